// geste site --lat DEG --lon DEG [--alt M] [--date YYYY-MM-DD|DECIMAL_YEAR] [--json]
// The Earth references at a place and date (docs/cli.md, "geste site --json"): WGS 84 normal
// gravity and the WMM2025 field. What `--site` gives the other commands, shown to the user.

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/earth/decimal_year.h"
#include "core/earth/model_files.h"
#include "core/earth/site.h"

namespace geste::cli {
namespace {

struct SiteCommandOptions {
  double latitude_deg = 0.0;   // --lat, geodetic, positive north [deg]
  double longitude_deg = 0.0;  // --lon, positive east [deg]
  double height_m = 0.0;       // --alt, above the WGS 84 ellipsoid [m]
  std::string date;            // --date, YYYY-MM-DD or a decimal year; "" = today (UTC)
  bool json = false;           // --json
};

std::string fixed(double value, int decimals, int width = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%*.*f", width, decimals, value);
  return buf;
}

void printTable(const earth::Site& site, const earth::MagneticModel& model,
                const SiteCommandOptions& options) {
  const earth::SiteSpec& spec = *site.spec();
  const earth::MagneticElements& f = site.magneticField()->field;
  const double year = *spec.decimal_year;
  // The calendar date as typed; a decimal year is shown once, below.
  const bool calendar = options.date.size() == 10 && options.date[4] == '-';
  const std::string date =
      options.date.empty() ? "today (UTC), " : calendar ? options.date + ", " : "";
  std::cout << "Site          " << fixed(std::abs(spec.latitude_deg), 6) << "° "
            << (spec.latitude_deg >= 0 ? 'N' : 'S') << ", "
            << fixed(std::abs(spec.longitude_deg), 6) << "° " << (spec.longitude_deg >= 0 ? 'E' : 'W') << ", " << fixed(spec.height_m, 1)
            << " m above the WGS 84 ellipsoid\n"
            << "Date          " << date << "decimal year " << fixed(year, 4) << '\n'
            << "Gravity       " << fixed(site.references().gravity_mps2, 6)
            << " m/s²  (WGS 84 normal gravity)\n"
            << "Declination   " << fixed(std::abs(f.declination_deg), 3) << "°  "
            << (f.declination_deg >= 0 ? "east" : "west") << " of true north\n"
            << "Inclination   " << fixed(std::abs(f.inclination_deg), 3) << "°  "
            << (f.inclination_deg >= 0 ? "below" : "above") << " the horizontal\n"
            << "Total field   " << fixed(f.total_nT, 1, 9) << " nT\n"
            << "  north       " << fixed(f.north_nT, 1, 9) << " nT\n"
            << "  east        " << fixed(f.east_nT, 1, 9) << " nT\n"
            << "  down        " << fixed(f.down_nT, 1, 9) << " nT\n"
            << "  horizontal  " << fixed(f.horizontal_nT, 1, 9) << " nT\n"
            << "Model         " << model.name() << " (valid " << fixed(model.validFromYear(), 1)
            << " to " << fixed(model.validUntilYear(), 1) << ")\n";
}

int runSite(const SiteCommandOptions& options) {
  earth::SiteSpec spec;
  spec.latitude_deg = options.latitude_deg;
  spec.longitude_deg = options.longitude_deg;
  spec.height_m = options.height_m;
  if (!options.date.empty()) {
    auto year = earth::parseDecimalYear(options.date);
    if (!year) return reportError(Error::usage("--date: " + year.error().message));
    spec.decimal_year = *year;
  }
  std::string why;
  if (!spec.isValid(&why)) return reportError(Error::usage(why));
  auto model = earth::loadShippedMagneticModel();
  if (!model) return reportError(model.error());
  auto site = earth::Site::at(spec, *model);
  if (!site) return reportError(site.error());

  if (!options.json) {
    printTable(*site, *model, options);
    return kExitOk;
  }
  const earth::MagneticElements& f = site->magneticField()->field;
  // ordered_json: the keys in docs/cli.md's order, then the additions (inputs echoed, so a
  // script that defaulted the date knows which one was used).
  nlohmann::ordered_json out;
  out["gravity_mps2"] = site->references().gravity_mps2;
  out["declination_deg"] = f.declination_deg;
  out["inclination_deg"] = f.inclination_deg;
  out["total_intensity_nT"] = f.total_nT;
  out["north_nT"] = f.north_nT;
  out["east_nT"] = f.east_nT;
  out["down_nT"] = f.down_nT;
  out["model"] = model->name();
  out["horizontal_intensity_nT"] = f.horizontal_nT;
  out["latitude_deg"] = spec.latitude_deg;
  out["longitude_deg"] = spec.longitude_deg;
  out["height_m"] = spec.height_m;
  out["decimal_year"] = *site->spec()->decimal_year;
  std::cout << out.dump(2) << '\n';
  return kExitOk;
}

}  // namespace

void registerSiteCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<SiteCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "site", "Earth references at a place and date: WGS 84 normal gravity and the WMM2025 "
              "magnetic field (declination, inclination, intensity)");
  command->add_option("--lat", options->latitude_deg, "geodetic latitude [deg], positive north")
      ->required()
      ->check(CLI::Range(-90.0, 90.0));
  command->add_option("--lon", options->longitude_deg, "longitude [deg], positive east")
      ->required()
      ->check(CLI::Range(-360.0, 360.0));
  command->add_option("--alt", options->height_m,
                      "height above the WGS 84 ellipsoid [m] (not above sea level; default 0)")
      ->check(CLI::Range(earth::MagneticModel::kMinHeight_m, earth::MagneticModel::kMaxHeight_m));
  command->add_option("--date", options->date,
                      "date of the field: YYYY-MM-DD or a decimal year such as 2027.5 "
                      "(default: today, UTC); WMM2025 covers 2025.0 to 2030.0");
  command->add_flag("--json", options->json, "print one JSON object (docs/cli.md)");
  command->callback([options, &exit_status] { exit_status = runSite(*options); });
}

}  // namespace geste::cli
