#include "core/calibration/repeatability.h"
#include "core/common/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace geste::calib {

namespace {

constexpr double kSecondsPerDay = 86400.0;

const std::optional<SensorCalibration>& sensorOf(const RepeatabilityEntry& e, SensorKind kind) {
  return kind == SensorKind::kAccelerometer ? e.accelerometer : e.magnetometer;
}

ParameterStats statsOf(const std::vector<double>& v) {
  ParameterStats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  if (v.size() < 2) return s;
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return s;
}

std::optional<DriftTrend> trendOf(const std::vector<double>& t_days,
                                  const std::vector<double>& y) {
  const std::size_t n = y.size();
  if (n < 3) return std::nullopt;
  double tm = 0.0, ym = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    tm += t_days[i];
    ym += y[i];
  }
  tm /= static_cast<double>(n);
  ym /= static_cast<double>(n);
  double stt = 0.0, sty = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    stt += (t_days[i] - tm) * (t_days[i] - tm);
    sty += (t_days[i] - tm) * (y[i] - ym);
  }
  if (!(stt > 0.0)) return std::nullopt;
  DriftTrend d;
  d.slope_per_day = sty / stt;
  double rss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - (ym + d.slope_per_day * (t_days[i] - tm));
    rss += r * r;
  }
  d.slope_sigma_per_day = std::sqrt(rss / static_cast<double>(n - 2) / stt);
  d.value_at_first = ym + d.slope_per_day * (0.0 - tm);
  d.span_days = *std::max_element(t_days.begin(), t_days.end());
  d.n = n;
  return d;
}

std::string num(double x, int significant = 6) { return formatSignificant(x, significant); }

std::string pad(std::string s, std::size_t width) {
  // Column widths count bytes: the cells are ASCII.
  if (s.size() < width) s.insert(0, width - s.size(), ' ');
  return s;
}

}  // namespace

std::array<double, 6> eq3Parameters(const SensorCalibration& sensor) {
  std::array<double, 6> p{};
  for (int k = 0; k < 3; ++k) {
    if (sensor.eq3) {
      p[k] = sensor.eq3->S[k];
      p[3 + k] = sensor.eq3->O[k];
    } else {
      p[k] = sensor.model.K(k, k);
      p[3 + k] = 1.0 / sensor.model.b[k];
    }
  }
  return p;
}

RepeatabilityTable computeRepeatability(const std::vector<RepeatabilityEntry>& entries) {
  RepeatabilityTable table;
  table.calibrations = entries.size();
  table.entries = entries;
  std::vector<std::string> methods;
  for (const RepeatabilityEntry& e : entries) {
    if (std::find(methods.begin(), methods.end(), e.method) == methods.end()) {
      methods.push_back(e.method);
    }
  }
  std::optional<double> first_time;
  for (const RepeatabilityEntry& e : entries) {
    if (e.time_unix_s && (!first_time || *e.time_unix_s < *first_time)) first_time = e.time_unix_s;
  }
  for (SensorKind kind : {SensorKind::kMagnetometer, SensorKind::kAccelerometer}) {
    for (const std::string& method : methods) {
      std::array<std::vector<double>, 6> values;
      std::array<std::vector<double>, 6> dated;
      std::vector<double> days;
      for (const RepeatabilityEntry& e : entries) {
        const std::optional<SensorCalibration>& s = sensorOf(e, kind);
        if (e.method != method || !s) continue;
        const std::array<double, 6> p = eq3Parameters(*s);
        for (std::size_t k = 0; k < 6; ++k) values[k].push_back(p[k]);
        if (e.time_unix_s) {
          days.push_back((*e.time_unix_s - *first_time) / kSecondsPerDay);
          for (std::size_t k = 0; k < 6; ++k) dated[k].push_back(p[k]);
        }
      }
      if (values[0].empty()) continue;
      RepeatabilityRow row;
      row.sensor = kind;
      row.method = method;
      for (std::size_t k = 0; k < 6; ++k) row.stats[k] = statsOf(values[k]);
      table.rows.push_back(row);
      for (std::size_t k = 0; k < 6; ++k) {
        if (auto d = trendOf(days, dated[k])) {
          d->sensor = kind;
          d->method = method;
          d->parameter = k;
          d->first_unix_s = *first_time;
          table.drift.push_back(*d);
        }
      }
    }
  }
  return table;
}

