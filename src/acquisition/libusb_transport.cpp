// UsbBus and UsbTransport over libusb-1.0 (Debian's libusb-1.0-0): synchronous bulk transfers
// with timeouts, and hot-plug departure notices where the platform offers them
// (LIBUSB_CAP_HAS_HOTPLUG; on Linux through udev or netlink). Without libusb at build time,
// makeLibusbBus() says how to get it.
//
// Synchronous transfers were preferred to libusb's asynchronous API: the acquisition thread
// already gives each source a thread of its own, a U6 stream is one bulk endpoint read in order,
// and a synchronous libusb_bulk_transfer() handles the context's events (hot-plug callbacks
// included) in the calling thread, so no event thread is needed.

#include "acquisition/usb_transport.h"

#include <atomic>
#include <cstdio>

#ifdef GESTE_HAVE_LIBUSB
#include <libusb.h>
#endif

namespace geste::acq {

std::string_view usbStatusName(int status) {
  switch (status) {
    case kUsbOk:
      return "LIBUSB_SUCCESS";
    case kUsbErrorIo:
      return "LIBUSB_ERROR_IO";
    case kUsbErrorInvalidParam:
      return "LIBUSB_ERROR_INVALID_PARAM";
    case kUsbErrorAccess:
      return "LIBUSB_ERROR_ACCESS";
    case kUsbErrorNoDevice:
      return "LIBUSB_ERROR_NO_DEVICE";
    case kUsbErrorNotFound:
      return "LIBUSB_ERROR_NOT_FOUND";
    case kUsbErrorBusy:
      return "LIBUSB_ERROR_BUSY";
    case kUsbErrorTimeout:
      return "LIBUSB_ERROR_TIMEOUT";
    case kUsbErrorOverflow:
      return "LIBUSB_ERROR_OVERFLOW";
    case kUsbErrorPipe:
      return "LIBUSB_ERROR_PIPE";
    case kUsbErrorInterrupted:
      return "LIBUSB_ERROR_INTERRUPTED";
    case kUsbErrorNoMem:
      return "LIBUSB_ERROR_NO_MEM";
    case kUsbErrorNotSupported:
      return "LIBUSB_ERROR_NOT_SUPPORTED";
    default:
      return "LIBUSB_ERROR_OTHER";
  }
}

#ifndef GESTE_HAVE_LIBUSB

Result<std::shared_ptr<UsbBus>> makeLibusbBus() {
  return Error::input(
      "Geste was built without libusb-1.0 (apt-get install libusb-1.0-0-dev, then rebuild)");
}

#else

constexpr bool sameCode(int ours, int theirs) { return ours == theirs; }
static_assert(sameCode(kUsbErrorIo, LIBUSB_ERROR_IO) &&
                  sameCode(kUsbErrorAccess, LIBUSB_ERROR_ACCESS) &&
                  sameCode(kUsbErrorNoDevice, LIBUSB_ERROR_NO_DEVICE) &&
                  sameCode(kUsbErrorNotFound, LIBUSB_ERROR_NOT_FOUND) &&
                  sameCode(kUsbErrorBusy, LIBUSB_ERROR_BUSY) &&
                  sameCode(kUsbErrorTimeout, LIBUSB_ERROR_TIMEOUT) &&
                  sameCode(kUsbErrorOverflow, LIBUSB_ERROR_OVERFLOW) &&
                  sameCode(kUsbErrorPipe, LIBUSB_ERROR_PIPE) &&
                  sameCode(kUsbErrorInterrupted, LIBUSB_ERROR_INTERRUPTED) &&
                  sameCode(kUsbErrorNoMem, LIBUSB_ERROR_NO_MEM) &&
                  sameCode(kUsbErrorNotSupported, LIBUSB_ERROR_NOT_SUPPORTED) &&
                  sameCode(kUsbErrorOther, LIBUSB_ERROR_OTHER),
              "UsbStatus must mirror libusb_error");

namespace {

class LibusbContext {
 public:
  libusb_context* ctx = nullptr;
  ~LibusbContext() {
    if (ctx) libusb_exit(ctx);
  }
};

std::string locationOf(libusb_device* device) {
  std::uint8_t ports[8];
  const int n = libusb_get_port_numbers(device, ports, 8);
  std::string path = "bus " + std::to_string(libusb_get_bus_number(device));
  if (n > 0) {
    path += " port ";
    for (int i = 0; i < n; ++i) {
      if (i) path += '.';
      path += std::to_string(ports[i]);
    }
  }
  return path;
}

class LibusbTransport final : public UsbTransport {
 public:
  LibusbTransport(std::shared_ptr<LibusbContext> context, libusb_device_handle* handle,
                  int interface_number, std::string location)
      : context_(std::move(context)),
        handle_(handle),
        device_(libusb_ref_device(libusb_get_device(handle))),
        interface_(interface_number),
        location_(std::move(location)) {
    if (libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) {
      libusb_device_descriptor d{};
      libusb_get_device_descriptor(device_, &d);
      if (libusb_hotplug_register_callback(context_->ctx, LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT,
                                           LIBUSB_HOTPLUG_NO_FLAGS, d.idVendor, d.idProduct,
                                           LIBUSB_HOTPLUG_MATCH_ANY, &LibusbTransport::onHotplug,
                                           this, &hotplug_) == LIBUSB_SUCCESS) {
        has_hotplug_ = true;
      }
    }
  }
  ~LibusbTransport() override {
    if (has_hotplug_) libusb_hotplug_deregister_callback(context_->ctx, hotplug_);
    libusb_release_interface(handle_, interface_);
    libusb_close(handle_);
    libusb_unref_device(device_);
  }

