#include "core/io/hdf5/broad_reader.h"

#include <H5Cpp.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace geste::io {
namespace {

// A 2-D (or 1-D) dataset read as doubles, row-major; HDF5 converts the stored type.
struct Table {
  std::vector<double> values;
  hsize_t rows = 0;
  hsize_t cols = 0;
};

Result<Table> readTable(const H5::H5File& file, const std::string& path, const char* name,
                        hsize_t want_cols, bool required, bool* present) {
  *present = false;
  if (!H5Lexists(file.getId(), name, H5P_DEFAULT)) {
    if (!required) return Table{};
    return Error::io(path, std::string("no dataset '") + name +
                               "' (a BROAD trial has imu_acc, imu_gyr, imu_mag, opt_quat and "
                               "movement)");
  }
  H5::DataSet ds = file.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  const int rank = space.getSimpleExtentNdims();
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2) {
    return Error::io(path, std::string("dataset '") + name + "' has " + std::to_string(rank) +
                               " dimensions, expected " + (want_cols == 1 ? "1" : "2"));
  }
  space.getSimpleExtentDims(dims);
  Table t;
  t.rows = dims[0];
  t.cols = rank == 2 ? dims[1] : 1;
  if (t.cols != want_cols) {
    return Error::io(path, std::string("dataset '") + name + "' has " + std::to_string(t.cols) +
                               " columns, expected " + std::to_string(want_cols));
  }
  const H5T_class_t cls = ds.getTypeClass();
  if (cls != H5T_FLOAT && cls != H5T_INTEGER && cls != H5T_ENUM) {
    return Error::io(path, std::string("dataset '") + name + "' is not numeric");
  }
  t.values.resize(t.rows * t.cols);
  if (!t.values.empty()) ds.read(t.values.data(), H5::PredType::NATIVE_DOUBLE);
  *present = true;
  return t;
}

std::vector<std::array<double, 3>> rows3(const Table& t) {
  std::vector<std::array<double, 3>> out(t.rows);
  for (hsize_t i = 0; i < t.rows; ++i) out[i] = {t.values[3 * i], t.values[3 * i + 1], t.values[3 * i + 2]};
  return out;
}

}  // namespace

Session sessionFromBroadTrial(const BroadTrial& trial) {
  Session s;
  s.source_path = trial.imu.source_path;
  s.format = "hdf5";
  const std::size_t n = trial.imu.size();
  s.time = TimeBase::uniform(trial.imu.sample_rate_hz, 0.0, n);
  auto add = [&](const char* prefix, const char* unit, const std::vector<std::array<double, 3>>& v) {
    for (int c = 0; c < 3; ++c) {
      Channel ch;
      ch.name = std::string(prefix) + "xyz"[c];
      ch.unit = unit;
      ch.values.resize(n);
      for (std::size_t i = 0; i < n; ++i) ch.values[i] = v[i][c];
      s.channels.push_back(std::move(ch));
    }
  };
  add("a", "m/s^2", trial.imu.acc_mps2);
  add("g", "rad/s", trial.imu.gyr_rps);
  if (trial.imu.hasMagnetometer()) add("h", "uT", trial.imu.mag);
  if (!trial.info.empty()) s.metadata.emplace_back("info", trial.info);
  return s;
}

bool looksLikeHdf5(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  static constexpr char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  return in.gcount() == 8 && std::equal(sig, sig + 8, kSignature);
}

Result<BroadTrial> readBroadTrial(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return Error::io(path, "cannot open the file");
  }
  if (!looksLikeHdf5(path)) return Error::io(path, "not an HDF5 file (no HDF5 signature)");
  H5::Exception::dontPrint();
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    BroadTrial trial;
    trial.imu.source_path = path;

    if (!file.attrExists("sampling_rate")) {
      return Error::io(path, "no root attribute 'sampling_rate' (the sample rate in Hz)");
    }
    {
      H5::Attribute a = file.openAttribute("sampling_rate");
      double rate = 0.0;
      a.read(H5::PredType::NATIVE_DOUBLE, &rate);
      if (!(std::isfinite(rate) && rate > 0.0)) {
        std::ostringstream os;
        os << "attribute 'sampling_rate' must be a rate > 0 Hz, found " << rate;
        return Error::io(path, os.str());
      }
      trial.imu.sample_rate_hz = rate;
    }
    if (file.attrExists("info")) {
      H5::Attribute a = file.openAttribute("info");
      H5::StrType type = a.getStrType();
      a.read(type, trial.info);
    }

    bool present = false;
    auto acc = readTable(file, path, "imu_acc", 3, true, &present);
    if (!acc) return acc.error();
    auto gyr = readTable(file, path, "imu_gyr", 3, true, &present);
    if (!gyr) return gyr.error();
    auto mag = readTable(file, path, "imu_mag", 3, false, &present);
    if (!mag) return mag.error();
    const bool has_mag = present;
    auto quat = readTable(file, path, "opt_quat", 4, true, &present);
    if (!quat) return quat.error();
    auto pos = readTable(file, path, "opt_pos", 3, false, &present);
    if (!pos) return pos.error();
    const bool has_pos = present;
    auto movement = readTable(file, path, "movement", 1, true, &present);
    if (!movement) return movement.error();

    const hsize_t n = gyr->rows;
    auto checkRows = [&](const Table& t, const char* name) -> Status {
      if (t.rows == n) return {};
      return Error::io(path, std::string("dataset '") + name + "' has " + std::to_string(t.rows) +
                                 " rows, imu_gyr has " + std::to_string(n));
    };
    for (auto [t, name] : {std::pair{&*acc, "imu_acc"}, std::pair{&*quat, "opt_quat"},
                           std::pair{&*movement, "movement"}}) {
      if (auto s = checkRows(*t, name); !s) return s.error();
    }
    if (has_mag) {
      if (auto s = checkRows(*mag, "imu_mag"); !s) return s.error();
    }
    if (has_pos) {
      if (auto s = checkRows(*pos, "opt_pos"); !s) return s.error();
    }
    if (n == 0) return Error::io(path, "the trial has no sample");

    trial.imu.gyr_rps = rows3(*gyr);
    trial.imu.acc_mps2 = rows3(*acc);
    if (has_mag) trial.imu.mag = rows3(*mag);
    if (has_pos) trial.opt_pos_m = rows3(*pos);
    for (hsize_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(trial.imu.gyr_rps[i][c]) || !std::isfinite(trial.imu.acc_mps2[i][c]) ||
            (has_mag && !std::isfinite(trial.imu.mag[i][c]))) {
          return Error::io(path, "IMU sample " + std::to_string(i) +
                                     " is not a finite number (the filters need every sample)");
        }
      }
    }
    trial.opt_quat_enu.resize(n);
    for (hsize_t i = 0; i < n; ++i) {
      trial.opt_quat_enu[i] = {quat->values[4 * i], quat->values[4 * i + 1],
                               quat->values[4 * i + 2], quat->values[4 * i + 3]};
    }
    trial.movement.resize(n);
    for (hsize_t i = 0; i < n; ++i) trial.movement[i] = movement->values[i] != 0.0 ? 1 : 0;
    trial.imu.time_s.resize(n);
    for (hsize_t i = 0; i < n; ++i) trial.imu.time_s[i] = static_cast<double>(i) / trial.imu.sample_rate_hz;
    return trial;
  } catch (const H5::Exception& e) {
    return Error::io(path, "HDF5: " + e.getDetailMsg());
  }
}

}  // namespace geste::io
