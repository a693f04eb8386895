#pragma once
// What `geste protocol` and `geste report` share: the session, its calibration and the
// protocol's options, turned into a protocols::ProtocolOutcome (docs/protocols.md).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "cli/cli_common.h"
#include "core/protocols/protocol_outcome.h"

namespace geste::cli {

struct ProtocolCommandOptions {
  SessionInput input;
  std::string protocol;                  // --protocol lifting|archery|holds|cyclic
  std::string calibration;               // --calibration FILE
  std::string axis;                      // --axis x|y|z: lifting's guide (sensor axis)
  std::optional<double> mass_kg;         // --mass [kg]
  std::optional<double> gravity_mps2;    // --gravity [m/s²]
  std::optional<double> inclination_deg;  // --inclination [deg]
  std::string bow;                       // --bow FILE: archery's second medallion
  std::string bow_calibration;           // --bow-calibration FILE ("" = --calibration's)
  std::optional<double> start_marker_s;  // --start-marker [s]: cyclic
  std::optional<double> min_hold_s;      // --min-hold [s]: holds
  std::optional<double> max_jerk_rms;    // --max-jerk-rms [m/s³]: archery
};

void addProtocolOptions(CLI::App* command, ProtocolCommandOptions& options);

// Everything the report needs besides the outcome: the session as read and what was used.
struct ProtocolRun {
  Session session;
  std::optional<Calibration> calibration;
  protocols::ProtocolOutcome outcome;
};

// Reads the calibration, the session (and the bow's), runs the protocol. Errors as values
// with interfaces' exit statuses (usage: 2, input or processing: 1).
Result<ProtocolRun> runProtocolCommand(const ProtocolCommandOptions& options);

}  // namespace geste::cli
