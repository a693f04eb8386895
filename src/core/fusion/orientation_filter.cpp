#include "core/fusion/orientation_filter.h"

#include <cmath>
#include <sstream>

namespace geste::fusion {
namespace {

class VqfFilter final : public OrientationFilter {
 public:
  VqfFilter(const VqfParams& params, const VqfRates& rates, bool use_mag)
      : vqf_(params, rates), use_mag_(use_mag) {}

  void update(const Vec3d& gyr, const Vec3d& acc, const Vec3d* mag) override {
    vqf_.updateGyr(gyr);
    vqf_.updateAcc(acc);
    if (use_mag_ && mag) vqf_.updateMag(*mag);
  }
  Quaternion orientation() const override { return use_mag_ ? vqf_.quat9d() : vqf_.quat6d(); }
  Quaternion orientation6d() const override { return vqf_.quat6d(); }
  Vec3d gyroBiasRps() const override { return vqf_.biasRps(); }
  bool restDetected() const override { return vqf_.restDetected(); }
  bool magDisturbed() const override { return use_mag_ && vqf_.magDisturbed(); }
  FilterState state() const override { return vqf_.state(); }
  Status setState(const FilterState& state) override {
    if (!std::holds_alternative<VqfState>(state)) {
      return Error::input("the saved filter state is not a VQF state");
    }
    vqf_.setState(std::get<VqfState>(state));
    return {};
  }
  FilterKind kind() const override { return FilterKind::kVqf; }
  Vqf& vqf() { return vqf_; }

 private:
  Vqf vqf_;
  bool use_mag_;
};

// Madgwick and Mahony start from the first sample's accelerometer (and field) orientation, as
// the BROAD example does; the 6D variant from the accelerometer alone.
template <typename Impl, typename Params, typename State, FilterKind kKind>
class ClassicFilter final : public OrientationFilter {
 public:
  ClassicFilter(const Params& params, double ts_s, bool use_mag)
      : impl_(params, ts_s), use_mag_(use_mag) {}

  void update(const Vec3d& gyr, const Vec3d& acc, const Vec3d* mag) override {
    if (!impl_.state().initialized) {
      State s = impl_.state();
      s.q = (use_mag_ && mag) ? orientationFromAccMag(acc, *mag) : orientationFromAcc(acc);
      s.initialized = true;
      impl_.setState(s);
    }
    if (use_mag_ && mag) {
      impl_.update(gyr, acc, *mag);
    } else {
      impl_.update(gyr, acc);
    }
  }
  Quaternion orientation() const override { return impl_.quaternion(); }
  Quaternion orientation6d() const override { return impl_.quaternion(); }
  Vec3d gyroBiasRps() const override {
    if constexpr (std::is_same_v<State, MahonyState>) {
      const Vec3d i = impl_.state().integral;
      return {-i[0], -i[1], -i[2]};
    } else {
      return {0.0, 0.0, 0.0};
    }
  }
  FilterState state() const override { return impl_.state(); }
  Status setState(const FilterState& state) override {
    if (!std::holds_alternative<State>(state)) {
      return Error::input(std::string("the saved filter state is not a ") +
                          std::string(filterName(kKind)) + " state");
    }
    impl_.setState(std::get<State>(state));
    return {};
  }
  FilterKind kind() const override { return kKind; }

