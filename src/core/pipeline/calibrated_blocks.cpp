#include "core/pipeline/calibrated_blocks.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace geste::pipeline {
namespace {

// The first row of `session` as a session of its own, for applyCalibration's checks.
Session firstRow(const Session& session) {
  Session one;
  one.source_path = session.source_path;
  one.format = session.format;
  one.time = TimeBase::uniform(1.0, session.time.startS(), 1);
  one.time_column = session.time_column;
  for (const Channel& c : session.channels) {
    Channel copy;
    copy.name = c.name;
    copy.unit = c.unit;
    copy.source_name = c.source_name;
    if (!c.values.empty()) copy.values.assign(1, c.values.front());
    one.channels.push_back(std::move(copy));
  }
  return one;
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

Result<SampleCalibrator> SampleCalibrator::create(
    const Session& session, const Calibration& calibration, const SensorProfile& profile,
    const analysis::ApplyCalibrationOptions& options) {
  const Session one = firstRow(session);
  // Its checks, its messages and its warnings (a vcc error here is row 1's, as it would be).
  auto probe = analysis::applyCalibration(one, calibration, profile, options);
  if (!probe) return probe.error();

  SampleCalibrator c;
  c.warnings_ = probe->warnings;
  c.vcc_from_channel_ = probe->vcc_from_channel;
  c.vcc_V_ = profile.ratiometric ? calibration.vcc_V : 1.0;
  c.min_vcc_V_ = options.min_vcc_V;
  if (calibration.accelerometer) c.acc_model_ = calibration.accelerometer->model;
  if (calibration.magnetometer) c.field_model_ = calibration.magnetometer->model;
  // applyCalibration's rule for generic readings without a calibration: a unit "g" is
  // converted with the standard gravity (the unit's definition, not the site's g).
  if (!profile.ratiometric && !calibration.accelerometer &&
      lower(session.find("ax")->unit) == "g") {
    c.acc_unit_scale_ = analysis::kStandardGravity_mps2;
  }
  return c;
}

Error SampleCalibrator::vccError(const std::string& file, std::size_t row, double time_s,
                                 double vcc) const {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "row %zu (t = %.6g s): vcc = %.6g V is not a usable supply (expected a "
                "finite value >= %.3g V; is the vcc column wired?)",
                row + 1, time_s, vcc, min_vcc_V_);
  Error e = Error::input(buf);
  e.file = file;
  return e;
}

Result<CalibratedBlocks> CalibratedBlocks::create(
    const Session& session, const Calibration& calibration, const SensorProfile& profile,
    const analysis::ApplyCalibrationOptions& options) {
  auto calibrator = SampleCalibrator::create(session, calibration, profile, options);
  if (!calibrator) return calibrator.error();

  CalibratedBlocks b;
  b.session_ = &session;
  b.n_ = session.rows();
  const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz"};
  for (int k = 0; k < 6; ++k) {
    const Channel* c = session.find(names[k]);
    if (c->values.size() != b.n_) {  // applyCalibration refuses this on the whole session
      Error e = Error::input("channel " + c->name + " has " + std::to_string(c->values.size()) +
                             " values for " + std::to_string(b.n_) + " rows");
      e.file = session.source_path;
      return e;
    }
    b.volts_[k] = c->values.data();
  }
  if (calibrator->usesVccChannel()) {
    const Channel* vcc = session.find("vcc");
    if (vcc->values.size() != b.n_) {
      Error e = Error::input("channel vcc has " + std::to_string(vcc->values.size()) +
                             " values for " + std::to_string(b.n_) + " rows");
      e.file = session.source_path;
      return e;
    }
    b.vcc_channel_ = vcc->values.data();
  }
  b.calibrator_ = std::move(*calibrator);
  return b;
}

Status CalibratedBlocks::convert(std::size_t begin, std::span<Vec3> acc,
                                 std::span<Vec3> field) const {
  const SampleCalibrator& c = *calibrator_;
  const std::size_t m = acc.size();
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t i = begin + j;
    double vcc = c.vccV();
    if (vcc_channel_ != nullptr) {
      vcc = vcc_channel_[i];
      if (!c.usableVcc(vcc)) {
        return c.vccError(session_->source_path, i, session_->time.at(i), vcc);
      }
    }
    const double volts[6] = {volts_[0][i], volts_[1][i], volts_[2][i],
                             volts_[3][i], volts_[4][i], volts_[5][i]};
    c.convert(volts, vcc, acc[j], field[j]);
  }
  return {};
}

Result<analysis::CalibratedSeries> CalibratedBlocks::all() const {
  analysis::CalibratedSeries s;
  s.time = session_->time;
  s.acc_sensor_mps2.resize(n_);
  s.field_sensor_unit.resize(n_);
  if (Status st = convert(0, s.acc_sensor_mps2, s.field_sensor_unit); !st) return st.error();
  if (vcc_channel_ != nullptr) {
    s.vcc_V.assign(vcc_channel_, vcc_channel_ + n_);
  } else {
    s.vcc_V.assign(n_, calibrator_->vccV());
  }
  s.vcc_from_channel = vcc_channel_ != nullptr;
  s.warnings = calibrator_->warnings();
  return s;
}

}  // namespace geste::pipeline
