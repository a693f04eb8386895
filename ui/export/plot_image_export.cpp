#include "ui/export/plot_image_export.h"

#include <QChartView>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <algorithm>

namespace geste::app {
namespace {

constexpr int kTitleHeightPx = 44;
constexpr int kPngScale = 2;

int stackHeight(const std::vector<QWidget*>& charts, int width_px) {
  int h = kTitleHeightPx;
  for (QWidget* c : charts) {
    h += c->width() > 0 ? c->height() * width_px / std::max(1, c->width()) : c->height();
  }
  return h;
}

// Paints title and charts in logical pixels (0..width_px).
void paintStack(QPainter& painter, const std::vector<QWidget*>& charts, const QString& title,
                int width_px) {
  painter.fillRect(QRect(0, 0, width_px, stackHeight(charts, width_px)), Qt::white);
  QFont font = painter.font();
  font.setPixelSize(18);
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(Qt::black);
  painter.drawText(QRect(12, 0, width_px - 24, kTitleHeightPx), Qt::AlignVCenter | Qt::AlignLeft,
                   title);
  int y = kTitleHeightPx;
  for (QWidget* c : charts) {
    const int h = c->height() * width_px / std::max(1, c->width());
    const QRect target(0, y, width_px, h);
    if (auto* view = qobject_cast<QChartView*>(c)) {
      // The scene itself: vector in SVG and PDF, sharp at any scale in PNG.
      view->render(&painter, QRectF(target), view->viewport()->rect(), Qt::KeepAspectRatio);
    } else {
      painter.save();
      painter.translate(target.topLeft());
      painter.scale(static_cast<double>(width_px) / std::max(1, c->width()),
                    static_cast<double>(h) / std::max(1, c->height()));
      c->render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
      painter.restore();
    }
    y += h;
  }
}

Error fileError(const QString& path, const QString& what) {
  return Error::io(path.toStdString(), what.toStdString());
}

}  // namespace

std::optional<ImageFormat> imageFormatFor(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("png")) return ImageFormat::kPng;
  if (suffix == QLatin1String("svg")) return ImageFormat::kSvg;
  if (suffix == QLatin1String("pdf")) return ImageFormat::kPdf;
  return std::nullopt;
}

Status writePlotsImage(const std::vector<QWidget*>& charts, const QString& title,
                       const QString& path, int width_px) {
  if (charts.empty()) return Error::usage("there is no plot to export: open a session first");
  const auto format = imageFormatFor(path);
  if (!format) {
    return Error::usage(path.toStdString() + ": the file must end in .png, .svg or .pdf");
  }
  const int height_px = stackHeight(charts, width_px);
  QSaveFile file(path);  // atomic: written beside, renamed on commit
  if (!file.open(QIODevice::WriteOnly)) {
    return fileError(path, QStringLiteral("cannot create the file: ") + file.errorString());
  }
  bool painted = false;
  switch (*format) {
    case ImageFormat::kPng: {
      QImage image(width_px * kPngScale, height_px * kPngScale, QImage::Format_ARGB32);
      image.setDevicePixelRatio(kPngScale);
      image.fill(Qt::white);
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing);
      paintStack(painter, charts, title, width_px);
      painter.end();
      painted = image.save(&file, "PNG");
      break;
    }
    case ImageFormat::kSvg: {
      QSvgGenerator svg;
      svg.setOutputDevice(&file);
      svg.setSize(QSize(width_px, height_px));
      svg.setViewBox(QRect(0, 0, width_px, height_px));
      svg.setTitle(title);
      svg.setDescription(QStringLiteral("Geste workbench plots"));
      QPainter painter;
      painted = painter.begin(&svg);
      if (painted) {
        paintStack(painter, charts, title, width_px);
        painted = painter.end();
      }
      break;
    }
    case ImageFormat::kPdf: {
      QPdfWriter pdf(&file);
      pdf.setTitle(title);
      pdf.setCreator(QStringLiteral("Geste workbench"));
      pdf.setResolution(96);
      pdf.setPageSize(QPageSize(QSizeF(width_px * 72.0 / 96.0, height_px * 72.0 / 96.0),
                                QPageSize::Point));
      pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
      QPainter painter;
      painted = painter.begin(&pdf);
      if (painted) {
        const double scale = static_cast<double>(pdf.width()) / width_px;
        painter.scale(scale, scale);
        paintStack(painter, charts, title, width_px);
        painted = painter.end();
      }
      break;
    }
  }
  if (!painted) {
    file.cancelWriting();
    return fileError(path, QStringLiteral("the image could not be written"));
  }
  if (!file.commit()) {
    return fileError(path, QStringLiteral("cannot write the file: ") + file.errorString());
  }
  return {};
}

}  // namespace geste::app
