#include "ui/controllers/tools_controller.h"

#include <algorithm>

#include "ui/models/time_window.h"

namespace geste::app {

ToolsController::ToolsController(TimeWindow* window, QObject* parent)
    : QObject(parent),
      window_(window),
      cursors_(new CursorModel(this)),
      markers_(new MarkerModel(this)) {}

void ToolsController::addCurveProvider(const QObject* owner, CurveProvider provider) {
  providers_.push_back({owner, std::move(provider)});
  connect(owner, &QObject::destroyed, this, [this] {
    std::erase_if(providers_, [](const OwnedProvider& p) { return p.owner.isNull(); });
    emit curvesChanged();
  });
  emit curvesChanged();
}

std::vector<CurveRef> ToolsController::curves() const {
  std::vector<CurveRef> all;
  for (const OwnedProvider& provider : providers_) {
    if (provider.owner.isNull()) continue;  // being destroyed
    for (CurveRef& curve : provider.provide()) {
      if (curve.isValid()) all.push_back(std::move(curve));
    }
  }
  return all;
}

std::vector<ToolsController::CursorReadout> ToolsController::cursorReadouts() const {
  const auto read = [](const CurveRef& c, std::optional<double> t) -> std::optional<double> {
    if (!t) return std::nullopt;
    const auto i = nearestSample(*c.time, *t);
    if (!i) return std::nullopt;
    return c.values[*i];
  };
  std::vector<CursorReadout> rows;
  for (CurveRef& c : curves()) {
    CursorReadout r;
    r.at_a = read(c, cursors_->cursorAS());
    r.at_b = read(c, cursors_->cursorBS());
    r.curve = std::move(c);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<ToolsController::CurveValue> ToolsController::valuesAt(double t_s,
                                                                    const QObject* chart) const {
  std::vector<CurveValue> out;
  for (CurveRef& c : curves()) {
    if (chart != nullptr && c.chart != chart) continue;
    const auto i = nearestSample(*c.time, t_s);
    if (!i) continue;
    CurveValue v;
    v.value = c.values[*i];
    v.sample_time_s = c.time->at(*i);
    v.curve = std::move(c);
    out.push_back(std::move(v));
  }
  return out;
}

const RangeStatsIndex& ToolsController::indexFor(const CurveRef& curve) const {
  for (auto it = indexes_.begin(); it != indexes_.end();) {
    it = it->second.owner.expired() ? indexes_.erase(it) : std::next(it);
  }
  const auto key = std::make_pair(curve.values.data(), curve.values.size());
  auto found = indexes_.find(key);
  if (found == indexes_.end()) {
    // A wrapped angle's mean, σ, min and max are those of the directions (circular): upside
    // down, 179° and −179° average to 180°, not to 0°.
    const CurveScale scale = curve.wrapped_deg ? CurveScale::kWrappedAngleDeg : CurveScale::kLinear;
    auto index = std::make_shared<RangeStatsIndex>(RangeStatsIndex::build(curve.values, scale));
    found = indexes_.emplace(key, CachedIndex{curve.owner, std::move(index)}).first;
  }
  return *found->second.index;
}

std::vector<ToolsController::RangeRow> ToolsController::rangeStats() const {
  std::vector<RangeRow> rows;
  const auto range = cursors_->range();
  if (!range) return rows;
  for (CurveRef& c : curves()) {
    const auto [first, last] = samplesIn(*c.time, *range);
    RangeRow row;
    row.stats = indexFor(c).stats(first, last);
    row.curve = std::move(c);
    rows.push_back(std::move(row));
  }
  return rows;
}

void ToolsController::setAttitudeSource(AttitudeAt source) {
  attitude_ = std::move(source);
  emit attitudeSourceChanged();
}

std::optional<Attitude> ToolsController::attitudeAt(double t_s) const {
  if (!attitude_) return std::nullopt;
  return attitude_(t_s);
}

double ToolsController::defaultTimeS() const {
  if (const auto hover = cursors_->hoverS()) return *hover;
  return window_->visible().centreS();
}

double ToolsController::clampToSession(double t_s) const {
  const TimeRange full = window_->full();
  return std::clamp(t_s, full.begin_s, full.end_s);
}

void ToolsController::placeCursorA(std::optional<double> t_s) {
  cursors_->setCursorA(clampToSession(t_s.value_or(defaultTimeS())));
}

void ToolsController::placeCursorB(std::optional<double> t_s) {
  cursors_->setCursorB(clampToSession(t_s.value_or(defaultTimeS())));
}

int ToolsController::addMarker(std::optional<double> t_s, const QString& name) {
  return markers_->add(clampToSession(t_s.value_or(defaultTimeS())), name);
}

void ToolsController::goToMarker(int id) {
  const auto marker = markers_->find(id);
  if (!marker) return;
  const double half = 0.5 * window_->visible().spanS();
  window_->setVisible({marker->time_s - half, marker->time_s + half});
  cursors_->setCursorA(marker->time_s);
}

void ToolsController::goToNextMarker() {
  const double from = cursors_->cursorAS().value_or(window_->visible().begin_s - 1e-12);
  if (const auto m = markers_->nextAfter(from)) goToMarker(m->id);
}

void ToolsController::goToPreviousMarker() {
  const double from = cursors_->cursorAS().value_or(window_->visible().end_s + 1e-12);
  if (const auto m = markers_->previousBefore(from)) goToMarker(m->id);
}

void ToolsController::resetForNewSession() {
  cursors_->clear();
  cursors_->setHover(std::nullopt);
  markers_->clear();
  indexes_.clear();
  emit curvesChanged();
}

}  // namespace geste::app
