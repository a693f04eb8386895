#include "test_support.h"

#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <QApplication>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "core/common/math_types.h"

namespace geste::app::test {

Session medallionSession(std::size_t rows, double rate_hz, std::uint32_t seed, double start_s) {
  std::mt19937 prng(seed);
  std::normal_distribution<double> noise(0.0, 1e-3);
  Session s;
  s.format = "simulated";
  s.time = TimeBase::uniform(rate_hz, start_s, rows);
  s.time_column = true;
  const double levels[7] = {2.50, 2.45, 2.85, 2.10, 2.60, 2.90, 5.0};
  const double swing[7] = {0.30, 0.25, 0.20, 0.35, 0.30, 0.25, 0.0};
  for (std::size_t k = 0; k < 7; ++k) {
    // Built, not assigned: GCC 12 warns falsely (-Wrestrict, PR 105329) on `unit = "V"`.
    Channel c{
        .name = std::string(kMedallionChannels[k]), .unit = "V", .source_name = {}, .values = {}};
    c.values.resize(rows);
    const double phase = 0.7 * static_cast<double>(k);
    for (std::size_t i = 0; i < rows; ++i) {
      const double t = static_cast<double>(i) / rate_hz;
      c.values[i] =
          levels[k] +
          swing[k] * std::sin(2.0 * kPi * 0.2 * t + phase) * std::sin(2.0 * kPi * 0.013 * t) +
          (k == 6 ? 0.2 : 1.0) * noise(prng);
    }
    s.channels.push_back(std::move(c));
  }
  return s;
}

Session genericSession(std::size_t rows, std::size_t channels, double rate_hz, std::uint32_t seed) {
  std::mt19937 prng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Session s;
  s.format = "csv";
  s.time = TimeBase::uniform(rate_hz, 0.0, rows);
  for (std::size_t k = 0; k < channels; ++k) {
    Channel c;
    c.name = "ch" + std::to_string(k + 1);
    c.values.resize(rows);
    for (double& v : c.values) v = value(prng);
    s.channels.push_back(std::move(c));
  }
  return s;
}

SessionController::Loader fixedLoader(Session session) {
  auto shared = std::make_shared<const Session>(std::move(session));
  return [shared](const std::string& path, const io::ReadOptions& options) -> Result<Session> {
    if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
    Session copy = *shared;
    copy.source_path = path;
    return copy;
  };
}

SessionController::Loader failingLoader(Error error) {
  return [error](const std::string&, const io::ReadOptions&) -> Result<Session> { return error; };
}

SessionController::Loader slowLoader(Session session, int steps, int step_ms,
                                     std::shared_ptr<SlowLoaderProbe> probe, bool jitter) {
  auto shared = std::make_shared<const Session>(std::move(session));
  if (!probe) probe = std::make_shared<SlowLoaderProbe>();
  return [shared, steps, step_ms, probe, jitter](
             const std::string& path, const io::ReadOptions& options) -> Result<Session> {
    ++probe->calls;
    for (int i = 1; i <= steps; ++i) {
      double fraction = static_cast<double>(i) / steps;
      if (jitter && i % 3 == 0) fraction -= 0.5 / steps;
      if (!reportProgress(options.progress, fraction)) {
        probe->observed_cancel = true;
        return Error::cancelled();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
    }
    Session copy = *shared;
    copy.source_path = path;
    return copy;
  };
}

SessionController::Loader pathLoader(std::vector<std::pair<std::string, Session>> sessions) {
  auto shared =
      std::make_shared<const std::vector<std::pair<std::string, Session>>>(std::move(sessions));
  return [shared](const std::string& path, const io::ReadOptions&) -> Result<Session> {
    for (const auto& [name, session] : *shared) {
      if (path == name || (path.size() > name.size() &&
                           path.compare(path.size() - name.size(), name.size(), name) == 0 &&
                           path[path.size() - name.size() - 1] == '/')) {
        Session copy = session;
        copy.source_path = path;
        return copy;
      }
    }
    return Error::io(path, "no such file");
  };
}

QMessageBox* visibleMessageBox(const QString& object_name) {
  for (QWidget* w : QApplication::topLevelWidgets()) {
    auto* box = qobject_cast<QMessageBox*>(w);
    if (box != nullptr && box->isVisible() && box->objectName() == object_name) return box;
  }
  return nullptr;
}

bool answerUnsavedWork(QMessageBox::StandardButton button, int timeout_ms) {
  QMessageBox* box = nullptr;
  QTest::qWaitFor([&] { return (box = visibleMessageBox(QStringLiteral("unsavedWorkBox"))); },
                  timeout_ms);
  if (box == nullptr || box->button(button) == nullptr) return false;
  box->button(button)->click();
  return true;
}

void useOwnSettings() {
  static QTemporaryDir folder;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder.path());
}

int closeMessageBoxes() {
  int closed = 0;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    auto* box = qobject_cast<QMessageBox*>(w);
    if (box != nullptr && box->isVisible()) {
      box->close();
      ++closed;
    }
  }
  return closed;
}

}  // namespace geste::app::test
