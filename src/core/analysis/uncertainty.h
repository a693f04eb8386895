#pragma once
// Uncertainty of each calibrated sample, the report's Eq. 8–9 (docs/method.md §7): per axis, with
// A = S·V/Vcc − S/O (Eq. 3),
//     ΔA = |∂A/∂V|·ΔV + |∂A/∂Vcc|·ΔVcc + |∂A/∂O|·ΔO + |∂A/∂S|·ΔS
//        = |S/Vcc|·ΔV + |S·V/Vcc²|·ΔVcc + |S/O²|·ΔO + |A/S|·ΔS,
// a worst-case (linear) bound, not a quadrature sum, as the report writes it. The last term
// grows with |A|: away from zero the calibration's scale uncertainty dominates (the report's
// Fig. 14). ΔV = 1 mV and ΔVcc = 0.2 mV are the report's figures; ΔO and ΔS are the
// calibration's parameter uncertainties (its repeatability or its fit's σ).
//
// Eq. 8–9 is written for the report's diagonal model: a calibration with cross-axis terms
// (a non-diagonal K) has no O/S form and is refused with a message that says so.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/calibrated_series.h"
#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/model/calibration.h"
#include "core/model/sensor_model.h"

namespace geste::analysis {

// ΔO and ΔS of one 3-axis sensor, per axis x y z, in the units of O and S.
struct Eq3Sigma {
  Vec3 O = Vec3::Zero();
  Vec3 S = Vec3::Zero();
  bool isValid(std::string* why) const;  // finite, >= 0
};

struct UncertaintyOptions {
  double voltage_uncertainty_V = 1.0e-3;  // ΔV, every sensor channel [V] (the report's 1 mV)
  double vcc_uncertainty_V = 0.2e-3;      // ΔVcc [V] (the report's 0.2 mV)
  Eq3Sigma accelerometer;                 // ΔO, ΔS of the accelerometer
  Eq3Sigma magnetometer;                  // ΔO, ΔS of the magnetometer
  bool isValid(std::string* why) const;
};

// The four terms of Eq. 9 for one sample of one sensor, per axis.
struct UncertaintyTerms {
  Vec3 voltage = Vec3::Zero();  // |S/Vcc|·ΔV
  Vec3 vcc = Vec3::Zero();      // |S·V/Vcc²|·ΔVcc
  Vec3 offset = Vec3::Zero();   // |S/O²|·ΔO
  Vec3 scale = Vec3::Zero();    // |A/S|·ΔS
  Vec3 total() const { return voltage + vcc + offset + scale; }
};

UncertaintyTerms eq3Uncertainty(const Vec3& volts, double vcc_V, const DiagonalModel& model,
                                const Eq3Sigma& sigma, double voltage_uncertainty_V,
                                double vcc_uncertainty_V);

struct UncertaintySeries {
  std::vector<Vec3> acc_mps2;      // ΔA per sample and axis [m/s²]
  std::vector<Vec3> field_unit;    // ΔH per sample and axis [field unit]
  Vec3 mean_acc_mps2 = Vec3::Zero();
  Vec3 max_acc_mps2 = Vec3::Zero();
  Vec3 mean_field_unit = Vec3::Zero();
  Vec3 max_field_unit = Vec3::Zero();
};

// Eq. 8–9 for every sample of a ratiometric session (the medallion profile), with the same
// supply as applyCalibration uses. Errors: a generic (non-ratiometric) profile, a calibration
// entry missing or not diagonal, the channel errors of applyCalibration, invalid options.
Result<UncertaintySeries> computeUncertainty(const Session& session,
                                             const Calibration& calibration,
                                             const SensorProfile& profile,
                                             const UncertaintyOptions& options = {},
                                             const ApplyCalibrationOptions& apply = {});

// ΔO and ΔS stored in a calibration entry: the extra key "sigma" holding
// {"O": [x, y, z], "S": [x, y, z]} (what `geste calibrate` writes as the parameters' standard
// deviations). nullopt when the key is absent; an Error naming the key ("accelerometer.sigma.O")
// when it is malformed.
Result<std::optional<Eq3Sigma>> sigmaFromCalibration(const SensorCalibration& sensor,
                                                     SensorKind kind);

// The two columns of the report's repeatability table (docs/method.md §4).
enum class RepeatabilityColumn : std::uint8_t { kExtremum, kRegression };

// The report's repeatability over ten calibrations (standard deviations): the fallback ΔO, ΔS
// when a calibration carries none.
Eq3Sigma reportRepeatabilitySigma(SensorKind sensor, RepeatabilityColumn column);

// Where the ΔO, ΔS of Eq. 9 came from. toString gives the words of `geste analyze --json`'s
// "accelerometer_sigma_source" (docs/cli.md "geste analyze").
enum class SigmaSource : std::uint8_t { kCalibration, kReportExtremum, kReportRegression };
std::string_view toString(SigmaSource source);  // "calibration" | "report-extremum" | ...

struct ParameterSigma {
  Eq3Sigma sigma;
  SigmaSource source = SigmaSource::kCalibration;
};

// The ΔO, ΔS that Eq. 9 uses for one sensor, the one rule of every door (`geste analyze`, the
// workbench's uncertainty bands): the entry's "sigma" key when it has one (its own fit or
// repeatability), else the report's repeatability for its method: the extremum column for an
// extremum calibration, the regression column for any other (the better of the two; a method
// Geste does not know is not taken for the worse). Errors: a malformed "sigma" key.
Result<ParameterSigma> parameterSigma(const SensorCalibration& sensor, SensorKind kind);

}  // namespace geste::analysis
