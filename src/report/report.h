#pragma once
// The coach's report: one page per session, PDF or HTML from one layout — the HTML is built
// once (header, the session's facts, the key figures, the protocol's plots drawn with
// QPainter, its table, the warnings) and the PDF is that HTML laid out by QTextDocument on an
// A4 page through QPdfWriter, so both show the same thing. French or English, chosen per
// report (not the application's language: a French coach may send an English report), with
// the decimal separator of that language.
//
// Needs a QGuiApplication (fonts); ensureGuiApplication() makes an offscreen one for tools
// that have none.

#include <QString>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/model/calibration.h"
#include "core/model/session.h"
#include "core/protocols/protocol_outcome.h"

namespace geste::report {

enum class Language { kEnglish, kFrench };
Result<Language> parseLanguage(const std::string& code);  // "en" | "fr"

struct ReportFacts {
  std::string athlete;           // "" = not given
  std::string session_file;      // as given on the command line
  std::string date;              // the recording's date and time ("" = unknown)
  std::string sensor;            // "medallion (LIS3L02AQ + HMC1023)", ...
  std::string calibration_file;  // "" = none
  std::string calibration_verdict;  // "good", "usable", "refuse", "truth", "" = not stated
  std::string software;          // "geste 0.1.0"
};

// What the session's header and the calibration say (date, sensor, verdict).
ReportFacts factsFrom(const Session& session, const std::optional<Calibration>& calibration,
                      const std::string& session_file, const std::string& calibration_file,
                      const std::string& profile_name);

struct ReportOptions {
  Language language = Language::kEnglish;
  int plot_width_px = 1400;    // the plots' images [px]: 17 cm at ≈ 200 dpi
  int plot_height_px = 380;
  int max_rows = 24;           // table rows on the page; the rest are counted in a note
};

// The report as one HTML document; plots are PNG images inlined as data URIs.
QString reportHtml(const protocols::ProtocolOutcome& outcome, const ReportFacts& facts,
                   const ReportOptions& options = {});

// Writes REPORT.pdf or REPORT.html (by the extension), atomically. Errors: an unknown
// extension (kUsage), a file that cannot be written (kIo).
Status writeReport(const std::string& path, const protocols::ProtocolOutcome& outcome,
                   const ReportFacts& facts, const ReportOptions& options = {});

// A QGuiApplication for the fonts when the process has none (offscreen platform unless
// QT_QPA_PLATFORM says otherwise). Call from the main thread before anything else here.
void ensureGuiApplication();

// The translation of an English source string of the report's context (for tests).
QString translate(Language language, const char* source);

}  // namespace geste::report
