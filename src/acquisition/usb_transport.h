#pragma once
// The lowest boundary of the USB drivers: bulk transfers to and from one opened device, and the
// bus that lists and opens devices. The LabJack source (labjack_source.h) speaks its protocol
// through these only, so the tests put a fake device model under it (a U6 that answers in its
// documented packets and can be told to fail) and the real one is libusb's
// (libusb_transport.h). Errors are values with libusb's own codes, so the fake returns exactly
// what libusb returns (LIBUSB_ERROR_NO_DEVICE on an unplug, LIBUSB_ERROR_TIMEOUT, ...)
// without the tests or the driver needing libusb's headers.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace geste::acq {

// libusb_error's values (libusb.h); libusb_transport.cpp checks they are the same.
enum UsbStatus : int {
  kUsbOk = 0,
  kUsbErrorIo = -1,
  kUsbErrorInvalidParam = -2,
  kUsbErrorAccess = -3,
  kUsbErrorNoDevice = -4,
  kUsbErrorNotFound = -5,
  kUsbErrorBusy = -6,
  kUsbErrorTimeout = -7,
  kUsbErrorOverflow = -8,
  kUsbErrorPipe = -9,
  kUsbErrorInterrupted = -10,
  kUsbErrorNoMem = -11,
  kUsbErrorNotSupported = -12,
  kUsbErrorOther = -99,
};
// "LIBUSB_ERROR_NO_DEVICE", as libusb_error_name() spells it.
std::string_view usbStatusName(int status);

// One bulk transfer's outcome: libusb's status, and the bytes moved (a timeout can come with
// part of the data).
struct UsbTransfer {
  int status = kUsbOk;
  std::size_t transferred = 0;
  bool ok() const { return status == kUsbOk; }
};

// An opened device with its interface claimed. Used by one thread at a time.
class UsbTransport {
 public:
  virtual ~UsbTransport() = default;
  virtual UsbTransfer write(std::uint8_t endpoint, std::span<const std::uint8_t> data,
                            std::chrono::milliseconds timeout) = 0;
  virtual UsbTransfer read(std::uint8_t endpoint, std::span<std::uint8_t> data,
                           std::chrono::milliseconds timeout) = 0;
  // True once the bus said the device left (hot-plug), before any transfer fails.
  virtual bool departed() const { return false; }
  // "bus 1 port 4" (where it is plugged, for messages).
  virtual std::string location() const = 0;
};

// A device on the bus, not opened.
struct UsbDeviceRef {
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::uint8_t bus = 0;
  std::uint8_t address = 0;
  std::string location;  // "bus 1 port 4"
};

// Lists and opens devices. The libusb one is made by makeLibusbBus(); the tests use a fake.
class UsbBus {
 public:
  virtual ~UsbBus() = default;
  // The devices with this vendor and product ID present now.
  virtual Result<std::vector<UsbDeviceRef>> devices(std::uint16_t vendor_id,
                                                    std::uint16_t product_id) = 0;
  // Opens the device and claims `interface_number`. Errors say what to do: a permission
  // denied ends with `permission_hint` (the driver's udev rule), a busy interface says another
  // program has it.
  virtual Result<std::unique_ptr<UsbTransport>> open(const UsbDeviceRef& device,
                                                     int interface_number,
                                                     std::string_view permission_hint) = 0;
  // Whether the bus reports arrivals and departures (libusb: LIBUSB_CAP_HAS_HOTPLUG).
  virtual bool hasHotplug() const { return false; }
};

// The machine's USB bus through libusb-1.0; an Error when this build has no libusb or
// libusb_init fails.
Result<std::shared_ptr<UsbBus>> makeLibusbBus();

}  // namespace geste::acq
