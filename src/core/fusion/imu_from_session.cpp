#include "core/fusion/imu_from_session.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace geste::fusion {
namespace {

std::string squeeze(const std::string& unit) {
  std::string out;
  for (char c : unit) {
    if (c != ' ') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

Error unknownUnit(const char* what, const std::string& unit, const char* accepted) {
  return Error::input(std::string("unknown ") + what + " unit '" + unit + "': expected " + accepted);
}

constexpr double kStandardGravity_mps2 = 9.80665;

}  // namespace

bool ImuUnitOptions::isValid(std::string* why) const {
  for (const auto& [unit, scale] : {std::pair{&acc_unit, &accelerationScale},
                                    std::pair{&gyr_unit, &rateScale},
                                    std::pair{&mag_unit, &fieldScale}}) {
    if (unit->empty()) continue;
    auto s = scale(*unit);
    if (!s) {
      if (why) *why = s.error().message;
      return false;
    }
  }
  if (!(std::isfinite(max_jitter) && max_jitter >= 0.0)) {
    if (why) *why = "max_jitter must be a finite fraction ≥ 0";
    return false;
  }
  return true;
}

Result<double> accelerationScale(const std::string& unit) {
  const std::string u = squeeze(unit);
  if (u == "m/s^2" || u == "m/s²" || u == "mps2" || u == "m/s2" || u == "ms-2" || u == "m.s-2") {
    return 1.0;
  }
  if (u == "g") return kStandardGravity_mps2;
  return unknownUnit("acceleration", unit, "m/s^2 or g");
}

Result<double> rateScale(const std::string& unit) {
  const std::string u = squeeze(unit);
  if (u == "rad/s" || u == "rps" || u == "rad.s-1" || u == "rads-1") return 1.0;
  if (u == "deg/s" || u == "°/s" || u == "dps" || u == "deg.s-1" || u == "degs-1") {
    return M_PI / 180.0;
  }
  return unknownUnit("angular rate", unit, "rad/s or deg/s");
}

Result<double> fieldScale(const std::string& unit) {
  const std::string u = squeeze(unit);
  if (u == "ut" || u == "µt" || u == "μt" || u == "microtesla") return 1.0;
  if (u == "nt") return 1e-3;
  if (u == "gauss" || u == "g" || u == "gs") return 100.0;
  if (u == "mg" || u == "milligauss") return 0.1;
  if (u == "counts" || u == "count" || u == "raw" || u == "lsb" || u == "au" || u == "a.u.") return 1.0;
  return unknownUnit("magnetic field", unit, "uT, nT, gauss, mG or counts");
}

Result<ImuSeries> imuSeriesFromSession(const Session& session, const ImuUnitOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  const std::size_t n = session.rows();
  if (n < 2) return Error::input(session.source_path + ": fewer than 2 samples");

  struct Triple {
    const Channel* c[3] = {nullptr, nullptr, nullptr};
  };
  auto find3 = [&](const char* prefix) {
    Triple t;
    const char axes[3] = {'x', 'y', 'z'};
    for (int i = 0; i < 3; ++i) t.c[i] = session.find(std::string(prefix) + axes[i]);
    return t;
  };
  const Triple acc = find3("a");
  const Triple gyr = find3("g");
  const Triple mag = find3("h");
  auto complete = [](const Triple& t) { return t.c[0] && t.c[1] && t.c[2]; };
  if (!complete(acc) || !complete(gyr)) {
    return Error::input(session.source_path +
                        ": an orientation needs the channels ax ay az (accelerometer) and gx gy gz "
                        "(gyroscope); found " +
                        [&] {
                          std::string names;
                          for (const auto& c : session.channels) names += (names.empty() ? "" : " ") + c.name;
                          return names.empty() ? std::string("none") : names;
                        }() + " (name the columns with --columns, e.g. time,ax,ay,az,gx,gy,gz,hx,hy,hz)");
  }
  const bool has_mag = complete(mag);

  auto scaleOf = [](const Triple& t, const std::string& forced, auto fn,
                    const std::string& fallback) -> Result<double> {
    std::string unit = forced;
    if (unit.empty()) unit = t.c[0]->unit;
    if (unit.empty()) unit = fallback;
    return fn(unit);
  };
  auto acc_scale = scaleOf(acc, options.acc_unit, accelerationScale, "m/s^2");
  if (!acc_scale) return acc_scale.error();
  auto gyr_scale = scaleOf(gyr, options.gyr_unit, rateScale, "rad/s");
  if (!gyr_scale) return gyr_scale.error();
  double mag_scale = 1.0;
  if (has_mag) {
    auto s = scaleOf(mag, options.mag_unit, fieldScale, "uT");
    if (!s) return s.error();
    mag_scale = *s;
  }

  ImuSeries imu;
  imu.source_path = session.source_path;
  const std::vector<double> t_in = session.time.materialize();

  // Samples kept: the first of each run of equal times.
  std::vector<std::size_t> keep;
  keep.reserve(n);
  keep.push_back(0);
  std::size_t repeated = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (t_in[i] < t_in[keep.back()]) {
      std::ostringstream os;
      os << session.source_path << ": the time goes backwards at sample " << i + 1 << " ("
         << t_in[i] << " s after " << t_in[keep.back()] << " s)";
      return Error::input(os.str());
    }
    if (t_in[i] == t_in[keep.back()]) {
      ++repeated;
      continue;
    }
    keep.push_back(i);
  }
  if (keep.size() < 2) return Error::input(session.source_path + ": all samples have the same time");
  if (repeated > 0) {
    imu.warnings.push_back(std::to_string(repeated) +
                           " repeated samples (same time as the previous one) were dropped");
  }
  std::vector<double> steps(keep.size() - 1);
  for (std::size_t k = 1; k < keep.size(); ++k) steps[k - 1] = t_in[keep[k]] - t_in[keep[k - 1]];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median_step = sorted[sorted.size() / 2];
  double worst = 0.0;
  for (double s : steps) worst = std::max(worst, std::abs(s - median_step) / median_step);
  const bool resample = worst > options.max_jitter;

  auto sampleAt = [&](const Triple& t, double scale, std::size_t i) {
    return std::array<double, 3>{t.c[0]->values[i] * scale, t.c[1]->values[i] * scale,
                                 t.c[2]->values[i] * scale};
  };
  if (!resample) {
    imu.sample_rate_hz = session.time.rateHz().value_or(1.0 / median_step);
    if (!session.time.rateHz() || repeated > 0) {
      const double mean_step = (t_in[keep.back()] - t_in[keep.front()]) / (keep.size() - 1);
      imu.sample_rate_hz = 1.0 / mean_step;
    }
    for (std::size_t i : keep) {
      imu.time_s.push_back(t_in[i]);
      imu.acc_mps2.push_back(sampleAt(acc, *acc_scale, i));
      imu.gyr_rps.push_back(sampleAt(gyr, *gyr_scale, i));
      if (has_mag) imu.mag.push_back(sampleAt(mag, mag_scale, i));
    }
  } else {
    std::ostringstream os;
    os << "sample times jitter by up to " << worst * 100.0
       << " % of the median step: resampled linearly at " << 1.0 / median_step << " Hz";
    imu.warnings.push_back(os.str());
    imu.sample_rate_hz = 1.0 / median_step;
    const double t0 = t_in[keep.front()];
    const double t1 = t_in[keep.back()];
    const auto m = static_cast<std::size_t>(std::floor((t1 - t0) / median_step + 1e-9)) + 1;
    std::size_t k = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const double t = t0 + static_cast<double>(j) * median_step;
      while (k + 2 < keep.size() && t_in[keep[k + 1]] < t) ++k;
      const std::size_t a = keep[k], b = keep[k + 1];
      const double f = std::clamp((t - t_in[a]) / (t_in[b] - t_in[a]), 0.0, 1.0);
      auto lerp = [&](const Triple& tr, double scale) {
        const auto va = sampleAt(tr, scale, a), vb = sampleAt(tr, scale, b);
        return std::array<double, 3>{va[0] + f * (vb[0] - va[0]), va[1] + f * (vb[1] - va[1]),
                                     va[2] + f * (vb[2] - va[2])};
      };
      imu.time_s.push_back(t);
      imu.acc_mps2.push_back(lerp(acc, *acc_scale));
      imu.gyr_rps.push_back(lerp(gyr, *gyr_scale));
      if (has_mag) imu.mag.push_back(lerp(mag, mag_scale));
    }
  }

  double max_rate = 0.0;
  for (const auto& g : imu.gyr_rps) {
    max_rate = std::max({max_rate, std::abs(g[0]), std::abs(g[1]), std::abs(g[2])});
  }
  if (max_rate > 40.0) {  // 2300 °/s: beyond any body motion, typical of deg/s read as rad/s
    std::ostringstream os;
    os << "the angular rate reaches " << max_rate
       << " rad/s: if the file is in deg/s, say so (--gyr-unit deg/s)";
    imu.warnings.push_back(os.str());
  }
  return imu;
}

}  // namespace geste::fusion
