#include "core/io/bad_rows.h"

namespace geste::io {
namespace {

// The placeholder as it was written: a warning is a core text, rendered by each door later.
std::string keepPlaceholder(const OptionMention& m) {
  std::string out = "{" + std::string(optionKey(m.option));
  if (!m.value.empty()) out += "=" + std::string(m.value);
  else if (!m.syntax.empty()) out += " " + std::string(m.syntax);
  return out + "}";
}

constexpr std::string_view kRowMark = "skipped a damaged row: ";
constexpr std::string_view kCountMark = " left out ({skip_bad_rows})";
constexpr std::string_view kShiftMark = "on they are early by one sample period per row";

}  // namespace

bool isBadRowWarning(std::string_view w) {
  return w.find(kRowMark) != std::string_view::npos ||
         w.find(kCountMark) != std::string_view::npos ||
         w.find(kShiftMark) != std::string_view::npos;
}

void BadRowLog::add(const Error& why) {
  if (count_ == 0) first_line_ = why.line;
  ++count_;
  if (listed_.size() < kListedBadRows) listed_.push_back(why);
}

void BadRowLog::appendWarnings(std::vector<std::string>& warnings,
                               bool rows_carry_times) const {
  if (count_ == 0) return;
  for (const Error& e : listed_) {
    Error located = e;
    located.message = std::string(kRowMark) + e.message;
    warnings.push_back(located.toString(keepPlaceholder));
  }
  std::string summary = std::to_string(count_) + (count_ == 1 ? " damaged row" : " damaged rows") +
                        std::string(kCountMark);
  if (count_ > listed_.size()) {
    summary += "; the first " + std::to_string(listed_.size()) + " are listed above";
  }
  warnings.push_back(summary);
  if (!rows_carry_times) {
    warnings.push_back(
        "the times come from a sample rate, not from each row: the rows after a damaged one "
        "take its time, so from line " +
        std::to_string(first_line_) +
        " " + std::string(kShiftMark) + " left out before them");
  }
}

}  // namespace geste::io
