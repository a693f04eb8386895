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

Result<std::optional<Session>> uniformTimeBase(const Session& session, double max_jitter,
                                               std::vector<std::string>* warnings) {
  const std::size_t n = session.rows();
  if (n < 2) return Error::input(session.source_path + ": fewer than 2 samples");
  if (session.time.isUniform()) return std::optional<Session>{};
  const std::vector<double>& t_in = session.time.explicitTimesS();

  // Samples kept: the first of each run of equal times.
  std::vector<std::size_t> keep;
  keep.reserve(n);
  keep.push_back(0);
  std::size_t repeated = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (t_in[i] < t_in[keep.back()]) {
      std::ostringstream os;
      os << "the time goes backwards at sample " << i + 1 << " (" << t_in[i] << " s after "
         << t_in[keep.back()] << " s)";
      Error e = Error::input(os.str());
      e.file = session.source_path;
      return e;
    }
    if (t_in[i] == t_in[keep.back()]) {
      ++repeated;
      continue;
    }
    keep.push_back(i);
  }
  if (keep.size() < 2) {
    Error e = Error::input("all samples have the same time");
    e.file = session.source_path;
    return e;
  }
  std::vector<double> steps(keep.size() - 1);
  for (std::size_t k = 1; k < keep.size(); ++k) steps[k - 1] = t_in[keep[k]] - t_in[keep[k - 1]];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median_step = sorted[sorted.size() / 2];
  double worst = 0.0;
  for (double s : steps) worst = std::max(worst, std::abs(s - median_step) / median_step);
  const bool resample = worst > max_jitter;
  if (repeated == 0 && !resample) return std::optional<Session>{};

  Session out;
  out.source_path = session.source_path;
  out.format = session.format;
  out.time_column = session.time_column;
  out.metadata = session.metadata;
  out.warnings = session.warnings;
  out.channels.reserve(session.channels.size());
  for (const Channel& c : session.channels) out.channels.push_back({c.name, c.unit, c.source_name, {}});
  if (repeated > 0 && warnings) {
    warnings->push_back(std::to_string(repeated) +
                        " repeated samples (same time as the previous one) were dropped");
  }
  if (!resample) {
    std::vector<double> times;
    times.reserve(keep.size());
    for (std::size_t i : keep) times.push_back(t_in[i]);
    for (std::size_t c = 0; c < session.channels.size(); ++c) {
      auto& v = out.channels[c].values;
      v.reserve(keep.size());
      for (std::size_t i : keep) v.push_back(session.channels[c].values[i]);
    }
    out.time = TimeBase::explicitTimes(std::move(times));
    return std::optional<Session>(std::move(out));
  }
  if (warnings) {
    std::ostringstream os;
    os << "sample times jitter by up to " << worst * 100.0
       << " % of the median step: every channel resampled linearly at " << 1.0 / median_step
       << " Hz";
    warnings->push_back(os.str());
  }
  const double t0 = t_in[keep.front()];
  const double t1 = t_in[keep.back()];
  const auto m = static_cast<std::size_t>(std::floor((t1 - t0) / median_step + 1e-9)) + 1;
  for (auto& c : out.channels) c.values.resize(m);
  std::size_t k = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const double t = t0 + static_cast<double>(j) * median_step;
    while (k + 2 < keep.size() && t_in[keep[k + 1]] < t) ++k;
    const std::size_t a = keep[k], b = keep[k + 1];
    const double f = std::clamp((t - t_in[a]) / (t_in[b] - t_in[a]), 0.0, 1.0);
    for (std::size_t c = 0; c < session.channels.size(); ++c) {
      const auto& v = session.channels[c].values;
      out.channels[c].values[j] = v[a] + f * (v[b] - v[a]);
    }
  }
  out.time = TimeBase::uniform(1.0 / median_step, t0, m);
  return std::optional<Session>(std::move(out));
}

Result<ImuSeries> imuSeriesFromSession(const Session& original, const ImuUnitOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  ImuSeries imu;
  auto uniform = uniformTimeBase(original, options.max_jitter, &imu.warnings);
  if (!uniform) return uniform.error();
  const Session& session = *uniform ? **uniform : original;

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
    std::string names;
    for (const auto& c : session.channels) names += (names.empty() ? "" : " ") + c.name;
    Error e = Error::input(
        "an orientation needs the channels ax ay az (accelerometer) and gx gy gz (gyroscope); "
        "found " + (names.empty() ? std::string("none") : names) +
        " (name the columns with {columns LIST}, e.g. time,ax,ay,az,gx,gy,gz,hx,hy,hz)");
    e.file = session.source_path;
    return e;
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

  const std::size_t n = session.rows();
  imu.source_path = session.source_path;
  imu.time_s = session.time.materialize();
  if (const auto rate = session.time.rateHz()) {
    imu.sample_rate_hz = *rate;
  } else {
    imu.sample_rate_hz = (n - 1) / (imu.time_s.back() - imu.time_s.front());
  }
  auto sampleAt = [](const Triple& t, double scale, std::size_t i) {
    return std::array<double, 3>{t.c[0]->values[i] * scale, t.c[1]->values[i] * scale,
                                 t.c[2]->values[i] * scale};
  };
  imu.acc_mps2.resize(n);
  imu.gyr_rps.resize(n);
  if (has_mag) imu.mag.resize(n);
  double max_rate = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    imu.acc_mps2[i] = sampleAt(acc, *acc_scale, i);
    imu.gyr_rps[i] = sampleAt(gyr, *gyr_scale, i);
    if (has_mag) imu.mag[i] = sampleAt(mag, mag_scale, i);
    for (double g : imu.gyr_rps[i]) max_rate = std::max(max_rate, std::abs(g));
  }
  if (max_rate > 40.0) {  // 2300 °/s: beyond any body motion, typical of deg/s read as rad/s
    std::ostringstream os;
    os << "the angular rate reaches " << max_rate
       << " rad/s: if the file is in deg/s, say so with {gyr_unit=deg/s}";
    imu.warnings.push_back(os.str());
  }
  return imu;
}

}  // namespace geste::fusion
