#pragma once
// Shared by the protocol tests: simulator sessions converted with the device's true
// calibration, and the bundled samples (data/) with their truth JSON.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "core/protocols/protocol_session.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"

namespace geste::protocols::testing {

struct Simulated {
  sim::SimulatedSession sim;
  ProtocolSession session;
};

inline std::optional<Simulated> simulateSession(const sim::ScenarioOptions& options) {
  auto simulated = sim::simulate(options);
  EXPECT_TRUE(simulated.ok()) << simulated.error().toString();
  if (!simulated.ok()) return std::nullopt;
  const Calibration calibration =
      sim::trueCalibration(simulated->truth.device, simulated->truth.gravity_mps2);
  auto session = prepareSession(simulated->session, calibration, SensorProfile::medallion());
  EXPECT_TRUE(session.ok()) << session.error().toString();
  if (!session.ok()) return std::nullopt;
  return Simulated{std::move(*simulated), std::move(*session)};
}

inline sim::ScenarioOptions scenario(sim::Scenario which, std::uint64_t seed) {
  sim::ScenarioOptions options;
  options.scenario = which;
  options.seed = seed;
  options.record_truth_samples = false;
  return options;
}

inline std::string sampleDataPath(const std::string& name) {
  return std::string(GESTE_SOURCE_DATA_DIR) + "/" + name;
}

inline nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

// A bundled sample (data/NAME.txt) with the shared true calibration and its truth.
struct Sample {
  ProtocolSession session;
  nlohmann::json truth;
};

inline std::optional<Sample> loadSample(const std::string& stem) {
  auto session = io::readSession(sampleDataPath(stem + ".txt"));
  EXPECT_TRUE(session.ok()) << session.error().toString();
  auto calibration =
      readCalibrationFile(sampleDataPath("calibration-tumble.truth-calibration.json"));
  EXPECT_TRUE(calibration.ok()) << calibration.error().toString();
  if (!session.ok() || !calibration.ok()) return std::nullopt;
  auto prepared = prepareSession(*session, *calibration, SensorProfile::medallion());
  EXPECT_TRUE(prepared.ok()) << prepared.error().toString();
  if (!prepared.ok()) return std::nullopt;
  return Sample{std::move(*prepared), readJsonFile(sampleDataPath(stem + ".truth.json"))};
}

}  // namespace geste::protocols::testing
