#include "core/calibration/sample_selection.h"

#include <algorithm>
#include <cmath>

#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"

namespace geste::calib {

namespace {

std::size_t samplesFor(double seconds, double rate_hz) {
  return static_cast<std::size_t>(std::llround(std::max(0.0, seconds) * rate_hz));
}

// Std of x over the centred window of `width` samples (cut at the ends), per sample; x is
// offset by `offset` first so that the running sums do not cancel.
std::vector<double> localStd(std::span<const double> x, std::size_t width, double offset) {
  const std::size_t n = x.size();
  std::vector<double> s1(n + 1, 0.0), s2(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = x[i] - offset;
    s1[i + 1] = s1[i] + v;
    s2[i + 1] = s2[i] + v * v;
  }
  const std::size_t half = std::max<std::size_t>(1, width / 2);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= half ? i - half : 0;
    const std::size_t hi = std::min(n, i + half + 1);
    const double m = static_cast<double>(hi - lo);
    const double mean = (s1[hi] - s1[lo]) / m;
    out[i] = std::sqrt(std::max(0.0, (s2[hi] - s2[lo]) / m - mean * mean));
  }
  return out;
}

// Widens every set flag by `guard` samples on both sides.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& flags, std::size_t guard) {
  const std::size_t n = flags.size();
  std::vector<std::uint8_t> out(flags);
  if (guard == 0) return out;
  std::size_t last = 0;
  bool seen = false;
  for (std::size_t i = 0; i < n; ++i) {  // forward: within guard after a flag
    if (flags[i]) {
      last = i;
      seen = true;
    } else if (seen && i - last <= guard) {
      out[i] = 1;
    }
  }
  seen = false;
  for (std::size_t j = n; j-- > 0;) {  // backward: within guard before a flag
    if (flags[j]) {
      last = j;
      seen = true;
    } else if (seen && last - j <= guard) {
      out[j] = 1;
    }
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

Selection finish(std::vector<std::uint8_t> motion, std::vector<std::uint8_t> norm,
                 std::size_t guard) {
  motion = dilate(motion, guard);
  norm = dilate(norm, guard);
  const std::size_t n = norm.size();
  Selection s;
  s.use.assign(n, 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!motion.empty() && motion[i]) {
      s.use[i] = 0;
      ++s.rejected_motion;
    } else if (norm[i]) {
      s.use[i] = 0;
      ++s.rejected_norm;
    } else {
      ++s.used;
    }
  }
  for (std::size_t i = 0; i < n;) {
    if (s.use[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && !s.use[j]) ++j;
    s.rejected_runs.push_back({i, j});
    i = j;
  }
  return s;
}

std::vector<std::uint8_t> normFlags(std::span<const double> n, double reference_norm,
                                    double tolerance, double cutoff_hz, double rate_hz) {
  const std::vector<double> lp = lowpassed(n, cutoff_hz, rate_hz);
  std::vector<std::uint8_t> flags(n.size(), 0);
  for (std::size_t i = 0; i < n.size(); ++i) {
    flags[i] = std::abs(lp[i] - reference_norm) > tolerance * reference_norm ? 1 : 0;
  }
  return flags;
}

}  // namespace

std::vector<double> norms(std::span<const Vec3> ratios, const LinearModel& model) {
  std::vector<double> out(ratios.size());
  for (std::size_t i = 0; i < ratios.size(); ++i) out[i] = (model.K * (ratios[i] - model.b)).norm();
  return out;
}

std::vector<double> lowpassed(std::span<const double> x, double cutoff_hz, double rate_hz) {
  dsp::ButterworthSpec spec;
  spec.order = 2;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  if (spec.isValid(nullptr)) {
    if (auto sos = dsp::designButterworth(spec)) {
      if (x.size() > dsp::padLength(*sos, {})) {
        if (auto y = dsp::filtfilt(*sos, x)) return std::move(*y);
      }
    }
  }
  return std::vector<double>(x.begin(), x.end());
}

Selection selectQuasiStatic(std::span<const Vec3> ratios, const LinearModel& model,
                            double reference_norm, double rate_hz,
                            const SelectionOptions& options) {
  const std::vector<double> n = norms(ratios, model);
  const std::size_t width = std::max<std::size_t>(3, samplesFor(options.window_s, rate_hz));
  const std::vector<double> sd = localStd(n, width, reference_norm);
  const double threshold =
      std::clamp(options.motion_std_factor * median(sd),
                 options.motion_std_min_fraction * reference_norm,
                 options.motion_std_max_fraction * reference_norm);
  std::vector<std::uint8_t> motion(n.size(), 0);
  for (std::size_t i = 0; i < n.size(); ++i) motion[i] = sd[i] > threshold ? 1 : 0;
  Selection s = finish(std::move(motion),
                       normFlags(n, reference_norm, options.accel_norm_tolerance,
                                 options.norm_lowpass_hz, rate_hz),
                       samplesFor(options.guard_s, rate_hz));
  s.motion_threshold = threshold;
  return s;
}

Selection rejectFieldOutliers(std::span<const Vec3> ratios, const LinearModel& model,
                              double reference_norm, double rate_hz,
                              const SelectionOptions& options) {
  const std::vector<double> n = norms(ratios, model);
  return finish({}, normFlags(n, reference_norm, options.field_norm_tolerance,
                              options.norm_lowpass_hz, rate_hz),
                samplesFor(options.guard_s, rate_hz));
}

std::vector<SampleRun> stillRuns(std::span<const Vec3> ratios, const LinearModel& model,
                                 double reference_norm, double rate_hz, double window_s,
                                 double still_fraction, double min_s) {
  const std::size_t n = ratios.size();
  const std::size_t width = std::max<std::size_t>(3, samplesFor(window_s, rate_hz));
  std::vector<double> var(n, 0.0);
  std::vector<double> axis(n);
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < n; ++i) axis[i] = (model.K.row(k) * (ratios[i] - model.b))(0);
    const std::vector<double> sd = localStd(axis, width, axis.empty() ? 0.0 : axis.front());
    for (std::size_t i = 0; i < n; ++i) var[i] += sd[i] * sd[i];
  }
  const double limit = still_fraction * reference_norm;
  const std::size_t min_len = std::max<std::size_t>(1, samplesFor(min_s, rate_hz));
  std::vector<SampleRun> runs;
  for (std::size_t i = 0; i < n;) {
    if (std::sqrt(var[i]) > limit) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && std::sqrt(var[j]) <= limit) ++j;
    if (j - i >= min_len) runs.push_back({i, j});
    i = j;
  }
  return runs;
}

}  // namespace geste::calib
