// The NI-DAQmx source against a fake libnidaqmx.so the tests build (fake_nidaqmx/), loaded by
// absolute path and adopted: the device list, the task it sets up (RSE ±10 V, continuous clock
// coerced to the 20 MHz timebase), reads grouped by scan (the values checked against the
// simulator the fake serves, so a by-channel read would fail), the buffer overflow -200279
// (restart, the loss counted), the device lost -201003, a reserved device -50103, wrong names
// and channels with NI's extended error text. And the loader's rule: the library only from a
// root-owned system directory, never from the working directory or a writable one.

#include "acquisition/nidaqmx_source.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "acquisition/acquisition.h"
#include "core/sim/sample_stream.h"

namespace geste::acq {
namespace {

namespace fs = std::filesystem;
using daqmx::NiDaqmxLibrary;

struct Fake {
  void* handle = nullptr;
  std::shared_ptr<const NiDaqmxLibrary> lib;
  void (*reset)() = nullptr;
  void (*set)(const char*, double) = nullptr;
  double (*get)(const char*) = nullptr;
};

const Fake& fake() {
  static const Fake f = [] {
    Fake x;
    x.handle = ::dlopen(FAKE_NIDAQMX_PATH, RTLD_NOW | RTLD_LOCAL);
    EXPECT_NE(x.handle, nullptr) << ::dlerror();
    auto lib = NiDaqmxLibrary::adopt(x.handle, FAKE_NIDAQMX_PATH);
    EXPECT_TRUE(lib) << (lib ? "" : lib.error().message);
    x.lib = *lib;
    x.reset = reinterpret_cast<void (*)()>(::dlsym(x.handle, "GesteFakeDaqmx_Reset"));
    x.set =
        reinterpret_cast<void (*)(const char*, double)>(::dlsym(x.handle, "GesteFakeDaqmx_Set"));
    x.get = reinterpret_cast<double (*)(const char*)>(::dlsym(x.handle, "GesteFakeDaqmx_Get"));
    return x;
  }();
  return f;
}

class NiDaqmxSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(fake().handle, nullptr);
    fake().reset();
  }
  std::unique_ptr<NiDaqmxSource> opened(const std::string& device = "Dev1") {
    NiDaqmxSourceOptions o;
    o.device = device;
    auto s = std::make_unique<NiDaqmxSource>(fake().lib, o);
    const Status ok = s->open();
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
    return s;
  }
};

struct Collected {
  std::vector<std::vector<double>> scans;  // by index, NaN rows for the lost ones
  std::vector<Event> events;
  std::optional<Event> final;
};

Collected readScans(Source& s, std::size_t count) {
  Collected out;
  Block b;
  Event e;
  int idle = 0;
  while (out.scans.size() < count && idle < 500) {
    const ReadStatus r = s.read(b, e, std::chrono::milliseconds(20));
    if (r == ReadStatus::kTimeout) {
      ++idle;
      continue;
    }
    idle = 0;
    if (r == ReadStatus::kEvent) {
      if (isFinal(e.kind)) {
        out.final = e;
        break;
      }
      out.events.push_back(e);
      continue;
    }
    EXPECT_GE(b.first_sample_index, out.scans.size());
    out.scans.resize(b.first_sample_index, std::vector<double>(b.channels, std::nan("")));
    for (std::uint32_t i = 0; i < b.scans; ++i) {
      out.scans.emplace_back(b.volts.begin() + i * b.channels,
                             b.volts.begin() + (i + 1) * b.channels);
    }
  }
  return out;
}

TEST_F(NiDaqmxSourceTest, ListsTheDevices) {
  fake().set("devices", 2);
  auto devices = NiDaqmxSource::listDevices(*fake().lib);
  ASSERT_TRUE(devices) << devices.error().message;
  ASSERT_EQ(devices->size(), 2u);
  EXPECT_EQ((*devices)[0].id, "Dev1");
  EXPECT_EQ((*devices)[0].model, "NI USB-6259 (BNC)");
  EXPECT_EQ((*devices)[0].serial_number, "1A2B3C4D");
  EXPECT_EQ((*devices)[0].physical_channels.size(), 32u);
  EXPECT_EQ((*devices)[0].physical_channels[3], "Dev1/ai3");
  EXPECT_EQ((*devices)[1].model, "NI USB-6009");
}

