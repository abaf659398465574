// An SpiTransport on a Linux spidev node (/dev/spidevB.C): mode, bits per word and the
// default speed are set at open(); every transfer() is one SPI_IOC_MESSAGE(1) ioctl of at
// most bufsiz bytes (the spidev module parameter, /sys/module/spidev/parameters/bufsiz,
// 4096 by default), so it never meets the kernel's EMSGSIZE rule. DcPinBus cuts pixel data
// into such transfers. Pixel bytes go out exactly as given: the HAL's RGB565 is already in
// wire (big-endian) order, so nothing is swapped here (8 bits per word, as BCM2835 needs).
//
// Coalescing (set_coalescing(true)): consecutive transfers are copied into one bufsiz buffer
// and go out as one SPI_IOC_MESSAGE when it is full or at flush_pending(). A panel driver
// writes a narrow damage rectangle row by row - one transfer per row - and this turns those
// rows into a few bufsiz-sized messages. The bytes held back must reach the wire before
// anything else the panel sees: a D/C or reset change, a delay, the end of the frame; wrap
// the pins and the clock in SpidevOrderedPins / SpidevOrderedClock (spidev_ordering.hpp) and
// call flush_pending() after the display's flush.
//
// Why copies into one transfer rather than several transfers per SPI_IOC_MESSAGE: spidev sums
// a message's transfers against the same bufsiz, each rounded up to ARCH_DMA_MINALIGN on newer
// kernels, and copies every TX byte into its bounce buffer anyway; one contiguous transfer
// carries the most bytes per ioctl, and the caller's buffers need not outlive the call.
//
// Errors are Status{kIoError|kBusy|kNotSupported|kInvalidArgument, errno}; last_error() says
// what failed on which device and how to fix it (enable SPI, join the spi group, ...).
#ifndef FXR_HAL_LINUX_SPIDEV_TRANSPORT_HPP
#define FXR_HAL_LINUX_SPIDEV_TRANSPORT_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/bus.hpp"
#include "fxr/hal/dc_pin_bus.hpp"

namespace fxr::hal::linux_backend {

inline constexpr const char* kSpidevBufsizPath = "/sys/module/spidev/parameters/bufsiz";
inline constexpr size_t kSpidevDefaultBufsiz = 4096;

struct SpidevConfig {
  std::string path = "/dev/spidev0.0";
  uint8_t mode = 0;           ///< SPI_MODE_0..3 (CPHA 0x01, CPOL 0x02); ST7789 boards often want 3
  uint8_t bits_per_word = 8;  ///< 8: RGB565 bytes go out high byte first
  uint32_t speed_hz = kDefaultSpiClockHz;  ///< default speed of every transfer; must be > 0
  size_t bufsiz = 0;  ///< largest transfer; 0 = read kSpidevBufsizPath (4096 if absent)
};

/// spidev's bufsiz from `sysfs_path`; kSpidevDefaultBufsiz when the file is missing or bad.
size_t read_spidev_bufsiz(const char* sysfs_path = kSpidevBufsizPath);

/// "spidev /dev/spidev0.0: <what>: <strerror> (ENAME). <fix>" for errno `err`.
std::string describe_spidev_error(const std::string& path, const std::string& what, int err);

class SpidevTransport final : public SpiTransport {
 public:
  SpidevTransport() = default;
  SpidevTransport(const SpidevTransport&) = delete;
  SpidevTransport& operator=(const SpidevTransport&) = delete;
  SpidevTransport(SpidevTransport&&) = delete;
  SpidevTransport& operator=(SpidevTransport&&) = delete;
  ~SpidevTransport() { close(); }

  /// Open the node and set mode, bits per word and speed. On failure nothing stays open.
  Status open(const SpidevConfig& config);
  void close();
  bool is_open() const { return fd_ >= 0; }

  Status transfer(const uint8_t* bytes, size_t count) override;
  size_t max_transfer_bytes() const override { return bufsiz_; }

  /// Hold transfers back and send them together (see above). Off: every transfer() is sent
  /// before it returns. Switching off sends what is held.
  Status set_coalescing(bool on);
  /// Send the bytes held back (nothing to do when none are).
  Status flush_pending();
  size_t pending_bytes() const { return pending_; }

  /// The message of the last failure ("" if none yet).
  const std::string& last_error() const { return last_error_; }
  /// Forget the last failure, so a caller can tell whether the next call failed here.
  void clear_error() { last_error_.clear(); }
  const SpidevConfig& config() const { return config_; }
  /// SPI_IOC_MESSAGE ioctls issued (successful or not).
  uint64_t transfers() const { return transfers_; }
  /// transfer() calls so far (with coalescing, more than the ioctls).
  uint64_t writes() const { return writes_; }
  uint64_t bytes_sent() const { return bytes_sent_; }

 private:
  Status fail(const std::string& what, int err);
  Status send(const uint8_t* bytes, size_t count);

  int fd_ = -1;
  SpidevConfig config_;
  size_t bufsiz_ = kSpidevDefaultBufsiz;
  std::string last_error_;
  uint64_t transfers_ = 0;
  uint64_t writes_ = 0;
  uint64_t bytes_sent_ = 0;
  bool coalescing_ = false;
  std::vector<uint8_t> stage_;  ///< bufsiz bytes while coalescing
  size_t pending_ = 0;
};

}  // namespace fxr::hal::linux_backend

#endif  // FXR_HAL_LINUX_SPIDEV_TRANSPORT_HPP
