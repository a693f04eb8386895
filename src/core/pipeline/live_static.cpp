#include "core/pipeline/live_static.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/attitude/rotation.h"
#include "core/dsp/butterworth.h"

namespace geste::pipeline {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A session of one row with the stream's channels, for SampleCalibrator::create's checks
// (which look at names, units and whether a usable vcc is logged, not at the volts).
Session probeSession(const std::vector<std::string>& names, const std::vector<std::string>& units,
                     double vcc_V) {
  Session s;
  s.format = "live";
  s.time = TimeBase::uniform(1.0, 0.0, 1);
  s.time_column = true;
  for (std::size_t c = 0; c < names.size(); ++c) {
    Channel ch;
    ch.name = names[c];
    ch.unit = c < units.size() ? units[c] : std::string();
    ch.source_name = ch.name;
    ch.values.assign(1, ch.name == "vcc" ? vcc_V : 0.0);
    s.channels.push_back(std::move(ch));
  }
  return s;
}

Result<dsp::Sos> lowpassDesign(double rate_hz, double cutoff_hz, int order, const char* what) {
  dsp::ButterworthSpec spec;
  spec.type = dsp::FilterType::kLowPass;
  spec.order = order;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  auto sos = dsp::designButterworth(spec);
  if (!sos) {
    Error e = sos.error();
    e.message = std::string(what) + ": " + e.message;  // lowpassChannels' words
    return e;
  }
  return *sos;
}

}  // namespace

Result<LiveStatic> LiveStatic::create(const ProcessingOptions& options,
                                      const std::vector<std::string>& channel_names,
                                      const std::vector<std::string>& channel_units,
                                      double rate_hz) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (options.mode != Mode::kStatic) {
    return Error::usage("the live pipeline runs the static mode only");
  }
  const bool prefilter = options.filter.prefilter_hz > 0.0;
  const bool lowpass = options.filter.lowpass_hz > 0.0;
  if ((prefilter || lowpass) && options.filter.zero_phase) {
    return Error::usage("a live filter cannot look ahead: the zero-phase filter is not possible "
                        "live (use the causal filter)");
  }
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    return Error::usage("the live pipeline needs a positive sample rate");
  }

  LiveStatic p;
  p.options_ = options;
  p.options_.progress = nullptr;
  p.rate_hz_ = rate_hz;
  auto references = resolveRunReferences(options);
  if (!references) return references.error();
  p.references_ = *references;

  const Calibration none;  // generic readings used as they are
  auto calibrator = SampleCalibrator::create(
      probeSession(channel_names, channel_units, std::max(5.0, options.apply.min_vcc_V)),
      options.calibration ? *options.calibration : none, options.profile, options.apply);
  if (!calibrator) return calibrator.error();
  p.calibrator_ = std::move(*calibrator);
  const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz"};
  for (int k = 0; k < 6; ++k) {
    const auto it = std::find(channel_names.begin(), channel_names.end(), names[k]);
    // SampleCalibrator::create refused a missing channel already.
    p.volts_channel_[k] = static_cast<int>(it - channel_names.begin());
  }
  if (p.calibrator_->usesVccChannel()) {
    const auto it = std::find(channel_names.begin(), channel_names.end(), "vcc");
    p.vcc_channel_ = static_cast<int>(it - channel_names.begin());
  }

  p.batch_.method = options.method;
  p.batch_.noise = options.noise;
  p.batch_.confidence = options.confidence;
  p.prefilter_ = prefilter;
  p.lowpass_ = lowpass;
  if (prefilter) {
    auto sos = lowpassDesign(rate_hz, options.filter.prefilter_hz, options.filter.order,
                             "--prefilter");
    if (!sos) return sos.error();
    p.prefilters_.assign(6, dsp::SosFilter(*sos));
  }
  if (lowpass) {
    auto sos =
        lowpassDesign(rate_hz, options.filter.lowpass_hz, options.filter.order, "--lowpass");
    if (!sos) return sos.error();
    p.lowpass_filters_.assign(3, dsp::SosFilter(*sos));
  }
  const std::size_t half =
      analysis::StillnessDetector::halfWindow(options.static_periods.window_s, 1.0 / rate_hz);
  if (half >= 1) {
    p.still_.emplace(options.static_periods, half);
    p.still_indices_.assign(2 * half + 2, 0);
  }
  return p;
}

