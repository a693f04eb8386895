#include "core/analysis/calibrated_series.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace geste::analysis {
namespace {

Error sessionError(const Session& session, std::string message) {
  Error e = Error::input(std::move(message));
  e.file = session.source_path;
  return e;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The three channels of a sensor, or the names of those that are missing.
Result<std::array<const Channel*, 3>> sensorChannels(const Session& session, SensorKind sensor) {
  static constexpr std::array<std::string_view, 3> kAcc = {"ax", "ay", "az"};
  static constexpr std::array<std::string_view, 3> kField = {"hx", "hy", "hz"};
  const auto& names = sensor == SensorKind::kAccelerometer ? kAcc : kField;
  std::array<const Channel*, 3> out{};
  std::string missing;
  for (int k = 0; k < 3; ++k) {
    out[k] = session.find(names[k]);
    if (out[k] == nullptr) missing += (missing.empty() ? "" : ", ") + std::string(names[k]);
  }
  if (!missing.empty()) {
    return sessionError(session, "missing channels " + missing +
                                     " (the analysis needs ax ay az hx hy hz; vcc is optional; "
                                     "{columns} names the columns of a file without headers)");
  }
  return out;
}

// The supply per sample: the vcc channel (checked) or a constant.
Status fillVcc(const Session& session, double fallback_V, const SensorProfile& profile,
               const ApplyCalibrationOptions& options, std::vector<double>& vcc,
               bool& from_channel) {
  const std::size_t n = session.rows();
  const Channel* channel = session.find("vcc");
  from_channel = profile.ratiometric && channel != nullptr &&
                 options.vcc_source == VccSource::kChannelWhenPresent;
  if (!from_channel) {
    vcc.assign(n, profile.ratiometric ? fallback_V : 1.0);
    return {};
  }
  vcc = channel->values;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(vcc[i]) || vcc[i] < options.min_vcc_V) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "row %zu (t = %.6g s): vcc = %.6g V is not a usable supply (expected a "
                    "finite value >= %.3g V; is the vcc column wired?)",
                    i + 1, session.time.at(i), vcc[i], options.min_vcc_V);
      return sessionError(session, buf);
    }
  }
  return {};
}

}  // namespace

bool ApplyCalibrationOptions::isValid(std::string* why) const {
  if (!std::isfinite(min_vcc_V) || min_vcc_V <= 0.0) {
    if (why) *why = "min_vcc_V must be a finite number > 0 V";
    return false;
  }
  return true;
}

Result<SensorVolts> sensorVolts(const Session& session, SensorKind sensor,
                                double calibration_vcc_V, const SensorProfile& profile,
                                const ApplyCalibrationOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  auto channels = sensorChannels(session, sensor);
  if (!channels) return channels.error();
  const std::size_t n = session.rows();
  for (const Channel* c : *channels) {
    if (c->values.size() != n) {
      return sessionError(session, "channel " + c->name + " has " +
                                       std::to_string(c->values.size()) + " values for " +
                                       std::to_string(n) + " rows");
    }
  }
  SensorVolts out;
  if (Status s = fillVcc(session, calibration_vcc_V, profile, options, out.vcc_V,
                         out.vcc_from_channel);
      !s) {
    return s.error();
  }
  out.volts.resize(n);
  const auto& ch = *channels;
  for (std::size_t i = 0; i < n; ++i) {
    out.volts[i] = Vec3(ch[0]->values[i], ch[1]->values[i], ch[2]->values[i]);
  }
  return out;
}

Result<CalibratedSeries> applyCalibration(const Session& session, const Calibration& calibration,
                                          const SensorProfile& profile,
                                          const ApplyCalibrationOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  // Channels first: a file with the wrong columns is the likelier mistake, and its message
  // says how to fix it.
  auto acc_channels = sensorChannels(session, SensorKind::kAccelerometer);
  if (!acc_channels) return acc_channels.error();
  auto field_channels = sensorChannels(session, SensorKind::kMagnetometer);
  if (!field_channels) return field_channels.error();
  if (profile.ratiometric) {
    std::string missing;
    if (!calibration.accelerometer) missing = "accelerometer";
    if (!calibration.magnetometer) missing += (missing.empty() ? "" : " and ") + std::string("magnetometer");
    if (!missing.empty()) {
      return Error::input("the calibration has no " + missing + " entry: the " + profile.name +
                          " profile's voltages need both (calibrate {sensors=both})");
    }
    if (!std::isfinite(calibration.vcc_V) || calibration.vcc_V <= 0.0) {
      return Error::input("the calibration's vcc must be a finite supply > 0 V");
    }
  }

  const std::size_t n = session.rows();
  for (const auto* channels : {&*acc_channels, &*field_channels}) {
    for (const Channel* c : *channels) {
      if (c->values.size() != n) {
        return sessionError(session, "channel " + c->name + " has " +
                                         std::to_string(c->values.size()) + " values for " +
                                         std::to_string(n) + " rows");
      }
    }
  }
  CalibratedSeries out;
  out.time = session.time;
  if (Status s = fillVcc(session, calibration.vcc_V, profile, options, out.vcc_V,
                         out.vcc_from_channel);
      !s) {
    return s.error();
  }
  out.acc_sensor_mps2.resize(n);
  out.field_sensor_unit.resize(n);

  double acc_unit_scale = 1.0;
  if (!profile.ratiometric && !calibration.accelerometer) {
    const std::string unit = lower((*acc_channels)[0]->unit);
    if (unit == "g") {
      acc_unit_scale = kStandardGravity_mps2;
      out.warnings.push_back("accelerometer readings in g converted with 9.80665 m/s² per g");
    } else if (!unit.empty() && unit != "m/s^2" && unit != "m/s2" && unit != "m/s²" &&
               unit != "mps2") {
      out.warnings.push_back("accelerometer unit '" + (*acc_channels)[0]->unit +
                             "' taken as m/s² (no calibration given)");
    }
  }
  if (profile.ratiometric && !out.vcc_from_channel) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s: the calibration's constant %.4g V is used as the supply",
                  session.find("vcc") ? "vcc channel ignored" : "no vcc channel",
                  calibration.vcc_V);
    out.warnings.push_back(buf);
  }

  const LinearModel identity;
  const LinearModel& acc_model =
      calibration.accelerometer ? calibration.accelerometer->model : identity;
  const LinearModel& field_model =
      calibration.magnetometer ? calibration.magnetometer->model : identity;
  // Straight from the channels (no intermediate voltage arrays: at 1 M samples those copies
  // cost more than the arithmetic), with physicalFromVolts' own formula, so the numbers are
  // the model's to the bit.
  const double* ax = (*acc_channels)[0]->values.data();
  const double* ay = (*acc_channels)[1]->values.data();
  const double* az = (*acc_channels)[2]->values.data();
  const double* hx = (*field_channels)[0]->values.data();
  const double* hy = (*field_channels)[1]->values.data();
  const double* hz = (*field_channels)[2]->values.data();
  const double* vcc = out.vcc_V.data();
  for (std::size_t i = 0; i < n; ++i) {
    out.acc_sensor_mps2[i] =
        acc_model.physicalFromVolts(Vec3(ax[i], ay[i], az[i]), vcc[i]) * acc_unit_scale;
    out.field_sensor_unit[i] = field_model.physicalFromVolts(Vec3(hx[i], hy[i], hz[i]), vcc[i]);
  }
  return out;
}

}  // namespace geste::analysis
