#include "cli/protocol_cli.h"

#include "cli/pipeline_cli.h"
#include "core/model/calibration_json.h"

namespace geste::cli {

void addProtocolOptions(CLI::App* c, ProtocolCommandOptions& o) {
  addSessionInputOptions(c, o.input);
  c->add_option("--protocol", o.protocol, "the coach's protocol")
      ->required()
      ->check(CLI::IsMember({"lifting", "archery", "holds", "cyclic"}));
  c->add_option("--calibration", o.calibration,
                "calibration file (geste calibrate); required for the medallion profile");
  c->add_option("--axis", o.axis,
                "lifting: the sensor axis along the bar's guide (default: the earth vertical)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  c->add_option("--mass", o.mass_kg, "lifting: the load (bar + plates) [kg]: force and power")
      ->check(positiveNumber("kg"));
  c->add_option("--gravity", o.gravity_mps2, "gravity [m/s²] (default 9.81)")
      ->check(positiveNumber("m/s²"));
  c->add_option("--inclination", o.inclination_deg, "magnetic inclination [deg] (default 64)")
      ->check(finiteNumber())
      ->check(CLI::Range(-90.0, 90.0));
  c->add_option("--bow", o.bow,
                "archery: the session of a second medallion on the bow (aligned on the "
                "release shock; adds the hand - bow differential)");
  c->add_option("--bow-calibration", o.bow_calibration,
                "archery: the bow medallion's own calibration (default: --calibration's)");
  c->add_option("--start-marker", o.start_marker_s,
                "cyclic: time of the start signal [s, session time]: adds the reaction time")
      ->check(finiteNumber());
  c->add_option("--min-hold", o.min_hold_s, "holds: a hold counts from this long [s] (default 2)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--max-jerk-rms", o.max_jerk_rms,
                "archery: a draw is smooth up to this jerk RMS [m/s³] (default 15)")
      ->check(positiveNumber("m/s³"));
}

namespace {

Result<protocols::ProtocolSession> prepare(const SessionInput& input,
                                           const std::optional<Calibration>& calibration,
                                           const SensorProfile& profile,
                                           const protocols::ProtocolSessionOptions& options,
                                           Session* keep) {
  auto session = loadSession(input);
  if (!session) return session.error();
  auto prepared = protocols::prepareSession(*session, calibration, profile, options);
  if (!prepared) {
    Error e = prepared.error();
    if (e.file.empty() && e.kind != ErrorKind::kUsage) e.message = input.file + ": " + e.message;
    return e;
  }
  if (keep) *keep = std::move(*session);
  return prepared;
}

}  // namespace

Result<ProtocolRun> runProtocolCommand(const ProtocolCommandOptions& o) {
  auto protocol = protocols::parseProtocol(o.protocol);
  if (!protocol) return protocol.error();
  auto profile = loadProfile(o.input);
  if (!profile) return profile.error();
  if (profile->ratiometric && o.calibration.empty()) {
    return Error::usage("--calibration CALIBRATION.json is required: the " + profile->name +
                        " profile's channels are voltages (make one with geste calibrate)");
  }
  if (!o.bow.empty() && *protocol != protocols::Protocol::kArchery) {
    return Error::usage("--bow is for --protocol archery");
  }
  if (!o.bow_calibration.empty() && o.bow.empty()) {
    return Error::usage("--bow-calibration needs --bow FILE");
  }
  if (o.mass_kg && *protocol != protocols::Protocol::kLifting) {
    return Error::usage("--mass is for --protocol lifting");
  }
  if (o.start_marker_s && *protocol != protocols::Protocol::kCyclic) {
    return Error::usage("--start-marker is for --protocol cyclic");
  }
  ProtocolRun run;
  if (!o.calibration.empty()) {
    auto calibration = readCalibrationFile(o.calibration);
    if (!calibration) return calibration.error();
    run.calibration = std::move(*calibration);
  }
  protocols::ProtocolSessionOptions session_options;
  session_options.references = attitude::AttitudeReferences::fromSite(
      o.gravity_mps2.value_or(kSeedGravity_mps2), o.inclination_deg.value_or(kSeedInclination_deg),
      profile->field_polarity);
  auto wrist = prepare(o.input, run.calibration, *profile, session_options, &run.session);
  if (!wrist) return wrist.error();

  protocols::ProtocolRunOptions options;
  options.protocol = *protocol;
  options.lifting.mass_kg = o.mass_kg;
  if (!o.axis.empty()) options.lifting.guide_sensor_axis = o.axis[0] - 'x';
  if (o.min_hold_s) options.holds.min_hold_s = *o.min_hold_s;
  if (o.max_jerk_rms) options.archery.max_smooth_jerk_rms_mps3 = *o.max_jerk_rms;
  options.cyclic.start_marker_s = o.start_marker_s;
  std::optional<protocols::ProtocolSession> bow;
  if (!o.bow.empty()) {
    SessionInput bow_input = o.input;
    bow_input.file = o.bow;
    std::optional<Calibration> bow_calibration = run.calibration;
    if (!o.bow_calibration.empty()) {
      auto c = readCalibrationFile(o.bow_calibration);
      if (!c) return c.error();
      bow_calibration = std::move(*c);
    }
    auto b = prepare(bow_input, bow_calibration, *profile, session_options, nullptr);
    if (!b) return b.error();
    bow = std::move(*b);
    options.bow = &*bow;
    options.bow_file = o.bow;
  }
  auto outcome = protocols::runProtocol(*wrist, options);
  if (!outcome) {
    Error e = outcome.error();
    if (e.kind == ErrorKind::kProcessing) e.message = o.input.file + ": " + e.message;
    return e;
  }
  run.outcome = std::move(*outcome);
  return run;
}

}  // namespace geste::cli
