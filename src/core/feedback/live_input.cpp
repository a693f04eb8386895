#include "core/feedback/live_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/analysis/calibrated_series.h"

namespace geste::feedback {

Result<LiveCalibrator> LiveCalibrator::create(const std::optional<Calibration>& calibration,
                                              const SensorProfile& profile,
                                              const std::vector<std::string>& names,
                                              bool acc_unit_is_g) {
  LiveCalibrator c;
  const char* needed[6] = {"ax", "ay", "az", "hx", "hy", "hz"};
  std::string missing;
  for (int k = 0; k < 6; ++k) {
    const auto it = std::find(names.begin(), names.end(), needed[k]);
    if (it == names.end()) {
      missing += (missing.empty() ? "" : ", ") + std::string(needed[k]);
    } else {
      c.index_[k] = static_cast<int>(it - names.begin());
    }
  }
  if (!missing.empty()) return Error::input("missing channels " + missing);
  const auto vcc = std::find(names.begin(), names.end(), "vcc");
  if (profile.ratiometric) {
    if (!calibration || !calibration->accelerometer || !calibration->magnetometer) {
      return Error::input("the " + profile.name +
                          " profile needs a calibration with both sensor entries");
    }
    c.vcc_index_ = vcc == names.end() ? -1 : static_cast<int>(vcc - names.begin());
    c.vcc_V_ = calibration->vcc_V;
  }
  if (calibration && calibration->accelerometer) c.acc_model_ = calibration->accelerometer->model;
  if (calibration && calibration->magnetometer) c.field_model_ = calibration->magnetometer->model;
  if (!profile.ratiometric && !(calibration && calibration->accelerometer) && acc_unit_is_g) {
    c.acc_scale_ = analysis::kStandardGravity_mps2;
  }
  return c;
}

Status LiveCalibrator::convert(std::span<const std::span<const double>> ch, std::span<Vec3> acc,
                               std::span<Vec3> field) const {
  const std::size_t n = acc.size();
  if (field.size() != n) return Error::processing("calibrator: output sizes differ");
  for (int k = 0; k < 6; ++k) {
    if (static_cast<std::size_t>(index_[k]) >= ch.size() || ch[index_[k]].size() != n) {
      return Error::processing("calibrator: a channel's block is missing or short");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    double vcc = vcc_V_;
    if (vcc_index_ >= 0) {
      vcc = ch[vcc_index_][i];
      if (!std::isfinite(vcc) || vcc < 1.0) {
        char buf[128];
        std::snprintf(buf, sizeof buf,
                      "vcc = %.6g V is not a usable supply (expected a finite value >= 1 V; "
                      "is the vcc input wired?)",
                      vcc);
        return Error::input(buf);
      }
    }
    acc[i] = acc_model_.physicalFromVolts(
                 Vec3(ch[index_[0]][i], ch[index_[1]][i], ch[index_[2]][i]), vcc) *
             acc_scale_;
    field[i] = field_model_.physicalFromVolts(
        Vec3(ch[index_[3]][i], ch[index_[4]][i], ch[index_[5]][i]), vcc);
  }
  return {};
}

Result<OfflineRun> runOnSession(const Session& session,
                                const std::optional<Calibration>& calibration,
                                const SensorProfile& profile, const RuleSet& rules,
                                const OfflineOptions& options) {
  if (profile.ratiometric && !calibration) {
    return Error::usage("a calibration is required: the " + profile.name +
                        " profile's channels are voltages");
  }
  auto series = analysis::applyCalibration(session, calibration.value_or(Calibration{}), profile,
                                           options.apply);
  if (!series) return series.error();
  StreamSetup setup;
  const double step = session.time.meanStepS();
  if (!(step > 0.0)) return Error::input("the session's time does not increase: no sample rate");
  setup.sample_rate_hz = 1.0 / step;
  setup.references = options.references;
  setup.channel_names = session.channelNames();
  auto engine = FeedbackEngine::create(rules, setup);
  if (!engine) return engine.error();

  const std::size_t n = session.rows();
  const std::vector<double> times = session.time.materialize();
  OfflineRun run;
  run.warnings = series->warnings;
  run.samples = n;
  std::vector<std::span<const double>> channels(session.channels.size());
  std::size_t begin = 0;
  while (begin < n) {
    std::size_t size = options.block_sizes ? options.block_sizes()
                       : options.block_samples > 0 ? options.block_samples
                                                   : n;
    size = std::clamp<std::size_t>(size, 1, n - begin);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      channels[c] = std::span<const double>(session.channels[c].values).subspan(begin, size);
    }
    LiveBlock block;
    block.time_s = std::span<const double>(times).subspan(begin, size);
    block.acc_sensor_mps2 = std::span<const Vec3>(series->acc_sensor_mps2).subspan(begin, size);
    block.field_sensor_unit = std::span<const Vec3>(series->field_sensor_unit).subspan(begin, size);
    block.channels = channels;
    if (Status s = engine->process(block, &run.decisions); !s) return s.error();
    begin += size;
    if (!reportProgress(options.progress, static_cast<double>(begin) / static_cast<double>(n))) {
      return Error::cancelled();
    }
  }
  return run;
}

}  // namespace geste::feedback
