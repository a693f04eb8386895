#pragma once
// Where the program finds the data it ships (data/wmm/WMM2025.COF), at run time.
//
// Places searched, in order:
//   1. $GESTE_DATA_DIR/wmm/             the user's explicit choice wins
//   2. <executable's folder>/../share/geste/wmm/   an installed program (bin/ + share/)
//   3. <source tree>/data/wmm/          a program run from its build tree (the path is
//                                        compiled in: the build knows where its sources are)
// The executable's folder comes from /proc/self/exe (Linux); elsewhere place 2 is skipped.

#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/earth/magnetic_model.h"

namespace geste::earth {

// File name of the magnetic model the program ships.
inline constexpr std::string_view kShippedMagneticModelFile = "WMM2025.COF";

// The folders searched for the magnetic model, in the order above (missing ones included, so
// an error can list them).
std::vector<std::string> magneticModelSearchFolders();

// The first `folder/file_name` that exists as a regular file; otherwise an Io error that
// names every place searched and how to fix it (GESTE_DATA_DIR).
Result<std::string> findDataFile(const std::vector<std::string>& folders,
                                 std::string_view file_name);

// Finds and reads the shipped WMM2025.COF.
Result<MagneticModel> loadShippedMagneticModel();

}  // namespace geste::earth
