#include "ui/views/processing_panel_site.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QRadioButton>
#include <QVBoxLayout>
#include <cmath>

#include "ui/models/option_words.h"
#include "ui/models/processing_state.h"
#include "core/earth/decimal_year.h"

namespace geste::app {

namespace {
// Paris, where the report's sessions were recorded: a sensible first place to edit from.
constexpr double kDefaultLatitude_deg = 48.8566;
constexpr double kDefaultLongitude_deg = 2.3522;
constexpr double kDefaultHeight_m = 80.0;

QDoubleSpinBox* spinBox(double min, double max, int decimals, double step, const QString& suffix,
                        QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);  // one run per edit, not one per keystroke
  box->setAccelerated(true);
  return box;
}

QDate dateOfDecimalYear(double decimal_year) {
  const int year = static_cast<int>(std::floor(decimal_year));
  const QDate first(year, 1, 1);
  const int day = static_cast<int>(std::lround((decimal_year - year) * first.daysInYear()));
  return first.addDays(day);
}
}  // namespace

QString referencesText(const earth::EarthReferences& r) {
  const QLocale locale;
  QString text = SiteEditor::tr("g %1 m/s² · inclination %2°")
                     .arg(locale.toString(r.gravity_mps2, 'f', 4),
                          locale.toString(r.inclination_deg, 'f', 1));
  if (r.from_model) {
    text += SiteEditor::tr(" · declination %1°").arg(locale.toString(r.declination_deg, 'f', 1));
  }
  return text;
}

