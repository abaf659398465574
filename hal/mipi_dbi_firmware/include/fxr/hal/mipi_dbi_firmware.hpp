// The Linux kernel's panel-mipi-dbi firmware file (drivers/gpu/drm/tiny/panel-mipi-dbi.c), so
// an init sequence that works under Linux works here unchanged. Freestanding: it reads and
// writes caller buffers only.
//
// Layout:  offset 0   15 bytes  "MIPI DBI" and 7 zero bytes
//          offset 15   1 byte   format version, 1
//          offset 16   records  command, n, n parameter bytes; back to back, ending at EOF
// A record with command 0x00 and exactly one parameter is a delay of that many milliseconds;
// any other record is a command (0x00 with another count is a real NOP).
// Validation matches the kernel: at least 18 bytes, exact magic and version, no record past
// the end, records ending exactly at the end of the file.
//
// The drivers keep their built-in sequences in the same record format (without the header),
// so both run through one interpreter (run_init_records in hal/panels).
#ifndef FXR_HAL_MIPI_DBI_FIRMWARE_HPP
#define FXR_HAL_MIPI_DBI_FIRMWARE_HPP

#include <stddef.h>
#include <stdint.h>

#include "fxr/hal/status.hpp"

namespace fxr::hal {

constexpr size_t kMipiDbiHeaderBytes = 16;
constexpr size_t kMipiDbiMinFileBytes = 18;
constexpr uint8_t kMipiDbiVersion = 1;
inline constexpr uint8_t kMipiDbiMagic[15] = {'M', 'I', 'P', 'I', ' ', 'D', 'B', 'I',
                                              0,   0,   0,   0,   0,   0,   0};

/// One record, pointing into the caller's buffer.
struct MipiDbiRecord {
  uint8_t command = 0;
  uint8_t param_count = 0;
  const uint8_t* params = nullptr;
  size_t offset = 0;  ///< of the command byte, from the start of the file (or record block)

  constexpr bool is_delay() const { return command == 0x00 && param_count == 1; }
  constexpr uint8_t delay_ms() const { return is_delay() ? params[0] : 0; }
};

/// Walks records that have already been validated.
class MipiDbiRecordReader {
 public:
  MipiDbiRecordReader(const uint8_t* records, size_t size, size_t base_offset)
      : data_(records), size_(size), base_(base_offset) {}
  /// The next record, or false at the end.
  bool next(MipiDbiRecord* record);

 private:
  const uint8_t* data_;
  size_t size_;
  size_t base_;
  size_t pos_ = 0;
};

/// Check a block of records (no header). On failure: kBadFormat, detail = base_offset + the
/// offset of the record that runs past the end.
Status validate_mipi_dbi_records(const uint8_t* records, size_t size, size_t base_offset = 0);

/// A parsed firmware file; it refers to the caller's buffer, which must outlive it.
class MipiDbiFirmware {
 public:
  MipiDbiFirmware() = default;

  /// Validate `data` as the kernel does. Errors (all kBadFormat, detail = byte offset):
  /// shorter than 18 bytes (detail = size), magic (first differing byte), version (15),
  /// a record past the end (its command byte's offset).
  static Status parse(const uint8_t* data, size_t size, MipiDbiFirmware* out);

  MipiDbiRecordReader records() const {
    return MipiDbiRecordReader(data_ + kMipiDbiHeaderBytes, size_ - kMipiDbiHeaderBytes,
                               kMipiDbiHeaderBytes);
  }
  const uint8_t* data() const { return data_; }
  size_t size() const { return size_; }
  bool empty() const { return data_ == nullptr; }

 private:
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

/// Build a firmware file into a caller buffer: the header at once, then one record per call.
/// After the first failure every call returns that failure (check status() or finish()).
class MipiDbiWriter {
 public:
  MipiDbiWriter(uint8_t* buffer, size_t capacity);

  /// `count` <= 255 parameters. Command 0x00 with one parameter would read back as a delay,
  /// so it is refused (kInvalidArgument); the format cannot express it.
  Status command(uint8_t cmd, const uint8_t* params = nullptr, size_t count = 0);
  /// A delay record (0..255 ms).
  Status delay_ms(uint8_t ms);
  /// The file so far; kBufferTooSmall (detail: bytes needed) if it did not fit, kBadFormat if
  /// it holds no record (the kernel needs at least one).
  Status finish(size_t* size) const;
  Status status() const { return status_; }
  size_t size() const { return size_; }

 private:
  Status append(uint8_t cmd, const uint8_t* params, size_t count);

  uint8_t* buffer_;
  size_t capacity_;
  size_t size_ = 0;
  size_t needed_ = 0;
  Status status_ = kOkStatus;
};

}  // namespace fxr::hal

#endif  // FXR_HAL_MIPI_DBI_FIRMWARE_HPP
