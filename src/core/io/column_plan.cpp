#include "core/io/column_plan.h"

#include "core/model/channel_names.h"

namespace geste::io {
namespace {

std::string headerAt(const TextLayout& layout, std::size_t k) {
  return k < layout.headers.size() ? layout.headers[k] : std::string();
}

// A graph export names its columns "Time - Ax", "Amplitude - Ax" (or just "Ax"): the channel
// is what follows the last " - " when that part is a channel name.
std::string pairChannelHeader(const std::string& value_header, const std::string& time_header) {
  for (const std::string* h : {&value_header, &time_header}) {
    const auto dash = h->rfind(" - ");
    if (dash == std::string::npos) continue;
    const std::string tail = h->substr(dash + 3);
    if (recogniseChannelName(tail)) return tail;
  }
  return value_header;
}

Error usageAt(const std::string& path, std::string message) {
  Error e = Error::usage(std::move(message));
  e.file = path;
  return e;
}

}  // namespace

Result<ColumnPlan> planColumns(const TextLayout& layout, const ReadOptions& options,
                               const std::string& path) {
  ColumnPlan plan;
  const std::size_t n = layout.columns;
  plan.roles.assign(n, ColumnRole::kDrop);
  plan.channel_of.assign(n, 0);

  if (options.columns) {
    const std::vector<std::string>& roles = options.columns->roles;
    if (roles.size() > n) {
      return usageAt(path, "{columns} gives " + std::to_string(roles.size()) +
                               " column roles but the file has " + std::to_string(n) + " columns");
    }
    if (roles.size() < n) {
      const std::size_t dropped = n - roles.size();
      plan.warnings.push_back("{columns} gives " + std::to_string(roles.size()) +
                              " column roles for the file's " + std::to_string(n) +
                              " columns; the last " + std::to_string(dropped) +
                              (dropped == 1 ? " column is" : " columns are") + " not read");
    }
    for (std::size_t k = 0; k < roles.size(); ++k) {
      if (roles[k] == "-") continue;
      if (roles[k] == "time") {
        plan.roles[k] = ColumnRole::kTime;
        plan.time_column = k;
        plan.time_named = true;
        continue;
      }
      if (k == 0 && layout.first_is_datetime) {
        return usageAt(path,
                       "{columns}: column 1 holds date-times; give it the role 'time' "
                       "or '-', not '" +
                           roles[k] + "'");
      }
      plan.roles[k] = ColumnRole::kChannel;
      plan.channel_of[k] = plan.channels.size();
      Channel c;
      c.name = roles[k];
      c.source_name = headerAt(layout, k);
      c.unit = unitInHeader(c.source_name);
      plan.channels.push_back(std::move(c));
    }
    return plan;
  }

  plan.time_column = layout.time_column;
  plan.time_named = layout.time_named || layout.first_is_datetime;
  std::vector<std::size_t> channel_columns;
  std::vector<std::string> naming_headers;
  for (std::size_t k = 0; k < n; ++k) {
    if (layout.time_column && k == *layout.time_column) {
      plan.roles[k] = ColumnRole::kTime;
      continue;
    }
    if (layout.pairs && k % 2 == 0) {
      plan.roles[k] = ColumnRole::kPairTime;
      continue;
    }
    plan.roles[k] = ColumnRole::kChannel;
    plan.channel_of[k] = channel_columns.size();
    channel_columns.push_back(k);
    const std::string header = headerAt(layout, k);
    naming_headers.push_back(layout.pairs ? pairChannelHeader(header, headerAt(layout, k - 1))
                                          : header);
  }
  if (channel_columns.empty()) {
    return Error::at(path, layout.first_data_line, 1,
                     "at least one data column besides the time column",
                     "only " + std::to_string(n) + (n == 1 ? " column" : " columns") + " of times");
  }
  const ChannelNaming naming = nameChannels(naming_headers);
  for (std::size_t i = 0; i < channel_columns.size(); ++i) {
    Channel c;
    c.name = naming.names[i];
    c.source_name = headerAt(layout, channel_columns[i]);
    c.unit = unitInHeader(c.source_name);
    plan.channels.push_back(std::move(c));
  }
  plan.warnings.insert(plan.warnings.end(), naming.warnings.begin(), naming.warnings.end());
  return plan;
}

}  // namespace geste::io
