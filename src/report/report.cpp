#include "report/report.h"

#include <QBuffer>
#include <QByteArray>
#include <QDateTime>
#include <QFile>
#include <QGuiApplication>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <QTranslator>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "core/common/option_text.h"
#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "report/report_plot.h"

namespace geste::report {

namespace {

// The width the report is laid out at [px at 96 dpi]: an A4 page's 182 mm of text.
constexpr double kLayoutWidthPx = 690.0;

// Every string of the report, marked for lupdate in the context "Report".
struct Label {
  const char* key;
  const char* text;
};

const Label kColumnLabels[] = {
    {"rep", QT_TRANSLATE_NOOP("Report", "Rep")},
    {"start_s", QT_TRANSLATE_NOOP("Report", "Start")},
    {"end_s", QT_TRANSLATE_NOOP("Report", "End")},
    {"peak_velocity_mps", QT_TRANSLATE_NOOP("Report", "Peak velocity")},
    {"mean_velocity_mps", QT_TRANSLATE_NOOP("Report", "Mean velocity")},
    {"range_m", QT_TRANSLATE_NOOP("Report", "Range")},
    {"peak_power_w", QT_TRANSLATE_NOOP("Report", "Peak power")},
    {"mean_power_w", QT_TRANSLATE_NOOP("Report", "Mean power")},
    {"concentric_s", QT_TRANSLATE_NOOP("Report", "Concentric")},
    {"eccentric_s", QT_TRANSLATE_NOOP("Report", "Eccentric")},
    {"time_under_tension_s", QT_TRANSLATE_NOOP("Report", "Under tension")},
    {"velocity_loss_pct", QT_TRANSLATE_NOOP("Report", "Velocity loss")},
    {"shot", QT_TRANSLATE_NOOP("Report", "Shot")},
    {"draw_start_s", QT_TRANSLATE_NOOP("Report", "Draw start")},
    {"anchor_s", QT_TRANSLATE_NOOP("Report", "Anchor")},
    {"release_s", QT_TRANSLATE_NOOP("Report", "Release")},
    {"holding_s", QT_TRANSLATE_NOOP("Report", "Holding")},
    {"draw_s", QT_TRANSLATE_NOOP("Report", "Draw")},
    {"jerk_rms_mps3", QT_TRANSLATE_NOOP("Report", "Jerk RMS")},
    {"smooth", QT_TRANSLATE_NOOP("Report", "Smooth")},
    {"follow_through_s", QT_TRANSLATE_NOOP("Report", "Follow-through")},
    {"differential_draw_rms_mps2", QT_TRANSLATE_NOOP("Report", "Hand − bow")},
    {"hold", QT_TRANSLATE_NOOP("Report", "Hold")},
    {"duration_s", QT_TRANSLATE_NOOP("Report", "Duration")},
    {"roll_deg", QT_TRANSLATE_NOOP("Report", "Roll")},
    {"pitch_deg", QT_TRANSLATE_NOOP("Report", "Pitch")},
    {"yaw_deg", QT_TRANSLATE_NOOP("Report", "Yaw")},
    {"meets_minimum", QT_TRANSLATE_NOOP("Report", "Counted")},
    {"steadiness_mps2", QT_TRANSLATE_NOOP("Report", "Steadiness")},
    {"cycle", QT_TRANSLATE_NOOP("Report", "Cycle")},
    {"cadence_per_min", QT_TRANSLATE_NOOP("Report", "Cadence")},
};

const Label kSummaryLabels[] = {
    {"reps", QT_TRANSLATE_NOOP("Report", "Reps")},
    {"velocity_loss_pct", QT_TRANSLATE_NOOP("Report", "Velocity loss")},
    {"peak_velocity_loss_pct", QT_TRANSLATE_NOOP("Report", "Peak velocity loss")},
    {"best_mean_velocity_mps", QT_TRANSLATE_NOOP("Report", "Best mean velocity")},
    {"last_mean_velocity_mps", QT_TRANSLATE_NOOP("Report", "Last mean velocity")},
    {"mean_velocity_mps", QT_TRANSLATE_NOOP("Report", "Mean velocity")},
    {"mean_power_w", QT_TRANSLATE_NOOP("Report", "Mean power")},
    {"time_under_tension_s", QT_TRANSLATE_NOOP("Report", "Time under tension")},
    {"shots", QT_TRANSLATE_NOOP("Report", "Shots")},
    {"smooth_shots", QT_TRANSLATE_NOOP("Report", "Smooth draws")},
    {"mean_holding_s", QT_TRANSLATE_NOOP("Report", "Mean holding")},
    {"clock_offset_s", QT_TRANSLATE_NOOP("Report", "Bow clock offset")},
    {"holds", QT_TRANSLATE_NOOP("Report", "Holds")},
    {"min_hold_s", QT_TRANSLATE_NOOP("Report", "Minimum hold")},
    {"counted", QT_TRANSLATE_NOOP("Report", "Counted")},
    {"total_hold_s", QT_TRANSLATE_NOOP("Report", "Total hold time")},
    {"longest_hold_s", QT_TRANSLATE_NOOP("Report", "Longest hold")},
    {"cadence_hz", QT_TRANSLATE_NOOP("Report", "Cadence")},
    {"cadence_per_min", QT_TRANSLATE_NOOP("Report", "Cadence per minute")},
    {"dominant_frequency_hz", QT_TRANSLATE_NOOP("Report", "Dominant frequency")},
    {"mean_cycle_s", QT_TRANSLATE_NOOP("Report", "Mean cycle")},
    {"std_cycle_s", QT_TRANSLATE_NOOP("Report", "Cycle spread (SD)")},
    {"reaction_time_s", QT_TRANSLATE_NOOP("Report", "Reaction time")},
    {"cycles", QT_TRANSLATE_NOOP("Report", "Cycles")},
};

const Label kPlotTitles[] = {
    {"velocity", QT_TRANSLATE_NOOP("Report", "Velocity along the guide")},
    {"position", QT_TRANSLATE_NOOP("Report", "Position along the guide")},
    {"power", QT_TRANSLATE_NOOP("Report", "Power")},
    {"acceleration_deviation", QT_TRANSLATE_NOOP("Report", "Acceleration off gravity, | |a| − g |")},
    {"jerk", QT_TRANSLATE_NOOP("Report", "Jerk (smoothness)")},
    {"differential", QT_TRANSLATE_NOOP("Report", "Hand − bow acceleration (earth frame)")},
    {"acceleration_norm", QT_TRANSLATE_NOOP("Report", "Acceleration |a|")},
    {"cadence", QT_TRANSLATE_NOOP("Report", "Cadence over time")},
    {"attitude", QT_TRANSLATE_NOOP("Report", "Attitude (roll, pitch, yaw)")},
};

const Label kSeriesLabels[] = {
    {"roll", QT_TRANSLATE_NOOP("Report", "roll")},
    {"pitch", QT_TRANSLATE_NOOP("Report", "pitch")},
    {"yaw", QT_TRANSLATE_NOOP("Report", "yaw")},
};

const Label kSpanLabels[] = {
    {"concentric", QT_TRANSLATE_NOOP("Report", "concentric")},
    {"eccentric", QT_TRANSLATE_NOOP("Report", "eccentric")},
    {"draw", QT_TRANSLATE_NOOP("Report", "draw")},
    {"holding", QT_TRANSLATE_NOOP("Report", "holding")},
    {"counted", QT_TRANSLATE_NOOP("Report", "counted")},
    {"short", QT_TRANSLATE_NOOP("Report", "too short")},
};

const Label kTitles[] = {
    {"lifting", QT_TRANSLATE_NOOP("Report", "Weight training on a guided bar")},
    {"archery", QT_TRANSLATE_NOOP("Report", "Archery")},
    {"holds", QT_TRANSLATE_NOOP("Report", "Holds")},
    {"cyclic", QT_TRANSLATE_NOOP("Report", "Cyclic sport")},
};

// The columns of the page's table per protocol (the CSV has them all).
const std::map<std::string, std::vector<std::string>>& pageColumns() {
  static const std::map<std::string, std::vector<std::string>> columns = {
      {"reps", {"rep", "peak_velocity_mps", "mean_velocity_mps", "range_m", "peak_power_w",
                "mean_power_w", "concentric_s", "eccentric_s", "time_under_tension_s",
                "velocity_loss_pct"}},
      {"shots", {"shot", "draw_start_s", "anchor_s", "release_s", "draw_s", "holding_s",
                 "jerk_rms_mps3", "smooth", "follow_through_s", "differential_draw_rms_mps2"}},
      {"holds", {"hold", "start_s", "duration_s", "roll_deg", "pitch_deg", "yaw_deg",
                 "steadiness_mps2", "meets_minimum"}},
      {"cycles", {"cycle", "start_s", "duration_s", "cadence_per_min"}},
  };
  return columns;
}

const char* find(const Label* begin, const Label* end, const std::string& key) {
  for (const Label* l = begin; l != end; ++l) {
    if (key == l->key) return l->text;
  }
  return nullptr;
}

template <std::size_t N>
QString label(Language lang, const Label (&table)[N], const std::string& key) {
  const char* text = find(table, table + N, key);
  return text ? translate(lang, text) : QString::fromStdString(key);
}

QLocale localeOf(Language lang) {
  return lang == Language::kFrench ? QLocale(QLocale::French, QLocale::France)
                                   : QLocale(QLocale::English, QLocale::UnitedKingdom);
}

QString unitText(const std::string& unit) {
  return unit.empty() ? QString() : QString::fromStdString(unit);
}

// Significant digits for a value in a unit (a time to the millisecond, a speed to the mm/s).
QString formatValue(const QLocale& locale, double x, const std::string& unit, bool integer) {
  if (!std::isfinite(x)) return QStringLiteral("–");
  if (integer) return locale.toString(static_cast<qlonglong>(std::llround(x)));
  int decimals = 2;
  if (unit == "s") decimals = 2;
  else if (unit == "m/s" || unit == "m") decimals = 3;
  else if (unit == "W" || unit == "N" || unit == "°" || unit == "1/min") decimals = 1;
  else if (unit == "%") decimals = 1;
  else if (unit == "m/s³") decimals = 1;
  else if (unit == "Hz") decimals = 3;
  // No "-0.0": a value that rounds to zero is written as zero.
  if (std::abs(x) < 0.5 * std::pow(10.0, -decimals)) x = 0.0;
  return locale.toString(x + 0.0, 'f', decimals);
}

QString esc(const QString& s) { return s.toHtmlEscaped(); }

QByteArray pngBytes(const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes;
}

struct Built {
  QString html;                 // with <img src="plotN.png">
  std::vector<QImage> images;   // plotN.png
};

QString verdictText(Language lang, const std::string& verdict) {
  if (verdict == "good") return translate(lang, QT_TRANSLATE_NOOP("Report", "good"));
  if (verdict == "usable") return translate(lang, QT_TRANSLATE_NOOP("Report", "usable"));
  if (verdict == "refuse") return translate(lang, QT_TRANSLATE_NOOP("Report", "refused"));
  if (verdict == "truth") {
    return translate(lang, QT_TRANSLATE_NOOP("Report", "true calibration (simulated session)"));
  }
  return translate(lang, QT_TRANSLATE_NOOP("Report", "verdict not stated"));
}

Built build(const protocols::ProtocolOutcome& o, const ReportFacts& f, const ReportOptions& opt) {
  const Language lang = opt.language;
  const QLocale locale = localeOf(lang);
  // (Not named tr: lupdate would take it for QObject::tr and skip the markers inside.)
  auto say = [lang](const char* s) { return translate(lang, s); };
  const std::string protocol(protocols::protocolName(o.protocol));
  Built b;
  QString h;
  h += QStringLiteral("<html><head><meta charset=\"utf-8\"><title>%1</title>"
                      "<style>body{font-family:sans-serif;font-size:9pt;color:#222;}"
                      "h1{font-size:15pt;margin:0;} h2{font-size:10.5pt;margin:6px 0 3px 0;}"
                      "td{font-size:8.5pt;} th{font-size:7.5pt;background-color:#eeeeee;}"
                      ".muted{color:#666666;} .warn{color:#a05a00;}</style></head><body>")
           .arg(esc(say(QT_TRANSLATE_NOOP("Report", "Coach's report"))));
  h += QStringLiteral("<h1>%1 — %2</h1>")
           .arg(esc(say(QT_TRANSLATE_NOOP("Report", "Coach's report"))),
                esc(label(lang, kTitles, protocol)));

  // The session's facts, two columns of label: value.
  const QString none = say(QT_TRANSLATE_NOOP("Report", "not given"));
  const QString unknown = say(QT_TRANSLATE_NOOP("Report", "unknown"));
  QString calibration = f.calibration_file.empty()
                            ? say(QT_TRANSLATE_NOOP("Report", "none (readings used as they are)"))
                            : QString::fromStdString(f.calibration_file) + QStringLiteral(" — ") +
                                  verdictText(lang, f.calibration_verdict);
  auto fact = [&](const char* name, const QString& value) {
    return QStringLiteral("<td class=\"muted\">%1</td><td><b>%2</b></td>")
        .arg(esc(say(name)), esc(value));
  };
  h += QStringLiteral("<table cellspacing=\"0\" cellpadding=\"2\" width=\"100%\">");
  h += QStringLiteral("<tr>") +
       fact(QT_TRANSLATE_NOOP("Report", "Athlete"),
            f.athlete.empty() ? none : QString::fromStdString(f.athlete)) +
       fact(QT_TRANSLATE_NOOP("Report", "Date"),
            f.date.empty() ? unknown : QString::fromStdString(f.date)) +
       QStringLiteral("</tr><tr>") +
       fact(QT_TRANSLATE_NOOP("Report", "Session"), QString::fromStdString(f.session_file)) +
       fact(QT_TRANSLATE_NOOP("Report", "Sensor"),
            f.sensor.empty() ? unknown : QString::fromStdString(f.sensor)) +
       QStringLiteral("</tr><tr>") + fact(QT_TRANSLATE_NOOP("Report", "Calibration"), calibration) +
       fact(QT_TRANSLATE_NOOP("Report", "Software"), QString::fromStdString(f.software)) +
       QStringLiteral("</tr></table>");

  // Key figures.
  h += QStringLiteral("<h2>%1</h2><table cellspacing=\"0\" cellpadding=\"4\"><tr>")
           .arg(esc(say(QT_TRANSLATE_NOOP("Report", "Key figures"))));
  int shown = 0;
  for (const protocols::SummaryValue& s : o.summary) {
    if (shown == 6) {
      h += QStringLiteral("</tr><tr>");
      shown = 0;
    }
    const bool integer = s.unit.empty();
    h += QStringLiteral("<td style=\"background-color:#f3f6fa;\"><span class=\"muted\">%1</span>"
                        "<br/><b style=\"font-size:11pt;\">%2</b> %3</td><td width=\"6\"></td>")
             .arg(esc(label(lang, kSummaryLabels, s.key)),
                  esc(formatValue(locale, s.value, s.unit, integer)), esc(unitText(s.unit)));
    ++shown;
  }
  h += QStringLiteral("</tr></table>");

  // Plots (at most three).
  const std::size_t plots = std::min<std::size_t>(o.plots.size(), 3);
  for (std::size_t k = 0; k < plots; ++k) {
    const protocols::Plot& p = o.plots[k];
    PlotLabels pl;
    pl.title = label(lang, kPlotTitles, p.key);
    pl.time_axis = say(QT_TRANSLATE_NOOP("Report", "Time (s)"));
    pl.value_axis = QString::fromStdString(p.unit);
    for (const auto& s : p.series) pl.series << label(lang, kSeriesLabels, s.name);
    for (const auto& s : p.spans) pl.spans << label(lang, kSpanLabels, s.label);
    pl.locale = locale;
    const int height = plots == 3 ? opt.plot_height_px * 4 / 5 : opt.plot_height_px;
    b.images.push_back(drawPlot(p, pl, opt.plot_width_px, height));
    const int shown_width = static_cast<int>(kLayoutWidthPx) - 12;
    h += QStringLiteral("<p style=\"margin:4px 0 0 0;\"><img src=\"plot%1.png\" width=\"%2\" "
                        "height=\"%3\"/></p>")
             .arg(k)
             .arg(shown_width)
             .arg(shown_width * height / opt.plot_width_px);
  }

  // The table.
  const protocols::ProtocolTable& t = o.table;
  const auto wanted = pageColumns().count(t.item_key) ? pageColumns().at(t.item_key)
                                                      : std::vector<std::string>{};
  std::vector<std::size_t> cols;
  for (const std::string& key : wanted) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (t.columns[c].key == key) cols.push_back(c);
    }
  }
  h += QStringLiteral("<h2>%1</h2>").arg(esc(label(lang, kSummaryLabels, t.item_key)));
  h += QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" width=\"100%\" "
                      "style=\"border-color:#cccccc;border-collapse:collapse;\"><tr>");
  for (std::size_t c : cols) {
    const std::string& unit = t.columns[c].unit;
    h += QStringLiteral("<th>%1%2</th>")
             .arg(esc(label(lang, kColumnLabels, t.columns[c].key)),
                  unit.empty() ? QString()
                               : QStringLiteral("<br/><span class=\"muted\">%1</span>")
                                     .arg(esc(QString::fromStdString(unit))));
  }
  h += QStringLiteral("</tr>");
  const QString yes = say(QT_TRANSLATE_NOOP("Report", "yes"));
  const QString no = say(QT_TRANSLATE_NOOP("Report", "no"));
  const std::size_t rows = std::min<std::size_t>(t.rows.size(), opt.max_rows);
  for (std::size_t r = 0; r < rows; ++r) {
    h += QStringLiteral("<tr>");
    for (std::size_t c : cols) {
      const protocols::TableColumn& col = t.columns[c];
      const double x = t.rows[r][c];
      QString cell;
      if (col.kind == protocols::ColumnKind::kBoolean && std::isfinite(x)) {
        cell = x != 0.0 ? yes : QStringLiteral("<b style=\"color:#c0392b;\">%1</b>").arg(no);
      } else {
        cell = esc(formatValue(locale, x, col.unit, col.kind == protocols::ColumnKind::kInteger));
      }
      h += QStringLiteral("<td align=\"right\">%1</td>").arg(cell);
    }
    h += QStringLiteral("</tr>");
  }
  h += QStringLiteral("</table>");
  if (t.rows.empty()) {
    h += QStringLiteral("<p class=\"warn\">%1</p>")
             .arg(esc(say(QT_TRANSLATE_NOOP("Report", "Nothing found in this session."))));
  }
  if (t.rows.size() > rows) {
    h += QStringLiteral("<p class=\"muted\">%1</p>")
             .arg(esc(say(QT_TRANSLATE_NOOP("Report", "%1 more rows in the table file (geste protocol -o TABLE.csv).")).arg(t.rows.size() - rows)));
  }
  if (o.protocol == protocols::Protocol::kArchery && o.json.contains("smoothness")) {
    h += QStringLiteral("<p class=\"muted\">%1</p>")
             .arg(esc(say(QT_TRANSLATE_NOOP("Report", "Smoothness: the jerk RMS over the last %1 s of the draw, lower is smoother; a draw is smooth up to %2 m/s³."))
                          .arg(locale.toString(o.json["smoothness"]["window_s"].get<double>(), 'f', 1),
                               locale.toString(o.json["smoothness"]["max_smooth_mps3"].get<double>(), 'f', 0))));
  }
  if (!o.warnings.empty()) {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(say(QT_TRANSLATE_NOOP("Report", "Warnings"))));
    for (const std::string& w : o.warnings) {
      h += QStringLiteral("<p class=\"warn\" style=\"margin:0;\">• %1</p>")
               .arg(esc(QString::fromStdString(renderNeutral(w))));
    }
  }
  h += QStringLiteral("<p class=\"muted\" style=\"margin-top:8px;\">%1</p></body></html>")
           .arg(esc(say(QT_TRANSLATE_NOOP("Report", "Made by %1 on %2."))
                        .arg(QString::fromStdString(f.software),
                             locale.toString(QDateTime::currentDateTime(), QLocale::ShortFormat))));
  b.html = h;
  return b;
}

}  // namespace

