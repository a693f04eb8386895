#include "cli/cli_common.h"

#include <iostream>

#include "cli/option_flags.h"
#include "core/io/hdf5/broad_reader.h"
#include "core/io/bad_rows.h"
#include "core/io/session_reader.h"

namespace geste::cli {

void addSessionInputOptions(CLI::App* command, SessionInput& input) {
  command->add_option("FILE", input.file, "session file: NI text (.txt), LabVIEW .lvm, CSV, or HDF5 (BROAD layout)")
      ->required();
  command->add_option("--rate", input.rate_hz,
                      "sample rate [Hz], required when the file has no time column")
      ->check(CLI::PositiveNumber);
  command->add_option("--columns", input.columns,
                      "column roles left to right, e.g. time,ax,ay,az,hx,hy,hz,vcc ('-' skips)");
  command->add_option("--profile", input.profile, "sensor profile")
      ->check(CLI::IsMember({"medallion", "generic"}))
      ->capture_default_str();
  command
      ->add_option("--threads", input.threads,
                   "threads reading, processing and writing (0 = one per core; 1 when many "
                   "files run side by side, e.g. xargs -P); the results do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  command->add_flag("--skip-bad-rows", input.skip_bad_rows,
                    "leave out data rows that do not parse (a wrong cell count, a non-number, a "
                    "time going back) instead of failing; each is listed as a warning with its "
                    "line and counted (info --json: skipped_rows)");
}

Result<Session> loadSession(const SessionInput& input) {
  // An HDF5 file in the BROAD layout is a 9-axis session like any other.
  if (io::looksLikeHdf5(input.file)) {
    auto trial = io::readBroadTrial(input.file);
    if (!trial) return trial.error();
    return io::sessionFromBroadTrial(*trial);
  }
  io::ReadOptions options;
  options.rate_hz = input.rate_hz;
  options.threads = input.threads;
  options.skip_bad_rows = input.skip_bad_rows;
  if (!input.columns.empty()) {
    auto spec = parseColumnSpec(input.columns);
    if (!spec) return spec.error();
    options.columns = std::move(*spec);
  }
  auto session = io::readSession(input.file, options);
  if (session && session->skipped_rows > 0) {
    for (const std::string& w : session->warnings) {
      if (io::isBadRowWarning(w)) {
        std::cerr << "geste: warning: " << cliText(w) << '\n';
      }
    }
  }
  return session;
}

Result<SensorProfile> loadProfile(const SessionInput& input) {
  return SensorProfile::byName(input.profile);
}

int reportError(const Error& error) {
  std::cerr << "geste: " << cliText(error) << '\n';
  switch (error.kind) {
    case ErrorKind::kUsage: return kExitUsage;
    default: return kExitFailed;
  }
}

void printJson(const nlohmann::json& object) { std::cout << object.dump(2) << '\n'; }

}  // namespace geste::cli
