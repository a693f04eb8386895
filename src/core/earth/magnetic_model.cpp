#include "core/earth/magnetic_model.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/common/math_types.h"
#include "core/earth/wgs84.h"

namespace geste::earth {
namespace {

// The WMM's reference radius, a sphere of mean Earth radius (not the ellipsoid's a) [m].
constexpr double kReferenceRadius_m = 6371200.0;

std::string formatNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

struct Token {
  std::string_view text;
  std::size_t column = 0;  // 1-based
};

std::vector<Token> splitWhitespace(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens.push_back({line.substr(start, i - start), start + 1});
  }
  return tokens;
}

bool parseDouble(std::string_view text, double* out) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;  // from_chars refuses a leading '+'
  const auto [end, ec] = std::from_chars(first, last, *out);
  return ec == std::errc() && end == last && std::isfinite(*out);
}

bool parseInt(std::string_view text, int* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size();
}

bool isTerminator(std::string_view first_token) { return first_token.starts_with("9999"); }

}  // namespace

Result<MagneticModel> MagneticModel::parseCof(std::string_view text,
                                              std::string_view source_name) {
  MagneticModel model;
  std::vector<std::vector<bool>> seen(kSize, std::vector<bool>(kSize, false));
  bool have_header = false;
  bool terminated = false;
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size() && !terminated) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::vector<Token> tokens = splitWhitespace(line);
    if (tokens.empty()) continue;
    if (!have_header) {
      // "    2025.0            WMM-2025        11/13/2024": epoch, name, release date.
      if (tokens.size() < 2 || !parseDouble(tokens[0].text, &model.epoch_year_)) {
        return Error::at(source_name, line_number, tokens[0].column,
                         "a COF header line \"EPOCH NAME DATE\" (e.g. 2025.0 WMM-2025)",
                         quoteFound(line));
      }
      for (char c : tokens[1].text) {
        if (c != '-') model.name_ += c;
      }
      have_header = true;
      continue;
    }
    if (isTerminator(tokens[0].text)) {
      terminated = true;
      break;
    }
    if (tokens.size() != 6) {
      return Error::at(source_name, line_number, tokens[0].column,
                       "6 fields \"n m g h gdot hdot\"",
                       std::to_string(tokens.size()) + " fields: " + quoteFound(line));
    }
    int n = 0, m = 0;
    if (!parseInt(tokens[0].text, &n) || n < 1 || n > kMaxDegree) {
      return Error::at(source_name, line_number, tokens[0].column,
                       "a degree n from 1 to " + std::to_string(kMaxDegree),
                       quoteFound(tokens[0].text));
    }
    if (!parseInt(tokens[1].text, &m) || m < 0 || m > n) {
      return Error::at(source_name, line_number, tokens[1].column,
                       "an order m from 0 to " + std::to_string(n), quoteFound(tokens[1].text));
    }
    if (seen[n][m]) {
      return Error::at(source_name, line_number, tokens[0].column,
                       "each (n, m) once", "a second row for n = " + std::to_string(n) +
                                               ", m = " + std::to_string(m));
    }
    double values[4];
    for (int k = 0; k < 4; ++k) {
      if (!parseDouble(tokens[2 + k].text, &values[k])) {
        return Error::at(source_name, line_number, tokens[2 + k].column, "a finite number [nT]",
                         quoteFound(tokens[2 + k].text));
      }
    }
    seen[n][m] = true;
    model.g_[n][m] = values[0];
    model.h_[n][m] = values[1];
    model.g_dot_[n][m] = values[2];
    model.h_dot_[n][m] = values[3];
    model.degree_ = std::max(model.degree_, n);
  }
  if (!have_header) {
    Error e = Error::input("expected a COF header line \"EPOCH NAME DATE\", found an empty file");
    e.file = std::string(source_name);
    return e;
  }
  if (!terminated) {
    // A truncated download must not pass for a lower-degree model.
    return Error::at(source_name, line_number + 1, 1, "a line of 9s ending the coefficients",
                     "the end of the file (truncated?)");
  }
  for (int n = 1; n <= model.degree_; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (!seen[n][m]) {
        Error e = Error::input("expected every coefficient up to degree " +
                               std::to_string(model.degree_) + ", found none for n = " +
                               std::to_string(n) + ", m = " + std::to_string(m));
        e.file = std::string(source_name);
        return e;
      }
    }
  }
  if (model.degree_ == 0) {
    Error e = Error::input("expected coefficient rows \"n m g h gdot hdot\", found none");
    e.file = std::string(source_name);
    return e;
  }
  return model;
}