TEST_F(NiDaqmxSourceTest, StreamsByScanTheSimulatorsVoltages) {
  auto s = opened();
  auto applied = s->configure(AcquisitionConfig::medallion(1000.0));
  ASSERT_TRUE(applied) << applied.error().message;
  EXPECT_DOUBLE_EQ(applied->rate_hz, 1000.0);
  EXPECT_TRUE(applied->warnings.empty());
  ASSERT_TRUE(s->start());
  const Collected run = readScans(*s, 2000);
  ASSERT_FALSE(run.final);
  EXPECT_TRUE(run.events.empty());
  ASSERT_GE(run.scans.size(), 2000u);
  EXPECT_EQ(fake().get("fill_mode"), 1.0);  // DAQmx_Val_GroupByScanNumber
  sim::ScenarioOptions o;
  o.seed = 11;
  o.rate_hz = 1000.0;
  o.record_truth_samples = false;
  auto stream = sim::SampleStream::create(o);
  ASSERT_TRUE(stream);
  std::array<double, 7> v{};
  const double half_lsb = 20.0 / 65536.0 / 2.0;
  for (std::size_t i = 0; i < 2000; ++i) {
    stream->next(v);
    for (std::size_t c = 0; c < 7; ++c) {
      ASSERT_LE(std::fabs(run.scans[i][c] - v[c]), half_lsb * 1.0001) << i << " " << c;
    }
  }
  EXPECT_TRUE(s->stop());
  s->close();
  EXPECT_EQ(fake().get("tasks"), 0.0);  // cleared
}

TEST_F(NiDaqmxSourceTest, RateCoercedToTheTimebaseAndRanges) {
  auto s = opened();
  AcquisitionConfig c = AcquisitionConfig::medallion(333.0);
  c.channels[2].range_V = 3.0;
  c.channels[4].physical = "ai12";
  auto applied = s->configure(c);
  ASSERT_TRUE(applied) << applied.error().message;
  EXPECT_DOUBLE_EQ(applied->rate_hz, 20e6 / std::round(20e6 / 333.0));
  ASSERT_EQ(applied->warnings.size(), 1u);
  EXPECT_NE(applied->warnings[0].find("timebase"), std::string::npos);
  EXPECT_EQ(applied->ranges_V[2], 5.0);
  ASSERT_TRUE(s->start());
  const Collected run = readScans(*s, 10);
  EXPECT_EQ(run.scans[5][4], 0.0);  // ai12 is not wired to the medallion in the fake
}

TEST_F(NiDaqmxSourceTest, ErrorsCarryNisExtendedText) {
  NiDaqmxSourceOptions o;
  o.device = "Dev7";
  NiDaqmxSource missing(fake().lib, o);
  Status e = missing.open();
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("no NI device named 'Dev7' (NI-DAQmx knows: Dev1)"),
            std::string::npos)
      << e.error().message;
  auto s = opened();
  AcquisitionConfig c = AcquisitionConfig::medallion(200.0);
  c.channels[1].physical = "ai40";
  auto r = s->configure(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("DAQmx error -200170"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("ai40"), std::string::npos);
  c = AcquisitionConfig::medallion(200.0);
  c.channels[0].range_V = 20.0;
  r = s->configure(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("-200077"), std::string::npos);
  EXPECT_FALSE(nidaqmxOptionsFor("Dev1", {{"buffer", "2"}}));
  EXPECT_FALSE(nidaqmxOptionsFor("Dev1/ai0", {}));
}

TEST_F(NiDaqmxSourceTest, ReservedDeviceSaysWhatToClose) {
  fake().set("reserved", 1);
  auto s = opened();
  ASSERT_TRUE(s->configure(AcquisitionConfig::medallion(200.0)));
  Status e = s->start();
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("-50103"), std::string::npos);
  EXPECT_NE(e.error().message.find("another task or program"), std::string::npos);
}

TEST_F(NiDaqmxSourceTest, OverflowRestartsTheTaskAndCountsTheLoss) {
  fake().set("paced", 1);
  fake().set("overflow_at", 300);
  auto s = opened();
  ASSERT_TRUE(s->configure(AcquisitionConfig::medallion(2000.0)));
  ASSERT_TRUE(s->start());
  const Collected run = readScans(*s, 1200);
  ASSERT_FALSE(run.final);
  ASSERT_EQ(run.events.size(), 1u);
  const Event& o = run.events[0];
  EXPECT_EQ(o.kind, EventKind::kOverflow);
  EXPECT_EQ(o.device_code, -200279);
  EXPECT_GE(o.samples, 1u);
  EXPECT_NE(o.textView().find("host clock"), std::string_view::npos);
  EXPECT_LE(o.sample_index, 300u);
  // Nothing delivered in the lost span, the data resumes right after it.
  for (std::uint64_t i = o.sample_index; i < o.sample_index + o.samples; ++i) {
    EXPECT_TRUE(std::isnan(run.scans[i][0])) << i;
  }
  EXPECT_FALSE(std::isnan(run.scans[o.sample_index + o.samples][0]));
  EXPECT_EQ(s->restarts(), 1u);
  EXPECT_EQ(fake().get("starts"), 2.0);
}

