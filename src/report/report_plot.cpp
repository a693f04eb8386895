#include "report/report_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <map>

namespace geste::report {

std::vector<double> niceTicks(double lo, double hi, int count) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || count < 1) return out;
  const double raw = (hi - lo) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return out;
}

namespace {

// A tick's text with the decimals its step needs (0.5 → 1 decimal, 2000 → none), in the
// report's locale (decimal comma in French), never in exponent form.
QString tickText(const QLocale& locale, double value, double step) {
  const int decimals =
      step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  QString text = locale.toString(value, 'f', decimals);
  if (locale.language() != QLocale::C) text.remove(locale.groupSeparator());
  return text;
}

QColor seriesColor(const protocols::Plot& plot, std::size_t k) {
  if (plot.series.size() == 1) return QColor(0x33, 0x33, 0x33);
  static const QColor axes[] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                QColor(0x1f, 0x77, 0xb4), QColor(0x99, 0x99, 0x99)};
  return axes[std::min<std::size_t>(k, 3)];
}

QColor spanColor(const std::string& label) {
  static const std::map<std::string, QColor> colors = {
      {"concentric", QColor(0x34, 0xc7, 0x59, 50)}, {"eccentric", QColor(0xff, 0x95, 0x00, 45)},
      {"draw", QColor(0x1f, 0x77, 0xb4, 35)},       {"holding", QColor(0x34, 0xc7, 0x59, 50)},
      {"counted", QColor(0x34, 0xc7, 0x59, 50)},    {"short", QColor(0xff, 0x3b, 0x30, 40)}};
  const auto it = colors.find(label);
  return it == colors.end() ? QColor(0x88, 0x88, 0x88, 40) : it->second;
}

}  // namespace