Result<MagneticModel> MagneticModel::readCof(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  // A COF is ~5 kB; a limit keeps a wrong path (a video, /dev/zero) from filling memory.
  constexpr std::size_t kMaxBytes = 1u << 20;
  text.resize(kMaxBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes) return Error::io(path, "too large for a COF coefficient file");
  return parseCof(text, path);
}

Result<MagneticFieldAt> MagneticModel::evaluate(const GeodeticPoint& point,
                                                double decimal_year) const {
  if (!std::isfinite(point.latitude_deg) || !std::isfinite(point.longitude_deg) ||
      !std::isfinite(point.height_m) || !std::isfinite(decimal_year)) {
    return Error::input("the magnetic model needs finite latitude, longitude, height and date");
  }
  if (decimal_year < validFromYear() || decimal_year > validUntilYear()) {
    return Error::input(name_ + " is valid from " + formatNumber(validFromYear()) + " to " +
                        formatNumber(validUntilYear()) + "; the date " +
                        formatNumber(decimal_year) +
                        " is outside it (a newer model is needed, not an extrapolation)");
  }
  if (point.latitude_deg < -90.0 || point.latitude_deg > 90.0) {
    return Error::input("expected a latitude from -90 to 90 degrees, found " +
                        formatNumber(point.latitude_deg));
  }
  if (point.height_m < kMinHeight_m || point.height_m > kMaxHeight_m) {
    return Error::input(name_ + " is valid from 1 km below to 850 km above the WGS 84 "
                        "ellipsoid; the height " + formatNumber(point.height_m) +
                        " m is outside it");
  }

  // Geodetic -> geocentric spherical (report eq. 7-8).
  const double lat = point.latitude_deg * kRadPerDeg;
  const double lon = point.longitude_deg * kRadPerDeg;
  const double sin_lat = std::sin(lat);
  const double cos_lat = std::cos(lat);
  const double rc = kWgs84A_m / std::sqrt(1.0 - kWgs84E2 * sin_lat * sin_lat);
  const double p = (rc + point.height_m) * cos_lat;
  const double z = (rc * (1.0 - kWgs84E2) + point.height_m) * sin_lat;
  const double r = std::hypot(p, z);
  const double lat_c = std::atan2(z, p);  // atan2, not asin: exact near the poles
  const double s = std::sin(lat_c);
  const double c = std::cos(lat_c);

  // Schmidt semi-normalised P_n^m(sin lat_c) and dP/dlat_c by the standard recursions:
  // diagonal P_n^n = sqrt((2n-1)/2n) c P_{n-1}^{n-1}, then upward in n for each m.
  Table P{}, dP{};
  P[0][0] = 1.0;
  if (degree_ >= 1) {
    P[1][1] = c;
    dP[1][1] = -s;
  }
  for (int n = 2; n <= degree_; ++n) {
    const double k = std::sqrt((2.0 * n - 1.0) / (2.0 * n));
    P[n][n] = k * c * P[n - 1][n - 1];
    dP[n][n] = k * (c * dP[n - 1][n - 1] - s * P[n - 1][n - 1]);
  }
  for (int m = 0; m <= degree_; ++m) {
    for (int n = m + 1; n <= degree_; ++n) {
      const double a1 = 2.0 * n - 1.0;
      const double a2 = n - 1 >= m ? std::sqrt(double((n - 1) * (n - 1) - m * m)) : 0.0;
      const double d = std::sqrt(double(n * n - m * m));
      const double p2 = n >= 2 ? P[n - 2][m] : 0.0;
      const double dp2 = n >= 2 ? dP[n - 2][m] : 0.0;
      P[n][m] = (a1 * s * P[n - 1][m] - a2 * p2) / d;
      dP[n][m] = (a1 * (s * dP[n - 1][m] + c * P[n - 1][m]) - a2 * dp2) / d;
    }
  }

  // Field and secular variation in geocentric spherical components (report eq. 10 and 11);
  // the same sums with (g, h) and with (gdot, hdot), since r and lat_c do not depend on time.
  const double dt = decimal_year - epoch_year_;
  double x = 0, y = 0, zc = 0, x_dot = 0, y_dot = 0, z_dot = 0;
  double ratio = kReferenceRadius_m / r;
  double ratio_n = ratio * ratio;  // (a/r)^(n+2) for n = 0
  for (int n = 1; n <= degree_; ++n) {
    ratio_n *= ratio;
    for (int m = 0; m <= n; ++m) {
      const double cos_m = std::cos(m * lon);
      const double sin_m = std::sin(m * lon);
      const double g = g_[n][m] + dt * g_dot_[n][m];
      const double h = h_[n][m] + dt * h_dot_[n][m];
      const double gc = g * cos_m + h * sin_m;
      const double gs = g * sin_m - h * cos_m;
      const double gc_dot = g_dot_[n][m] * cos_m + h_dot_[n][m] * sin_m;
      const double gs_dot = g_dot_[n][m] * sin_m - h_dot_[n][m] * cos_m;
      x -= ratio_n * gc * dP[n][m];
      y += ratio_n * m * gs * P[n][m];
      zc -= ratio_n * (n + 1) * gc * P[n][m];
      x_dot -= ratio_n * gc_dot * dP[n][m];
      y_dot += ratio_n * m * gs_dot * P[n][m];
      z_dot -= ratio_n * (n + 1) * gc_dot * P[n][m];
    }
  }
  // Y' has a 1/cos(lat_c); P_n^m with m >= 1 carries a factor cos(lat_c), so the ratio stays
  // finite at the poles, where c is ~1e-17 rather than 0 in floating point.
  y /= c;
  y_dot /= c;

  // Rotate to the geodetic frame (report eq. 17).
  const double psi = lat_c - lat;
  const double cos_psi = std::cos(psi);
  const double sin_psi = std::sin(psi);
  MagneticFieldAt out;
  MagneticElements& f = out.field;
  f.north_nT = x * cos_psi - zc * sin_psi;
  f.east_nT = y;
  f.down_nT = x * sin_psi + zc * cos_psi;
  f.horizontal_nT = std::hypot(f.north_nT, f.east_nT);
  f.total_nT = std::hypot(f.horizontal_nT, f.down_nT);
  f.inclination_deg = std::atan2(f.down_nT, f.horizontal_nT) * kDegPerRad;
  f.declination_deg = std::atan2(f.east_nT, f.north_nT) * kDegPerRad;

  // Rates of the elements (report eq. 19 differentiated in time).
  MagneticElementRates& v = out.rates;
  v.north_nT_per_year = x_dot * cos_psi - z_dot * sin_psi;
  v.east_nT_per_year = y_dot;
  v.down_nT_per_year = x_dot * sin_psi + z_dot * cos_psi;
  const double H = f.horizontal_nT;
  const double F = f.total_nT;
  const double X = f.north_nT, Y = f.east_nT, Z = f.down_nT;
  v.horizontal_nT_per_year = (X * v.north_nT_per_year + Y * v.east_nT_per_year) / H;
  v.total_nT_per_year =
      (X * v.north_nT_per_year + Y * v.east_nT_per_year + Z * v.down_nT_per_year) / F;
  v.declination_deg_per_year =
      (X * v.east_nT_per_year - Y * v.north_nT_per_year) / (H * H) * kDegPerRad;
  v.inclination_deg_per_year =
      (H * v.down_nT_per_year - Z * v.horizontal_nT_per_year) / (F * F) * kDegPerRad;
  return out;
}

}  // namespace geste::earth