 private:
  Impl impl_;
  bool use_mag_;
};

using MadgwickFilter = ClassicFilter<Madgwick, MadgwickParams, MadgwickState, FilterKind::kMadgwick>;
using MahonyFilter = ClassicFilter<Mahony, MahonyParams, MahonyState, FilterKind::kMahony>;

std::unique_ptr<OrientationFilter> makeUnchecked(const FusionOptions& o, double rate_hz) {
  switch (o.filter) {
    case FilterKind::kVqf:
    case FilterKind::kVqfOffline:
      return std::make_unique<VqfFilter>(o.vqf, VqfRates::uniform(rate_hz), o.use_magnetometer);
    case FilterKind::kMadgwick:
      return std::make_unique<MadgwickFilter>(o.madgwick, 1.0 / rate_hz, o.use_magnetometer);
    case FilterKind::kMahony:
      return std::make_unique<MahonyFilter>(o.mahony, 1.0 / rate_hz, o.use_magnetometer);
  }
  return nullptr;
}

struct Pass {
  std::vector<Quaternion> q;
  std::vector<Vec3d> bias_rps;
  std::vector<std::uint8_t> rest;
  std::vector<std::uint8_t> mag_disturbed;
  VqfState final_state;
};

// A state to start a pass in the other time direction from: the orientation the previous pass
// ended at becomes the strapdown frame (I = NWU, no inclination or heading offset yet), the bias
// changes sign with the rates, the field reference and its status carry over; the low-passes and
// the rest detection start afresh (their contents belong to the other direction's past).
VqfState reversedStart(const Vqf& previous, bool use_mag, const VqfState& fresh) {
  const VqfState& p = previous.state();
  VqfState s = fresh;
  s.gyr_quat = use_mag ? previous.quat9d() : previous.quat6d();
  s.acc_quat = Quaternion::identity();
  s.delta_rad = 0.0;
  s.bias_rps = {-p.bias_rps[0], -p.bias_rps[1], -p.bias_rps[2]};
  s.bias_p = p.bias_p;
  s.k_mag_init = 0.0;
  s.mag_disturbed = p.mag_disturbed;
  s.mag_ref_norm = p.mag_ref_norm;
  s.mag_ref_dip_rad = p.mag_ref_dip_rad;
  s.mag_undisturbed_s = p.mag_undisturbed_s;
  s.mag_reject_s = p.mag_reject_s;
  s.mag_candidate_norm = p.mag_candidate_norm;
  s.mag_candidate_dip_rad = p.mag_candidate_dip_rad;
  s.mag_candidate_s = p.mag_candidate_s;
  return s;
}

// One VQF pass. Forward: sample i is gyro i then acc/mag i. Backward: the orientation at
// sample i is reached from i+1 by undoing gyro sample i+1, so the pass feeds −gyr[i+1] with
// acc/mag i (the last sample has no successor: its own rate stands in).
Pass runVqfPass(Vqf* vqf, const ImuSeries& imu, bool use_mag, bool backward, bool skip_first_gyro,
                const ProgressCallback& progress, bool* cancelled) {
  const std::size_t n = imu.size();
  Pass pass;
  pass.q.resize(n);
  pass.bias_rps.resize(n);
  pass.rest.resize(n);
  pass.mag_disturbed.resize(n);
  const bool mag = use_mag && imu.hasMagnetometer();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = backward ? n - 1 - k : k;
    if (!(skip_first_gyro && k == 0)) {
      if (backward) {
        const Vec3d& g = imu.gyr_rps[i + 1 < n ? i + 1 : i];
        vqf->updateGyr({-g[0], -g[1], -g[2]});
      } else {
        vqf->updateGyr(imu.gyr_rps[i]);
      }
    }
    vqf->updateAcc(imu.acc_mps2[i]);
    if (mag) vqf->updateMag(imu.mag[i]);
    pass.q[i] = mag ? vqf->quat9d() : vqf->quat6d();
    const Vec3d b = vqf->biasRps();
    pass.bias_rps[i] = backward ? Vec3d{-b[0], -b[1], -b[2]} : b;
    pass.rest[i] = vqf->restDetected() ? 1 : 0;
    pass.mag_disturbed[i] = mag && vqf->magDisturbed() ? 1 : 0;
    if ((k & 0xFFFF) == 0xFFFF && !reportProgress(progress, static_cast<double>(k) / n)) {
      *cancelled = true;
      return pass;
    }
  }
  pass.final_state = vqf->state();
  return pass;
}

}  // namespace

std::string_view filterName(FilterKind kind) {
  switch (kind) {
    case FilterKind::kVqf: return "vqf";
    case FilterKind::kVqfOffline: return "vqf-offline";
    case FilterKind::kMadgwick: return "madgwick";
    case FilterKind::kMahony: return "mahony";
  }
  return "?";
}

Result<FilterKind> parseFilterKind(std::string_view name) {
  for (FilterKind k : {FilterKind::kVqf, FilterKind::kVqfOffline, FilterKind::kMadgwick,
                       FilterKind::kMahony}) {
    if (name == filterName(k)) return k;
  }
  return Error::usage("unknown filter '" + std::string(name) +
                      "': expected vqf, vqf-offline, madgwick or mahony");
}

bool FusionOptions::isValid(std::string* why) const {
  if (!vqf.isValid(why) || !madgwick.isValid(why) || !mahony.isValid(why)) return false;
  if (offline_passes < 1 || offline_passes > 10) {
    if (why) *why = "offline_passes must be between 1 and 10, found " + std::to_string(offline_passes);
    return false;
  }
  return true;
}

