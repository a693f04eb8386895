#include "acquisition/nidaqmx_api.h"

#include <dlfcn.h>
#include <glob.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

namespace geste::acq::daqmx {
namespace {

namespace fs = std::filesystem;

// Reads an ld.so.conf-style file: one directory per line, '#' comments, "include GLOB" lines
// (relative globs are relative to the including file's directory). Only files that are
// themselves root-owned and not writable by others are read.
void readLdConf(const std::string& file, std::vector<std::string>& out, int depth) {
  if (depth > 8 || !vetSystemLibrary(file)) return;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    if (line.rfind("include", 0) == 0 && line.size() > 7 && (line[7] == ' ' || line[7] == '\t')) {
      std::string pattern = line.substr(line.find_first_not_of(" \t", 7));
      if (pattern.empty()) continue;
      if (pattern[0] != '/') pattern = fs::path(file).parent_path().string() + "/" + pattern;
      glob_t g{};
      if (::glob(pattern.c_str(), 0, nullptr, &g) == 0) {
        for (std::size_t i = 0; i < g.gl_pathc; ++i) readLdConf(g.gl_pathv[i], out, depth + 1);
      }
      ::globfree(&g);
    } else if (line[0] == '/') {
      out.push_back(line);
    }
  }
}

template <typename F>
bool resolve(void* handle, const char* name, F& slot, std::string& missing) {
  void* p = ::dlsym(handle, name);
  if (!p) {
    missing += (missing.empty() ? "" : ", ") + std::string(name);
    return false;
  }
  slot = reinterpret_cast<F>(p);
  return true;
}

}  // namespace

std::vector<std::string> systemLibraryDirectories() {
  std::vector<std::string> candidates;
  readLdConf("/etc/ld.so.conf", candidates, 0);
  // Where libc itself came from: the multiarch directory of this machine.
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&std::fopen), &info) != 0 && info.dli_fname &&
      info.dli_fname[0] == '/') {
    const fs::path libc_dir = fs::path(info.dli_fname).parent_path();
    candidates.push_back(libc_dir.string());
    const std::string multiarch = libc_dir.filename().string();
    candidates.push_back("/lib/" + multiarch);
    candidates.push_back("/usr/lib/" + multiarch);
  }
  for (const char* d : {"/lib64", "/usr/lib64", "/lib", "/usr/lib"}) candidates.emplace_back(d);
  std::vector<std::string> dirs;
  std::set<std::string> seen;
  for (const std::string& c : candidates) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(c, ec);
    if (ec || !fs::is_directory(canonical, ec)) continue;
    if (seen.insert(canonical.string()).second) dirs.push_back(canonical.string());
  }
  return dirs;
}

Status vetSystemLibrary(const std::string& path) {
  if (path.empty() || path[0] != '/') {
    return Error::input("'" + path + "' is not an absolute path");
  }
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec) return Error::input("'" + path + "' cannot be resolved (" + ec.message() + ")");
  struct stat st {};
  if (::stat(real.c_str(), &st) != 0) return Error::input("'" + real.string() + "' cannot be read");
  if (!S_ISREG(st.st_mode)) return Error::input("'" + real.string() + "' is not a regular file");
  for (fs::path p = real;; p = p.parent_path()) {
    struct stat s {};
    if (::lstat(p.c_str(), &s) != 0) return Error::input("'" + p.string() + "' cannot be read");
    if (s.st_uid != 0) return Error::input("'" + p.string() + "' is not owned by root");
    if ((s.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
      return Error::input("'" + p.string() + "' is writable by users other than root");
    }
    if (p == p.root_path()) break;
  }
  return {};
}

Result<std::string> findNiDaqmx(const std::vector<std::string>& dirs) {
  std::string refused;
  for (const std::string& dir : dirs) {
    if (dir.empty() || dir[0] != '/') continue;  // never the working directory
    for (const char* name : {"libnidaqmx.so.1", "libnidaqmx.so"}) {
      const std::string candidate = (fs::path(dir) / name).string();
      std::error_code ec;
      if (!fs::exists(candidate, ec)) continue;
      if (Status ok = vetSystemLibrary(candidate); !ok) {
        refused += (refused.empty() ? "" : "; ") + candidate + " refused: " + ok.error().message;
        continue;
      }
      return candidate;
    }
  }
  if (!refused.empty()) return Error::input(refused);
  return Error::input("libnidaqmx.so is in none of the system library directories");
}

