#include "core/analysis/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/common/enum_words.h"

namespace geste::analysis {
namespace {

Result<DiagonalModel> diagonalOf(const std::optional<SensorCalibration>& entry,
                                 const char* name) {
  if (!entry) {
    return Error::input(std::string("the calibration has no ") + name +
                        " entry: the uncertainty needs its O and S");
  }
  if (entry->eq3) return *entry->eq3;
  auto diagonal = toDiagonal(entry->model);
  if (!diagonal) {
    return Error::processing(std::string("the ") + name +
                             " calibration has cross-axis terms: Eq. 8-9 needs the report's "
                             "diagonal O/S model");
  }
  return *diagonal;
}

void summarise(const std::vector<Vec3>& series, Vec3* mean, Vec3* max) {
  *mean = Vec3::Zero();
  *max = Vec3::Zero();
  for (const Vec3& v : series) {
    *mean += v;
    *max = max->cwiseMax(v);
  }
  if (!series.empty()) *mean /= static_cast<double>(series.size());
}

}  // namespace

bool Eq3Sigma::isValid(std::string* why) const {
  if (!O.allFinite() || !S.allFinite() || (O.array() < 0.0).any() || (S.array() < 0.0).any()) {
    if (why) *why = "the O and S uncertainties must be finite and >= 0";
    return false;
  }
  return true;
}

bool UncertaintyOptions::isValid(std::string* why) const {
  if (!std::isfinite(voltage_uncertainty_V) || voltage_uncertainty_V < 0.0 ||
      !std::isfinite(vcc_uncertainty_V) || vcc_uncertainty_V < 0.0) {
    if (why) *why = "the voltage and supply uncertainties must be finite and >= 0 V";
    return false;
  }
  return accelerometer.isValid(why) && magnetometer.isValid(why);
}

UncertaintyTerms eq3Uncertainty(const Vec3& volts, double vcc_V, const DiagonalModel& model,
                                const Eq3Sigma& sigma, double dV, double dVcc) {
  UncertaintyTerms t;
  for (int k = 0; k < 3; ++k) {
    const double s = model.S[k];
    const double o = model.O[k];
    const double a = s * volts[k] / vcc_V - s / o;
    t.voltage[k] = std::abs(s / vcc_V) * dV;
    t.vcc[k] = std::abs(s * volts[k] / (vcc_V * vcc_V)) * dVcc;
    t.offset[k] = std::abs(s / (o * o)) * sigma.O[k];
    t.scale[k] = std::abs(a / s) * sigma.S[k];
  }
  return t;
}

Result<UncertaintySeries> computeUncertainty(const Session& session,
                                             const Calibration& calibration,
                                             const SensorProfile& profile,
                                             const UncertaintyOptions& options,
                                             const ApplyCalibrationOptions& apply) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("uncertainty: " + why);
  if (!profile.ratiometric) {
    return Error::input("the Eq. 8-9 uncertainty is for ratiometric voltages (the medallion "
                        "profile), not the " + profile.name + " profile's readings");
  }
  auto acc_model = diagonalOf(calibration.accelerometer, "accelerometer");
  if (!acc_model) return acc_model.error();
  auto field_model = diagonalOf(calibration.magnetometer, "magnetometer");
  if (!field_model) return field_model.error();
  auto acc = sensorVolts(session, SensorKind::kAccelerometer, calibration.vcc_V, profile, apply);
  if (!acc) return acc.error();
  auto field = sensorVolts(session, SensorKind::kMagnetometer, calibration.vcc_V, profile, apply);
  if (!field) return field.error();

  UncertaintySeries out;
  const std::size_t n = acc->volts.size();
  out.acc_mps2.resize(n);
  out.field_unit.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.acc_mps2[i] = eq3Uncertainty(acc->volts[i], acc->vcc_V[i], *acc_model,
                                     options.accelerometer, options.voltage_uncertainty_V,
                                     options.vcc_uncertainty_V)
                          .total();
    out.field_unit[i] = eq3Uncertainty(field->volts[i], field->vcc_V[i], *field_model,
                                       options.magnetometer, options.voltage_uncertainty_V,
                                       options.vcc_uncertainty_V)
                            .total();
  }
  summarise(out.acc_mps2, &out.mean_acc_mps2, &out.max_acc_mps2);
  summarise(out.field_unit, &out.mean_field_unit, &out.max_field_unit);
  return out;
}

Result<std::optional<Eq3Sigma>> sigmaFromCalibration(const SensorCalibration& sensor,
                                                     SensorKind kind) {
  const std::string key = std::string(toString(kind)) + ".sigma";
  for (const auto& [name, text] : sensor.extra) {
    if (name != "sigma") continue;
    const nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    Eq3Sigma sigma;
    for (const char* part : {"O", "S"}) {
      if (!value.is_object() || !value.contains(part) || !value[part].is_array() ||
          value[part].size() != 3) {
        return Error::input(key + "." + part + ": expected 3 numbers >= 0, found " +
                            quoteFound(text));
      }
      Vec3& target = part[0] == 'O' ? sigma.O : sigma.S;
      for (int k = 0; k < 3; ++k) {
        const auto& item = value[part][static_cast<std::size_t>(k)];
        if (!item.is_number() || !std::isfinite(item.get<double>()) || item.get<double>() < 0.0) {
          return Error::input(key + "." + part + ": expected 3 numbers >= 0, found " +
                              quoteFound(text));
        }
        target[k] = item.get<double>();
      }
    }
    return std::optional<Eq3Sigma>(sigma);
  }
  return std::optional<Eq3Sigma>();
}

Eq3Sigma reportRepeatabilitySigma(SensorKind sensor, RepeatabilityColumn column) {
  // docs/method.md §4, standard deviations over 10 calibrations (x, y, z).
  const bool extremum = column == RepeatabilityColumn::kExtremum;
  Eq3Sigma s;
  if (sensor == SensorKind::kAccelerometer) {
    s.S = extremum ? Vec3(0.988, 2.737, 1.512) : Vec3(0.569, 0.277, 0.233);
    s.O = extremum ? Vec3(0.00219, 0.00316, 0.00481) : Vec3(0.00094, 0.00053, 0.00028);
  } else {
    s.S = extremum ? Vec3(0.0608, 0.1315, 0.0999) : Vec3(0.0403, 0.0591, 0.0761);
    s.O = extremum ? Vec3(0.01049, 0.00797, 0.00812) : Vec3(0.00355, 0.00137, 0.00206);
  }
  return s;
}

std::string_view toString(SigmaSource source) {
  static constexpr EnumWord<SigmaSource> kWords[] = {
      {SigmaSource::kCalibration, "calibration"},
      {SigmaSource::kReportExtremum, "report-extremum"},
      {SigmaSource::kReportRegression, "report-regression"}};
  return wordOf(kWords, source);
}

Result<ParameterSigma> parameterSigma(const SensorCalibration& sensor, SensorKind kind) {
  auto stored = sigmaFromCalibration(sensor, kind);
  if (!stored) return stored.error();
  if (stored->has_value()) return ParameterSigma{**stored, SigmaSource::kCalibration};
  if (sensor.method == CalibrationMethod::kExtremum) {
    return ParameterSigma{reportRepeatabilitySigma(kind, RepeatabilityColumn::kExtremum),
                          SigmaSource::kReportExtremum};
  }
  return ParameterSigma{reportRepeatabilitySigma(kind, RepeatabilityColumn::kRegression),
                        SigmaSource::kReportRegression};
}

}  // namespace geste::analysis
