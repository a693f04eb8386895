// libFuzzer target of the NI text reader (readDelimitedText), through its in-memory door: the
// input is read in place (LineReaderOptions::bytes), the same sniffer, planner and row
// streamer as a file, with no file written. Read four ways: as it is, with --rate, with a
// --columns spec, and with --skip-bad-rows. Besides "no crash, no leak, no UB", it checks
// what callers rely on — a session's channels have one finite value per row and a valid time
// base, a refusal names the file (and a line, for input errors), progress only goes forward
// and ends at 1, a damaged row it leaves out is counted and listed — and that a session it
// reads survives the CSV writer: written and read back, the channel values are the same bits.
// fuzz-seeds: tests/data/ni-text

#include "fuzz_text_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  geste::fuzz::fuzzDelimited("fuzz.txt", std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz_text_reader");
  return 0;
}
