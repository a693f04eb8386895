#pragma once
// What each column of a delimited text file becomes: a channel, the time, a repeated time
// of a LabVIEW graph export, or nothing. `--columns` decides alone when given (docs/cli.md);
// otherwise the sniffed layout and the header names do.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/session_reader.h"
#include "core/io/text_sniffer.h"
#include "core/model/session.h"

namespace geste::io {

enum class ColumnRole : std::uint8_t {
  kChannel,   // values go to a channel
  kTime,      // the time column
  kPairTime,  // a graph export's per-channel time: must equal the time column's
  kDrop,      // read (so a broken file is still refused) but not kept
};

struct ColumnPlan {
  std::vector<ColumnRole> roles;        // one per file column
  std::vector<std::size_t> channel_of;  // per file column: the channel index (kChannel only)
  std::optional<std::size_t> time_column;
  // The time column was named (a header, or --columns): irregular times are kept as explicit
  // times. Without a name a column is time only because it looked uniform in the window.
  bool time_named = false;
  std::vector<Channel> channels;  // names, units and source names; no values yet
  std::vector<std::string> warnings;
};

// An Error (kUsage) when --columns names more columns than the file has, or gives a date-time
// column a channel role.
Result<ColumnPlan> planColumns(const TextLayout& layout, const ReadOptions& options,
                               const std::string& path);

}  // namespace geste::io
