#include "core/dsp/session_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/dsp/sos_filter.h"

namespace geste::dsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A medallion session at 1 kHz: a slow 0.5 Hz motion plus 50 Hz mains hum on each channel.
Session humSession(std::size_t rows = 4000) {
  Session s;
  s.source_path = "trial.txt";
  s.format = "ni-text";
  s.time = TimeBase::uniform(1000.0, 0.0, rows);
  s.time_column = true;
  for (std::size_t c = 0; c < 6; ++c) {
    Channel ch{std::string(kMedallionChannels[c]), "V", "", std::vector<double>(rows)};
    for (std::size_t i = 0; i < rows; ++i) {
      const double t = i / 1000.0;
      ch.values[i] = 2.5 + 0.3 * std::sin(2 * kPi * 0.5 * t + c) + 0.1 * std::sin(2 * kPi * 50 * t);
    }
    s.channels.push_back(std::move(ch));
  }
  return s;
}

TEST(SessionFilter, ZeroPhaseLowPassRemovesHumKeepsMotionAndTime) {
  // 12 s: the 18-sample pad leaves start-up transients of ~2 s at both ends (a 2 Hz filter
  // at 1 kHz settles slowly), so the check is on the middle.
  const Session in = humSession(12000);
  SessionFilterOptions options;  // the report's 2 Hz, order 5, zero phase
  Result<Session> out = filterSession(in, options);
  ASSERT_TRUE(out.ok()) << out.error().toString();
  ASSERT_EQ(out->channels.size(), 6u);
  EXPECT_EQ(*out->time.rateHz(), 1000.0);
  EXPECT_EQ(out->rows(), in.rows());
  for (std::size_t c = 0; c < 6; ++c) {
    for (std::size_t i = 4000; i < 8000; ++i) {
      const double t = i / 1000.0;
      const double motion = 2.5 + 0.3 * std::sin(2 * kPi * 0.5 * t + c);
      // |H(0.5 Hz)|² of the 2 Hz order-5 filter is 1 − 2e-7: the motion passes unchanged,
      // in phase, and the hum (|H(50 Hz)|² ~ 1e-14) is gone.
      ASSERT_NEAR(out->channels[c].values[i], motion, 1e-4) << c << " " << i;
    }
  }
  ASSERT_FALSE(out->metadata.empty());
  EXPECT_EQ(out->metadata.back().first, "filter");
  EXPECT_EQ(out->metadata.back().second, "butterworth lowpass order 5, 2 Hz, zero-phase");
}

TEST(SessionFilter, CausalFilteringIsTheLiveFilterPrimedOnTheFirstSample) {
  const Session in = humSession();
  SessionFilterOptions options;
  options.zero_phase = false;
  options.type = FilterType::kBandStop;
  options.low_hz = 45.0;
  options.high_hz = 55.0;
  options.order = 3;
  Result<Session> out = filterSession(in, options);
  ASSERT_TRUE(out.ok());
  Result<Sos> sos = designButterworth(options.spec(1000.0));
  ASSERT_TRUE(sos.ok());
  SosFilter live(*sos);
  live.resetToSteadyState(in.channels[2].values[0]);
  for (std::size_t i = 0; i < in.rows(); ++i) {
    ASSERT_EQ(out->channels[2].values[i], live.process(in.channels[2].values[i]));
  }
  EXPECT_EQ(out->metadata.back().second, "butterworth bandstop order 3, 45-55 Hz, causal");
}

TEST(SessionFilter, OnlyTheNamedChannelsAreFiltered) {
  const Session in = humSession();
  SessionFilterOptions options;
  options.channels = {"az", "hx"};
  Result<Session> out = filterSession(in, options);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->channels[0].values, in.channels[0].values);
  EXPECT_NE(out->channels[2].values, in.channels[2].values);
  EXPECT_NE(out->channels[3].values, in.channels[3].values);
  options.channels = {"gx"};
  Result<Session> missing = filterSession(in, options);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().file, "trial.txt");
  EXPECT_NE(missing.error().message.find("among ax, ay, az, hx, hy, hz, found \"gx\""),
            std::string::npos)
      << missing.error().message;
}

TEST(SessionFilter, RefusesBadCutoffsOrdersIrregularTimeAndTooShortSessions) {
  const Session in = humSession();
  const auto fails_with = [&](SessionFilterOptions o, const Session& s, const std::string& words) {
    Result<Session> r = filterSession(s, o);
    ASSERT_FALSE(r.ok()) << words;
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
    EXPECT_EQ(r.error().file, s.source_path);
    EXPECT_NE(r.error().message.find(words), std::string::npos) << r.error().message;
  };
  SessionFilterOptions o;
  o.cutoff_hz = 500.0;
  fails_with(o, in, "cut-off 500 Hz must be below the Nyquist frequency, 500 Hz");
  o.cutoff_hz = 0.0;
  fails_with(o, in, "above 0 Hz");
  o = {};
  o.order = 11;
  fails_with(o, in, "order must be 1 to 10, found 11");
  o = {};
  Session irregular = in;
  irregular.time = TimeBase::explicitTimes({0.0, 0.001, 0.0025});
  fails_with(o, irregular, "no constant sample rate");
  fails_with(o, humSession(18), "too short");
}

TEST(SessionFilter, CancellationLeavesNoSession) {
  SessionFilterOptions options;
  options.progress = [](double f) { return f < 0.5; };
  Result<Session> out = filterSession(humSession(200000), options);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().kind, ErrorKind::kCancelled);
}

TEST(SessionFilter, BandsAreParsedFromLoCommaHi) {
  Result<std::pair<double, double>> band = parseBandHz("1.5,20");
  ASSERT_TRUE(band.ok());
  EXPECT_EQ(band->first, 1.5);
  EXPECT_EQ(band->second, 20.0);
  EXPECT_TRUE(parseBandHz(" 45 , 55 ").ok());
  for (const char* bad : {"20", "1;20", "a,20", "1,", ",5", "0,5", "-1,5", "1,20x", "inf,5"}) {
    Result<std::pair<double, double>> r = parseBandHz(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    EXPECT_NE(r.error().message.find("expected a band LO,HI in Hz"), std::string::npos);
    EXPECT_NE(r.error().message.find(bad), std::string::npos);
  }
  Result<std::pair<double, double>> reversed = parseBandHz("20,1");
  ASSERT_FALSE(reversed.ok());
  EXPECT_NE(reversed.error().message.find("LO below HI"), std::string::npos);
}

}  // namespace
}  // namespace geste::dsp
