#include "fxr/hal/linux/spidev_transport.hpp"

#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fxr/hal/linux/errno_text.hpp"

namespace fxr::hal::linux_backend {

size_t read_spidev_bufsiz(const char* sysfs_path) {
  FILE* f = std::fopen(sysfs_path, "r");
  if (f == nullptr) {
    return kSpidevDefaultBufsiz;
  }
  char text[32] = {};
  const size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  text[n] = '\0';
  char* end = nullptr;
  const unsigned long v = std::strtoul(text, &end, 10);
  if (end == text || v < 2 || v > (1ul << 24)) {
    return kSpidevDefaultBufsiz;
  }
  return static_cast<size_t>(v);
}

std::string describe_spidev_error(const std::string& path, const std::string& what, int err) {
  std::string msg = "spidev " + path + ": " + what + ": " + errno_text(err) + ".";
  switch (err) {
    case ENOENT:
    case ENXIO:
    case ENODEV:
      msg +=
          " No such SPI device: enable SPI (Raspberry Pi: dtparam=spi=on in config.txt, or "
          "raspi-config > Interface Options > SPI) and check the bus.chip-select numbers "
          "(ls /dev/spidev*).";
      break;
    case EACCES:
    case EPERM:
      msg += " Permission denied: add the user to the group owning " + path +
             " (Raspberry Pi OS: sudo usermod -aG spi $USER, then log in again) or add a udev "
             "rule.";
      break;
    case EBUSY:
      msg += " The device is in use by another process.";
      break;
    case EMSGSIZE:
      msg +=
          " The transfer is larger than spidev's buffer: check "
          "/sys/module/spidev/parameters/bufsiz, or raise it (spidev.bufsiz=65536 on the "
          "kernel command line).";
      break;
    case EINVAL:
      msg += " The controller refused the setting (mode, bits per word or speed).";
      break;
    case EIO:
    case ETIMEDOUT:
      msg +=
          " The SPI controller failed mid-transfer (wiring, signal integrity at this speed: "
          "try a lower --speed); the next frame is sent whole.";
      break;
    case ENOTTY:
      msg += " This is not a spidev node.";
      break;
    default:
      break;
  }
  return msg;
}

Status SpidevTransport::fail(const std::string& what, int err) {
  last_error_ = describe_spidev_error(config_.path, what, err);
  return status_from_errno(err);
}

Status SpidevTransport::open(const SpidevConfig& config) {
  close();
  config_ = config;
  if (config.speed_hz == 0) {
    last_error_ = "spidev " + config.path + ": the speed must be > 0 Hz";
    return Status::error(StatusCode::kInvalidArgument);
  }
  if (config.mode > 3) {
    last_error_ = "spidev " + config.path + ": SPI mode " + std::to_string(config.mode) +
                  " is not one of 0..3";
    return Status::error(StatusCode::kInvalidArgument);
  }
  bufsiz_ = config.bufsiz != 0 ? config.bufsiz : read_spidev_bufsiz();
  if (bufsiz_ < 2) {
    last_error_ = "spidev " + config.path + ": bufsiz must be >= 2";
    return Status::error(StatusCode::kInvalidArgument);
  }
  const int fd = ::open(config.path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    return fail("open", errno);
  }
  fd_ = fd;
  uint8_t mode = config.mode;
  if (::ioctl(fd_, SPI_IOC_WR_MODE, &mode) < 0) {
    const int err = errno;
    close();
    return fail("set SPI mode " + std::to_string(config.mode), err);
  }
  uint8_t bits = config.bits_per_word;
  if (::ioctl(fd_, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0) {
    const int err = errno;
    close();
    return fail("set " + std::to_string(config.bits_per_word) + " bits per word", err);
  }
  uint32_t speed = config.speed_hz;
  if (::ioctl(fd_, SPI_IOC_WR_MAX_SPEED_HZ, &speed) < 0) {
    const int err = errno;
    close();
    return fail("set speed " + std::to_string(config.speed_hz) + " Hz", err);
  }
  last_error_.clear();
  return kOkStatus;
}

void SpidevTransport::close() {
  pending_ = 0;
  coalescing_ = false;
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

Status SpidevTransport::transfer(const uint8_t* bytes, size_t count) {
  if (fd_ < 0) {
    last_error_ = "spidev " + config_.path + ": not open";
    return Status::error(StatusCode::kNotInitialized);
  }
  if (bytes == nullptr || count == 0 || count > bufsiz_) {
    last_error_ = "spidev " + config_.path + ": transfer of " + std::to_string(count) +
                  " bytes outside 1.." + std::to_string(bufsiz_);
    return Status::error(StatusCode::kInvalidArgument);
  }
  ++writes_;
  if (!coalescing_) {
    return send(bytes, count);
  }
  if (pending_ + count > bufsiz_) {  // pending_ <= bufsiz_ and count <= bufsiz_: no overflow
    FXR_HAL_TRY(flush_pending());
  }
  if (pending_ == 0 && count > bufsiz_ / 2) {
    return send(bytes, count);  // a big chunk alone: no copy, nothing to join it
  }
  std::memcpy(stage_.data() + pending_, bytes, count);
  pending_ += count;
  return kOkStatus;
}

Status SpidevTransport::set_coalescing(bool on) {
  if (!on) {
    const Status s = flush_pending();
    coalescing_ = false;
    return s;
  }
  stage_.resize(bufsiz_);
  coalescing_ = true;
  return kOkStatus;
}

Status SpidevTransport::flush_pending() {
  if (pending_ == 0) {
    return kOkStatus;
  }
  const size_t count = pending_;
  pending_ = 0;  // sent or lost: a failed frame is resent whole by the caller
  return send(stage_.data(), count);
}

Status SpidevTransport::send(const uint8_t* bytes, size_t count) {
  if (fd_ < 0) {
    last_error_ = "spidev " + config_.path + ": not open";
    return Status::error(StatusCode::kNotInitialized);
  }
  spi_ioc_transfer xfer{};
  std::memset(&xfer, 0, sizeof xfer);  // the kernel rejects non-zero padding and unknown fields
  xfer.tx_buf = reinterpret_cast<uintptr_t>(bytes);
  xfer.len = static_cast<uint32_t>(count);
  xfer.speed_hz = config_.speed_hz;
  xfer.bits_per_word = config_.bits_per_word;
  ++transfers_;
  int r = 0;
  do {
    r = ::ioctl(fd_, SPI_IOC_MESSAGE(1), &xfer);
  } while (r < 0 && errno == EINTR);
  if (r < 0) {
    return fail("SPI transfer of " + std::to_string(count) + " bytes", errno);
  }
  if (static_cast<size_t>(r) != count) {
    return fail("SPI transfer of " + std::to_string(count) + " bytes moved " + std::to_string(r),
                EIO);
  }
  bytes_sent_ += count;
  return kOkStatus;
}

}  // namespace fxr::hal::linux_backend