Result<Language> parseLanguage(const std::string& code) {
  if (code == "en") return Language::kEnglish;
  if (code == "fr") return Language::kFrench;
  return Error::usage("unknown language \"" + code + "\" (expected en or fr)");
}

QString translate(Language language, const char* source) {
  if (language == Language::kEnglish) return QString::fromUtf8(source);
  static std::once_flag once;
  static std::unique_ptr<QTranslator> french;
  std::call_once(once, [] {
    auto t = std::make_unique<QTranslator>();
    if (t->load(QStringLiteral(":/i18n/geste_report_fr.qm"))) french = std::move(t);
  });
  if (french) {
    const QString text = french->translate("Report", source);
    if (!text.isEmpty()) return text;
  }
  return QString::fromUtf8(source);
}

ReportFacts factsFrom(const Session& session, const std::optional<Calibration>& calibration,
                      const std::string& session_file, const std::string& calibration_file,
                      const std::string& profile_name) {
  ReportFacts f;
  f.session_file = session_file;
  f.calibration_file = calibration_file;
  f.software = std::string("geste ") + kVersion;
  std::string date, time;
  for (const auto& [key, value] : session.metadata) {
    if (key == "Date" && date.empty()) date = value;
    if ((key == "Start Time" || key == "Time") && time.empty()) time = value;
  }
  f.date = date.empty() ? std::string() : (time.empty() ? date : date + " " + time);
  f.sensor = profile_name == "medallion" ? "medallion (LIS3L02AQ + HMC1023), " : profile_name + ", ";
  char rate[64];
  std::snprintf(rate, sizeof rate, "%g Hz", 1.0 / std::max(1e-12, session.time.meanStepS()));
  f.sensor += rate;
  if (calibration) {
    auto verdictIn = [](const ExtraJson& extra) -> std::string {
      for (const auto& [k, v] : extra) {
        if (k == "verdict" && v.size() >= 2 && v.front() == '"') return v.substr(1, v.size() - 2);
      }
      return {};
    };
    f.calibration_verdict = verdictIn(calibration->extra);
    if (f.calibration_verdict.empty() && calibration->accelerometer &&
        calibration->accelerometer->method == CalibrationMethod::kTruth) {
      f.calibration_verdict = "truth";
    }
  }
  return f;
}

