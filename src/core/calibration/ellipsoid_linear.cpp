#include "core/calibration/ellipsoid_linear.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace geste::calib {

namespace {

bool used(SampleMask use, std::size_t i) { return use.empty() || use[i] != 0; }

// Centre and scale of the used samples: x = (r − centre) / scale has unit RMS per axis.
struct Normaliser {
  Vec3 centre = Vec3::Zero();
  double scale = 1.0;
  std::size_t count = 0;
};

// A mask of the wrong size gives count 0 without being read: checkInput reports it.
Normaliser normaliser(std::span<const Vec3> ratios, SampleMask use) {
  Normaliser n;
  if (!use.empty() && use.size() != ratios.size()) return n;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (!used(use, i)) continue;
    n.centre += ratios[i];
    ++n.count;
  }
  if (n.count == 0) return n;
  n.centre /= static_cast<double>(n.count);
  double sum = 0.0;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (used(use, i)) sum += (ratios[i] - n.centre).squaredNorm();
  }
  n.scale = std::sqrt(sum / (3.0 * static_cast<double>(n.count)));
  return n;
}

template <int N, typename Row>
Eigen::Matrix<double, N, 1> smallestEigenvector(std::span<const Vec3> ratios, SampleMask use,
                                                const Normaliser& norm, Row row) {
  Eigen::Matrix<double, N, N> dtd = Eigen::Matrix<double, N, N>::Zero();
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (!used(use, i)) continue;
    const Eigen::Matrix<double, N, 1> d = row((ratios[i] - norm.centre) / norm.scale);
    dtd.template selfadjointView<Eigen::Lower>().rankUpdate(d);
  }
  Eigen::Matrix<double, N, N> full = dtd.template selfadjointView<Eigen::Lower>();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(full);
  return eig.eigenvectors().col(0);  // eigenvalues are sorted increasing
}

Status checkInput(std::span<const Vec3> ratios, SampleMask use, const Normaliser& norm) {
  if (!use.empty() && use.size() != ratios.size()) {
    return Error::processing("the sample mask does not match the samples");
  }
  if (norm.count < 10) {
    return Error::processing("only " + std::to_string(norm.count) +
                             " samples to fit an ellipsoid: at least 10 are needed");
  }
  if (!(norm.scale > 0.0) || !std::isfinite(norm.scale)) {
    return Error::processing("the samples do not change: the sensor was not turned");
  }
  return {};
}

Error notAnEllipsoid() {
  return Error::processing(
      "the samples do not lie on an ellipsoid: the sensor was not turned in enough directions");
}

}  // namespace

std::optional<Mat3> symmetricSqrt(const Mat3& m) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (m + m.transpose()));
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0)) return std::nullopt;
  return Mat3(eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() *
              eig.eigenvectors().transpose());
}

Result<LinearModel> fitAxisAlignedLinear(std::span<const Vec3> ratios, SampleMask use,
                                         double reference_norm) {
  const Normaliser norm = normaliser(ratios, use);
  if (Status s = checkInput(ratios, use, norm); !s) return s.error();
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  Vec7 p = smallestEigenvector<7>(ratios, use, norm, [](const Vec3& x) {
    Vec7 d;
    d << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), x.x(), x.y(), x.z(), 1.0;
    return d;
  });
  if (p.head<3>().sum() < 0.0) p = -p;
  const Vec3 u = p.head<3>();
  const Vec3 v = p.segment<3>(3);
  if (!(u.minCoeff() > 0.0)) return notAnEllipsoid();
  const Vec3 x0 = -v.cwiseQuotient(2.0 * u);
  const double g = u.dot(x0.cwiseProduct(x0)) - p[6];
  if (!(g > 0.0)) return notAnEllipsoid();
  LinearModel model;
  Vec3 s;
  for (int k = 0; k < 3; ++k) {
    const double semi_axis_ratio = norm.scale * std::sqrt(g / u[k]);
    s[k] = reference_norm / semi_axis_ratio;
  }
  model.K = s.asDiagonal();
  model.b = norm.centre + norm.scale * x0;
  if (!model.K.allFinite() || !model.b.allFinite()) return notAnEllipsoid();
  return model;
}

Result<LinearModel> fitGeneralLinear(std::span<const Vec3> ratios, SampleMask use,
                                     double reference_norm) {
  const Normaliser norm = normaliser(ratios, use);
  if (Status s = checkInput(ratios, use, norm); !s) return s.error();
  using Vec10 = Eigen::Matrix<double, 10, 1>;
  Vec10 p = smallestEigenvector<10>(ratios, use, norm, [](const Vec3& x) {
    Vec10 d;
    d << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), 2.0 * x.x() * x.y(), 2.0 * x.x() * x.z(),
        2.0 * x.y() * x.z(), x.x(), x.y(), x.z(), 1.0;
    return d;
  });
  if (p.head<3>().sum() < 0.0) p = -p;
  Mat3 m;
  m << p[0], p[3], p[4], p[3], p[1], p[5], p[4], p[5], p[2];
  const Vec3 v = p.segment<3>(6);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
  if (!(eig.eigenvalues().minCoeff() > 0.0)) return notAnEllipsoid();
  const Vec3 x0 = -0.5 * m.ldlt().solve(v);
  const double g = x0.dot(m * x0) - p[9];
  if (!(g > 0.0)) return notAnEllipsoid();
  const Mat3 ktk = (reference_norm * reference_norm / (norm.scale * norm.scale * g)) * m;
  const std::optional<Mat3> k = symmetricSqrt(ktk);
  if (!k) return notAnEllipsoid();
  LinearModel model;
  model.K = *k;
  model.b = norm.centre + norm.scale * x0;
  if (!model.K.allFinite() || !model.b.allFinite()) return notAnEllipsoid();
  return model;
}

}  // namespace geste::calib
