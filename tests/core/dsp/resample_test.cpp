#include "core/dsp/resample.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dsp_test_support.h"

namespace geste::dsp {
namespace {

using testing::doubles;
using testing::loadGolden;
using testing::maxAbs;
using testing::maxAbsDiff;

struct OwnedSeries {
  std::vector<double> times;
  std::vector<std::vector<double>> values;
  SeriesView view(std::string name) const {
    SeriesView v;
    v.times_s = times;
    for (const auto& c : values) v.channels.emplace_back(c);
    v.name = std::move(name);
    return v;
  }
};

OwnedSeries seriesFromJson(const nlohmann::json& j) {
  OwnedSeries s;
  s.times = doubles(j["times_s"]);
  for (const auto& c : j["values"]) s.values.push_back(doubles(c));
  return s;
}

TEST(Resample, MatchesNumpyInterpOnTheOverlapAtTheFasterOrAGivenRate) {
  const auto golden = loadGolden("smoothing.json");
  const OwnedSeries a = seriesFromJson(golden["series_a"]);
  const OwnedSeries b = seriesFromJson(golden["series_b"]);
  ASSERT_EQ(golden["resample"].size(), 2u);
  for (const auto& c : golden["resample"]) {
    CommonTimeBaseOptions options;
    if (!c["rate_hz"].is_null()) options.rate_hz = c["rate_hz"].get<double>();
    Result<CommonTimeBase> base = resampleToCommonTimeBase(a.view("a"), b.view("b"), options);
    ASSERT_TRUE(base.ok()) << base.error().message;
    EXPECT_NEAR(base->rate_hz, c["used_rate_hz"].get<double>(), 1e-9);
    const std::vector<double> times = doubles(c["times_s"]);
    ASSERT_EQ(base->times_s.size(), times.size());
    EXPECT_LE(maxAbsDiff(base->times_s, times), 1e-12);
    for (std::size_t k = 0; k < 2; ++k) {
      const std::vector<double> ea = doubles(c["a"][k]);
      const std::vector<double> eb = doubles(c["b"][k]);
      EXPECT_LE(maxAbsDiff(base->a_values[k], ea), 1e-12 * maxAbs(ea));
      EXPECT_LE(maxAbsDiff(base->b_values[k], eb), 1e-12 * maxAbs(eb));
    }
  }
}

TEST(Resample, TheGridCoversOnlyTheOverlapAndNeverExtrapolates) {
  OwnedSeries a{{0.0, 1.0, 2.0, 3.0, 4.0}, {{0.0, 10.0, 20.0, 30.0, 40.0}}};  // 1 Hz
  OwnedSeries b{{1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0}, {{1, 2, 3, 4, 5, 6, 7, 8}}};  // 2 Hz
  Result<CommonTimeBase> base = resampleToCommonTimeBase(a.view("a"), b.view("b"));
  ASSERT_TRUE(base.ok());
  EXPECT_EQ(base->rate_hz, 2.0);  // the faster one
  EXPECT_EQ(base->times_s, (std::vector<double>{1.5, 2.0, 2.5, 3.0, 3.5, 4.0}));
  EXPECT_EQ(base->a_values[0], (std::vector<double>{15, 20, 25, 30, 35, 40}));
  EXPECT_EQ(base->b_values[0], (std::vector<double>{1, 2, 3, 4, 5, 6}));
  // At 0.7 Hz the end 4.0 s is not on the grid 1.5 + k / 0.7: the last point is 2.93 s.
  CommonTimeBaseOptions slow;
  slow.rate_hz = 0.7;
  Result<CommonTimeBase> coarse = resampleToCommonTimeBase(a.view("a"), b.view("b"), slow);
  ASSERT_TRUE(coarse.ok());
  ASSERT_EQ(coarse->times_s.size(), 2u);
  EXPECT_EQ(coarse->times_s[0], 1.5);
  EXPECT_NEAR(coarse->times_s[1], 1.5 + 1.0 / 0.7, 1e-15);
  // At 0.8 Hz it is: 1.5, 2.75, 4.0.
  slow.rate_hz = 0.8;
  Result<CommonTimeBase> exact = resampleToCommonTimeBase(a.view("a"), b.view("b"), slow);
  ASSERT_TRUE(exact.ok());
  EXPECT_EQ(exact->times_s, (std::vector<double>{1.5, 2.75, 4.0}));
}

TEST(Resample, SeriesThatDoNotOverlapOrAreMalformedAreRefused) {
  OwnedSeries a{{0.0, 1.0, 2.0}, {{0, 1, 2}}};
  OwnedSeries late{{5.0, 6.0, 7.0}, {{0, 1, 2}}};
  Result<CommonTimeBase> none = resampleToCommonTimeBase(a.view("wrist.txt"), late.view("bow.txt"));
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("wrist.txt (0 s to 2 s) and bow.txt (5 s to 7 s) do not "
                                      "overlap"),
            std::string::npos)
      << none.error().message;
  OwnedSeries backwards{{0.0, 1.0, 0.5}, {{0, 1, 2}}};
  Result<CommonTimeBase> bad = resampleToCommonTimeBase(a.view("a"), backwards.view("b"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("b: times must be finite and increase strictly, found 0.5 s "
                                     "at sample 2 after 1 s"),
            std::string::npos)
      << bad.error().message;
  OwnedSeries short_channel{{0.0, 1.0, 2.0}, {{0, 1}}};
  EXPECT_FALSE(resampleToCommonTimeBase(a.view("a"), short_channel.view("b")).ok());
  CommonTimeBaseOptions huge;
  huge.rate_hz = 1e12;
  Result<CommonTimeBase> too_big = resampleToCommonTimeBase(a.view("a"), a.view("b"), huge);
  ASSERT_FALSE(too_big.ok());
  EXPECT_NE(too_big.error().message.find("choose a lower rate"), std::string::npos);
}

TEST(Resample, SessionsComeBackOnOneUniformTimeBaseWithTheirChannels) {
  Session wrist;
  wrist.source_path = "wrist.txt";
  wrist.time = TimeBase::uniform(100.0, 0.0, 101);  // 0 .. 1 s
  std::vector<double> ramp(101);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 0.01 * i;
  wrist.channels.push_back({"ax", "V", "Ax", ramp});
  Session bow;
  bow.source_path = "bow.txt";
  std::vector<double> t;
  std::vector<double> v;
  for (int i = 0; i <= 40; ++i) {
    t.push_back(0.5 + i * 0.025);  // 40 Hz, 0.5 .. 1.5 s
    v.push_back(2.0 * t.back());
  }
  bow.time = TimeBase::explicitTimes(t);
  bow.channels.push_back({"hx", "V", "Hx", v});
  Result<std::pair<Session, Session>> both = resampleSessions(wrist, bow);
  ASSERT_TRUE(both.ok()) << both.error().message;
  const auto& [a, b] = *both;
  ASSERT_TRUE(a.time.rateHz().has_value());
  EXPECT_EQ(*a.time.rateHz(), 100.0);
  EXPECT_EQ(a.rows(), 51u);  // 0.5 .. 1.0 s at 100 Hz
  EXPECT_EQ(b.rows(), 51u);
  EXPECT_DOUBLE_EQ(a.time.startS(), 0.5);
  EXPECT_EQ(a.channels[0].name, "ax");
  EXPECT_EQ(b.channels[0].unit, "V");
  for (std::size_t i = 0; i < a.rows(); ++i) {
    EXPECT_NEAR(a.channels[0].values[i], a.time.at(i), 1e-12);
    EXPECT_NEAR(b.channels[0].values[i], 2.0 * b.time.at(i), 1e-12);
  }
  ASSERT_FALSE(a.warnings.empty());
  EXPECT_NE(a.warnings.back().find("resampled"), std::string::npos);
}

}  // namespace
}  // namespace geste::dsp
