#include "ui/views/processing_panel_section.h"

#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace geste::app {

PanelSection::PanelSection(const QString& title, QWidget* content, QWidget* parent)
    : QWidget(parent), header_(new QToolButton(this)), summary_(new QLabel(this)),
      content_(content) {
  header_->setText(title);
  header_->setCheckable(true);
  header_->setChecked(true);
  header_->setArrowType(Qt::DownArrow);
  header_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  header_->setAutoRaise(true);
  header_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  QFont bold = header_->font();
  bold.setBold(true);
  header_->setFont(bold);
  header_->setToolTip(tr("Click to fold or unfold this section"));

  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setContentsMargins(22, 0, 4, 2);
  QPalette muted = summary_->palette();
  muted.setColor(QPalette::WindowText, muted.color(QPalette::Disabled, QPalette::WindowText));
  summary_->setPalette(muted);

  content_->setParent(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 2, 0, 6);
  layout->setSpacing(2);
  layout->addWidget(header_);
  layout->addWidget(summary_);
  layout->addWidget(content_);
  summary_->hide();  // expanded at first
  connect(header_, &QToolButton::toggled, this, &PanelSection::setExpanded);
}

QString PanelSection::summary() const { return summary_->text(); }

void PanelSection::setSummary(const QString& summary) {
  summary_->setText(summary);
  summary_->setToolTip(summary);
}

bool PanelSection::isExpanded() const { return header_->isChecked(); }

void PanelSection::setExpanded(bool expanded) {
  if (header_->isChecked() != expanded) {
    header_->setChecked(expanded);  // toggled() comes back here
    return;
  }
  header_->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
  content_->setVisible(expanded);
  summary_->setVisible(!expanded);  // open, the content says it all
  emit expandedChanged(expanded);
}

}  // namespace geste::app
