#include "core/pipeline/fusion_evaluation.h"

#include <string>
#include <vector>

namespace geste::pipeline {

Result<fusion::OrientationErrors> scoreAgainstReference(
    const ProcessingResult& result, std::span<const std::array<double, 4>> reference_enu,
    std::span<const std::uint8_t> scored) {
  const std::size_t n = result.size();
  if (result.q_w.size() != n || result.q_x.size() != n || result.q_y.size() != n ||
      result.q_z.size() != n || n == 0) {
    return Error::processing("the run kept no quaternions to score");
  }
  if (n != reference_enu.size()) {
    return Error::processing("the estimate has " + std::to_string(n) + " samples, the reference " +
                             std::to_string(reference_enu.size()));
  }
  std::vector<fusion::Quaternion> enu(n);
  for (std::size_t i = 0; i < n; ++i) {
    enu[i] = fusion::nwuToEnu({result.q_w[i], result.q_x[i], result.q_y[i], result.q_z[i]});
  }
  return fusion::scoreOrientation(enu, reference_enu, scored);
}

}  // namespace geste::pipeline
