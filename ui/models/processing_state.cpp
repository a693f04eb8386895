#include "ui/models/processing_state.h"

#include "core/earth/model_files.h"
#include "core/model/calibration_json.h"

namespace geste::app {

namespace {

bool sameSite(const std::optional<earth::SiteSpec>& a, const std::optional<earth::SiteSpec>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->latitude_deg == b->latitude_deg && a->longitude_deg == b->longitude_deg &&
         a->height_m == b->height_m && a->decimal_year == b->decimal_year;
}

bool sameEarth(const earth::EarthReferenceOptions& a, const earth::EarthReferenceOptions& b) {
  return sameSite(a.site, b.site) && a.gravity_mps2 == b.gravity_mps2 &&
         a.inclination_deg == b.inclination_deg;
}

bool sameFilter(const pipeline::FilterOptions& a, const pipeline::FilterOptions& b) {
  return a.lowpass_hz == b.lowpass_hz && a.prefilter_hz == b.prefilter_hz &&
         a.order == b.order && a.zero_phase == b.zero_phase;
}

// The fusion choices the workbench edits; the filters' fine parameters are the defaults the
// CLI has too, or a project's.
bool sameFusion(const pipeline::FusionModeOptions& a, const pipeline::FusionModeOptions& b) {
  return a.filter.filter == b.filter.filter &&
         a.filter.use_magnetometer == b.filter.use_magnetometer &&
         a.gyro_calibration == b.gyro_calibration && a.units.acc_unit == b.units.acc_unit &&
         a.units.gyr_unit == b.units.gyr_unit && a.units.mag_unit == b.units.mag_unit &&
         a.kinematics == b.kinematics && a.zero_velocity_updates == b.zero_velocity_updates;
}

// A string value of the calibration's extra keys (raw JSON text), "" when absent or not a
// string.
QString extraText(const ExtraJson& extra, const char* key) {
  return QString::fromStdString(extraString(extra, key));
}

}  // namespace

ProcessingState::ProcessingState(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const ProcessedRun>>();
}

void ProcessingState::setOptions(const pipeline::ProcessingOptions& options) {
  std::optional<Calibration> calibration = std::move(options_.calibration);
  options_ = options;
  options_.calibration = std::move(calibration);
  options_.progress = {};
  emit optionsChanged();
}

void ProcessingState::setMode(pipeline::Mode mode) {
  if (options_.mode == mode) return;
  options_.mode = mode;
  emit optionsChanged();
}

void ProcessingState::setStaticMethod(attitude::StaticMethod method) {
  if (options_.method == method) return;
  options_.method = method;
  emit optionsChanged();
}

void ProcessingState::setFreeAxis(attitude::FreeAxis axis) {
  if (options_.dynamic.axis == axis) return;
  options_.dynamic.axis = axis;
  emit optionsChanged();
}

void ProcessingState::setStaticUntil(std::optional<double> static_until_s) {
  if (options_.dynamic.static_until_s == static_until_s) return;
  options_.dynamic.static_until_s = static_until_s;
  emit optionsChanged();
}

void ProcessingState::setEarth(const earth::EarthReferenceOptions& earth) {
  if (sameEarth(options_.earth, earth)) return;
  options_.earth = earth;
  emit optionsChanged();
}

void ProcessingState::setNorth(earth::NorthReference north) {
  if (options_.north == north) return;
  options_.north = north;
  emit optionsChanged();
}

void ProcessingState::setFilter(const pipeline::FilterOptions& filter) {
  if (sameFilter(options_.filter, filter)) return;
  options_.filter = filter;
  emit optionsChanged();
}

void ProcessingState::setMass(std::optional<double> mass_kg) {
  if (options_.mass_kg == mass_kg) return;
  options_.mass_kg = mass_kg;
  emit optionsChanged();
}

void ProcessingState::setProfile(const SensorProfile& profile) {
  if (options_.profile.name == profile.name) return;
  options_.profile = profile;
  emit optionsChanged();
}

void ProcessingState::setFusion(const pipeline::FusionModeOptions& fusion) {
  if (sameFusion(options_.fusion, fusion)) return;
  options_.fusion = fusion;
  emit optionsChanged();
}

void ProcessingState::setCalibration(std::optional<Calibration> calibration,
                                     CalibrationSource source) {
  options_.calibration = std::move(calibration);
  source_ = options_.calibration ? std::move(source) : CalibrationSource{};
  emit calibrationChanged();
}

void ProcessingState::setBandsWanted(bool wanted) {
  if (bands_wanted_ == wanted) return;
  bands_wanted_ = wanted;
  emit bandsWantedChanged(wanted);
}

void ProcessingState::setRun(std::shared_ptr<const ProcessedRun> run) {
  if (run == run_) return;
  run_ = std::move(run);
  emit runChanged(run_);
}

Result<earth::EarthReferences> ProcessingState::resolvedReferences() const {
  return resolveReferences(options_.earth);
}

Result<earth::EarthReferences> ProcessingState::resolveReferences(
    const earth::EarthReferenceOptions& earth) const {
  std::string why;
  if (!earth.isValid(&why)) return Error::usage(why);
  if (!earth.site) return earth::resolveEarthReferences(earth);  // no model needed
  if (!model_) model_ = earth::loadShippedMagneticModel();
  if (!*model_) return model_->error();
  return earth::resolveEarthReferences(earth, model_->value());
}

QString calibrationMethodName(const Calibration& calibration) {
  for (const auto* sensor : {&calibration.accelerometer, &calibration.magnetometer}) {
    if (*sensor && !methodWord(**sensor).empty()) {
      return QString::fromStdString(methodWord(**sensor));
    }
  }
  return extraText(calibration.extra, "method");
}

QString calibrationVerdict(const Calibration& calibration) {
  return extraText(calibration.extra, "verdict");
}

}  // namespace geste::app
