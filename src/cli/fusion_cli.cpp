#include "cli/fusion_cli.h"

namespace geste::cli {

void addFusionOptions(CLI::App* command, FusionCliOptions& o) {
  command->add_option("--filter", o.filter,
                      "Orientation filter: vqf (default), vqf-offline (forward-backward, "
                      "recordings only), madgwick, mahony")
      ->check(CLI::IsMember({"vqf", "vqf-offline", "madgwick", "mahony"}));
  command->add_flag("--6d", o.six_d,
                    "Gyroscope and accelerometer only (no magnetometer): heading is arbitrary");
  command->add_option("--tau-acc", o.tau_acc_s, "VQF accelerometer time constant [s] (3)");
  command->add_option("--tau-mag", o.tau_mag_s, "VQF magnetometer time constant [s] (9)");
  command->add_flag("--no-rest-bias", o.no_rest_bias, "VQF: no rest detection / bias at rest");
  command->add_flag("--no-motion-bias", o.no_motion_bias, "VQF: no bias estimation in motion");
  command->add_flag("--no-mag-rejection", o.no_mag_rejection,
                    "VQF: no magnetic disturbance rejection");
  command->add_option("--beta", o.beta, "Madgwick gain [rad/s] (0.12)");
  command->add_option("--kp", o.kp, "Mahony proportional gain [rad/s] (0.74)");
  command->add_option("--ki", o.ki, "Mahony integral gain [rad/s^2] (0.0012)");
  command->add_option("--offline-passes", o.offline_passes,
                      "vqf-offline: backward+forward pass pairs after the first pass (1)");
}

Result<fusion::FusionOptions> toFusionOptions(const FusionCliOptions& o) {
  auto kind = fusion::parseFilterKind(o.filter);
  if (!kind) return kind.error();
  fusion::FusionOptions f;
  f.filter = *kind;
  f.use_magnetometer = !o.six_d;
  f.vqf.tau_acc_s = o.tau_acc_s;
  f.vqf.tau_mag_s = o.tau_mag_s;
  f.vqf.rest_bias_estimation = !o.no_rest_bias;
  f.vqf.motion_bias_estimation = !o.no_motion_bias;
  f.vqf.mag_disturbance_rejection = !o.no_mag_rejection;
  f.madgwick.beta = o.beta;
  f.mahony.kp = o.kp;
  f.mahony.ki = o.ki;
  f.offline_passes = o.offline_passes;
  std::string why;
  if (!f.isValid(&why)) return Error::usage(why);
  return f;
}

}  // namespace geste::cli
