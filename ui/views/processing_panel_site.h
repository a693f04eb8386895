#pragma once
// The site part of the Processing section: where and when the session was recorded (latitude,
// longitude, height, date: the WGS 84 normal gravity and the WMM2025 field give g, the
// inclination and the declination, shown at once), or g and the inclination typed in; and
// whether yaw is from magnetic or true north. It edits earth::EarthReferenceOptions the way
// `--site` / `--gravity` / `--inclination` / `--true-north` do.

#include <QWidget>

#include "core/common/result.h"
#include "core/earth/site.h"

class QButtonGroup;
class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QLabel;
class QRadioButton;

namespace geste::app {

class ProcessingState;

class SiteEditor : public QWidget {
  Q_OBJECT

 public:
  explicit SiteEditor(ProcessingState* state, QWidget* parent = nullptr);

  // The widgets show the state's options (no signal back to the state).
  void refresh();
  // The Earth references the widgets give now, as the state resolves them (for the summary).
  Result<earth::EarthReferences> references() const;

  QRadioButton* placeButton() const { return place_; }
  QRadioButton* explicitButton() const { return explicit_; }
  QDoubleSpinBox* latitudeBox() const { return latitude_; }
  QDoubleSpinBox* longitudeBox() const { return longitude_; }
  QDoubleSpinBox* heightBox() const { return height_; }
  QDateEdit* dateEdit() const { return date_; }
  QDoubleSpinBox* gravityBox() const { return gravity_; }
  QDoubleSpinBox* inclinationBox() const { return inclination_; }
  QComboBox* northBox() const { return north_; }
  QLabel* derivedLabel() const { return derived_; }

 private:
  void apply();  // widgets -> state
  void showDerived();
  void enableForMode();
  earth::EarthReferenceOptions earthFromWidgets() const;

  ProcessingState* state_;
  QRadioButton* place_;
  QRadioButton* explicit_;
  QDoubleSpinBox* latitude_;
  QDoubleSpinBox* longitude_;
  QDoubleSpinBox* height_;
  QDateEdit* date_;
  QDoubleSpinBox* gravity_;
  QDoubleSpinBox* inclination_;
  QComboBox* north_;
  QLabel* derived_;
};

// g, inclination and (with a site) declination in a line: "g 9.8094 m/s² · inclination
// 64.0° · declination 1.5° E".
QString referencesText(const earth::EarthReferences& references);

}  // namespace geste::app
