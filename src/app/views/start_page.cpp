#include "app/views/start_page.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace geste::app {

StartPage::StartPage(QWidget* parent)
    : QWidget(parent), open_(new QPushButton(tr("Open a session…"), this)) {
  auto* title = new QLabel(tr("Geste workbench"), this);
  QFont title_font = title->font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.8);
  title->setFont(title_font);
  auto* hint =
      new QLabel(tr("Open a recorded session (NI text .txt, LabVIEW .lvm or CSV) with File > Open "
                    "(Ctrl+O), or drop the file anywhere on this window."),
                 this);
  hint->setWordWrap(true);
  hint->setAlignment(Qt::AlignCenter);
  hint->setFixedWidth(480);  // a fixed width gives the wrapped text its full height

  auto* layout = new QVBoxLayout(this);
  layout->addStretch(1);
  layout->addWidget(title, 0, Qt::AlignHCenter);
  layout->addWidget(hint, 0, Qt::AlignHCenter);
  layout->addSpacing(12);
  layout->addWidget(open_, 0, Qt::AlignHCenter);
  layout->addStretch(2);
  connect(open_, &QPushButton::clicked, this, &StartPage::openRequested);
}

}  // namespace geste::app
