#pragma once
// File > Import…: what the readers make of a file before it is read (io::previewSession) —
// format, encoding, delimiter, decimal separator, header lines, time column, rate, the role
// of every column — and its first rows as parsed, so the user sees at once whether the
// numbers are right. Each column's role can be corrected (a combo box over the column: time,
// ax … vcc, the file's own name, or "-" to leave it out); the dialog turns the roles into
// io::ReadOptions::columns (the CLI's --columns) and asks for the rate when no time column is
// left and the header gives none (--rate). What the user chose is remembered per file pattern
// (ImportSettings) and offered first the next time.
//
// The preview reads only the first rows (a thousand at most) on the GUI thread: a few
// milliseconds even for a one-hour file, not worth a worker and a progress bar.

#include <QDialog>
#include <optional>
#include <string>
#include <vector>

#include "core/io/session_preview.h"
#include "core/io/session_reader.h"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QTableWidget;

namespace geste::app {

class ImportDialog : public QDialog {
  Q_OBJECT

 public:
  // Previews `path` at once. `note` (optional) says why the dialog is shown ("This file has
  // no time column…") above the rest.
  explicit ImportDialog(const QString& path, const QString& note = QString(),
                        QWidget* parent = nullptr);

  QString path() const { return path_; }
  // Null when the file could not be previewed (the dialog then shows the error).
  const io::SessionPreview* preview() const { return preview_ ? &*preview_ : nullptr; }
  bool usedRememberedChoice() const { return used_remembered_; }

  std::vector<std::string> roles() const;
  void setRoles(const std::vector<std::string>& roles);
  void resetToDetected();
  QComboBox* roleBox(int column) const;
  QDoubleSpinBox* rateBox() const { return rate_; }
  QTableWidget* table() const { return table_; }
  QLabel* problemLabel() const { return problem_; }
  QPushButton* openButton() const;
  QString detectedText(const QString& field) const;  // the summary's value of a field (tests)

  // What the reader needs for the roles and rate shown; nullopt (and the reason in *why)
  // when they are not usable (a name twice, no channel, a rate missing).
  std::optional<io::ReadOptions> readOptions(QString* why = nullptr) const;

  void accept() override;  // remembers the choice, then closes

 private:
  void buildSummary(QFormLayout* form);
  void buildTable();
  void validate();
  bool rateNeeded() const;

  QString path_;
  std::optional<io::SessionPreview> preview_;
  bool used_remembered_ = false;
  QFormLayout* form_ = nullptr;
  QTableWidget* table_ = nullptr;
  std::vector<QComboBox*> role_boxes_;
  QDoubleSpinBox* rate_ = nullptr;
  QLabel* rate_note_ = nullptr;
  QLabel* problem_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace geste::app
