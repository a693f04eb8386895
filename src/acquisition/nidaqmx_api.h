#pragma once
// NI-DAQmx's C API, as far as Geste uses it, loaded at run time: the documented functions'
// prototypes (NI-DAQmx C Reference), their constants and error codes, and a loader that takes
// libnidaqmx.so from the system's library directories only. Nothing of NI is needed to build.
//
// Where the library may come from: only a directory the run-time loader treats as a system one
// (/etc/ld.so.conf and its includes, the multiarch and plain lib directories), and only a file
// whose path, from the file up to /, is owned by root and writable by no one else. The library
// is then opened by that absolute path. Neither the working directory nor LD_LIBRARY_PATH is
// searched for it: a dlopen("libnidaqmx.so") would follow LD_LIBRARY_PATH, where an empty entry
// or "." means the working directory, so opening a session from a folder holding a stray
// libnidaqmx.so would run that file's code. NI's installer puts the library in
// /usr/lib/x86_64-linux-gnu, which the search covers. (The libraries NI's own library needs are
// still found by the loader as usual: LD_LIBRARY_PATH then is the user's choice for the whole
// process, as it is for libc.)
//
// There is no way to point the loader at another directory from production code: the tests
// dlopen their fake library by absolute path themselves and hand the handle to
// NiDaqmxLibrary::adopt().

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace geste::acq::daqmx {

// NIDAQmx.h's types on 64-bit Linux (int32 is 32 bits there).
using int32 = std::int32_t;
using uInt32 = std::uint32_t;
using uInt64 = std::uint64_t;
using float64 = double;
using bool32 = std::uint32_t;
using TaskHandle = void*;

// Constants (NIDAQmx.h).
inline constexpr int32 kValRse = 10083;
inline constexpr int32 kValNrse = 10078;
inline constexpr int32 kValDiff = 10106;
inline constexpr int32 kValCfgDefault = -1;
inline constexpr int32 kValVolts = 10348;
inline constexpr int32 kValRising = 10280;
inline constexpr int32 kValContSamps = 10123;
inline constexpr bool32 kValGroupByChannel = 0;
inline constexpr bool32 kValGroupByScanNumber = 1;

// Error codes (NIDAQmx.h, DAQmxError...).
inline constexpr int32 kErrorSamplesNoLongerAvailable = -200279;  // the buffer overflowed
inline constexpr int32 kErrorSamplesNotYetAvailable = -200284;    // the read timed out
inline constexpr int32 kErrorInvalidDeviceId = -200220;           // no such device
inline constexpr int32 kErrorPhysicalChanDoesNotExist = -200170;
inline constexpr int32 kErrorInvalidAttributeValue = -200077;
inline constexpr int32 kErrorDeviceRemoved = -200045;
inline constexpr int32 kErrorDevCannotBeAccessed = -201003;  // unplugged, powered off
inline constexpr int32 kErrorPalResourceReserved = -50103;   // in use by another task

// The functions Geste calls, with their documented prototypes.
struct Api {
  int32 (*CreateTask)(const char* taskName, TaskHandle* taskHandle) = nullptr;
  int32 (*CreateAIVoltageChan)(TaskHandle taskHandle, const char* physicalChannel,
                               const char* nameToAssignToChannel, int32 terminalConfig,
                               float64 minVal, float64 maxVal, int32 units,
                               const char* customScaleName) = nullptr;
  int32 (*CfgSampClkTiming)(TaskHandle taskHandle, const char* source, float64 rate,
                            int32 activeEdge, int32 sampleMode,
                            uInt64 sampsPerChanToAcquire) = nullptr;
  int32 (*CfgInputBuffer)(TaskHandle taskHandle, uInt32 numSampsPerChan) = nullptr;
  int32 (*GetSampClkRate)(TaskHandle taskHandle, float64* data) = nullptr;
  int32 (*StartTask)(TaskHandle taskHandle) = nullptr;
  int32 (*ReadAnalogF64)(TaskHandle taskHandle, int32 numSampsPerChan, float64 timeout,
                         bool32 fillMode, float64* readArray, uInt32 arraySizeInSamps,
                         int32* sampsPerChanRead, bool32* reserved) = nullptr;
  int32 (*GetReadAvailSampPerChan)(TaskHandle taskHandle, uInt32* data) = nullptr;
  int32 (*StopTask)(TaskHandle taskHandle) = nullptr;
  int32 (*ClearTask)(TaskHandle taskHandle) = nullptr;
  int32 (*GetExtendedErrorInfo)(char* errorString, uInt32 bufferSize) = nullptr;
  int32 (*GetSysDevNames)(char* data, uInt32 bufferSize) = nullptr;
  int32 (*GetDevProductType)(const char* device, char* data, uInt32 bufferSize) = nullptr;
  int32 (*GetDevSerialNum)(const char* device, uInt32* data) = nullptr;
  int32 (*GetDevAIPhysicalChans)(const char* device, char* data, uInt32 bufferSize) = nullptr;
};

class NiDaqmxLibrary {
 public:
  // The system's libnidaqmx.so (see the file comment), or an Error saying how to install it.
  static Result<std::shared_ptr<const NiDaqmxLibrary>> loadFromSystem();
  // A library already opened by the caller (the tests' fake, opened by absolute path): resolves
  // the functions. `path` is for messages. The handle stays open for the process's life (NI's
  // library is not meant to be unloaded).
  static Result<std::shared_ptr<const NiDaqmxLibrary>> adopt(void* handle, std::string path);

  const Api& api() const { return api_; }
  const std::string& path() const { return path_; }
  // "DAQmx error -200279: <the extended error info>".
  std::string errorText(int32 code) const;
  // A DAQmx string getter's result (asks for the size first, as the C Reference says).
  Result<std::string> getString(int32 (*getter)(char*, uInt32)) const;
  Result<std::string> getDeviceString(int32 (*getter)(const char*, char*, uInt32),
                                      const std::string& device) const;

 private:
  Api api_;
  std::string path_;
};

// The library directories the run-time loader trusts (ld.so.conf with its includes, the
// directory libc itself was loaded from, /lib, /usr/lib and their 64/multiarch forms),
// absolute and canonical, without duplicates.
std::vector<std::string> systemLibraryDirectories();
// Ok when `path` may be loaded as a system library: absolute, no ".." or symlink games left
// after canonicalisation, a regular file, and the file and every directory above it owned by
// root and not writable by group or others. The Error says which rule failed.
Status vetSystemLibrary(const std::string& path);
// The first of libnidaqmx.so.1, libnidaqmx.so in `dirs` that passes vetSystemLibrary. Relative
// directories are skipped (never resolved against the working directory). The Error lists what
// was refused and why, or says nothing was found.
Result<std::string> findNiDaqmx(const std::vector<std::string>& dirs);

// What a user reads when NI-DAQmx is not there.
std::string notInstalledMessage(const std::string& detail);

}  // namespace geste::acq::daqmx