std::string notInstalledMessage(const std::string& detail) {
  return "NI-DAQmx is not installed (" + detail +
         "): install NI-DAQmx for Linux from ni.com (its installer puts libnidaqmx.so in "
         "/usr/lib/x86_64-linux-gnu), then check with geste record --list-sources";
}

Result<std::shared_ptr<const NiDaqmxLibrary>> NiDaqmxLibrary::loadFromSystem() {
  auto path = findNiDaqmx(systemLibraryDirectories());
  if (!path) return Error::input(notInstalledMessage(path.error().message));
  void* handle = ::dlopen(path->c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    return Error::input(notInstalledMessage(
        *path + " cannot be loaded: " + (why ? std::string(why) : std::string("unknown"))));
  }
  return adopt(handle, *path);
}

Result<std::shared_ptr<const NiDaqmxLibrary>> NiDaqmxLibrary::adopt(void* handle,
                                                                    std::string path) {
  auto lib = std::shared_ptr<NiDaqmxLibrary>(new NiDaqmxLibrary());
  lib->path_ = std::move(path);
  Api& a = lib->api_;
  std::string missing;
  resolve(handle, "DAQmxCreateTask", a.CreateTask, missing);
  resolve(handle, "DAQmxCreateAIVoltageChan", a.CreateAIVoltageChan, missing);
  resolve(handle, "DAQmxCfgSampClkTiming", a.CfgSampClkTiming, missing);
  resolve(handle, "DAQmxCfgInputBuffer", a.CfgInputBuffer, missing);
  resolve(handle, "DAQmxGetSampClkRate", a.GetSampClkRate, missing);
  resolve(handle, "DAQmxStartTask", a.StartTask, missing);
  resolve(handle, "DAQmxReadAnalogF64", a.ReadAnalogF64, missing);
  resolve(handle, "DAQmxGetReadAvailSampPerChan", a.GetReadAvailSampPerChan, missing);
  resolve(handle, "DAQmxStopTask", a.StopTask, missing);
  resolve(handle, "DAQmxClearTask", a.ClearTask, missing);
  resolve(handle, "DAQmxGetExtendedErrorInfo", a.GetExtendedErrorInfo, missing);
  resolve(handle, "DAQmxGetSysDevNames", a.GetSysDevNames, missing);
  resolve(handle, "DAQmxGetDevProductType", a.GetDevProductType, missing);
  resolve(handle, "DAQmxGetDevSerialNum", a.GetDevSerialNum, missing);
  resolve(handle, "DAQmxGetDevAIPhysicalChans", a.GetDevAIPhysicalChans, missing);
  if (!missing.empty()) {
    return Error::input(lib->path_ + " lacks NI-DAQmx functions (" + missing +
                        "): is it NI-DAQmx (not NI-DAQmx Base), version 9 or later?");
  }
  return std::shared_ptr<const NiDaqmxLibrary>(std::move(lib));
}

std::string NiDaqmxLibrary::errorText(int32 code) const {
  std::string text = "DAQmx error " + std::to_string(code);
  const int32 size = api_.GetExtendedErrorInfo(nullptr, 0);
  if (size > 1 && size < (1 << 20)) {
    std::string info(static_cast<std::size_t>(size), '\0');
    if (api_.GetExtendedErrorInfo(info.data(), static_cast<uInt32>(size)) == 0) {
      info.resize(info.find('\0') == std::string::npos ? info.size() : info.find('\0'));
      // NI's text spans lines (the property, the task, the status code); one line here.
      std::replace(info.begin(), info.end(), '\n', ' ');
      if (!info.empty()) text += ": " + info;
    }
  }
  return text;
}

Result<std::string> NiDaqmxLibrary::getString(int32 (*getter)(char*, uInt32)) const {
  const int32 size = getter(nullptr, 0);
  if (size < 0) return Error::io("", errorText(size));
  std::string s(static_cast<std::size_t>(std::max<int32>(size, 1)), '\0');
  if (const int32 e = getter(s.data(), static_cast<uInt32>(s.size())); e < 0) {
    return Error::io("", errorText(e));
  }
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}

Result<std::string> NiDaqmxLibrary::getDeviceString(int32 (*getter)(const char*, char*, uInt32),
                                                    const std::string& device) const {
  const int32 size = getter(device.c_str(), nullptr, 0);
  if (size < 0) return Error::io("", errorText(size));
  std::string s(static_cast<std::size_t>(std::max<int32>(size, 1)), '\0');
  if (const int32 e = getter(device.c_str(), s.data(), static_cast<uInt32>(s.size())); e < 0) {
    return Error::io("", errorText(e));
  }
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}

}  // namespace geste::acq::daqmx
