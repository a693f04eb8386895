#pragma once
// File > Export data…: which curves (the CLI's columns ticked by default), over the whole
// session or the selected range, in which format (CSV as docs/cli.md, CSV for a French
// Excel, MATLAB .mat), with or without the description of the run, to which file. The dialog
// only collects the choice; ExportController writes.

#include <QDialog>
#include <QMetaType>
#include <optional>

#include "ui/export/csv_export.h"
#include "ui/export/export_curves.h"
#include "ui/plot/time_range.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QLineEdit;
class QListWidget;
class QRadioButton;

namespace geste::app {

enum class ExportFormat { kCsvStandard, kCsvFrenchExcel, kMat };

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  // `range`: the selected range (the "Selected range" choice is disabled without one);
  // `can_describe`: a processing run exists, so the metadata header can be written.
  ExportDialog(const ExportCurves& curves, std::optional<TimeRange> range, bool can_describe,
               QWidget* parent = nullptr);

  ExportFormat format() const;
  bool withMetadata() const;
  // The choice as a request (metadata lines left empty: the controller adds them).
  CsvExportRequest request() const;

  // For tests and for the controller.
  QListWidget* curveList() const { return curves_; }
  QRadioButton* wholeSessionButton() const { return whole_; }
  QRadioButton* rangeButton() const { return range_button_; }
  QComboBox* formatBox() const { return format_; }
  QCheckBox* metadataBox() const { return metadata_; }
  QLineEdit* pathEdit() const { return path_; }
  QDialogButtonBox* buttons() const { return buttons_; }
  void setPath(const QString& path);
  // Ticks exactly these columns.
  void selectColumns(const std::vector<std::string>& columns);

 signals:
  void exportRequested(const geste::app::CsvExportRequest& request, bool with_metadata,
                       geste::app::ExportFormat format);

 private:
  void browse();
  void updateOk();
  void onFormatChanged();
  void emitRequest();

  std::vector<std::string> columns_;  // row i of the list
  std::vector<std::string> standard_;
  std::optional<TimeRange> range_;
  QListWidget* curves_;
  QRadioButton* whole_;
  QRadioButton* range_button_;
  QComboBox* format_;
  QCheckBox* metadata_;
  QLineEdit* path_;
  QDialogButtonBox* buttons_;
};

// The default file suffix of a format: "csv" or "mat".
QString suffixFor(ExportFormat format);

}  // namespace geste::app

Q_DECLARE_METATYPE(geste::app::CsvExportRequest)
