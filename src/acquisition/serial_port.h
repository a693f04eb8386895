#pragma once
// A serial port opened raw through POSIX termios (a USB-CDC board's /dev/ttyACM*, a USB-UART
// bridge's /dev/ttyUSB*, a pseudo-terminal in the tests), and the list of the ports present.
// The list is what the machine shows (/dev/serial/by-id, /dev/ttyUSB*, /dev/ttyACM*): Geste
// never picks a port by itself, the user names one.
//
// termios rather than QtSerialPort: the acquisition library has no Qt (the CLI and its tests
// stay free of it), and a raw read with a timeout is a dozen lines of POSIX.

#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace geste::acq {

struct SerialPortInfo {
  std::string path;         // the device node, "/dev/ttyACM0"
  std::string stable_path;  // its /dev/serial/by-id link when there is one (survives replugs)
};

// The serial ports present now: every /dev/serial/by-id link (with the node it points to),
// then any /dev/ttyUSB* and /dev/ttyACM* not already listed. Sorted, nothing guessed.
std::vector<SerialPortInfo> listSerialPorts();

// The baud rates termios names (the board's UART must match; USB-CDC ignores it).
bool isSupportedBaud(int baud);

enum class SerialReadStatus : std::uint8_t { kData, kTimeout, kHangup, kError };
struct SerialRead {
  SerialReadStatus status = SerialReadStatus::kTimeout;
  std::size_t bytes = 0;
  std::string message;  // for kHangup / kError
};

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `path` raw (8N1, no flow control, no echo, no line discipline), at `baud`, and
  // takes it exclusively (TIOCEXCL: a second open fails, root aside). Errors name the port and
  // say what to do (permissions: the dialout group).
  static Result<SerialPort> open(const std::string& path, int baud);

  // Waits up to `timeout` for bytes and reads what is there (at most data.size()).
  SerialRead read(std::span<std::uint8_t> data, std::chrono::milliseconds timeout);
  // Discards what the port has received and not yet been read.
  void flushInput();
  bool isOpen() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  void close();

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace geste::acq
