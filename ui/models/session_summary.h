#pragma once
// The one-line description of a loaded session the status bar shows (docs/workbench.md):
// "NI text · 200 Hz · 1 h 02 min · 7 channels".

#include <QString>
#include <optional>
#include <string>

#include "core/model/session.h"

namespace geste::app {

// "NI text", "LabVIEW LVM", "CSV", "Simulated"; the format id itself when unknown.
QString formatName(const std::string& format);
// "1000 Hz", "12.5 Hz", or "irregular rate" when the times are not uniform.
QString rateText(std::optional<double> rate_hz);
// "850 ms", "12.3 s", "2 min 05 s", "1 h 02 min".
QString durationText(double duration_s);
// Everything together, plus "· 3 damaged rows skipped" when the reader left rows out
// (io::ReadOptions::skip_bad_rows) and "· 2 warnings" when it had any.
QString sessionSummary(const Session& session);
// The reader's warnings, one per line ("" when none), for the summary's tooltip.
QString warningsText(const Session& session);
// The window title: "archery-draw.txt — Geste workbench".
QString windowTitleFor(const Session& session);

}  // namespace geste::app
