#include "ui/views/failure_banner.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace geste::app {

FailureBanner::FailureBanner(QWidget* parent)
    : QFrame(parent),
      icon_(new QLabel(this)),
      label_(new QLabel(this)),
      fixes_layout_(new QHBoxLayout),
      close_(new QToolButton(this)) {
  setObjectName(QStringLiteral("failureBanner"));
  setFrameShape(QFrame::StyledPanel);
  // The message over the whole width, the fixes under it on the right: buttons beside a long
  // message would squeeze it into a narrow column.
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(8, 4, 4, 6);
  column->setSpacing(4);
  auto* row = new QHBoxLayout;
  row->addWidget(icon_, 0, Qt::AlignTop);
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  row->addWidget(label_, 1);
  close_->setAutoRaise(true);
  close_->setText(QStringLiteral("×"));
  close_->setToolTip(tr("Hide this message"));
  connect(close_, &QToolButton::clicked, this, &FailureBanner::clear);
  row->addWidget(close_, 0, Qt::AlignTop);
  column->addLayout(row);
  fixes_layout_->setSpacing(6);
  fixes_layout_->addStretch(1);
  column->addLayout(fixes_layout_);
  hide();
}

void FailureBanner::showMessage(const QString& text, const QList<QAction*>& fixes,
                                Severity severity) {
  for (QToolButton* b : buttons_) delete b;
  buttons_.clear();
  const bool error = severity == Severity::kError;
  // Light tints that read in both the light and the dark palettes' text colour.
  setStyleSheet(error ? QStringLiteral("#failureBanner { background: #fde8e8; border: 1px solid "
                                       "#d9534f; } #failureBanner QLabel { color: #5a1212; }")
                      : QStringLiteral("#failureBanner { background: #fff6dc; border: 1px solid "
                                       "#e0b000; } #failureBanner QLabel { color: #4a3a00; }"));
  const int size = style()->pixelMetric(QStyle::PM_SmallIconSize);
  icon_->setPixmap(style()
                       ->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                            : QStyle::SP_MessageBoxInformation)
                       .pixmap(size, size));
  label_->setText(text);
  for (QAction* fix : fixes) {
    auto* button = new QToolButton(this);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setText(fix->text());
    button->setToolTip(fix->toolTip());
    connect(button, &QToolButton::clicked, this, [this, fix] {
      clear();
      fix->trigger();
    });
    fixes_layout_->addWidget(button);
    buttons_.push_back(button);
  }
  show();
}

void FailureBanner::clear() {
  hide();
  label_->clear();
  for (QToolButton* b : buttons_) b->deleteLater();
  buttons_.clear();
}

QString FailureBanner::text() const { return label_->text(); }

}  // namespace geste::app
