// The block-by-block calibration of the static mode gives analysis::applyCalibration's
// numbers bit for bit, and its errors and warnings word for word, in every profile and supply
// case.

#include "core/pipeline/calibrated_blocks.h"

#include <gtest/gtest.h>

#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::simulateScenario;

void expectSameAsApplyCalibration(const Session& session, const Calibration& calibration,
                                  const SensorProfile& profile,
                                  const analysis::ApplyCalibrationOptions& options = {}) {
  auto expected = analysis::applyCalibration(session, calibration, profile, options);
  auto blocks = CalibratedBlocks::create(session, calibration, profile, options);
  ASSERT_EQ(expected.ok(), blocks.ok());
  if (!expected.ok()) {
    EXPECT_EQ(blocks.error().toString(), expected.error().toString());
    return;
  }
  EXPECT_EQ(blocks->warnings(), expected->warnings);
  const std::size_t n = session.rows();
  ASSERT_EQ(blocks->size(), n);
  // In uneven blocks, as the static mode reads them.
  std::vector<Vec3> acc(777), field(777);
  for (std::size_t begin = 0; begin < n; begin += acc.size()) {
    const std::size_t m = std::min(acc.size(), n - begin);
    ASSERT_TRUE(blocks->convert(begin, std::span(acc).first(m), std::span(field).first(m)).ok());
    for (std::size_t j = 0; j < m; ++j) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(acc[j][k], expected->acc_sensor_mps2[begin + j][k]) << begin + j;
        ASSERT_EQ(field[j][k], expected->field_sensor_unit[begin + j][k]) << begin + j;
      }
    }
  }
  auto all = blocks->all();
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->vcc_V, expected->vcc_V);
  EXPECT_EQ(all->vcc_from_channel, expected->vcc_from_channel);
  EXPECT_EQ(all->warnings, expected->warnings);
}

class CalibratedBlocksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    simulated_ = simulateScenario(sim::Scenario::kStatic, 3, 2007);
    calibration_ = sim::trueCalibration(simulated_.truth.device, simulated_.truth.gravity_mps2);
  }
  sim::SimulatedSession simulated_;
  Calibration calibration_;
};

TEST_F(CalibratedBlocksTest, MedallionWithTheLoggedSupply) {
  expectSameAsApplyCalibration(simulated_.session, calibration_, SensorProfile::medallion());
}

TEST_F(CalibratedBlocksTest, MedallionWithTheCalibrationsSupply) {
  analysis::ApplyCalibrationOptions constant;
  constant.vcc_source = analysis::VccSource::kCalibration;
  expectSameAsApplyCalibration(simulated_.session, calibration_, SensorProfile::medallion(),
                               constant);
  Session no_vcc = simulated_.session;
  std::erase_if(no_vcc.channels, [](const Channel& c) { return c.name == "vcc"; });
  expectSameAsApplyCalibration(no_vcc, calibration_, SensorProfile::medallion());
}

TEST_F(CalibratedBlocksTest, GenericReadingsWithAndWithoutCalibration) {
  expectSameAsApplyCalibration(simulated_.session, calibration_, SensorProfile::generic());
  expectSameAsApplyCalibration(simulated_.session, Calibration{}, SensorProfile::generic());
  Session in_g = simulated_.session;
  for (Channel& c : in_g.channels) {
    if (c.name == "ax" || c.name == "ay" || c.name == "az") c.unit = "g";
  }
  expectSameAsApplyCalibration(in_g, Calibration{}, SensorProfile::generic());
}

TEST_F(CalibratedBlocksTest, SameErrorsAsApplyCalibration) {
  // A missing channel and a calibration without its magnetometer entry.
  Session missing = simulated_.session;
  std::erase_if(missing.channels, [](const Channel& c) { return c.name == "hy"; });
  expectSameAsApplyCalibration(missing, calibration_, SensorProfile::medallion());
  Calibration half = calibration_;
  half.magnetometer.reset();
  expectSameAsApplyCalibration(simulated_.session, half, SensorProfile::medallion());
  // A dead supply in row 1234: the same words, the row in the whole session.
  Session dead = simulated_.session;
  dead.find("vcc")->values[1233] = 0.0;
  auto expected = analysis::applyCalibration(dead, calibration_, SensorProfile::medallion());
  ASSERT_FALSE(expected.ok());
  auto blocks = CalibratedBlocks::create(dead, calibration_, SensorProfile::medallion(), {});
  ASSERT_TRUE(blocks.ok());  // row 1 is fine
  auto all = blocks->all();
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.error().toString(), expected.error().toString());
  EXPECT_NE(all.error().message.find("row 1234"), std::string::npos);
}

}  // namespace
}  // namespace geste::pipeline
