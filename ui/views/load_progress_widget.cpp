#include "ui/views/load_progress_widget.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <cmath>

namespace geste::app {

namespace {
constexpr int kBarSteps = 1000;  // per mille: smooth on a long file, cheap to update
}

LoadProgressWidget::LoadProgressWidget(QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      bar_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  bar_->setRange(0, kBarSteps);
  bar_->setFixedWidth(200);
  bar_->setTextVisible(true);
  cancel_->setToolTip(tr("Stop reading this file"));
  connect(cancel_, &QPushButton::clicked, this, &LoadProgressWidget::cancelRequested);
  hide();
}

void LoadProgressWidget::start(const QString& path) {
  label_->setText(tr("Reading %1").arg(QFileInfo(path).fileName()));
  bar_->setValue(0);
  show();
}

void LoadProgressWidget::setFraction(double fraction) {
  bar_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kBarSteps)));
}

void LoadProgressWidget::finish() { hide(); }

}  // namespace geste::app
