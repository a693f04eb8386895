#pragma once
// What a result looks like on disk: which curves become which CSV columns, under which names,
// in which order (docs/cli.md "Output CSV"), and the `# key: value` lines that describe the
// run. The CLI and the workbench's export both go through here, so they write the same bytes.
//
//   static:  time_s,roll_deg,pitch_deg,yaw_deg
//            [,q_w,q_x,q_y,q_z] [,moving,disturbed,no_attitude,gravity_norm_error_mps2,
//            field_norm_error,dip_error_deg] [,acc_x_mps2,...,field_norm] [,reliable,filtered]
//   dynamic: time_s,ax_mps2,ay_mps2,az_mps2[,vx_mps,vy_mps,vz_mps,px_m,py_m,pz_m]
//            [,fx_N,fy_N,fz_N,power_W],axial_field_deviation [,theta_deg]
//            [,q_w,q_x,q_y,q_z] [,disturbed,no_attitude,unconstrained] [,acc_x_mps2,...]

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/io/csv_writer.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/processing_result.h"

namespace geste::pipeline {

struct ExportOptions {
  bool quaternion = false;  // --with-quaternion: q_w, q_x, q_y, q_z
  bool flags = false;       // --with-flags: 0/1 flag columns (+ static mode's confidence numbers)
  bool calibrated = false;  // --with-calibrated: the calibrated sensor-frame readings, norms
  bool angle = false;       // --with-angle (dynamic): θ about the free axis [deg]
  bool acceleration = false;  // --with-acceleration (fusion): earth-frame a (and v, p if computed)
  bool gyro_bias = false;     // --with-bias (fusion): the filter's gyro bias estimate [rad/s]
  // --with-reliability (static): `reliable` (0/1: the angles mean something, the sample is
  // neither moving nor without an attitude) and `filtered` (0/1: the angles are the low-pass
  // output; 0 everywhere without --lowpass), last.
  bool reliability = false;
};

// The columns after time_s. Flag columns are converted to 0/1 doubles and owned here; every
// other column is a view of the result's curve (no copy), so the result must outlive it.
class ExportTable {
 public:
  ExportTable() = default;
  ExportTable(const ExportTable&) = delete;  // the columns point into owned_
  ExportTable& operator=(const ExportTable&) = delete;
  ExportTable(ExportTable&&) = default;
  ExportTable& operator=(ExportTable&&) = default;

  const std::vector<io::CsvColumn>& columns() const { return columns_; }
  std::vector<std::string> names() const;  // time_s first

 private:
  friend Result<ExportTable> exportTable(const ProcessingResult&, const ExportOptions&);
  friend Result<ExportTable> exportFusion(const ProcessingResult&, const ExportOptions&,
                                          ExportTable);
  std::vector<io::CsvColumn> columns_;
  std::vector<std::vector<double>> owned_;
};

// Errors (kUsage): a group asked for that the run did not compute (e.g. quaternions with
// ResultContents::quaternions off, the angle in static mode, the reliability in dynamic mode).
Result<ExportTable> exportTable(const ProcessingResult& result, const ExportOptions& options);

// The ProcessingOptions and ResultContents a run needs for these export options: the CLI
// computes only what it writes.
ResultContents contentsFor(const ExportOptions& options);

// What the run was, as `# key: value` lines (--with-metadata): software, source, mode, method
// or free axis, calibration, filters, Earth references, site, static interval, and a summary.
// `calibration_source` is the calibration file's name ("" = none).
std::vector<std::pair<std::string, std::string>> describeRun(const Session& session,
                                                             const ProcessingOptions& options,
                                                             const ProcessingResult& result,
                                                             std::string_view calibration_source);

// The result's CSV through io::writeCsv (atomic: the file appears whole or not at all).
Status writeResultCsv(const std::string& path, const ProcessingResult& result,
                      const ExportTable& table,
                      const std::vector<std::pair<std::string, std::string>>& metadata = {},
                      const ProgressCallback& progress = {}, int threads = 0);

}  // namespace geste::pipeline
