// Replay: a recorded session (data/archery-draw.txt, NI text) streamed again equals the file's
// rows exactly, at the file's rate, ending with kEnd; what it refuses (another rate, a missing
// channel, a missing file); a file without a time column takes its rate from the request.

#include "acquisition/replay_source.h"

#include <gtest/gtest.h>

#include "acquisition/source_registry.h"
#include "acquisition_test_support.h"
#include "core/io/session_reader.h"

namespace geste::acq {
namespace {

std::string sample(const std::string& name) { return std::string(GESTE_SOURCE_DATA_DIR) + "/" + name; }

TEST(ReplaySource, StreamsTheFilesRowsAtItsRateThenEnds) {
  ReplaySourceOptions o;
  o.path = sample("archery-draw.txt");
  o.speed = 0.0;
  ReplaySource source(o);
  ASSERT_TRUE(source.open().ok());
  const AcquisitionConfig config = source.defaultConfig();
  ASSERT_EQ(config.channels.size(), 7u);
  EXPECT_EQ(config.channels[0].name, "ax");
  EXPECT_EQ(config.rate_hz, 0.0);  // the file's own
  auto applied = source.configure(config);
  ASSERT_TRUE(applied.ok()) << applied.error().toString();
  auto file = io::readSession(o.path);
  ASSERT_TRUE(file.ok());
  EXPECT_EQ(applied->rate_hz, *file->time.rateHz());
  ASSERT_TRUE(source.start().ok());
  std::uint64_t next = 0;
  Block b;
  Event e;
  for (;;) {
    const ReadStatus st = source.read(b, e, std::chrono::milliseconds(100));
    if (st == ReadStatus::kEvent) break;
    ASSERT_EQ(st, ReadStatus::kBlock);
    ASSERT_EQ(b.first_sample_index, next);
    for (std::uint32_t s = 0; s < b.scans; ++s) {
      for (std::size_t c = 0; c < 7; ++c) ASSERT_EQ(b.at(s, c), file->channels[c].values[next + s]);
    }
    next += b.scans;
  }
  EXPECT_EQ(e.kind, EventKind::kEnd);
  EXPECT_EQ(e.sample_index, file->rows());
  EXPECT_EQ(next, file->rows());
  EXPECT_EQ(source.read(b, e, std::chrono::milliseconds(1)), ReadStatus::kEvent);
  EXPECT_EQ(e.kind, EventKind::kEnd);
}

TEST(ReplaySource, RefusesAnotherRateAMissingChannelAndAMissingFile) {
  ReplaySourceOptions o;
  o.path = sample("archery-draw.txt");
  ReplaySource source(o);
  ASSERT_TRUE(source.open().ok());
  AcquisitionConfig faster = source.defaultConfig();
  faster.rate_hz = 1000.0;
  auto f = source.configure(faster);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().message.find("own rate"), std::string::npos) << f.error().message;
  AcquisitionConfig other = source.defaultConfig();
  other.channels[2].physical = "gyro_z";
  auto m = source.configure(other);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("gyro_z"), std::string::npos);
  ReplaySourceOptions missing;
  missing.path = sample("no-such-file.txt");
  ReplaySource nothing(missing);
  EXPECT_FALSE(nothing.open().ok());
}

TEST(ReplaySource, AFileWithoutTimeTakesTheRequestedRate) {
  SourceRequest q;
  q.kind = "replay";
  q.argument = std::string(GESTE_TEST_DATA_DIR) + "/ni-text/no_time_column.txt";
  q.options = {{"rate", "250"}};
  q.speed = 0.0;
  auto s = SourceRegistry::builtin().create(q);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  ASSERT_TRUE((*s)->open().ok());
  auto applied = (*s)->configure((*s)->defaultConfig());
  ASSERT_TRUE(applied.ok()) << applied.error().toString();
  EXPECT_EQ(applied->rate_hz, 250.0);
}

}  // namespace
}  // namespace geste::acq
