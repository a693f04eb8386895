#include "core/model/session.h"

#include <gtest/gtest.h>

namespace geste {
namespace {

// The words are the JSON contract's (docs/cli.md "geste info --json"); parse reads them back.
TEST(SessionFormat, WordsRoundTripAndUnknownWordsAreRefused) {
  EXPECT_EQ(toString(SessionFormat::kNiText), "ni-text");
  EXPECT_EQ(toString(SessionFormat::kLvm), "lvm");
  EXPECT_EQ(toString(SessionFormat::kCsv), "csv");
  EXPECT_EQ(toString(SessionFormat::kSimulated), "simulated");
  for (SessionFormat f : {SessionFormat::kNiText, SessionFormat::kLvm, SessionFormat::kCsv,
                          SessionFormat::kSimulated}) {
    EXPECT_EQ(parseSessionFormat(toString(f)), f);
  }
  EXPECT_EQ(parseSessionFormat(""), std::nullopt);
  EXPECT_EQ(parseSessionFormat("CSV"), std::nullopt);
  EXPECT_EQ(parseSessionFormat("xlsx"), std::nullopt);
}

TEST(TimeBase, UniformTimesAndDuration) {
  const TimeBase t = TimeBase::uniform(1000.0, 2.0, 3'600'000);
  EXPECT_TRUE(t.isUniform());
  ASSERT_TRUE(t.rateHz().has_value());
  EXPECT_DOUBLE_EQ(*t.rateHz(), 1000.0);
  EXPECT_DOUBLE_EQ(t.at(0), 2.0);
  EXPECT_DOUBLE_EQ(t.at(1500), 3.5);
  EXPECT_DOUBLE_EQ(t.durationS(), 3600.0);
  EXPECT_EQ(t.size(), 3'600'000u);
}

TEST(TimeBase, ExplicitTimes) {
  const TimeBase t = TimeBase::explicitTimes({0.0, 0.1, 0.25, 0.3});
  EXPECT_FALSE(t.isUniform());
  EXPECT_FALSE(t.rateHz().has_value());
  EXPECT_DOUBLE_EQ(t.at(2), 0.25);
  EXPECT_DOUBLE_EQ(t.meanStepS(), 0.1);
  EXPECT_DOUBLE_EQ(t.durationS(), 0.4);
  EXPECT_EQ(t.materialize(), (std::vector<double>{0.0, 0.1, 0.25, 0.3}));
}

TEST(Session, FindsChannelsAndKnowsTheMedallionLayout) {
  Session s;
  for (auto name : kMedallionChannels) s.channels.push_back({std::string(name), "V", "", {}});
  EXPECT_TRUE(s.hasMedallionChannels());
  ASSERT_NE(s.find("hz"), nullptr);
  EXPECT_EQ(s.find("hz")->unit, "V");
  EXPECT_EQ(s.find("gx"), nullptr);
  s.channels.erase(s.channels.begin() + 6);  // vcc is optional
  EXPECT_TRUE(s.hasMedallionChannels());
  s.channels.erase(s.channels.begin());
  EXPECT_FALSE(s.hasMedallionChannels());
}

}  // namespace
}  // namespace geste
