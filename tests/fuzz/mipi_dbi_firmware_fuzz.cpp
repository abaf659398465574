// Fuzz target: the kernel's panel-mipi-dbi firmware file (hal/mipi_dbi_firmware).
// Input: the file's bytes. A leading 0xFF byte asks for a header to be put in front of the
// rest, so the fuzzer reaches the record walk without first guessing the magic.
// Properties: parse() accepts exactly the files the kernel's rules accept (checked here by
// an independent walk); the records of an accepted file tile bytes 16..size with every
// parameter inside the buffer; writing them back through MipiDbiWriter gives the same bytes;
// and the unvalidated reader never steps past the end of arbitrary bytes.
#include <cstring>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/hal/mipi_dbi_firmware.hpp"

namespace {

using fxr::hal::kMipiDbiHeaderBytes;

/// The kernel's acceptance rule, written out for comparison.
bool kernel_accepts(const std::vector<uint8_t>& f) {
  if (f.size() < fxr::hal::kMipiDbiMinFileBytes ||
      std::memcmp(f.data(), fxr::hal::kMipiDbiMagic, 15) != 0 || f[15] != 1) {
    return false;
  }
  size_t pos = kMipiDbiHeaderBytes;
  while (pos < f.size()) {
    if (pos + 1 >= f.size()) {
      return false;  // a command byte without its count
    }
    pos += 2 + size_t{f[pos + 1]};
  }
  return pos == f.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> file;
  if (size > 0 && data[0] == 0xFF) {
    file.assign(fxr::hal::kMipiDbiMagic, fxr::hal::kMipiDbiMagic + 15);
    file.push_back(fxr::hal::kMipiDbiVersion);
    file.insert(file.end(), data + 1, data + size);
  } else {
    file.assign(data, data + size);
  }
  // An exact-size heap copy: ASan flags any read past the end.
  fxr::hal::MipiDbiFirmware fw;
  const fxr::hal::Status s = fxr::hal::MipiDbiFirmware::parse(file.data(), file.size(), &fw);
  const bool expected = kernel_accepts(file);
  FXR_FUZZ_CHECK(s.ok() == expected, std::string("parse ") + (s.ok() ? "accepted" : "refused") +
                                         " a file of " + std::to_string(file.size()) +
                                         " bytes the kernel " + (expected ? "accepts" : "refuses") +
                                         ", detail " + std::to_string(s.detail));
  if (!s.ok()) {
    FXR_FUZZ_CHECK(fw.empty(), "a refused file left the firmware set");
    FXR_FUZZ_CHECK(s.detail >= 0 && static_cast<size_t>(s.detail) <= file.size(),
                   "error offset " + std::to_string(s.detail) + " beyond " +
                       std::to_string(file.size()) + " bytes");
  } else {
    std::vector<uint8_t> rebuilt(file.size() + 8);
    fxr::hal::MipiDbiWriter writer(rebuilt.data(), rebuilt.size());
    auto reader = fw.records();
    fxr::hal::MipiDbiRecord r;
    size_t expected_offset = kMipiDbiHeaderBytes;
    while (reader.next(&r)) {
      FXR_FUZZ_CHECK(r.offset == expected_offset, "record at " + std::to_string(r.offset) +
                                                      ", expected " +
                                                      std::to_string(expected_offset));
      FXR_FUZZ_CHECK(r.params == file.data() + r.offset + 2, "parameters not after the count");
      FXR_FUZZ_CHECK(r.offset + 2 + r.param_count <= file.size(), "record past the end");
      expected_offset = r.offset + 2 + r.param_count;
      if (r.is_delay()) {
        (void)writer.delay_ms(r.delay_ms());
      } else {
        (void)writer.command(r.command, r.params, r.param_count);
      }
    }
    FXR_FUZZ_CHECK(
        expected_offset == file.size(),
        "records end at " + std::to_string(expected_offset) + " of " + std::to_string(file.size()));
    size_t written = 0;
    const fxr::hal::Status w = writer.finish(&written);
    FXR_FUZZ_CHECK(w.ok(), "writing the records back failed, detail " + std::to_string(w.detail));
    FXR_FUZZ_CHECK(written == file.size() && std::memcmp(rebuilt.data(), file.data(), written) == 0,
                   "rewritten file differs (" + std::to_string(written) + " bytes)");
  }
  // The reader on bytes nobody validated.
  fxr::hal::MipiDbiRecordReader raw(file.data(), file.size(), 0);
  fxr::hal::MipiDbiRecord r;
  size_t end = 0;
  while (raw.next(&r)) {
    FXR_FUZZ_CHECK(r.offset + 2 + r.param_count <= file.size(), "unvalidated record past the end");
    end = r.offset + 2 + r.param_count;
  }
  FXR_FUZZ_CHECK(end <= file.size(), "reader went past the end");
  return 0;
}
