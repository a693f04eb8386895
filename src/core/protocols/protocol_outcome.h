#pragma once
// One protocol run as the doors show it: the per-item table (reps, shots, holds, cycles)
// with the keys of `geste protocol --json` (docs/cli.md) as its column names, the JSON object
// that command prints, the summary lines and the curves of the coach's report. The CLI, the
// report renderer and the workbench all take it from runProtocol(), so a table in a PDF and
// a column in a CSV are the same numbers.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/protocols/archery.h"
#include "core/protocols/cyclic.h"
#include "core/protocols/holds.h"
#include "core/protocols/lifting.h"
#include "core/protocols/protocol_session.h"

namespace geste::protocols {

enum class Protocol { kLifting, kArchery, kHolds, kCyclic };
std::string_view protocolName(Protocol p);  // "lifting" | "archery" | "holds" | "cyclic"
Result<Protocol> parseProtocol(std::string_view name);

enum class ColumnKind { kNumber, kInteger, kBoolean };

struct TableColumn {
  std::string key;   // JSON key and CSV header ("peak_velocity_mps")
  std::string unit;  // "m/s", "s", "" for counts and flags
  ColumnKind kind = ColumnKind::kNumber;
};

struct ProtocolTable {
  std::string item_key;  // the JSON array's key: "reps", "shots", "holds", "cycles"
  std::vector<TableColumn> columns;
  std::vector<std::vector<double>> rows;  // NaN: no value (null in JSON, empty in CSV)
};

// A summary figure of the session (the set's velocity loss, the cadence, ...).
struct SummaryValue {
  std::string key;   // "velocity_loss_pct"
  std::string unit;  // "%"
  double value = 0.0;
};

// A curve plotted against time, with shaded spans (phases) and marked instants.
struct PlotSeries {
  std::string name;  // "velocity", "|a| - g", ...
  std::vector<double> values;
};
struct PlotSpan {
  double start_s = 0.0, end_s = 0.0;
  std::string label;  // "concentric", "holding", "hold 2"
};
struct Plot {
  std::string key;     // "velocity", "acceleration", ... (the report translates it)
  std::string unit;    // of the y axis
  std::vector<double> time_s;
  std::vector<PlotSeries> series;
  std::vector<PlotSpan> spans;
  std::vector<double> marks_s;  // vertical lines (releases, markers)
};

struct ProtocolOutcome {
  Protocol protocol = Protocol::kLifting;
  ProtocolTable table;
  std::vector<SummaryValue> summary;
  nlohmann::ordered_json json;  // what `geste protocol --json` prints (without "file")
  std::vector<Plot> plots;
  std::vector<std::string> warnings;
};

struct ProtocolRunOptions {
  Protocol protocol = Protocol::kLifting;
  LiftingOptions lifting;
  ArcheryOptions archery;
  HoldsOptions holds;
  CyclicOptions cyclic;
  // Archery with a second medallion on the bow (its own session and clock).
  const ProtocolSession* bow = nullptr;
  std::string bow_file;  // named in the JSON
};

Result<ProtocolOutcome> runProtocol(const ProtocolSession& session,
                                    const ProtocolRunOptions& options);

// The table as CSV: one header row of the column keys, one row per item, shortest
// round-trip numbers, booleans 0/1, empty cells for no value; written atomically.
std::string tableCsvText(const ProtocolTable& table);
Status writeTableCsv(const std::string& path, const ProtocolTable& table);

}  // namespace geste::protocols