  UsbTransfer write(std::uint8_t endpoint, std::span<const std::uint8_t> data,
                    std::chrono::milliseconds timeout) override {
    return transfer(endpoint, const_cast<std::uint8_t*>(data.data()), data.size(), timeout);
  }
  UsbTransfer read(std::uint8_t endpoint, std::span<std::uint8_t> data,
                   std::chrono::milliseconds timeout) override {
    return transfer(endpoint, data.data(), data.size(), timeout);
  }
  bool departed() const override { return departed_.load(std::memory_order_acquire); }
  std::string location() const override { return location_; }

 private:
  UsbTransfer transfer(std::uint8_t endpoint, std::uint8_t* data, std::size_t size,
                       std::chrono::milliseconds timeout) {
    if (departed()) return {kUsbErrorNoDevice, 0};
    int moved = 0;
    const auto ms = static_cast<unsigned>(std::max<std::int64_t>(1, timeout.count()));
    const int r = libusb_bulk_transfer(handle_, endpoint, data, static_cast<int>(size), &moved, ms);
    return {r, static_cast<std::size_t>(std::max(moved, 0))};
  }

  static int LIBUSB_CALL onHotplug(libusb_context*, libusb_device* device,
                                   libusb_hotplug_event event, void* self) {
    auto* t = static_cast<LibusbTransport*>(self);
    if (event == LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT && device == t->device_) {
      t->departed_.store(true, std::memory_order_release);
    }
    return 0;  // stay registered
  }

  std::shared_ptr<LibusbContext> context_;
  libusb_device_handle* handle_;
  libusb_device* device_;
  int interface_;
  std::string location_;
  libusb_hotplug_callback_handle hotplug_{};
  bool has_hotplug_ = false;
  std::atomic<bool> departed_{false};
};

class LibusbBus final : public UsbBus {
 public:
  explicit LibusbBus(std::shared_ptr<LibusbContext> context) : context_(std::move(context)) {}

  Result<std::vector<UsbDeviceRef>> devices(std::uint16_t vendor_id,
                                            std::uint16_t product_id) override {
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(context_->ctx, &list);
    if (n < 0) {
      return Error::io("", "cannot list the USB devices (" +
                               std::string(usbStatusName(static_cast<int>(n))) + ")");
    }
    std::vector<UsbDeviceRef> found;
    for (ssize_t i = 0; i < n; ++i) {
      libusb_device_descriptor d{};
      if (libusb_get_device_descriptor(list[i], &d) != LIBUSB_SUCCESS) continue;
      if (d.idVendor != vendor_id || d.idProduct != product_id) continue;
      UsbDeviceRef ref;
      ref.vendor_id = d.idVendor;
      ref.product_id = d.idProduct;
      ref.bus = libusb_get_bus_number(list[i]);
      ref.address = libusb_get_device_address(list[i]);
      ref.location = locationOf(list[i]);
      found.push_back(ref);
    }
    libusb_free_device_list(list, 1);
    return found;
  }

  Result<std::unique_ptr<UsbTransport>> open(const UsbDeviceRef& ref, int interface_number,
                                             std::string_view permission_hint) override {
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(context_->ctx, &list);
    if (n < 0) return Error::io("", "cannot list the USB devices");
    libusb_device* device = nullptr;
    for (ssize_t i = 0; i < n; ++i) {
      if (libusb_get_bus_number(list[i]) == ref.bus &&
          libusb_get_device_address(list[i]) == ref.address) {
        device = list[i];
      }
    }
    char ids[16];
    std::snprintf(ids, sizeof ids, "%04x:%04x", ref.vendor_id, ref.product_id);
    const std::string what = "USB " + std::string(ids) + " at " + ref.location;
    if (!device) {
      libusb_free_device_list(list, 1);
      return Error::io("", what + " is gone (unplugged?)");
    }
    libusb_device_handle* handle = nullptr;
    const int r = libusb_open(device, &handle);
    libusb_free_device_list(list, 1);
    if (r == LIBUSB_ERROR_ACCESS) {
      return Error::io("", "permission denied on " + what + ": " + std::string(permission_hint));
    }
    if (r != LIBUSB_SUCCESS) {
      return Error::io("", "cannot open " + what + " (" + std::string(usbStatusName(r)) + ")");
    }
    libusb_set_auto_detach_kernel_driver(handle, 1);
    const int c = libusb_claim_interface(handle, interface_number);
    if (c != LIBUSB_SUCCESS) {
      libusb_close(handle);
      if (c == LIBUSB_ERROR_BUSY) {
        return Error::io("", what + " is in use by another program (close it and try again)");
      }
      return Error::io("", "cannot claim " + what + " (" + std::string(usbStatusName(c)) + ")");
    }
    return std::unique_ptr<UsbTransport>(
        std::make_unique<LibusbTransport>(context_, handle, interface_number, ref.location));
  }

  bool hasHotplug() const override { return libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) != 0; }

 private:
  std::shared_ptr<LibusbContext> context_;
};

}  // namespace

Result<std::shared_ptr<UsbBus>> makeLibusbBus() {
  auto context = std::make_shared<LibusbContext>();
  const int r = libusb_init(&context->ctx);
  if (r != LIBUSB_SUCCESS) {
    context->ctx = nullptr;
    return Error::io("", "libusb cannot start (" + std::string(usbStatusName(r)) +
                             "): is /dev/bus/usb there (inside a container, pass it through)?");
  }
  return std::shared_ptr<UsbBus>(std::make_shared<LibusbBus>(std::move(context)));
}

#endif  // GESTE_HAVE_LIBUSB

}  // namespace geste::acq
