#pragma once
// How a file's column headers become channel names (docs/cli.md, "Channels are recognised
// by name"): `Ax`, `acc_x`, `Ax (V)`, `Hx`, `mag_x`, `Vcc`, ... map to the canonical names; a
// `--columns` spec overrides everything.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace geste {

// The canonical name ("ax" ... "hz", "gx" "gy" "gz" for a gyroscope, "vcc") a header stands for, or nullopt. Case, spaces,
// '_' '-' '.', a trailing unit in () or [] and a "Dev1/" style prefix do not matter.
std::optional<std::string> recogniseChannelName(std::string_view header);

// True for headers that name a time column ("Time", "t (s)", "Temps", "X_Value", ...).
bool isTimeHeader(std::string_view header);

// The unit written in a header, "Ax (V)" -> "V", "t [s]" -> "s"; empty when none.
std::string unitInHeader(std::string_view header);

// A parsed `--columns` spec: one role per file column, left to right. A role is "time",
// a channel name (canonical or any other identifier), or "-" (skip the column).
struct ColumnSpec {
  std::vector<std::string> roles;

  bool hasTime() const;
  std::size_t channelCount() const;  // roles that are neither "time" nor "-"
};

// Parses "time,ax,ay,az,hx,hy,hz,vcc". Refuses empty items, a repeated name or a second
// "time", with the item's 1-based position in the message.
Result<ColumnSpec> parseColumnSpec(std::string_view spec);

// Names for the data columns of a file, given their header texts (empty strings when the
// file has no header row). Recognised headers get canonical names. When none is recognised
// and there are 6 or 7 columns, the medallion order ax ay az hx hy hz [vcc] is used, with a
// warning that says so; otherwise the file's own names are kept (or "ch1".."chN" when there
// are none). Duplicates are made unique ("name 2").
struct ChannelNaming {
  std::vector<std::string> names;
  std::vector<std::string> warnings;
};
ChannelNaming nameChannels(const std::vector<std::string>& headers);

}  // namespace geste
