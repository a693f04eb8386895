#include "ui/views/processing_panel_progress.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <algorithm>
#include <cmath>

namespace geste::app {

namespace {
constexpr int kBarSteps = 1000;
}

ProcessingProgressWidget::ProcessingProgressWidget(QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(tr("Processing…"), this)),
      bar_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
  setObjectName(QStringLiteral("processingProgress"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  bar_->setRange(0, kBarSteps);
  bar_->setFixedWidth(160);
  cancel_->setToolTip(tr("Stop this processing run; the curves shown stay"));
  show_timer_.setSingleShot(true);
  show_timer_.setInterval(kShowDelayMs);
  connect(&show_timer_, &QTimer::timeout, this, [this] { setVisible(active_); });
  connect(cancel_, &QPushButton::clicked, this, &ProcessingProgressWidget::cancelRequested);
  hide();
}

void ProcessingProgressWidget::start() {
  active_ = true;
  bar_->setValue(0);
  if (!isVisible()) show_timer_.start();
}

void ProcessingProgressWidget::setFraction(double fraction) {
  bar_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kBarSteps)));
}

void ProcessingProgressWidget::finish() {
  active_ = false;
  show_timer_.stop();
  hide();
}

}  // namespace geste::app
