#include "core/common/option_text.h"

#include <gtest/gtest.h>

#include "core/common/error.h"

namespace geste {
namespace {

// A door that writes what it was handed, to see the parse: <key|syntax|value>.
std::string echo(const OptionMention& m) {
  return "<" + std::string(optionKey(m.option)) + "|" + std::string(m.syntax) + "|" +
         std::string(m.value) + ">";
}

TEST(OptionText, EveryKeyIsItsFieldAndRoundTrips) {
  for (Option o : kAllOptions) EXPECT_EQ(optionFromKey(optionKey(o)), o);
  EXPECT_EQ(optionKey(Option::kRateHz), "rate_hz");
  EXPECT_EQ(optionKey(Option::kStaticUntil), "static_until_s");
  EXPECT_EQ(optionFromKey("rate"), std::nullopt);
  EXPECT_EQ(optionFromKey(""), std::nullopt);
}

TEST(OptionText, ThePlaceholdersThreeFormsAreParsed) {
  EXPECT_EQ(renderOptions("give {rate_hz} now", echo), "give <rate_hz||> now");
  EXPECT_EQ(renderOptions("give {rate_hz HZ}", echo), "give <rate_hz|HZ|>");
  EXPECT_EQ(renderOptions("{rate_hz=100 Hz} ignored", echo), "<rate_hz||100 Hz> ignored");
  EXPECT_EQ(renderOptions("({site LAT,LON[,ALT_M[,DATE]]})", echo),
            "(<site|LAT,LON[,ALT_M[,DATE]]|>)");
  EXPECT_EQ(renderOptions("{columns} and {rate_hz}", echo), "<columns||> and <rate_hz||>");
}

// Braces that open no option's field are text: a quoted file line, a JSON snippet.
TEST(OptionText, OtherBracesStayAsTheyAre) {
  for (const char* text : {"found \"{\"", "{}", "{rate}", "{ rate_hz}", "{rate_hz", "a } b {",
                           "{\"O\": [1, 2]}", "{{columns}"}) {
    const std::string expected = std::string(text) == "{{columns}" ? "{<columns||>" : text;
    EXPECT_EQ(renderOptions(text, echo), expected) << text;
  }
  EXPECT_EQ(renderOptions("", echo), "");
}

TEST(OptionText, NeutralWordsReadAsASentence) {
  EXPECT_EQ(renderNeutral("no time column: give the sample rate with {rate_hz HZ}"),
            "no time column: give the sample rate with the sample rate");
  EXPECT_EQ(renderNeutral("{static_until_s=0.01 s} leaves 2 samples"),
            "the end of the static interval (0.01 s) leaves 2 samples");
  EXPECT_EQ(renderNeutral("(calibrate {sensors=both})"), "(calibrate both sensors)");
  for (Option o : kAllOptions) {
    const std::string words = neutralOptionWords({o, {}, {}});
    EXPECT_FALSE(words.empty());
    EXPECT_EQ(words.find("--"), std::string::npos) << words;
    EXPECT_EQ(words.find('{'), std::string::npos) << words;
  }
}

TEST(OptionText, OptionsNamedAreListedOnceInOrder) {
  EXPECT_EQ(optionsNamed("use {columns} and {rate_hz}; {columns=a,b} again"),
            (std::vector<Option>{Option::kColumns, Option::kRateHz}));
  EXPECT_TRUE(optionsNamed("no option {here}").empty());
}

TEST(OptionText, AnErrorRendersItsMessageAndKeepsItsLocation) {
  Error e = Error::usage("{rate_hz} must be a positive number of Hz");
  e.file = "a.txt";
  e.line = 3;
  EXPECT_EQ(e.toString(), "a.txt:3: the sample rate must be a positive number of Hz");
  EXPECT_EQ(e.toString([](const OptionMention&) { return std::string("--rate"); }),
            "a.txt:3: --rate must be a positive number of Hz");
  EXPECT_EQ(e.options(), std::vector<Option>{Option::kRateHz});
  EXPECT_EQ(e.message, "{rate_hz} must be a positive number of Hz");  // the core's text
  EXPECT_FALSE(e.fixed_by.has_value());
  EXPECT_EQ(atPath(Error::io("", "x"), "out.csv").file, "out.csv");
}

}  // namespace
}  // namespace geste