SiteEditor::SiteEditor(ProcessingState* state, QWidget* parent)
    : QWidget(parent),
      state_(state),
      place_(new QRadioButton(tr("Place and date"), this)),
      explicit_(new QRadioButton(tr("g and inclination"), this)),
      latitude_(spinBox(-90.0, 90.0, 4, 0.1, QStringLiteral("°"), this)),
      longitude_(spinBox(-180.0, 180.0, 4, 0.1, QStringLiteral("°"), this)),
      height_(spinBox(-1000.0, 9000.0, 0, 10.0, tr(" m"), this)),
      date_(new QDateEdit(this)),
      gravity_(spinBox(9.7, 9.9, 4, 0.001, tr(" m/s²"), this)),
      inclination_(spinBox(-90.0, 90.0, 2, 0.5, QStringLiteral("°"), this)),
      north_(new QComboBox(this)),
      derived_(new QLabel(this)) {
  auto* mode = new QButtonGroup(this);
  mode->addButton(place_);
  mode->addButton(explicit_);
  latitude_->setToolTip(tr("Latitude, positive north"));
  longitude_->setToolTip(tr("Longitude, positive east"));
  height_->setToolTip(tr("Height above the WGS 84 ellipsoid"));
  date_->setCalendarPopup(true);
  // The month in words: unambiguous in every language ("21 Dec 2026", "21 déc. 2026").
  date_->setDisplayFormat(QStringLiteral("d MMM yyyy"));
  date_->setToolTip(tr("Date of the session: the magnetic field changes over the years "
                       "(WMM2025 covers 2025 to 2030)"));
  gravity_->setToolTip(tr("Gravity at the site (the report's 9.81 m/s² by default)"));
  inclination_->setToolTip(tr("Magnetic inclination: the field's dip below the horizontal "
                              "(64° in Paris)"));
  north_->addItem(tr("Magnetic north"));
  north_->addItem(tr("True north"));
  north_->setToolTip(tr("What yaw 0° points to; true north needs a place (its declination)"));
  derived_->setWordWrap(true);
  derived_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* place_form = new QFormLayout;
  place_form->setContentsMargins(18, 0, 0, 0);
  place_form->addRow(tr("Latitude"), latitude_);
  place_form->addRow(tr("Longitude"), longitude_);
  place_form->addRow(tr("Height"), height_);
  place_form->addRow(tr("Date"), date_);
  auto* explicit_form = new QFormLayout;
  explicit_form->setContentsMargins(18, 0, 0, 0);
  explicit_form->addRow(tr("Gravity"), gravity_);
  explicit_form->addRow(tr("Inclination"), inclination_);
  auto* north_form = new QFormLayout;
  north_form->addRow(tr("Yaw from"), north_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(explicit_);
  layout->addLayout(explicit_form);
  layout->addWidget(place_);
  layout->addLayout(place_form);
  layout->addWidget(derived_);
  layout->addLayout(north_form);

  refresh();
  for (QDoubleSpinBox* box : {latitude_, longitude_, height_, gravity_, inclination_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, &SiteEditor::apply);
  }
  connect(date_, &QDateEdit::dateChanged, this, &SiteEditor::apply);
  connect(place_, &QRadioButton::toggled, this, &SiteEditor::apply);
  connect(north_, &QComboBox::currentIndexChanged, this, &SiteEditor::apply);
}

void SiteEditor::refresh() {
  const pipeline::ProcessingOptions& o = state_->options();
  const QSignalBlocker blockers[] = {
      QSignalBlocker(place_),    QSignalBlocker(explicit_), QSignalBlocker(latitude_),
      QSignalBlocker(longitude_), QSignalBlocker(height_),  QSignalBlocker(date_),
      QSignalBlocker(gravity_),  QSignalBlocker(inclination_), QSignalBlocker(north_)};
  const earth::EarthReferenceOptions& e = o.earth;
  place_->setChecked(e.site.has_value());
  explicit_->setChecked(!e.site.has_value());
  latitude_->setValue(e.site ? e.site->latitude_deg : kDefaultLatitude_deg);
  longitude_->setValue(e.site ? e.site->longitude_deg : kDefaultLongitude_deg);
  height_->setValue(e.site ? e.site->height_m : kDefaultHeight_m);
  date_->setDate(e.site && e.site->decimal_year ? dateOfDecimalYear(*e.site->decimal_year)
                                                : QDate::currentDate());
  gravity_->setValue(e.gravity_mps2.value_or(kSeedGravity_mps2));
  inclination_->setValue(e.inclination_deg.value_or(kSeedInclination_deg));
  north_->setCurrentIndex(o.north == earth::NorthReference::kTrue ? 1 : 0);
  enableForMode();
  showDerived();
}

earth::EarthReferenceOptions SiteEditor::earthFromWidgets() const {
  earth::EarthReferenceOptions e;
  if (place_->isChecked()) {
    earth::SiteSpec site;
    site.latitude_deg = latitude_->value();
    site.longitude_deg = longitude_->value();
    site.height_m = height_->value();
    const QDate d = date_->date();
    auto year = earth::decimalYearFromDate(d.year(), d.month(), d.day());
    if (year) site.decimal_year = *year;
    e.site = site;
    return e;
  }
  // The report's values are the pipeline's defaults: stored as "not given", exactly what
  // `geste attitude` without --gravity / --inclination runs with.
  if (gravity_->value() != kSeedGravity_mps2) e.gravity_mps2 = gravity_->value();
  if (inclination_->value() != kSeedInclination_deg) e.inclination_deg = inclination_->value();
  return e;
}

void SiteEditor::apply() {
  enableForMode();
  state_->setEarth(earthFromWidgets());
  const bool true_north = place_->isChecked() && north_->currentIndex() == 1;
  state_->setNorth(true_north ? earth::NorthReference::kTrue : earth::NorthReference::kMagnetic);
  showDerived();
}

void SiteEditor::enableForMode() {
  const bool place = place_->isChecked();
  for (QWidget* w : std::initializer_list<QWidget*>{latitude_, longitude_, height_, date_}) {
    w->setEnabled(place);
  }
  gravity_->setEnabled(!place);
  inclination_->setEnabled(!place);
  if (!place && north_->currentIndex() == 1) {
    const QSignalBlocker blocker(north_);
    north_->setCurrentIndex(0);
  }
  north_->setEnabled(place);
}

Result<earth::EarthReferences> SiteEditor::references() const {
  return state_->resolveReferences(earthFromWidgets());
}

void SiteEditor::showDerived() {
  auto r = references();
  if (r) {
    derived_->setText(referencesText(*r));
    derived_->setStyleSheet(QString());
  } else {
    derived_->setText(WorkbenchWords::message(r.error()));
    derived_->setStyleSheet(QStringLiteral("color: #b00020;"));
  }
}

}  // namespace geste::app
