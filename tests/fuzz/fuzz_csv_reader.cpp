// libFuzzer target of the CSV reader: readDelimitedText on a ".csv" name (the name decides the
// format's word, and a comma-delimited file with at most a names row is CSV), in memory, with
// the checks of fuzz_text_common.h. Seeds: the CSV files of the tests, spreadsheet exports
// (French decimal comma with semicolons, quoted cells, a BOM) among them.
// fuzz-seeds: tests/data/csv

#include "fuzz_text_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  geste::fuzz::fuzzDelimited("fuzz.csv", std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz_csv_reader");
  return 0;
}
