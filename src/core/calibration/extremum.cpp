#include "core/calibration/extremum.h"

#include <array>
#include <cmath>
#include <limits>

#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"

namespace geste::calib {

Result<ExtremumFit> fitExtremum(std::span<const Vec3> ratios, SampleMask use,
                                double reference_norm) {
  if (!use.empty() && use.size() != ratios.size()) {
    return Error::processing("the sample mask does not match the samples");
  }
  ExtremumFit fit;
  fit.ratio_max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  fit.ratio_min = Vec3::Constant(std::numeric_limits<double>::infinity());
  std::size_t count = 0;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    ++count;
    for (int k = 0; k < 3; ++k) {
      if (ratios[i][k] > fit.ratio_max[k]) {
        fit.ratio_max[k] = ratios[i][k];
        fit.index_max[k] = i;
      }
      if (ratios[i][k] < fit.ratio_min[k]) {
        fit.ratio_min[k] = ratios[i][k];
        fit.index_min[k] = i;
      }
    }
  }
  if (count == 0) return Error::processing("no usable sample for the extremum method");
  for (int k = 0; k < 3; ++k) {
    const double span = fit.ratio_max[k] - fit.ratio_min[k];
    const double mid = 0.5 * (fit.ratio_max[k] + fit.ratio_min[k]);
    if (!(span > 0.0) || !(mid != 0.0)) {
      return Error::processing(std::string("channel ") + "xyz"[k] +
                               " never changed: the sensor was not turned");
    }
    fit.eq3.O[k] = 1.0 / mid;
    fit.eq3.S[k] = 2.0 * reference_norm / span;
  }
  return fit;
}

Result<std::vector<Vec3>> lowpassRatios(std::span<const Vec3> ratios, double rate_hz, int order,
                                        double cutoff_hz) {
  dsp::ButterworthSpec spec;
  spec.order = order;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  std::string why;
  if (!spec.isValid(&why)) return Error::input("extremum low-pass: " + why);
  auto sos = dsp::designButterworth(spec);
  if (!sos) return sos.error();
  std::vector<Vec3> out(ratios.begin(), ratios.end());
  if (ratios.size() <= dsp::padLength(*sos, {})) return out;
  std::array<std::vector<double>, 3> channels;
  for (int k = 0; k < 3; ++k) {
    channels[k].resize(ratios.size());
    for (std::size_t i = 0; i < ratios.size(); ++i) channels[k][i] = ratios[i][k];
  }
  const std::array<std::span<const double>, 3> in = {channels[0], channels[1], channels[2]};
  const std::array<std::span<double>, 3> io = {channels[0], channels[1], channels[2]};
  if (Status s = dsp::filtfiltChannels(*sos, in, io); !s) return s.error();
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < ratios.size(); ++i) out[i][k] = channels[k][i];
  }
  return out;
}

}  // namespace geste::calib
