#pragma once
// The options `geste orientation` and `geste evaluate` share: the filter and its documented
// parameters (docs/fusion.md), turned into a fusion::FusionOptions.

#include <CLI/CLI.hpp>
#include <string>

#include "core/common/result.h"
#include "core/fusion/orientation_filter.h"

namespace geste::cli {

struct FusionCliOptions {
  std::string filter = "vqf";  // --filter vqf|vqf-offline|madgwick|mahony
  bool six_d = false;          // --6d: no magnetometer
  double tau_acc_s = fusion::VqfParams{}.tau_acc_s;  // --tau-acc [s]
  double tau_mag_s = fusion::VqfParams{}.tau_mag_s;  // --tau-mag [s]
  bool no_rest_bias = false;       // --no-rest-bias
  bool no_motion_bias = false;     // --no-motion-bias
  bool no_mag_rejection = false;   // --no-mag-rejection
  double beta = fusion::MadgwickParams{}.beta;  // --beta [rad/s]
  double kp = fusion::MahonyParams{}.kp;        // --kp [rad/s]
  double ki = fusion::MahonyParams{}.ki;        // --ki [rad/s²]
  int offline_passes = 1;                       // --offline-passes
};

void addFusionOptions(CLI::App* command, FusionCliOptions& options);
Result<fusion::FusionOptions> toFusionOptions(const FusionCliOptions& options);

}  // namespace geste::cli