void ensureGuiApplication() {
  if (QGuiApplication::instance() != nullptr) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // A command-line tool's stderr carries its own messages: Qt's debug and warning chatter
  // (an unset XDG_RUNTIME_DIR, font lookups) is dropped, its critical messages kept.
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtCriticalMsg || type == QtFatalMsg) {
      std::fprintf(stderr, "geste: Qt: %s\n", message.toLocal8Bit().constData());
    }
  });
  static int argc = 1;
  static char name[] = "geste";
  static char* argv[] = {name, nullptr};
  static QGuiApplication* app = new QGuiApplication(argc, argv);  // lives for the process
  (void)app;
}

QString reportHtml(const protocols::ProtocolOutcome& outcome, const ReportFacts& facts,
                   const ReportOptions& options) {
  Built b = build(outcome, facts, options);
  QString html = b.html;
  for (std::size_t k = 0; k < b.images.size(); ++k) {
    html.replace(QStringLiteral("src=\"plot%1.png\"").arg(k),
                 QStringLiteral("src=\"data:image/png;base64,%1\"")
                     .arg(QString::fromLatin1(pngBytes(b.images[k]).toBase64())));
  }
  return html;
}

Status writeReport(const std::string& path, const protocols::ProtocolOutcome& outcome,
                   const ReportFacts& facts, const ReportOptions& options) {
  const QString p = QString::fromStdString(path).toLower();
  const bool pdf = p.endsWith(QStringLiteral(".pdf"));
  if (!pdf && !p.endsWith(QStringLiteral(".html")) && !p.endsWith(QStringLiteral(".htm"))) {
    return Error::usage("the report's name must end in .pdf or .html, found " + quoteFound(path));
  }
  QByteArray bytes;
  if (pdf) {
    const Built b = build(outcome, facts, options);
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
      QPdfWriter writer(&buffer);
      writer.setPageSize(QPageSize(QPageSize::A4));
      writer.setPageMargins(QMarginsF(14, 12, 14, 12), QPageLayout::Millimeter);
      writer.setResolution(300);
      writer.setTitle(QStringLiteral("Geste — %1").arg(
          QString::fromStdString(std::string(protocols::protocolName(outcome.protocol)))));
      writer.setCreator(QString::fromStdString(facts.software));
      QTextDocument doc;
      for (std::size_t k = 0; k < b.images.size(); ++k) {
        doc.addResource(QTextDocument::ImageResource,
                        QUrl(QStringLiteral("plot%1.png").arg(k)), QVariant(b.images[k]));
      }
      doc.setHtml(b.html);
      // One page: the layout is kLayoutWidthPx wide (as in a browser) and scaled onto the
      // page's printable width, or smaller if it is taller than the page. QTextDocument's
      // own print() was rejected: it paginates (a long table went onto a second page).
      doc.setTextWidth(kLayoutWidthPx);
      QPainter painter(&writer);
      const QRectF page = writer.pageLayout().paintRectPixels(writer.resolution());
      const double height = doc.size().height();
      const double scale = std::min(page.width() / kLayoutWidthPx, page.height() / height);
      painter.scale(scale, scale);
      doc.drawContents(&painter);
    }
  } else {
    bytes = reportHtml(outcome, facts, options).toUtf8();
  }
  auto file = io::AtomicFile::create(path);
  if (!file) return file.error();
  if (Status s = (*file)->write(std::string_view(bytes.constData(), bytes.size())); !s) return s;
  return (*file)->commit();
}

}  // namespace geste::report
