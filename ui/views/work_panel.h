#pragma once
// The left panel, in the order of the work: what was loaded (Session), how it is calibrated
// (Calibration), how it is processed (Processing). Each section's header says its state in
// one line, so the panel reads top to bottom even folded (docs/workbench.md, "How the
// workbench should look and feel").

#include <QScrollArea>

class QLabel;

namespace geste::app {

struct LoadedSession;
class CalibrationPanel;
class PanelSection;
class ProcessingPanel;
class Workbench;

class WorkPanel : public QScrollArea {
  Q_OBJECT

 public:
  explicit WorkPanel(Workbench* workbench, QWidget* parent = nullptr);

  CalibrationPanel* calibrationPanel() const { return calibration_panel_; }
  ProcessingPanel* processingPanel() const { return processing_panel_; }
  PanelSection* sessionSection() const { return session_section_; }
  PanelSection* calibrationSection() const { return calibration_section_; }
  PanelSection* processingSection() const { return processing_section_; }

  // What the Session section says of `session`.
  void showSession(const LoadedSession& session);

 private:
  QLabel* session_label_;
  CalibrationPanel* calibration_panel_;
  ProcessingPanel* processing_panel_;
  PanelSection* session_section_;
  PanelSection* calibration_section_;
  PanelSection* processing_section_;
};

}  // namespace geste::app
