#pragma once
// Reading the scipy golden files of tests/data/dsp (see the README there for provenance).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/dsp/butterworth.h"
#include "core/dsp/sos.h"

namespace geste::dsp::testing {

inline nlohmann::json loadGolden(const std::string& name) {
  const std::string path = std::string(GESTE_TEST_DATA_DIR) + "/dsp/" + name;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  if (!in.good()) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

inline std::vector<double> doubles(const nlohmann::json& j) {
  return j.get<std::vector<double>>();
}

inline Sos sosFromJson(const nlohmann::json& rows) {
  Sos sos;
  for (const auto& r : rows) {
    EXPECT_EQ(r.at(3).get<double>(), 1.0);
    sos.sections.push_back({r.at(0).get<double>(), r.at(1).get<double>(),
                            r.at(2).get<double>(), r.at(4).get<double>(),
                            r.at(5).get<double>()});
  }
  return sos;
}

// The design a golden case was made with (fields type, order, f1_hz, f2_hz, sample_rate_hz).
inline ButterworthSpec specFromJson(const nlohmann::json& c) {
  ButterworthSpec spec;
  spec.type = *parseFilterType(c.at("type").get<std::string>());
  spec.order = c.at("order").get<int>();
  spec.sample_rate_hz = c.at("sample_rate_hz").get<double>();
  if (spec.type == FilterType::kLowPass || spec.type == FilterType::kHighPass) {
    spec.cutoff_hz = c.at("f1_hz").get<double>();
  } else {
    spec.low_hz = c.at("f1_hz").get<double>();
    spec.high_hz = c.at("f2_hz").get<double>();
  }
  return spec;
}

// A Butterworth spec: f1 is the cut-off (low- and high-pass) and the band's low edge, f2 the
// band's high edge [Hz].
inline ButterworthSpec butterworthSpec(FilterType type, int order, double f1, double f2,
                                       double fs_hz) {
  ButterworthSpec s;
  s.type = type;
  s.order = order;
  s.cutoff_hz = f1;
  s.low_hz = f1;
  s.high_hz = f2;
  s.sample_rate_hz = fs_hz;
  return s;
}

// The filter of butterworthSpec(); a failed design fails the test (and gives no sections).
inline Sos design(FilterType type, int order, double f1, double f2, double fs_hz) {
  Result<Sos> sos = designButterworth(butterworthSpec(type, order, f1, f2, fs_hz));
  EXPECT_TRUE(sos.ok());
  return sos.ok() ? *sos : Sos{};
}

inline double rangeOf(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

inline double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

inline double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    m = std::max(m, std::abs(a[i] - b[i]));
  }
  return m;
}

}  // namespace geste::dsp::testing