QImage drawPlot(const protocols::Plot& plot, const PlotLabels& labels, int w, int h) {
  QImage image(w, h, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  QFont font = p.font();
  font.setPixelSize(std::max(12, h / 17));
  p.setFont(font);
  const QFontMetrics fm(font);
  const int left = fm.horizontalAdvance(QStringLiteral("-0000.0")) + fm.height() + 8;
  const int right = 12;
  const int top = fm.height() + 10;
  const int bottom = 2 * fm.height() + 10;
  const QRectF area(left, top, w - left - right, h - top - bottom);

  // Ranges: time over the plot's samples, values over every finite one (+5 % margin).
  double t0 = 0.0, t1 = 1.0;
  if (!plot.time_s.empty()) {
    t0 = plot.time_s.front();
    t1 = plot.time_s.back();
  }
  if (!(t1 > t0)) t1 = t0 + 1.0;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : plot.series) {
    for (double v : s.values) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!std::isfinite(lo)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  auto X = [&](double t) { return area.left() + (t - t0) / (t1 - t0) * area.width(); };
  auto Y = [&](double v) { return area.bottom() - (v - lo) / (hi - lo) * area.height(); };

  // Spans, then grid and ticks.
  for (std::size_t k = 0; k < plot.spans.size(); ++k) {
    const auto& s = plot.spans[k];
    const double a = std::clamp(X(s.start_s), area.left(), area.right());
    const double b = std::clamp(X(s.end_s), area.left(), area.right());
    if (b > a) p.fillRect(QRectF(a, area.top(), b - a, area.height()), spanColor(s.label));
  }
  p.setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 1));
  const auto xt = niceTicks(t0, t1, 10);
  const auto yt = niceTicks(lo, hi, 5);
  for (double t : xt) p.drawLine(QPointF(X(t), area.top()), QPointF(X(t), area.bottom()));
  for (double v : yt) p.drawLine(QPointF(area.left(), Y(v)), QPointF(area.right(), Y(v)));
  p.setPen(QColor(0x55, 0x55, 0x55));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double t : xt) {
    const QString s = tickText(labels.locale, t, xstep);
    p.drawText(QRectF(X(t) - 40, area.bottom() + 2, 80, fm.height()), Qt::AlignCenter, s);
  }
  for (double v : yt) {
    const QString s = tickText(labels.locale, v, ystep);
    p.drawText(QRectF(0, Y(v) - fm.height() / 2.0, left - 6, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, s);
  }
  p.drawRect(area);
  p.drawText(QRectF(area.left(), h - fm.height() - 2, area.width(), fm.height()),
             Qt::AlignCenter, labels.time_axis);
  p.save();
  p.translate(fm.height() / 2.0 + 1, area.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-area.height() / 2, -fm.height() / 2.0, area.height(), fm.height()),
             Qt::AlignCenter, labels.value_axis);
  p.restore();
  QFont bold = font;
  bold.setBold(true);
  p.setFont(bold);
  p.setPen(QColor(0x22, 0x22, 0x22));
  p.drawText(QRectF(area.left(), 2, area.width(), fm.height() + 4), Qt::AlignLeft | Qt::AlignVCenter,
             labels.title);
  p.setFont(font);

  // Marks.
  p.setPen(QPen(QColor(0x88, 0x22, 0xaa), 1.5, Qt::DashLine));
  for (double m : plot.marks_s) {
    if (m >= t0 && m <= t1) p.drawLine(QPointF(X(m), area.top()), QPointF(X(m), area.bottom()));
  }

  // Series: one path each, min/max per pixel column when there are more samples than pixels.
  p.setClipRect(area);
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const auto& values = plot.series[k].values;
    const std::size_t n = std::min(values.size(), plot.time_s.size());
    QPainterPath path;
    bool pen_down = false;
    const bool dense = n > static_cast<std::size_t>(2 * area.width());
    int column = -1;
    double cmin = 0.0, cmax = 0.0;
    auto flush = [&](int col) {
      const double x = area.left() + col + 0.5;
      if (!pen_down) {
        path.moveTo(x, Y(cmin));
        pen_down = true;
      } else {
        path.lineTo(x, Y(cmin));
      }
      if (cmax != cmin) path.lineTo(x, Y(cmax));
    };
    for (std::size_t i = 0; i < n; ++i) {
      const double v = values[i];
      if (!std::isfinite(v)) {
        if (dense && column >= 0) flush(column);
        column = -1;
        pen_down = false;
        continue;
      }
      if (!dense) {
        const QPointF pt(X(plot.time_s[i]), Y(v));
        if (!pen_down) {
          path.moveTo(pt);
          pen_down = true;
        } else {
          path.lineTo(pt);
        }
        continue;
      }
      const int col = static_cast<int>(X(plot.time_s[i]) - area.left());
      if (col != column) {
        if (column >= 0) flush(column);
        column = col;
        cmin = cmax = v;
      } else {
        cmin = std::min(cmin, v);
        cmax = std::max(cmax, v);
      }
    }
    if (dense && column >= 0) flush(column);
    p.setPen(QPen(seriesColor(plot, k), std::max(1.5, h / 250.0)));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    if (!dense && n < 60) {  // few points (a cadence per cycle): show them
      p.setBrush(seriesColor(plot, k));
      for (std::size_t i = 0; i < n; ++i) {
        if (std::isfinite(values[i])) p.drawEllipse(QPointF(X(plot.time_s[i]), Y(values[i])), 3, 3);
      }
    }
  }
  p.setClipping(false);

  // Legend: series, then the kinds of span, top right.
  QStringList entries;
  std::vector<QColor> colors;
  if (plot.series.size() > 1) {
    for (std::size_t k = 0; k < plot.series.size(); ++k) {
      entries << (k < static_cast<std::size_t>(labels.series.size()) ? labels.series[k]
                                                                     : QString::fromStdString(plot.series[k].name));
      colors.push_back(seriesColor(plot, k));
    }
  }
  std::vector<std::string> kinds;
  for (std::size_t k = 0; k < plot.spans.size(); ++k) {
    if (std::find(kinds.begin(), kinds.end(), plot.spans[k].label) != kinds.end()) continue;
    kinds.push_back(plot.spans[k].label);
    entries << (k < static_cast<std::size_t>(labels.spans.size()) ? labels.spans[k]
                                                                  : QString::fromStdString(plot.spans[k].label));
    QColor c = spanColor(plot.spans[k].label);
    c.setAlpha(160);
    colors.push_back(c);
  }
  double x = area.right() - 6;
  for (int k = entries.size() - 1; k >= 0; --k) {
    const int tw = fm.horizontalAdvance(entries[k]);
    x -= tw;
    p.setPen(QColor(0x33, 0x33, 0x33));
    p.drawText(QPointF(x, top - 4), entries[k]);
    x -= 16;
    p.fillRect(QRectF(x, top - 4 - fm.ascent() * 0.7, 12, fm.ascent() * 0.6), colors[k]);
    x -= 14;
  }
  return image;
}

}  // namespace geste::report