std::string repeatabilityText(const RepeatabilityTable& table) {
  std::string out = "Repeatability over " + std::to_string(table.calibrations) +
                    " calibrations (mean / standard deviation)\n";
  for (SensorKind kind : {SensorKind::kMagnetometer, SensorKind::kAccelerometer}) {
    bool header = false;
    for (const RepeatabilityRow& row : table.rows) {
      if (row.sensor != kind) continue;
      if (!header) {
        out += '\n';
        out += toString(kind);
        out += '\n';
        out += pad("method", 12);
        out += pad("", 6);
        for (const char* name : kEq3ParameterNames) out += pad(name, 12);
        out += "\n";
        header = true;
      }
      out += pad(row.method, 12);
      out += pad("mean", 6);
      for (const ParameterStats& s : row.stats) out += pad(num(s.mean, 7), 12);
      out += '\n';
      out += pad("n=" + std::to_string(row.stats[0].n), 12);
      out += pad("std", 6);
      for (const ParameterStats& s : row.stats) out += pad(num(s.stddev, 4), 12);
      out += "\n";
    }
  }
  if (!table.drift.empty()) {
    out += "\nDrift (linear trend against the session dates, per day ± standard error)\n";
    for (const DriftTrend& d : table.drift) {
      out += "  " + std::string(toString(d.sensor)) + " " + d.method + " " +
             kEq3ParameterNames[d.parameter] + ": " + num(d.slope_per_day, 4) + " ± " +
             num(d.slope_sigma_per_day, 2) + " per day over " + num(d.span_days, 3) +
             " days (n = " + std::to_string(d.n) + ")\n";
    }
  }
  return out;
}

std::string repeatabilityCsv(const RepeatabilityTable& table) {
  std::string out = "sensor,method,statistic";
  for (const char* name : kEq3ParameterNames) out += std::string(",") + name;
  out += "\n";
  auto line = [&out](const std::string& sensor, const std::string& method, const char* stat,
                     const std::array<double, 6>& v) {
    out += sensor;
    out += ',';
    out += method;
    out += ',';
    out += stat;
    for (double x : v) {
      out += ',';
      if (!std::isnan(x)) out += num(x, 17);  // empty: no value
    }
    out += "\n";
  };
  for (const RepeatabilityRow& row : table.rows) {
    const std::string sensor(toString(row.sensor));
    std::array<double, 6> mean{}, sd{}, n{}, slope{}, slope_sd{};
    slope.fill(std::nan(""));
    slope_sd.fill(std::nan(""));
    for (std::size_t k = 0; k < 6; ++k) {
      mean[k] = row.stats[k].mean;
      sd[k] = row.stats[k].stddev;
      n[k] = static_cast<double>(row.stats[k].n);
    }
    bool has_drift = false;
    for (const DriftTrend& d : table.drift) {
      if (d.sensor != row.sensor || d.method != row.method) continue;
      slope[d.parameter] = d.slope_per_day;
      slope_sd[d.parameter] = d.slope_sigma_per_day;
      has_drift = true;
    }
    line(sensor, row.method, "mean", mean);
    line(sensor, row.method, "std", sd);
    line(sensor, row.method, "n", n);
    if (has_drift) {
      line(sensor, row.method, "slope_per_day", slope);
      line(sensor, row.method, "slope_sigma_per_day", slope_sd);
    }
  }
  return out;
}

std::string repeatabilityJson(const RepeatabilityTable& table) {
  using Json = nlohmann::ordered_json;
  Json out;
  out["calibrations"] = table.calibrations;
  Json rows = Json::array();
  for (const RepeatabilityRow& row : table.rows) {
    Json mean, sd;
    for (std::size_t k = 0; k < 6; ++k) {
      mean[kEq3ParameterNames[k]] = row.stats[k].mean;
      sd[kEq3ParameterNames[k]] = row.stats[k].stddev;
    }
    rows.push_back({{"sensor", toString(row.sensor)}, {"method", row.method},
                    {"n", row.stats[0].n}, {"mean", mean}, {"std", sd}});
  }
  out["table"] = rows;
  Json drift = Json::array();
  for (const DriftTrend& d : table.drift) {
    drift.push_back({{"sensor", toString(d.sensor)}, {"method", d.method},
                     {"parameter", kEq3ParameterNames[d.parameter]},
                     {"slope_per_day", d.slope_per_day},
                     {"slope_sigma_per_day", d.slope_sigma_per_day},
                     {"value_at_first", d.value_at_first}, {"span_days", d.span_days},
                     {"n", d.n}});
  }
  out["drift"] = drift;
  Json sessions = Json::array();
  for (const RepeatabilityEntry& e : table.entries) {
    Json s;
    s["label"] = e.label;
    s["time_unix_s"] = e.time_unix_s ? Json(*e.time_unix_s) : Json(nullptr);
    s["method"] = e.method;
    for (SensorKind kind : {SensorKind::kAccelerometer, SensorKind::kMagnetometer}) {
      const std::optional<SensorCalibration>& c = sensorOf(e, kind);
      if (!c) continue;
      const std::array<double, 6> p = eq3Parameters(*c);
      s[std::string(toString(kind))] = {{"S", {p[0], p[1], p[2]}}, {"O", {p[3], p[4], p[5]}}};
    }
    sessions.push_back(s);
  }
  out["sessions"] = sessions;
  return out.dump(2) + "\n";
}

}  // namespace geste::calib
