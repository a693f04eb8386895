// process() is re-entrant (process.h): the workbench runs it on a worker thread while the
// user may start another run. Concurrent runs on different sessions and options give the
// same bits as the same runs one after the other; a shared session is only read.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

struct Job {
  sim::SimulatedSession simulated;
  ProcessingOptions options;
};

std::vector<Job> jobs() {
  std::vector<Job> out;
  for (int k = 0; k < 4; ++k) {
    const bool dynamic = k % 2 == 1;
    Job job{testing::simulateScenario(dynamic ? sim::Scenario::kDynamicZ : sim::Scenario::kStatic,
                                      300 + k, 2007),
            {}};
    job.options.calibration =
        sim::trueCalibration(job.simulated.truth.device, job.simulated.truth.gravity_mps2);
    job.options.mode = dynamic ? Mode::kDynamic : Mode::kStatic;
    job.options.filter.lowpass_hz = k < 2 ? 2.0 : 0.0;
    job.options.method = k == 2 ? attitude::StaticMethod::kWahba : attitude::StaticMethod::kTriad;
    out.push_back(std::move(job));
  }
  return out;
}

// Every curve of the result, in a fixed order (the dynamic ones empty in static mode, ...).
std::vector<const std::vector<double>*> curves(const ProcessingResult& r) {
  return {&r.roll_deg,
          &r.pitch_deg,
          &r.yaw_deg,
          &r.q_w,
          &r.q_x,
          &r.q_y,
          &r.q_z,
          &r.acc_x_mps2,
          &r.acc_norm_mps2,
          &r.field_z,
          &r.field_norm,
          &r.gravity_norm_error_mps2,
          &r.dip_error_deg,
          &r.theta_deg,
          &r.acc_earth_x_mps2,
          &r.acc_earth_y_mps2,
          &r.acc_earth_z_mps2,
          &r.axial_field_deviation,
          &r.vel_x_mps,
          &r.pos_z_m};
}

void expectSameBits(const ProcessingResult& a, const ProcessingResult& b) {
  const auto ca = curves(a), cb = curves(b);
  for (std::size_t c = 0; c < ca.size(); ++c) {
    ASSERT_EQ(ca[c]->size(), cb[c]->size()) << "curve " << c;
    for (std::size_t i = 0; i < ca[c]->size(); ++i) {
      // Bit equality; NaN (a held θ's deviation) equals NaN.
      const double x = (*ca[c])[i], y = (*cb[c])[i];
      ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << "curve " << c << " sample " << i;
    }
  }
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.warnings, b.warnings);
}

TEST(Reentrancy, ConcurrentRunsGiveTheSequentialBits) {
  const std::vector<Job> work = jobs();
  std::vector<ProcessingResult> sequential;
  for (const Job& job : work) {
    auto r = process(job.simulated.session, job.options);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    sequential.push_back(std::move(*r));
  }
  // Each job on its own thread, plus a second thread on job 0's session (shared, read-only).
  std::vector<std::optional<Result<ProcessingResult>>> concurrent(work.size() + 1);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < concurrent.size(); ++k) {
    const Job& job = work[k < work.size() ? k : 0];
    threads.emplace_back([&job, &slot = concurrent[k]] {
      slot.emplace(process(job.simulated.session, job.options));
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < concurrent.size(); ++k) {
    SCOPED_TRACE("job " + std::to_string(k));
    ASSERT_TRUE(concurrent[k].has_value());
    ASSERT_TRUE(concurrent[k]->ok()) << concurrent[k]->error().toString();
    expectSameBits(**concurrent[k], sequential[k < work.size() ? k : 0]);
  }
}

// A run cancelled on one thread does not disturb another run at the same time.
TEST(Reentrancy, ACancelOnOneThreadLeavesTheOtherRunWhole) {
  const std::vector<Job> work = jobs();
  auto reference = process(work[1].simulated.session, work[1].options);
  ASSERT_TRUE(reference.ok()) << reference.error().toString();
  ProcessingOptions cancelling = work[0].options;
  cancelling.progress = [](double fraction) { return fraction < 0.3; };
  std::optional<Result<ProcessingResult>> cancelled, whole;
  std::thread a([&] { cancelled.emplace(process(work[0].simulated.session, cancelling)); });
  std::thread b([&] { whole.emplace(process(work[1].simulated.session, work[1].options)); });
  a.join();
  b.join();
  ASSERT_FALSE(cancelled->ok());
  EXPECT_EQ(cancelled->error().kind, ErrorKind::kCancelled);
  ASSERT_TRUE(whole->ok()) << whole->error().toString();
  expectSameBits(**whole, *reference);
}

}  // namespace
}  // namespace geste::pipeline
