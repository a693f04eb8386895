// The HDF5 reader on files written here with libhdf5: a minimal valid trial, and each way a
// file can be wrong, with the message naming what is missing.

#include "core/io/hdf5/broad_reader.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace geste::io {
namespace {

class BroadReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("geste_broad_reader_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A trial of n samples; `skip` leaves a dataset out, `acc_cols` changes imu_acc's width,
  // `quat_rows` opt_quat's length, `rate` false leaves the attribute out.
  std::string write(const std::string& name, hsize_t n, const std::string& skip = "",
                    hsize_t acc_cols = 3, hsize_t quat_rows = 0, bool rate = true) {
    const std::string path = (dir_ / name).string();
    H5::H5File f(path, H5F_ACC_TRUNC);
    auto table = [&](const char* ds, hsize_t rows, hsize_t cols, double value) {
      if (skip == ds) return;
      hsize_t dims[2] = {rows, cols};
      H5::DataSpace space(cols == 1 ? 1 : 2, dims);
      H5::DataSet d = f.createDataSet(ds, H5::PredType::NATIVE_DOUBLE, space);
      std::vector<double> v(rows * cols, value);
      d.write(v.data(), H5::PredType::NATIVE_DOUBLE);
    };
    table("imu_acc", n, acc_cols, 9.81);
    table("imu_gyr", n, 3, 0.01);
    table("imu_mag", n, 3, 40.0);
    table("opt_quat", quat_rows ? quat_rows : n, 4, 0.5);
    if (skip != "movement") {
      hsize_t dims[1] = {n};
      H5::DataSpace space(1, dims);
      H5::DataSet d = f.createDataSet("movement", H5::PredType::NATIVE_INT8, space);
      std::vector<std::int8_t> v(n, 1);
      d.write(v.data(), H5::PredType::NATIVE_INT8);
    }
    if (rate) {
      H5::Attribute a = f.createAttribute("sampling_rate", H5::PredType::NATIVE_DOUBLE,
                                          H5::DataSpace(H5S_SCALAR));
      const double r = 100.0;
      a.write(H5::PredType::NATIVE_DOUBLE, &r);
    }
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(BroadReader, ReadsAMinimalTrial) {
  auto t = readBroadTrial(write("ok.hdf5", 10));
  ASSERT_TRUE(t.ok()) << t.error().toString();
  EXPECT_EQ(t->imu.size(), 10u);
  EXPECT_DOUBLE_EQ(t->imu.sample_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(t->imu.time_s[9], 0.09);
  EXPECT_DOUBLE_EQ(t->imu.acc_mps2[3][1], 9.81);
  EXPECT_EQ(t->movement[4], 1);
  EXPECT_TRUE(t->opt_pos_m.empty());  // optional
  const Session s = sessionFromBroadTrial(*t);
  EXPECT_EQ(s.channelNames(), (std::vector<std::string>{"ax", "ay", "az", "gx", "gy", "gz", "hx",
                                                         "hy", "hz"}));
  EXPECT_EQ(s.find("gx")->unit, "rad/s");
  // No magnetometer: a 6-axis trial.
  auto six = readBroadTrial(write("six.hdf5", 10, "imu_mag"));
  ASSERT_TRUE(six.ok());
  EXPECT_FALSE(six->imu.hasMagnetometer());
}

TEST_F(BroadReader, SaysWhatIsWrong) {
  auto expectError = [](const std::string& path, const std::string& words) {
    auto t = readBroadTrial(path);
    ASSERT_FALSE(t.ok()) << path;
    EXPECT_NE(t.error().toString().find(words), std::string::npos) << t.error().toString();
    EXPECT_EQ(t.error().file, path);
  };
  expectError(write("nogyr.hdf5", 10, "imu_gyr"), "no dataset 'imu_gyr'");
  expectError(write("nomove.hdf5", 10, "movement"), "no dataset 'movement'");
  expectError(write("cols.hdf5", 10, "", 2), "'imu_acc' has 2 columns, expected 3");
  expectError(write("rows.hdf5", 10, "", 3, 7), "'opt_quat' has 7 rows, imu_gyr has 10");
  expectError(write("rate.hdf5", 10, "", 3, 0, false), "sampling_rate");
  const std::string text = (dir_ / "text.hdf5").string();
  std::ofstream(text) << "time,ax\n0,1\n";
  expectError(text, "not an HDF5 file");
  expectError((dir_ / "missing.hdf5").string(), "cannot open");
}

}  // namespace
}  // namespace geste::io
