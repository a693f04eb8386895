#pragma once
// Writes LabVIEW Measurement (.lvm) text as LabVIEW's "Write To Measurement File" does with
// one header, X_Columns One (a time column), tab separator, decimal point, Time_Pref Relative:
// the file header, one segment header, the names row (X_Value, the channels, Comment), then a
// row per sample. readLvm reads it back (tested round trip), and so do NI's own tools.
//
//   LabVIEW Measurement<TAB>
//   Writer_Version<TAB>2 ... Date<TAB>2026/12/13, Time<TAB>10:31:12.345
//   ***End_of_Header***<TAB>
//   Channels<TAB>7, Samples<TAB>(empty: not known while recording), Y_Unit_Label, X0 0,
//   Delta_X 1/rate (shortest round trip), ***End_of_Header***
//   X_Value<TAB>Ax (V)<TAB>...<TAB>Vcc (V)<TAB>Comment
//   0.000000<TAB>2.4512031<TAB>...
//
// Samples is left empty because a recorder does not know the count when it writes the
// header; a LabVIEW file with one header holds the first write's count there, which readers
// then contradict (readLvm warns), so no count is the honest value.

#include <span>
#include <string>

#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::io {

struct LvmWriteOptions {
  std::string operator_name = "Geste";  // the Operator key
  int year = 2026;  // Date (file and segment headers)
  int month = 12;
  int day = 13;
  int hour = 10;  // Time
  int minute = 31;
  int second = 12;
  int millisecond = 345;
  int value_decimals = 7;  // digits after the point (−1: shortest round trip)
  int time_decimals = 6;   // of the X_Value column [s]
  bool isValid(std::string* why) const;
};

// The file header, segment header and names row for `channels` (names and units only) at
// `rate_hz`.
std::string lvmHeader(std::span<const Channel> channels, double rate_hz,
                      const LvmWriteOptions& options);
// One row (time, then the values, which must be finite), appended to `out`.
void appendLvmRow(std::string& out, double time_s, std::span<const double> values,
                  const LvmWriteOptions& options);

// A whole session, atomically (AtomicFile). Errors: options, lengths, non-finite values.
Status writeLvm(const Session& session, const std::string& path, const LvmWriteOptions& options = {});

}  // namespace geste::io
