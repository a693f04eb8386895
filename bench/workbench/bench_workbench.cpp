// Workbench plotting cost on a 1-hour 1 kHz medallion session (3.6 M samples × 7 channels),
// offscreen, with the real widgets:
//   BM_PyramidBuild      the min/max pyramids of all 7 channels (done once, on the worker)
//   BM_Decimate          decimate() of all 7 channels, full range, 1600 columns
//   BM_FullRangeRedraw   what a zoom/pan costs the GUI thread: decimate + QLineSeries::replace
//                        + axes, for every chart, at a 1600-px plot width (no painting)
//   BM_FullRangeRepaint  the same plus painting the window (QWidget::grab)
//   BM_FirstPaint        show() + open() of the in-memory session to the first paint of the
//                        last chart: pyramids on the worker, charts built, laid out, painted
//   BM_ExportCsvHour     the Export dialog's standard CSV of the 7 channels of the hour
//                        (writeCurvesCsv, on the export worker; to /dev/shm, so the disk of
//                        the shared machine is not what is measured)
// Figures: docs/performance.md, "## Workbench". Run: ./build/bench/workbench/bench_workbench
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QLineSeries>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "ui/controllers/session_controller.h"
#include "ui/export/csv_export.h"
#include "ui/export/export_curves.h"
#include "ui/models/loaded_session.h"
#include "ui/models/time_window.h"
#include "ui/plot/decimation.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/time_plots_view.h"

namespace {

using namespace geste;
using namespace geste::app;

constexpr std::size_t kRows = 3'600'000;  // one hour at 1 kHz
constexpr double kRateHz = 1000.0;
constexpr int kColumns = 1600;

Session hourSession() {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 1e-3);
  Session s;
  s.format = toString(SessionFormat::kSimulated);
  s.source_path = "hour.txt";
  s.time = TimeBase::uniform(kRateHz, 0.0, kRows);
  for (std::size_t k = 0; k < kMedallionChannels.size(); ++k) {
    // Built, not assigned: GCC 12 warns falsely (-Wrestrict, PR 105329) on `unit = "V"`.
    Channel c{
        .name = std::string(kMedallionChannels[k]), .unit = "V", .source_name = {}, .values = {}};
    c.values.resize(kRows);
    for (std::size_t i = 0; i < kRows; ++i) {
      const double t = static_cast<double>(i) / kRateHz;
      c.values[i] =
          (k == 6 ? 5.0 : 2.5 + 0.3 * std::sin(0.7 * t + static_cast<double>(k))) + noise(prng);
    }
    s.channels.push_back(std::move(c));
  }
  return s;
}

const std::shared_ptr<const Session>& sharedHour() {
  static const auto session = std::make_shared<const Session>(hourSession());
  return session;
}

const std::shared_ptr<const LoadedSession>& preparedHour() {
  static const auto loaded = prepareForPlotting(sharedHour()).value();
  return loaded;
}

void BM_PyramidBuild(benchmark::State& state) {
  const Session& s = *sharedHour();
  for (auto _ : state) {
    for (const Channel& c : s.channels) benchmark::DoNotOptimize(MinMaxPyramid::build(c.values));
  }
  state.counters["samples"] = static_cast<double>(kRows * s.channels.size());
}

void BM_Decimate(benchmark::State& state) {
  const auto& loaded = preparedHour();
  const TimeRange full{0.0, loaded->session->time.at(kRows - 1)};
  QList<QPointF> points;
  for (auto _ : state) {
    for (const MinMaxPyramid& p : loaded->pyramids) {
      decimate(p, loaded->session->time, full, kColumns, &points);
      benchmark::DoNotOptimize(points.data());
    }
  }
  state.counters["points_per_channel"] = static_cast<double>(points.size());
}

// Runs the event loop for `ms` (layouts, deferred redraws).
void settle(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

// A plots view whose charts have a 1600-px plot area, shown offscreen.
struct PlotsFixture {
  TimeWindow window;
  TimePlotsView view{&window};
  PlotsFixture() {
    view.resize(kColumns + 140, 900);  // value axis and legend take ~140 px
    view.show();
    view.setSession(preparedHour());
    settle(100);
  }
};

void redrawLoop(benchmark::State& state, bool paint) {
  PlotsFixture f;
  const TimeRange full = f.window.full();
  const TimeRange almost{full.begin_s + 1.0, full.end_s};  // still every sample's worth
  bool flip = false;
  for (auto _ : state) {
    f.window.setVisible((flip = !flip) ? almost : full);
    if (paint) benchmark::DoNotOptimize(f.view.grab());
  }
  state.counters["columns"] = f.view.charts().front()->columns();
  state.counters["points"] =
      static_cast<double>(f.view.charts().front()->series().front()->count());
}

void BM_FullRangeRedraw(benchmark::State& state) { redrawLoop(state, false); }
void BM_FullRangeRepaint(benchmark::State& state) { redrawLoop(state, true); }

// Times show() + open() to the first paint event of the last chart's viewport.
class FirstPaintProbe : public QObject {
 public:
  bool painted = false;
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint) painted = true;
    return QObject::eventFilter(watched, event);
  }
};

void BM_FirstPaint(benchmark::State& state) {
  for (auto _ : state) {
    auto session = std::make_shared<Session>(*sharedHour());  // the reader's output, moved in
    Workbench workbench(
        [session](const std::string&, const io::ReadOptions&) -> Result<Session> {
          return std::move(*session);
        });
  MainWindow window(&workbench);
    window.resize(1400, 900);
    FirstPaintProbe probe;
    QObject::connect(workbench.sessions(), &SessionController::loaded, &window, [&] {
      window.views().plots->charts().back()->viewport()->installEventFilter(&probe);
    });
    QElapsedTimer clock;
    clock.start();
    window.show();
    workbench.sessions()->open(QStringLiteral("hour.txt"));
    while (!probe.painted) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    state.SetIterationTime(static_cast<double>(clock.nsecsElapsed()) * 1e-9);
  }
}

void BM_ExportCsvHour(benchmark::State& state) {
  const ExportCurves curves = ExportCurves::build(sharedHour(), nullptr);
  CsvExportRequest request;
  request.path = "/dev/shm/geste_bench_export.csv";
  request.columns = curves.standardColumns();
  for (auto _ : state) {
    if (!writeCurvesCsv(curves, request).ok()) state.SkipWithError("export failed");
  }
  std::FILE* f = std::fopen(request.path.c_str(), "rb");
  if (f != nullptr) {
    std::fseek(f, 0, SEEK_END);
    state.counters["MB"] = static_cast<double>(std::ftell(f)) / 1e6;
    std::fclose(f);
  }
  std::remove(request.path.c_str());
}

BENCHMARK(BM_PyramidBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Decimate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullRangeRedraw)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullRangeRepaint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FirstPaint)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);
BENCHMARK(BM_ExportCsvHour)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak resident memory: %.0f MB (session: %.0f MB of samples)\n",
              static_cast<double>(usage.ru_maxrss) / 1024.0,
              static_cast<double>(kRows * 7 * sizeof(double)) / 1e6);
  return 0;
}
