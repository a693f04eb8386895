#include "ui/views/progress_strip.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <algorithm>
#include <cmath>

#include "ui/controllers/background_job.h"

namespace geste::app {

namespace {
constexpr int kBarSteps = 1000;  // per mille: smooth on a long file, cheap to update
}

ProgressStrip::ProgressStrip(const Options& options, QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      bar_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  label_->hide();
  bar_->setRange(0, kBarSteps);
  bar_->setFixedWidth(options.bar_width_px);
  bar_->setTextVisible(true);
  cancel_->setToolTip(options.cancel_tip);
  show_timer_.setSingleShot(true);
  show_timer_.setInterval(options.show_delay_ms);
  connect(&show_timer_, &QTimer::timeout, this, [this] { setVisible(active_); });
  connect(cancel_, &QPushButton::clicked, this, &ProgressStrip::cancelRequested);
  hide();
}

void ProgressStrip::follow(const BackgroundJob* job) {
  connect(job, &BackgroundJob::started, this, &ProgressStrip::start);
  connect(job, &BackgroundJob::progress, this, &ProgressStrip::setFraction);
  connect(job, &BackgroundJob::succeeded, this, &ProgressStrip::finish);
  connect(job, &BackgroundJob::failed, this, &ProgressStrip::finish);
  connect(job, &BackgroundJob::cancelled, this, &ProgressStrip::finish);
}

void ProgressStrip::setText(const QString& text) {
  label_->setText(text);
  label_->setVisible(!text.isEmpty());
}

void ProgressStrip::start() {
  active_ = true;
  bar_->setValue(0);
  if (show_timer_.interval() == 0) {
    show();
  } else if (!isVisible()) {
    show_timer_.start();
  }
}

void ProgressStrip::setFraction(double fraction) {
  bar_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kBarSteps)));
}

void ProgressStrip::finish() {
  active_ = false;
  show_timer_.stop();
  hide();
}

}  // namespace geste::app
