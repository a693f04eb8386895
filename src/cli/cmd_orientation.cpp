// geste orientation FILE --filter vqf|vqf-offline|madgwick|mahony [--6d] -o OUT.csv
// Free 3-D orientation of a 9-axis (or 6-axis) recording: a session with gx gy gz channels
// (CSV/TSV, NI text, LVM: units from the headers or --acc-unit/--gyr-unit/--mag-unit) or an HDF5
// file in the BROAD layout. Writes time_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg: the quaternion
// maps sensor → earth (NWU, magnetic north; with --6d the heading is the gyro's own, arbitrary),
// the angles are Z-Y-X of the same rotation (docs/cli.md, docs/fusion.md).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/fusion_cli.h"
#include "core/attitude/rotation.h"
#include "core/fusion/imu_from_session.h"
#include "core/fusion/orientation_filter.h"
#include "core/io/csv_writer.h"
#include "core/io/hdf5/broad_reader.h"

namespace geste::cli {
namespace {

struct OrientationCommandOptions {
  SessionInput input;
  FusionCliOptions fusion;
  fusion::ImuUnitOptions units;
  std::string output;
  bool with_bias = false;   // --with-bias
  bool with_flags = false;  // --with-flags
};

Result<ImuSeries> loadImu(const OrientationCommandOptions& o) {
  if (io::looksLikeHdf5(o.input.file)) {
    auto trial = io::readBroadTrial(o.input.file);
    if (!trial) return trial.error();
    return std::move(trial->imu);
  }
  auto session = loadSession(o.input);
  if (!session) return session.error();
  auto imu = fusion::imuSeriesFromSession(*session, o.units);
  if (!imu) return imu.error();
  for (const std::string& w : session->warnings) imu->warnings.insert(imu->warnings.begin(), w);
  return imu;
}

int runOrientation(const OrientationCommandOptions& o) {
  auto options = toFusionOptions(o.fusion);
  if (!options) return reportError(options.error());
  auto imu = loadImu(o);
  if (!imu) return reportError(imu.error());
  for (const std::string& w : imu->warnings) std::cerr << "geste: warning: " << w << '\n';
  auto series = fusion::estimateOrientation(*imu, *options);
  if (!series) {
    Error e = series.error();
    if (e.file.empty()) e.file = o.input.file;
    return reportError(e);
  }
  const std::size_t n = imu->size();
  std::vector<std::vector<double>> cols(8 + (o.with_bias ? 3 : 0) + (o.with_flags ? 2 : 0),
                                        std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const fusion::Quaternion& q = series->quaternion[i];
    cols[0][i] = q.w;
    cols[1][i] = q.x;
    cols[2][i] = q.y;
    cols[3][i] = q.z;
    const auto e = attitude::eulerFromQuaternion(fusion::toEigen(q));
    cols[4][i] = e.roll_deg;
    cols[5][i] = e.pitch_deg;
    cols[6][i] = e.yaw_deg;
  }
  std::vector<std::string> names = {"qw", "qx", "qy", "qz", "roll_deg", "pitch_deg", "yaw_deg"};
  std::size_t next = 7;
  if (o.with_bias) {
    for (int c = 0; c < 3; ++c) {
      for (std::size_t i = 0; i < n; ++i) cols[next][i] = series->gyro_bias_rps[i][c];
      names.push_back(std::string("gyro_bias_") + "xyz"[c] + "_rps");
      ++next;
    }
  }
  if (o.with_flags) {
    for (std::size_t i = 0; i < n; ++i) {
      cols[next][i] = series->rest[i];
      cols[next + 1][i] = series->mag_disturbed[i];
    }
    names.push_back("rest");
    names.push_back("mag_disturbed");
    next += 2;
  }
  std::vector<io::CsvColumn> columns;
  for (std::size_t c = 0; c < next; ++c) columns.push_back({names[c], cols[c]});
  io::CsvWriteOptions write;
  write.threads = o.input.threads;
  auto status = io::writeCsv(o.output, TimeBase::explicitTimes(imu->time_s), columns, write);
  if (!status) return reportError(status.error());
  return kExitOk;
}

}  // namespace

void registerOrientationCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<OrientationCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "orientation", "Free 3-D orientation from gyroscope + accelerometer (+ magnetometer)");
  addSessionInputOptions(cmd, options->input);
  addFusionOptions(cmd, options->fusion);
  cmd->add_option("--acc-unit", options->units.acc_unit,
                  "Accelerometer unit when the file does not say (or to override): m/s^2, g");
  cmd->add_option("--gyr-unit", options->units.gyr_unit,
                  "Gyroscope unit when the file does not say (or to override): rad/s, deg/s");
  cmd->add_option("--mag-unit", options->units.mag_unit,
                  "Magnetometer unit: uT, nT, gauss, mG, counts (only direction and relative norm "
                  "matter)");
  cmd->add_option("-o,--output", options->output, "Output CSV")->required();
  cmd->add_flag("--with-bias", options->with_bias, "Add the gyro bias estimate (rad/s)");
  cmd->add_flag("--with-flags", options->with_flags, "Add the rest and magnetic-disturbance flags");
  cmd->callback([options, &exit_status] { exit_status = runOrientation(*options); });
}

}  // namespace geste::cli
