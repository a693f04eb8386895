#pragma once
// MATLAB / Octave export through Debian's matio: the same curves, range and description as
// the CSV export (csv_export.h), for researchers who continue in MATLAB or Octave.
//
// Layout (a level-5 MAT file, zlib-compressed: MATLAB ≥ 7, Octave, scipy.io.loadmat read it;
// v7.3/HDF5 was rejected, as scipy and older Octave need extra packages for it):
//   time_s            N×1 double
//   <variable>        N×1 double per curve, named matVariableName(column) ("ax (V)" -> ax_V)
//   geste_columns     1×K cell of the CSV column names, in the same order
//   geste_variables   1×K cell of the variable names
//   geste_units       1×K cell of the units ("" unknown)
//   geste_metadata    M×2 cell of {key, value} (only with a description)
// The values are the same doubles as the CSV's (bit for bit); the file appears whole or not at
// all (written beside the target, renamed at the end).

#include <string>

#include "ui/export/csv_export.h"
#include "ui/export/export_curves.h"
#include "core/common/progress.h"
#include "core/common/result.h"

namespace geste::app {

// A valid MATLAB identifier for a column: letters, digits and '_' (others become '_', runs
// collapsed, trailing '_' dropped), starting with a letter ("x" prefixed otherwise), at most
// 63 characters.
std::string matVariableName(const std::string& column);

// The request's dialect is ignored (a .mat file holds doubles, not text).
Status writeCurvesMat(const ExportCurves& curves, const CsvExportRequest& request,
                      const ProgressCallback& progress = {});

// matio's version, "1.5.23".
std::string matioVersion();

}  // namespace geste::app
