#include "core/calibration/ratio_data.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace geste::calib {

std::size_t RatioSeries::size() const {
  return accelerometer.empty() ? magnetometer.size() : accelerometer.size();
}

namespace {

Error sessionError(const Session& session, std::string message) {
  Error e = Error::input(std::move(message));
  e.file = session.source_path;
  return e;
}

std::string sampleWhere(const Session& session, std::size_t i) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "sample %zu (t = %.6g s)", i + 1, session.time.at(i));
  return buf;
}

Result<std::vector<Vec3>> readSensor(const Session& session, const char* const names[3],
                                     const std::vector<double>* vcc, double nominal_vcc) {
  std::array<const Channel*, 3> channels{};
  for (int k = 0; k < 3; ++k) {
    channels[k] = session.find(names[k]);
    if (channels[k] == nullptr) {
      return sessionError(session, std::string("the session has no '") + names[k] +
                                       "' channel (calibration needs " + names[0] + " " +
                                       names[1] + " " + names[2] + "; see {columns})");
    }
    if (channels[k]->values.size() != session.rows()) {
      return sessionError(session, std::string("channel '") + names[k] +
                                       "' does not have one value per sample");
    }
  }
  const std::size_t n = session.rows();
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double supply = vcc ? (*vcc)[i] : nominal_vcc;
    for (int k = 0; k < 3; ++k) {
      const double v = channels[k]->values[i];
      if (!std::isfinite(v)) {
        return sessionError(session, std::string("channel '") + names[k] + "' is not a finite "
                                         "number at " + sampleWhere(session, i));
      }
      out[i][k] = v / supply;
    }
  }
  return out;
}

}  // namespace

Result<RatioSeries> ratiosFromSession(const Session& session, const SensorProfile& profile,
                                      bool accelerometer, bool magnetometer) {
  const std::size_t n = session.rows();
  if (n < 10) {
    return sessionError(session, "the session has " + std::to_string(n) +
                                     " samples: a calibration needs a tumble of a minute or so");
  }
  RatioSeries out;
  const std::optional<double> rate = session.time.rateHz();
  const double step = session.time.meanStepS();
  out.rate_hz = rate ? *rate : (step > 0.0 ? 1.0 / step : 0.0);
  if (!(out.rate_hz > 0.0) || !std::isfinite(out.rate_hz)) {
    return sessionError(session, "the session has no usable sample rate (see {rate_hz})");
  }
  out.start_s = session.time.startS();

  const std::vector<double>* vcc = nullptr;
  if (profile.ratiometric) {
    if (const Channel* c = session.find("vcc"); c != nullptr && c->values.size() == n) {
      vcc = &c->values;
    }
  }
  double sum = 0.0;
  if (vcc != nullptr) {
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (*vcc)[i];
      if (!std::isfinite(v) || v <= 0.0) {
        return sessionError(session, "the supply channel 'vcc' must be a positive voltage; "
                                     "it is " + std::to_string(v) + " at " +
                                     sampleWhere(session, i));
      }
      sum += v;
    }
    out.vcc_measured = true;
    out.vcc_mean_V = sum / static_cast<double>(n);
  } else {
    out.vcc_mean_V = profile.ratiometric ? profile.nominal_vcc_V : 1.0;
  }
  const double nominal = profile.ratiometric ? profile.nominal_vcc_V : 1.0;

  static const char* const kAcc[3] = {"ax", "ay", "az"};
  static const char* const kMag[3] = {"hx", "hy", "hz"};
  if (accelerometer) {
    auto r = readSensor(session, kAcc, vcc, nominal);
    if (!r) return r.error();
    out.accelerometer = std::move(*r);
  }
  if (magnetometer) {
    auto r = readSensor(session, kMag, vcc, nominal);
    if (!r) return r.error();
    out.magnetometer = std::move(*r);
  }
  return out;
}

}  // namespace geste::calib