Result<std::unique_ptr<OrientationFilter>> makeOrientationFilter(const FusionOptions& options,
                                                                 double sample_rate_hz) {
  std::string why;
  if (!options.isValid(&why)) return Error::input(why);
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0)) {
    return Error::input("the sample rate must be > 0 Hz");
  }
  if (options.filter == FilterKind::kVqfOffline) {
    return Error::input("vqf-offline needs the whole recording: it cannot run live (use vqf)");
  }
  return makeUnchecked(options, sample_rate_hz);
}

Result<OrientationSeries> estimateOrientation(const ImuSeries& imu, const FusionOptions& options,
                                              const ProgressCallback& progress) {
  std::string why;
  if (!options.isValid(&why)) return Error::input(why);
  const std::size_t n = imu.size();
  if (n == 0) return Error::input("the recording has no sample");
  if (imu.gyr_rps.size() != n || imu.acc_mps2.size() != n ||
      (imu.hasMagnetometer() && imu.mag.size() != n)) {
    return Error::input("the gyroscope, accelerometer and magnetometer series differ in length");
  }
  if (!(std::isfinite(imu.sample_rate_hz) && imu.sample_rate_hz > 0.0)) {
    return Error::input("the recording's sample rate must be > 0 Hz");
  }
  if (options.use_magnetometer && !imu.hasMagnetometer()) {
    return Error::input("the recording has no magnetometer: use the 6D mode (--6d)");
  }

  OrientationSeries out;
  out.nine_d = options.use_magnetometer;

  if (options.filter == FilterKind::kVqfOffline) {
    const bool mag = options.use_magnetometer;
    const VqfRates rates = VqfRates::uniform(imu.sample_rate_hz);
    const int passes = 1 + 2 * options.offline_passes;
    bool cancelled = false;
    Vqf forward(options.vqf, rates);
    Pass fwd = runVqfPass(&forward, imu, mag, false, false,
                          subProgress(progress, 0.0, 1.0 / passes), &cancelled);
    if (cancelled) return Error::cancelled();
    Pass bwd;
    Vqf backward(options.vqf, rates);
    for (int p = 0; p < options.offline_passes; ++p) {
      Vqf fresh(options.vqf, rates);
      backward = fresh;
      backward.setState(reversedStart(forward, mag, fresh.state()));
      bwd = runVqfPass(&backward, imu, mag, true, true,
                       subProgress(progress, (1.0 + 2 * p) / passes, (2.0 + 2 * p) / passes),
                       &cancelled);
      if (cancelled) return Error::cancelled();
      forward = fresh;
      forward.setState(reversedStart(backward, mag, fresh.state()));
      fwd = runVqfPass(&forward, imu, mag, false, true,
                       subProgress(progress, (2.0 + 2 * p) / passes, (3.0 + 2 * p) / passes),
                       &cancelled);
      if (cancelled) return Error::cancelled();
    }
    out.quaternion.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Quaternion& a = fwd.q[i];
      const Quaternion b = alignedWith(bwd.q[i], a);
      out.quaternion[i] = positiveW(normalized({a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}));
    }
    // Bias and flags: the last forward pass's (a live run started in the right state).
    out.gyro_bias_rps = std::move(fwd.bias_rps);
    out.rest = std::move(fwd.rest);
    out.mag_disturbed = std::move(fwd.mag_disturbed);
    reportProgress(progress, 1.0);
    return out;
  }

  auto filter = makeUnchecked(options, imu.sample_rate_hz);
  out.quaternion.resize(n);
  out.gyro_bias_rps.resize(n);
  out.rest.resize(n);
  out.mag_disturbed.resize(n);
  const bool mag = options.use_magnetometer;
  for (std::size_t i = 0; i < n; ++i) {
    filter->update(imu.gyr_rps[i], imu.acc_mps2[i], mag ? &imu.mag[i] : nullptr);
    out.quaternion[i] = positiveW(filter->orientation());
    out.gyro_bias_rps[i] = filter->gyroBiasRps();
    out.rest[i] = filter->restDetected() ? 1 : 0;
    out.mag_disturbed[i] = filter->magDisturbed() ? 1 : 0;
    if ((i & 0xFFFF) == 0xFFFF && !reportProgress(progress, static_cast<double>(i) / n)) {
      return Error::cancelled();
    }
  }
  reportProgress(progress, 1.0);
  return out;
}

}  // namespace geste::fusion
