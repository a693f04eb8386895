#include "ui/models/session_summary.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>
#include <QStringList>
#include <cmath>

#include "ui/models/option_words.h"

namespace geste::app {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("SessionSummary", text); }

// The user's locale (decimal comma in French), without thousands separators: "1000 Hz".
QLocale displayLocale() {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return locale;
}

QString countText(std::size_t n, const char* one, const char* many) {
  return n == 1 ? tr(one) : tr(many).arg(n);
}
}  // namespace

QString formatName(const std::string& format) {
  if (format == "ni-text") return tr("NI text");
  if (format == "lvm") return tr("LabVIEW LVM");
  if (format == "csv") return tr("CSV");
  if (format == "simulated") return tr("Simulated");
  return QString::fromStdString(format);
}

QString rateText(std::optional<double> rate_hz) {
  if (!rate_hz) return tr("irregular rate");
  const QLocale locale = displayLocale();
  const double rate = *rate_hz;
  const bool whole = std::abs(rate - std::round(rate)) < 1e-9 * std::max(1.0, rate);
  return tr("%1 Hz").arg(whole ? locale.toString(static_cast<qlonglong>(std::llround(rate)))
                               : locale.toString(rate, 'g', 6));
}

QString durationText(double duration_s) {
  const QLocale locale = displayLocale();
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) return tr("unknown duration");
  if (duration_s < 1.0) return tr("%1 ms").arg(std::llround(duration_s * 1000.0));
  if (duration_s < 60.0) return tr("%1 s").arg(locale.toString(duration_s, 'f', 1));
  const long long total_s = std::llround(duration_s);
  if (total_s < 3600) {
    return tr("%1 min %2 s").arg(total_s / 60).arg(total_s % 60, 2, 10, QLatin1Char('0'));
  }
  const long long total_min = std::llround(duration_s / 60.0);
  return tr("%1 h %2 min").arg(total_min / 60).arg(total_min % 60, 2, 10, QLatin1Char('0'));
}

QString sessionSummary(const Session& session) {
  QStringList parts;
  parts << formatName(session.format) << rateText(session.time.rateHz())
        << durationText(session.time.durationS())
        << countText(session.channels.size(), QT_TRANSLATE_NOOP("SessionSummary", "1 channel"),
                     QT_TRANSLATE_NOOP("SessionSummary", "%1 channels"));
  if (session.skipped_rows > 0) {
    parts << countText(session.skipped_rows,
                       QT_TRANSLATE_NOOP("SessionSummary", "1 damaged row skipped"),
                       QT_TRANSLATE_NOOP("SessionSummary", "%1 damaged rows skipped"));
  }
  if (!session.warnings.empty()) {
    parts << countText(session.warnings.size(), QT_TRANSLATE_NOOP("SessionSummary", "1 warning"),
                       QT_TRANSLATE_NOOP("SessionSummary", "%1 warnings"));
  }
  return parts.join(QStringLiteral(" · "));
}

QString warningsText(const Session& session) {
  QStringList lines;
  for (const std::string& warning : session.warnings) lines << WorkbenchWords::render(warning);
  return lines.join(QLatin1Char('\n'));
}

QString windowTitleFor(const Session& session) {
  const QString name = session.source_path.empty()
                           ? tr("Untitled session")
                           : QFileInfo(QString::fromStdString(session.source_path)).fileName();
  return tr("%1 — Geste workbench").arg(name);
}

}  // namespace geste::app