void LiveStatic::process(std::span<const double> values, std::size_t channels,
                         std::uint64_t first_index, LiveOutputs& out) {
  const std::size_t m = channels == 0 ? 0 : values.size() / channels;
  if (m == 0) return;
  if (acc_.size() < m) {
    acc_.resize(m);
    field_.resize(m);
    euler_.resize(m);
    quality_.resize(m);
    status_.resize(m);
    bad_supply_.resize(m);
  }
  const SampleCalibrator& cal = *calibrator_;

  // 1. Calibration (and the prefilter, primed on the first sample as lowpassChannels does).
  for (std::size_t j = 0; j < m; ++j) {
    const double* scan = values.data() + j * channels;
    double vcc = cal.vccV();
    bad_supply_[j] = 0;
    if (vcc_channel_ >= 0) {
      vcc = scan[vcc_channel_];
      if (!cal.usableVcc(vcc)) {
        bad_supply_[j] = 1;
        ++unusable_supply_;
        if (!first_supply_error_) {
          const std::uint64_t i = first_index + j;
          first_supply_error_ =
              cal.vccError("", static_cast<std::size_t>(i), static_cast<double>(i) / rate_hz_, vcc);
        }
        acc_[j] = Vec3::Constant(kNaN);
        field_[j] = Vec3::Constant(kNaN);
        continue;
      }
    }
    const double volts[6] = {scan[volts_channel_[0]], scan[volts_channel_[1]],
                             scan[volts_channel_[2]], scan[volts_channel_[3]],
                             scan[volts_channel_[4]], scan[volts_channel_[5]]};
    cal.convert(volts, vcc, acc_[j], field_[j]);
    if (prefilter_) {
      if (!started_) {
        for (int k = 0; k < 3; ++k) {
          prefilters_[k].resetToSteadyState(acc_[j][k]);
          prefilters_[3 + k].resetToSteadyState(field_[j][k]);
        }
      }
      for (int k = 0; k < 3; ++k) {
        acc_[j][k] = prefilters_[k].process(acc_[j][k]);
        field_[j][k] = prefilters_[3 + k].process(field_[j][k]);
      }
    }
    started_ = true;
  }

  // 2. The attitude and its confidence: the batch's own per-sample code on this block.
  const attitude::StaticBatchOutputs outputs{std::span(euler_).first(m), {},
                                             std::span(quality_).first(m),
                                             std::span(status_).first(m)};
  const auto summary = attitude::computeStaticAttitudeInto(
      std::span<const Vec3>(acc_).first(m), std::span<const Vec3>(field_).first(m),
      references_.attitude, batch_, outputs);
  // The options and references were checked by create(), and the spans have one element per
  // sample: nothing here can fail.
  assert(summary.ok());
  (void)summary;

  // 3. Per sample: flags, the angles (held when unusable), the low-pass, the quaternion.
  for (std::size_t j = 0; j < m; ++j) {
    LiveSample s;
    s.index = first_index + j;
    s.time_s = static_cast<double>(s.index) / rate_hz_;
    s.acc_mps2 = acc_[j];
    s.field = field_[j];
    s.acc_norm_mps2 = acc_[j].norm();
    s.field_norm = field_[j].norm();
    s.gravity_norm_error_mps2 = quality_[j].gravity_norm_error_mps2;
    s.field_norm_error = quality_[j].field_norm_error;
    s.dip_error_deg = quality_[j].dip_error_deg;
    s.flags = staticSampleFlags(quality_[j], status_[j]);
    if (bad_supply_[j]) s.flags |= kFlagNoAttitude;
    double roll = euler_[j].roll_deg, pitch = euler_[j].pitch_deg, yaw = euler_[j].yaw_deg;
    const bool usable = status_[j] == attitude::PairStatus::kOk && !bad_supply_[j];
    if (!usable) {
      roll = last_roll_;
      pitch = last_pitch_;
      yaw = last_yaw_;
    }
    if (usable || angles_started_) {
      last_roll_ = roll;
      last_pitch_ = pitch;
      last_yaw_ = yaw;
      if (lowpass_) {
        // process()'s order: roll and yaw unwrapped, the three filtered (primed on the first
        // sample), roll and yaw wrapped back, pitch clamped.
        roll = unwrap_roll_.next(roll);
        yaw = unwrap_yaw_.next(yaw);
        if (!angles_started_) {
          lowpass_filters_[0].resetToSteadyState(roll);
          lowpass_filters_[1].resetToSteadyState(pitch);
          lowpass_filters_[2].resetToSteadyState(yaw);
        }
        roll = wrapDegValue(lowpass_filters_[0].process(roll));
        pitch = std::clamp(lowpass_filters_[1].process(pitch), -90.0, 90.0);
        yaw = wrapDegValue(lowpass_filters_[2].process(yaw));
      }
      angles_started_ = true;
      s.roll_deg = roll;
      s.pitch_deg = pitch;
      s.yaw_deg = yaw;
      const attitude::Quat q = attitude::quaternionFromEuler({roll, pitch, yaw});
      s.q_w = q.w();
      s.q_x = q.x();
      s.q_y = q.y();
      s.q_z = q.z();
    } else {
      s.roll_deg = s.pitch_deg = s.yaw_deg = kNaN;
      s.q_w = s.q_x = s.q_y = s.q_z = kNaN;
    }
    out.samples.push_back(s);
  }

  // 4. The still verdicts, half a window late.
  if (still_) {
    for (std::size_t j = 0; j < m; ++j) {
      if (bad_supply_[j]) continue;  // NaN readings would poison the window's sums
      still_indices_[still_pushed_++ % still_indices_.size()] = first_index + j;
      still_scratch_.clear();
      const std::size_t before = still_->decidedCount();
      still_->push(acc_[j], field_[j], still_scratch_);
      for (std::size_t k = 0; k < still_scratch_.size(); ++k) {
        out.still.push_back(
            {still_indices_[(before + k) % still_indices_.size()], still_scratch_[k] != 0});
      }
    }
  }
}

void LiveStatic::finish(LiveOutputs& out) {
  if (!still_) return;
  still_scratch_.clear();
  const std::size_t before = still_->decidedCount();
  still_->finish(still_scratch_);
  for (std::size_t k = 0; k < still_scratch_.size(); ++k) {
    out.still.push_back(
        {still_indices_[(before + k) % still_indices_.size()], still_scratch_[k] != 0});
  }
}

}  // namespace geste::pipeline
