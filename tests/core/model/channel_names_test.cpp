#include "core/model/channel_names.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace geste {
namespace {

TEST(RecogniseChannelName, KnownSpellings) {
  const std::pair<const char*, const char*> cases[] = {
      {"Ax", "ax"},        {"acc_x", "ax"},     {"Ax (V)", "ax"},   {"ACC-Y", "ay"},
      {"accel z [V]", "az"}, {"Hx", "hx"},     {"mag_x", "hx"},    {"Mag Y", "hy"},
      {"magnetometer.z", "hz"}, {"Vcc", "vcc"}, {"VCC (V)", "vcc"}, {"Dev1/Ax", "ax"},
      {"Bz", "hz"},        {"supply", "vcc"}};
  for (const auto& [header, expected] : cases) {
    const auto got = recogniseChannelName(header);
    ASSERT_TRUE(got.has_value()) << header;
    EXPECT_EQ(*got, expected) << header;
  }
}

TEST(RecogniseChannelName, RefusesNamesThatDoNotSayTheAxis) {
  for (const char* header : {"Dev1/ai0", "Voltage_0", "Voltage", "x", "", "Untitled 1",
                             "Excitation (Trigger)"}) {
    EXPECT_FALSE(recogniseChannelName(header).has_value()) << header;
  }
}

TEST(RecogniseChannelName, GyroscopeChannels) {
  // A 9-axis IMU log: the rate channels are gx gy gz (never the accelerometer's "g" stem).
  for (const auto& [header, expected] :
       std::vector<std::pair<const char*, const char*>>{{"gx", "gx"}, {"Gyr_Y (deg/s)", "gy"},
                                                        {"gyro_z", "gz"}, {"omega_x", "gx"}}) {
    const auto got = recogniseChannelName(header);
    ASSERT_TRUE(got.has_value()) << header;
    EXPECT_EQ(*got, expected) << header;
  }
}

TEST(IsTimeHeader, Spellings) {
  for (const char* h : {"Time", "t (s)", "Temps", "X_Value", "time [s]", "Timestamp"}) {
    EXPECT_TRUE(isTimeHeader(h)) << h;
  }
  for (const char* h : {"Ax", "tx", "Dev1/ai0"}) EXPECT_FALSE(isTimeHeader(h)) << h;
}

TEST(UnitInHeader, ReadsParenthesesAndBrackets) {
  EXPECT_EQ(unitInHeader("Ax (V)"), "V");
  EXPECT_EQ(unitInHeader("t [s]"), "s");
  EXPECT_EQ(unitInHeader("Ax"), "");
}

TEST(ParseColumnSpec, RolesAndErrors) {
  const auto spec = parseColumnSpec("time,ax,ay,az,hx,hy,hz,-,vcc");
  ASSERT_TRUE(spec.ok());
  EXPECT_TRUE(spec->hasTime());
  EXPECT_EQ(spec->channelCount(), 7u);
  EXPECT_EQ(spec->roles[7], "-");

  const auto repeated = parseColumnSpec("ax,ay,ax");
  ASSERT_FALSE(repeated.ok());
  EXPECT_EQ(repeated.error().kind, ErrorKind::kUsage);
  EXPECT_NE(repeated.error().message.find("item 3"), std::string::npos);
  EXPECT_FALSE(parseColumnSpec("ax,,ay").ok());
  EXPECT_FALSE(parseColumnSpec("-,-").ok());
  EXPECT_FALSE(parseColumnSpec("time,ax,time").ok());
}

TEST(NameChannels, RecognisedNamesWin) {
  const auto n = nameChannels({"Acc X", "Acc Y", "Acc Z", "Mag X", "Mag Y", "Mag Z", "Vcc"});
  EXPECT_EQ(n.names, (std::vector<std::string>{"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
  EXPECT_TRUE(n.warnings.empty());
}

TEST(NameChannels, UnrecognisedSixOrSevenColumnsTakeTheMedallionOrderWithAWarning) {
  const auto seven = nameChannels({"Dev1/ai0", "Dev1/ai1", "Dev1/ai2", "Dev1/ai3", "Dev1/ai4",
                                   "Dev1/ai5", "Dev1/ai6"});
  EXPECT_EQ(seven.names, (std::vector<std::string>{"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
  ASSERT_EQ(seven.warnings.size(), 1u);
  EXPECT_NE(seven.warnings[0].find("medallion order"), std::string::npos);
  const auto six = nameChannels(std::vector<std::string>(6));
  EXPECT_EQ(six.names.back(), "hz");
  EXPECT_NE(six.warnings[0].find("no channel names"), std::string::npos);
}

TEST(NameChannels, OtherCountsKeepTheFilesNames) {
  const auto n = nameChannels({"Excitation (Trigger)", "Response (Trigger)"});
  EXPECT_EQ(n.names, (std::vector<std::string>{"Excitation (Trigger)", "Response (Trigger)"}));
  const auto unnamed = nameChannels({"", ""});
  EXPECT_EQ(unnamed.names, (std::vector<std::string>{"ch1", "ch2"}));
  const auto dup = nameChannels({"v", "v", "v"});
  EXPECT_EQ(dup.names, (std::vector<std::string>{"v", "v 2", "v 3"}));
}

}  // namespace
}  // namespace geste