TEST_F(NiDaqmxSourceTest, DeviceLostIsFinal) {
  fake().set("lost_at", 1500);
  auto s = opened();
  ASSERT_TRUE(s->configure(AcquisitionConfig::medallion(1000.0)));
  ASSERT_TRUE(s->start());
  const Collected run = readScans(*s, 100000);
  ASSERT_TRUE(run.final);
  EXPECT_EQ(run.final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(run.final->device_code, -201003);
  EXPECT_NE(run.final->textView().find("cannot be accessed"), std::string_view::npos);
  EXPECT_EQ(run.scans.size(), 1500u);
  Block b;
  Event e;
  EXPECT_EQ(s->read(b, e, std::chrono::milliseconds(5)), ReadStatus::kEvent);
  EXPECT_EQ(e.kind, EventKind::kDeviceLost);
}

TEST_F(NiDaqmxSourceTest, ThroughTheAcquisitionThreadPaced) {
  fake().set("paced", 1);
  fake().set("lost_at", 1000);
  auto a = Acquisition::open(std::make_unique<NiDaqmxSource>(fake().lib, NiDaqmxSourceOptions{}),
                             AcquisitionConfig::medallion(4000.0));
  ASSERT_TRUE(a) << a.error().message;
  Consumer& c = (*a)->addConsumer("test");
  ASSERT_TRUE((*a)->start());
  std::uint64_t scans = 0;
  std::optional<Event> final;
  while (!final) {
    c.waitPopWith(
        [&](const Packet& p) {
          if (p.kind == PacketKind::kBlock) {
            scans += p.block.scans;
            EXPECT_GE(p.block.device_buffer_fill, 0.0f);
          } else if (isFinal(p.event.kind)) {
            final = p.event;
          }
        },
        std::chrono::milliseconds(50));
    if (c.drained() && !final) final = (*a)->finalEvent();
  }
  (*a)->join();
  EXPECT_EQ(final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(scans, 1000u);
}

// ---------------------------------------------------------------------------------------------
// Where the library may come from.

class NiDaqmxLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("geste_nidaqmx_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(FAKE_NIDAQMX_PATH, dir_ / "libnidaqmx.so");
    cwd_ = fs::current_path();
  }
  void TearDown() override {
    fs::current_path(cwd_);
    fs::remove_all(dir_);
  }
  fs::path dir_, cwd_;
};

TEST_F(NiDaqmxLoaderTest, NeverTheWorkingDirectoryOrARelativeOne) {
  fs::current_path(dir_);
  ASSERT_TRUE(fs::exists("libnidaqmx.so"));
  auto found = daqmx::findNiDaqmx({".", "", "./", "lib", dir_.filename().string()});
  EXPECT_FALSE(found) << *found;
  EXPECT_FALSE(daqmx::vetSystemLibrary("libnidaqmx.so"));
  EXPECT_FALSE(daqmx::vetSystemLibrary("./libnidaqmx.so"));
  // The production loader, from a working directory holding a libnidaqmx.so: not loaded.
  if (!daqmx::findNiDaqmx(daqmx::systemLibraryDirectories())) {
    auto lib = NiDaqmxLibrary::loadFromSystem();
    ASSERT_FALSE(lib);
    EXPECT_EQ(lib.error().message.rfind("NI-DAQmx is not installed", 0), 0u) << lib.error().message;
    EXPECT_NE(lib.error().message.find("ni.com"), std::string::npos);
  }
}

TEST_F(NiDaqmxLoaderTest, NeverAWritableOrForeignDirectory) {
  fs::permissions(dir_, fs::perms::all);  // 0777
  auto found = daqmx::findNiDaqmx({dir_.string()});
  ASSERT_FALSE(found);
  EXPECT_NE(found.error().message.find("writable by users other than root"), std::string::npos)
      << found.error().message;
  fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  // The temporary directory itself (/tmp, sticky and world-writable) is above it.
  found = daqmx::findNiDaqmx({dir_.string()});
  ASSERT_FALSE(found);
  if (::geteuid() == 0) {
    const std::string lib = (dir_ / "libnidaqmx.so").string();
    ASSERT_EQ(::chown(lib.c_str(), 65534, 65534), 0);
    Status e = daqmx::vetSystemLibrary(lib);
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().message.find("not owned by root"), std::string::npos);
  }
}

TEST_F(NiDaqmxLoaderTest, SystemDirectoriesAreAbsoluteAndHoldLibc) {
  const auto dirs = daqmx::systemLibraryDirectories();
  ASSERT_FALSE(dirs.empty());
  Dl_info info{};
  ASSERT_NE(::dladdr(reinterpret_cast<void*>(&std::fopen), &info), 0);
  const std::string libc_dir = fs::canonical(fs::path(info.dli_fname).parent_path()).string();
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), libc_dir), dirs.end()) << libc_dir;
  for (const std::string& d : dirs) EXPECT_EQ(d[0], '/') << d;
  // libc passes the rule where the system is installed by root.
  if (::geteuid() == 0 || fs::status(info.dli_fname).permissions() != fs::perms::none) {
    const Status ok = daqmx::vetSystemLibrary(fs::canonical(info.dli_fname).string());
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
  }
}

}  // namespace
}  // namespace geste::acq
