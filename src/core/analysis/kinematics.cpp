#include "core/analysis/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"

namespace geste::analysis {
namespace {

// Zero-phase high-pass of each component of a 3-vector series, in place.
Status highpass(std::vector<Vec3>& series, double rate_hz, double cutoff_hz, int order) {
  dsp::ButterworthSpec spec;
  spec.type = dsp::FilterType::kHighPass;
  spec.order = order;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  auto sos = dsp::designButterworth(spec);
  if (!sos) return sos.error();
  std::vector<double> component(series.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < series.size(); ++i) component[i] = series[i][k];
    auto filtered = dsp::filtfilt(*sos, component);
    if (!filtered) {
      Error e = filtered.error();
      e.message = "kinematics high-pass: " + e.message;
      return e;
    }
    for (std::size_t i = 0; i < series.size(); ++i) series[i][k] = (*filtered)[i];
  }
  return {};
}

}  // namespace

bool KinematicsOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(highpass_hz >= 0.0) || !std::isfinite(highpass_hz)) {
    return fail("highpass_hz must be a finite number >= 0 Hz (0 = off)");
  }
  if (highpass_order < 1 || highpass_order > 10) return fail("highpass_order must be 1..10");
  if (!initial_velocity_mps.allFinite() || !initial_position_m.allFinite() ||
      !gravity_earth_mps2.allFinite()) {
    return fail("the initial velocity, position and gravity must be finite");
  }
  if (mass_kg && (!std::isfinite(*mass_kg) || *mass_kg <= 0.0)) {
    return fail("mass_kg must be a finite number > 0 kg");
  }
  return true;
}

Result<KinematicsResult> integrateKinematics(std::span<const Vec3> acc,
                                             double sample_rate_hz,
                                             std::span<const SampleRange> still,
                                             const KinematicsOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("kinematics: " + why);
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0) {
    return Error::input("kinematics: the sample rate must be finite and > 0 Hz");
  }
  const std::size_t n = acc.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!acc[i].allFinite()) {
      return Error::input("kinematics: the acceleration is not finite at sample " +
                          std::to_string(i + 1));
    }
  }
  std::size_t previous_end = 0;
  for (const SampleRange& r : still) {
    if (r.begin >= r.end || r.end > n || r.begin < previous_end) {
      return Error::processing("kinematics: the still ranges must be non-empty, in order, "
                               "not overlapping and inside the series");
    }
    previous_end = r.end;
  }
  const double h = 1.0 / sample_rate_hz;
  KinematicsResult out;
  if (n == 0) return out;

  const bool zupt = options.zero_velocity_updates && !still.empty();
  if (!zupt) {
    out.velocity_mps = cumulativeIntegral(acc, h, options.rule, options.initial_velocity_mps);
  } else {
    out.velocity_mps.assign(n, Vec3::Zero());
    auto integrate = [&](std::size_t from, std::size_t to) {  // samples [from, to], v(from) = 0
      return cumulativeIntegral(acc.subspan(from, to - from + 1), h, options.rule);
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Before the first still period: anchored at its first sample.
    if (still.front().begin > 0) {
      const std::size_t b = still.front().begin;
      const std::vector<Vec3> u = integrate(0, b);
      for (std::size_t i = 0; i < b; ++i) out.velocity_mps[i] = u[i] - u[b];
      out.segments.push_back({0, b, 0.0, static_cast<double>(b) * h, false,
                              Vec3::Constant(nan), Vec3::Constant(nan)});
    }
    for (std::size_t k = 0; k + 1 < still.size(); ++k) {
      const std::size_t a = still[k].end - 1;
      const std::size_t b = still[k + 1].begin;
      const std::vector<Vec3> u = integrate(a, b);
      const double duration = static_cast<double>(b - a) * h;
      const Vec3 slope = u.back() / duration;
      for (std::size_t j = 0; j + a <= b; ++j) {
        out.velocity_mps[a + j] = u[j] - slope * (static_cast<double>(j) * h);
      }
      out.segments.push_back({a, b, static_cast<double>(a) * h, static_cast<double>(b) * h,
                              true, slope, u.back()});
      out.max_residual_drift_mps2 = std::max(out.max_residual_drift_mps2, slope.norm());
    }
    // After the last: integrated from v = 0, nothing to close it.
    if (still.back().end < n) {
      const std::size_t a = still.back().end - 1;
      const std::vector<Vec3> u = integrate(a, n - 1);
      for (std::size_t j = 0; j < u.size(); ++j) out.velocity_mps[a + j] = u[j];
      out.segments.push_back({a, n - 1, static_cast<double>(a) * h,
                              static_cast<double>(n - 1) * h, false, Vec3::Constant(nan),
                              Vec3::Constant(nan)});
    }
  }
  if (options.highpass_hz > 0.0) {
    if (Status s = highpass(out.velocity_mps, sample_rate_hz, options.highpass_hz,
                            options.highpass_order);
        !s) {
      return s.error();
    }
  }
  out.position_m = cumulativeIntegral(std::span<const Vec3>(out.velocity_mps), h, options.rule,
                                      options.initial_position_m);
  if (options.highpass_hz > 0.0) {
    if (Status s = highpass(out.position_m, sample_rate_hz, options.highpass_hz,
                            options.highpass_order);
        !s) {
      return s.error();
    }
  }
  if (options.mass_kg) {
    const double m = *options.mass_kg;
    const Vec3 offset = options.force_includes_gravity ? options.gravity_earth_mps2 : Vec3::Zero();
    out.force_N.resize(n);
    out.power_W.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      out.force_N[i] = m * (acc[i] + offset);
      out.power_W[i] = out.force_N[i].dot(out.velocity_mps[i]);
    }
    out.work_J = cumulativeIntegral(std::span<const double>(out.power_W), h, options.rule);
  }
  return out;
}

std::vector<Vec3> earthMotionAcceleration(std::span<const Vec3> acc_sensor_mps2,
                                          const Mat3& sensor_to_earth,
                                          const Vec3& gravity_earth_mps2) {
  std::vector<Vec3> out(acc_sensor_mps2.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = sensor_to_earth * acc_sensor_mps2[i] - gravity_earth_mps2;
  }
  return out;
}

}  // namespace geste::analysis
