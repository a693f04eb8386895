#include "acquisition/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <utility>

namespace geste::acq {
namespace {

speed_t speedFor(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1152000:
      return B1152000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 2500000:
      return B2500000;
    case 3000000:
      return B3000000;
    case 3500000:
      return B3500000;
    case 4000000:
      return B4000000;
    default:
      return B0;
  }
}

}  // namespace

bool isSupportedBaud(int baud) { return speedFor(baud) != B0; }

std::vector<SerialPortInfo> listSerialPorts() {
  namespace fs = std::filesystem;
  std::vector<SerialPortInfo> ports;
  std::set<std::string> nodes;
  std::error_code ec;
  const fs::path by_id = "/dev/serial/by-id";
  if (fs::is_directory(by_id, ec)) {
    for (const auto& entry : fs::directory_iterator(by_id, ec)) {
      const fs::path target = fs::canonical(entry.path(), ec);
      if (ec) continue;
      ports.push_back({target.string(), entry.path().string()});
      nodes.insert(target.string());
    }
  }
  for (const auto& entry : fs::directory_iterator("/dev", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("ttyUSB", 0) != 0 && name.rfind("ttyACM", 0) != 0) continue;
    if (nodes.insert(entry.path().string()).second) ports.push_back({entry.path().string(), ""});
  }
  std::sort(ports.begin(), ports.end(),
            [](const SerialPortInfo& a, const SerialPortInfo& b) { return a.path < b.path; });
  return ports;
}

SerialPort::~SerialPort() { close(); }

SerialPort::SerialPort(SerialPort&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)), path_(std::move(o.path_)) {}

SerialPort& SerialPort::operator=(SerialPort&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = std::exchange(o.fd_, -1);
    path_ = std::move(o.path_);
  }
  return *this;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Result<SerialPort> SerialPort::open(const std::string& path, int baud) {
  const speed_t speed = speedFor(baud);
  if (speed == B0) {
    return Error::usage("serial: " + std::to_string(baud) +
                        " baud is not a rate termios knows (115200, 921600, 1000000, ...)");
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    std::string hint;
    if (e == EACCES) {
      hint =
          ": add yourself to the port's group (sudo usermod -aG dialout $USER, then log in "
          "again)";
    } else if (e == ENOENT) {
      hint = ": no such port (geste record --list-sources lists those present)";
    } else if (e == EBUSY) {
      hint = ": another program has it open";
    }
    return Error::io(path,
                     std::string("cannot open the serial port (") + std::strerror(e) + ")" + hint);
  }
  SerialPort port;
  port.fd_ = fd;
  port.path_ = path;
  if (!::isatty(fd)) return Error::io(path, "this is not a serial port (not a terminal device)");
  if (::ioctl(fd, TIOCEXCL) != 0) {
    return Error::io(
        path, std::string("cannot take the port exclusively (") + std::strerror(errno) + ")");
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    return Error::io(path,
                     std::string("cannot read the port's settings (") + std::strerror(errno) + ")");
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    return Error::io(path, std::string("cannot set the port raw at ") + std::to_string(baud) +
                               " baud (" + std::strerror(errno) + ")");
  }
  return port;
}

SerialRead SerialPort::read(std::span<std::uint8_t> data, std::chrono::milliseconds timeout) {
  SerialRead r;
  if (fd_ < 0) {
    r.status = SerialReadStatus::kError;
    r.message = "the port is not open";
    return r;
  }
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, timeout.count())));
  if (n < 0) {
    if (errno == EINTR) return r;
    r.status = SerialReadStatus::kError;
    r.message = std::string("poll failed (") + std::strerror(errno) + ")";
    return r;
  }
  if (n == 0) return r;
  const ssize_t got = ::read(fd_, data.data(), data.size());
  if (got > 0) {
    r.status = SerialReadStatus::kData;
    r.bytes = static_cast<std::size_t>(got);
    return r;
  }
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return r;
  // 0 bytes after POLLIN/POLLHUP, or EIO: the other end is gone (a USB board unplugged, a
  // pseudo-terminal's master closed).
  r.status = (got == 0 || errno == EIO || (p.revents & POLLHUP) != 0) ? SerialReadStatus::kHangup
                                                                      : SerialReadStatus::kError;
  r.message = got == 0 ? std::string("the port hung up")
                       : std::string("read failed (") + std::strerror(errno) + ")";
  return r;
}

void SerialPort::flushInput() {
  if (fd_ >= 0) ::tcflush(fd_, TCIFLUSH);
}

}  // namespace geste::acq
