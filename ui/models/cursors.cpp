#include "ui/models/cursors.h"

#include <algorithm>

namespace geste::app {

CursorModel::CursorModel(QObject* parent) : QObject(parent) {}

std::optional<double> CursorModel::deltaS() const {
  if (!a_s_ || !b_s_) return std::nullopt;
  return *b_s_ - *a_s_;
}

void CursorModel::emitFocusIfChanged(std::optional<double> before) {
  if (focusS() != before) emit focusChanged(focusS());
}

void CursorModel::setHover(std::optional<double> t_s) {
  if (t_s == hover_s_) return;
  const auto before = focusS();
  hover_s_ = t_s;
  emit hoverChanged(hover_s_);
  emitFocusIfChanged(before);
}

void CursorModel::setCursorA(std::optional<double> t_s) {
  if (t_s == a_s_) return;
  const auto before = focusS();
  a_s_ = t_s;
  emit cursorsChanged();
  emitFocusIfChanged(before);
}

void CursorModel::setCursorB(std::optional<double> t_s) {
  if (t_s == b_s_) return;
  b_s_ = t_s;
  emit cursorsChanged();
}

void CursorModel::setRange(std::optional<TimeRange> range) {
  if (range) {
    range = TimeRange{std::min(range->begin_s, range->end_s),
                      std::max(range->begin_s, range->end_s)};
    if (!range->isValid()) range.reset();
  }
  if (range == range_) return;
  range_ = range;
  emit rangeChanged(range_);
}

bool CursorModel::setRangeFromCursors() {
  if (!a_s_ || !b_s_ || *a_s_ == *b_s_) return false;
  setRange(TimeRange{*a_s_, *b_s_});
  return true;
}

void CursorModel::clear() {
  const auto before = focusS();
  const bool had_cursors = a_s_ || b_s_;
  a_s_.reset();
  b_s_.reset();
  if (had_cursors) emit cursorsChanged();
  setRange(std::nullopt);
  emitFocusIfChanged(before);
}

}  // namespace geste::app
