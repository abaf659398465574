#include "fxr/hal/mipi_dbi_firmware.hpp"

namespace fxr::hal {

bool MipiDbiRecordReader::next(MipiDbiRecord* record) {
  if (pos_ + 2 > size_) {
    return false;
  }
  const uint8_t count = data_[pos_ + 1];
  if (pos_ + 2 + count > size_) {
    return false;  // not validated; never read past the end
  }
  record->command = data_[pos_];
  record->param_count = count;
  record->params = data_ + pos_ + 2;
  record->offset = base_ + pos_;
  pos_ += 2u + count;
  return true;
}

Status validate_mipi_dbi_records(const uint8_t* records, size_t size, size_t base_offset) {
  if (records == nullptr && size != 0) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  size_t pos = 0;
  while (pos < size) {
    // A record needs its command and count bytes, then `count` parameters.
    if (size - pos < 2 || size - pos - 2 < records[pos + 1]) {
      return Status::error(StatusCode::kBadFormat, static_cast<int32_t>(base_offset + pos));
    }
    pos += 2u + records[pos + 1];
  }
  return kOkStatus;
}

Status MipiDbiFirmware::parse(const uint8_t* data, size_t size, MipiDbiFirmware* out) {
  if (out == nullptr || (data == nullptr && size != 0)) {
    return Status::error(StatusCode::kInvalidArgument);
  }
  if (size < kMipiDbiMinFileBytes) {
    return Status::error(StatusCode::kBadFormat, static_cast<int32_t>(size));
  }
  for (size_t i = 0; i < sizeof kMipiDbiMagic; ++i) {
    if (data[i] != kMipiDbiMagic[i]) {
      return Status::error(StatusCode::kBadFormat, static_cast<int32_t>(i));
    }
  }
  if (data[15] != kMipiDbiVersion) {
    return Status::error(StatusCode::kBadFormat, 15);
  }
  FXR_HAL_TRY(validate_mipi_dbi_records(data + kMipiDbiHeaderBytes, size - kMipiDbiHeaderBytes,
                                        kMipiDbiHeaderBytes));
  out->data_ = data;
  out->size_ = size;
  return kOkStatus;
}

MipiDbiWriter::MipiDbiWriter(uint8_t* buffer, size_t capacity)
    : buffer_(buffer), capacity_(buffer == nullptr ? 0 : capacity), needed_(kMipiDbiHeaderBytes) {
  if (capacity_ < kMipiDbiHeaderBytes) {
    status_ = Status::error(StatusCode::kBufferTooSmall, static_cast<int32_t>(needed_));
    return;
  }
  for (size_t i = 0; i < sizeof kMipiDbiMagic; ++i) {
    buffer_[i] = kMipiDbiMagic[i];
  }
  buffer_[15] = kMipiDbiVersion;
  size_ = kMipiDbiHeaderBytes;
}

Status MipiDbiWriter::append(uint8_t cmd, const uint8_t* params, size_t count) {
  needed_ += 2u + count;
  if (!status_.ok()) {
    if (status_.code == StatusCode::kBufferTooSmall) {
      status_.detail = static_cast<int32_t>(needed_);
    }
    return status_;
  }
  if (capacity_ - size_ < 2u + count) {
    status_ = Status::error(StatusCode::kBufferTooSmall, static_cast<int32_t>(needed_));
    return status_;
  }
  buffer_[size_] = cmd;
  buffer_[size_ + 1] = static_cast<uint8_t>(count);
  for (size_t i = 0; i < count; ++i) {
    buffer_[size_ + 2 + i] = params[i];
  }
  size_ += 2u + count;
  return kOkStatus;
}

Status MipiDbiWriter::command(uint8_t cmd, const uint8_t* params, size_t count) {
  if (count > 255 || (count != 0 && params == nullptr) || (cmd == 0x00 && count == 1)) {
    if (status_.ok()) {
      status_ = Status::error(StatusCode::kInvalidArgument);
    }
    return status_;
  }
  return append(cmd, params, count);
}

Status MipiDbiWriter::delay_ms(uint8_t ms) { return append(0x00, &ms, 1); }

Status MipiDbiWriter::finish(size_t* size) const {
  if (!status_.ok()) {
    return status_;
  }
  if (size_ < kMipiDbiMinFileBytes) {
    return Status::error(StatusCode::kBadFormat, static_cast<int32_t>(size_));
  }
  if (size != nullptr) {
    *size = size_;
  }
  return kOkStatus;
}

}  // namespace fxr::hal
