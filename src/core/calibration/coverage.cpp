#include "core/calibration/coverage.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

namespace geste::calib {

namespace {

using Face = std::array<std::size_t, 3>;

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
};

Mesh icosahedron() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh m;
  const double v[12][3] = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                           {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                           {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : v) m.vertices.push_back(Vec3(p[0], p[1], p[2]).normalized());
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return m;
}

Mesh subdivide(const Mesh& in) {
  Mesh out;
  out.vertices = in.vertices;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoints;
  auto midpoint = [&](std::size_t a, std::size_t b) {
    const auto key = std::minmax(a, b);
    auto it = midpoints.find(key);
    if (it != midpoints.end()) return it->second;
    out.vertices.push_back((out.vertices[a] + out.vertices[b]).normalized());
    midpoints.emplace(key, out.vertices.size() - 1);
    return out.vertices.size() - 1;
  };
  for (const Face& f : in.faces) {
    const std::size_t ab = midpoint(f[0], f[1]);
    const std::size_t bc = midpoint(f[1], f[2]);
    const std::size_t ca = midpoint(f[2], f[0]);
    out.faces.push_back({f[0], ab, ca});
    out.faces.push_back({f[1], bc, ab});
    out.faces.push_back({f[2], ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

std::string axisSign(double c, char axis) {
  return std::string(c > 0 ? "+" : "-") + axis;
}

Eigen::Vector3i nearestAxes(const Vec3& direction) {
  const Vec3 d = direction.normalized();
  Eigen::Vector3i best = Eigen::Vector3i::Zero();
  double best_dot = -2.0;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const double dot = d.dot(Vec3(x, y, z).normalized());
        if (dot > best_dot) {
          best_dot = dot;
          best = Eigen::Vector3i(x, y, z);
        }
      }
    }
  }
  return best;
}

std::string joinAnd(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " and " : ", ";
    out += parts[i];
  }
  return out;
}

}  // namespace

Icosphere::Icosphere(int subdivisions) {
  Mesh mesh = icosahedron();
  for (int i = 0; i < subdivisions; ++i) mesh = subdivide(mesh);
  centres_.reserve(mesh.faces.size());
  for (const Face& f : mesh.faces) {
    centres_.push_back((mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]).normalized());
  }
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> edge_faces;
  for (std::size_t c = 0; c < mesh.faces.size(); ++c) {
    const Face& f = mesh.faces[c];
    for (int e = 0; e < 3; ++e) edge_faces[std::minmax(f[e], f[(e + 1) % 3])].push_back(c);
  }
  neighbours_.assign(mesh.faces.size(), {});
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2) continue;
    neighbours_[faces[0]].push_back(faces[1]);
    neighbours_[faces[1]].push_back(faces[0]);
  }
}

const Icosphere& Icosphere::withSubdivisions(int subdivisions) {
  assert(subdivisions >= 0 && subdivisions <= 4);
  static std::mutex mutex;
  static std::array<std::unique_ptr<Icosphere>, 5> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[static_cast<std::size_t>(subdivisions)];
  if (!slot) slot.reset(new Icosphere(subdivisions));
  return *slot;
}

std::size_t Icosphere::cellOf(const Vec3& v) const {
  std::size_t best = 0;
  double best_dot = -std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    const double dot = centres_[c].dot(v);
    if (dot > best_dot) {
      best_dot = dot;
      best = c;
    }
  }
  return best;
}

std::string nearestAxesName(const Vec3& direction) {
  const Eigen::Vector3i a = nearestAxes(direction);
  std::string out;
  for (int k = 0; k < 3; ++k) {
    if (a[k] != 0) out += axisSign(a[k], "xyz"[k]);
  }
  return out;
}

std::string adviceFor(const Vec3& direction, const GuidanceContext& context) {
  const Eigen::Vector3i a = nearestAxes(direction);
  const int count = a.cwiseAbs().sum();
  if (context.kind == SensorKind::kAccelerometer) {
    // The reading is "up" in the sensor frame: +k up for a positive component, down otherwise.
    std::vector<std::string> parts;
    for (int k = 0; k < 3; ++k) {
      if (a[k] != 0) parts.push_back(std::string("+") + "xyz"[k] + " points " + (a[k] > 0 ? "up" : "down"));
    }
    std::string out = "turn the sensor so that " + joinAnd(parts);
    if (count == 2) out += ", each 45° from the vertical";
    if (count == 3) out += ", each 55° from the vertical";
    return out;
  }
  // The reading is the field as reported; a −B sensor reads −B, so the direction that points
  // along the field line (B) is the opposite of the missing reading.
  const Eigen::Vector3i e = context.polarity == FieldPolarity::kMinusB ? Eigen::Vector3i(-a) : a;
  std::vector<std::string> names;
  for (int k = 0; k < 3; ++k) {
    if (e[k] != 0) names.push_back(axisSign(e[k], "xyz"[k]));
  }
  const std::string name =
      count == 1 ? names.front() : "the direction halfway between " + joinAnd(names);
  char dip[96];
  const double i = context.inclination_deg;
  if (std::abs(i) < 0.5) {
    std::snprintf(dip, sizeof dip, "towards magnetic north, horizontal");
  } else {
    std::snprintf(dip, sizeof dip, "towards magnetic north, %.0f° %s the horizontal",
                  std::abs(i), i > 0 ? "below" : "above");
  }
  return "turn the sensor so that " + name + " points along the magnetic field (" + dip + ")";
}

Coverage computeCoverage(std::span<const Vec3> vectors, SampleMask use, double sample_period_s,
                         const QualityOptions& options, const GuidanceContext& context) {
  const Icosphere& sphere = Icosphere::withSubdivisions(options.icosahedron_subdivisions);
  std::vector<double> time_s(sphere.size(), 0.0);
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    if (!(vectors[i].squaredNorm() > 0.0) || !vectors[i].allFinite()) continue;
    time_s[sphere.cellOf(vectors[i])] += sample_period_s;
  }
  // A cell needs at least one sample even when the time threshold is 0.
  const double needed = std::max(options.min_cell_time_s, 0.5 * sample_period_s);
  Coverage c;
  c.cells = sphere.size();
  std::vector<std::uint8_t> covered(sphere.size(), 0);
  for (std::size_t k = 0; k < sphere.size(); ++k) {
    covered[k] = time_s[k] >= needed ? 1 : 0;
    c.covered += covered[k];
  }
  c.fraction = static_cast<double>(c.covered) / static_cast<double>(c.cells);

  std::vector<std::uint8_t> seen(sphere.size(), 0);
  for (std::size_t start = 0; start < sphere.size(); ++start) {
    if (covered[start] || seen[start]) continue;
    MissingRegion region;
    Vec3 sum = Vec3::Zero();
    std::vector<std::size_t> stack = {start};
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t cell = stack.back();
      stack.pop_back();
      sum += sphere.centre(cell);
      ++region.cells;
      for (std::size_t n : sphere.neighbours(cell)) {
        if (!covered[n] && !seen[n]) {
          seen[n] = 1;
          stack.push_back(n);
        }
      }
    }
    // A region wrapping the whole sphere (nothing covered) has no mean direction.
    region.direction = sum.norm() > 1e-9 ? Vec3(sum.normalized()) : Vec3::UnitZ();
    region.axes = nearestAxesName(region.direction);
    region.advice = adviceFor(region.direction, context);
    c.missing.push_back(std::move(region));
  }
  std::stable_sort(c.missing.begin(), c.missing.end(),
                   [](const MissingRegion& a, const MissingRegion& b) { return a.cells > b.cells; });
  return c;
}

}  // namespace geste::calib
