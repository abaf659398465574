// Fuzz target: loading a panel-mipi-dbi file and its text form (host_sim/panels/
// mipi_dbi_text.hpp). Input: byte 0 picks the mode, the rest is the file.
//   even: the rest as a .bin, written to a file and read by load_mipi_dbi_file (the bounded
//         regular-file reader, then the kernel's validation);
//   odd:  the rest as mipi-dbi-cmd text, parsed by parse_mipi_dbi_text.
// Properties: load_mipi_dbi_file accepts exactly what MipiDbiFirmware::parse accepts (within
// kMaxMipiDbiFileBytes) and returns the file's bytes; a refusal names the file and leaves the
// output empty; text that parses gives a valid firmware file whose text form parses back to
// the same bytes.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/hal/mipi_dbi_firmware.hpp"
#include "fxr/host_sim/panels/mipi_dbi_text.hpp"

namespace {

const std::string& scratch_path() {
  static const std::string path = [] {
    const char* base = std::getenv("TMPDIR");
    std::string p =
        std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/fxr-fuzz-mipi-XXXXXX";
    const int fd = mkstemp(p.data());
    if (fd >= 0) {
      close(fd);
    }
    return p;
  }();
  return path;
}

void check_loader(const uint8_t* data, size_t size) {
  const std::string& path = scratch_path();
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  file.close();
  if (!file) {
    return;
  }
  fxr::hal::MipiDbiFirmware fw;
  const bool valid = fxr::hal::MipiDbiFirmware::parse(data, size, &fw).ok() &&
                     size <= fxr::host_sim::kMaxMipiDbiFileBytes;
  std::vector<uint8_t> bytes = {0xAA};
  const fxr::host_sim::Result s = fxr::host_sim::load_mipi_dbi_file(path, &bytes);
  FXR_FUZZ_CHECK(s.ok() == valid, "the loader " + std::string(s.ok() ? "accepted" : "refused") +
                                      " a file of " + std::to_string(size) +
                                      " bytes that parse() " + (valid ? "accepts" : "refuses") +
                                      (s.ok() ? "" : ": " + s.message()));
  if (s.ok()) {
    FXR_FUZZ_CHECK(bytes == std::vector<uint8_t>(data, data + size),
                   "the loaded bytes differ from the file's");
  } else {
    FXR_FUZZ_CHECK(s.message().rfind(path + ": ", 0) == 0,
                   "the error does not name the file: " + s.message());
    FXR_FUZZ_CHECK(bytes == std::vector<uint8_t>{0xAA}, "a refusal changed the output");
  }
}

void check_text(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<uint8_t> bin;
  const fxr::host_sim::Result s = fxr::host_sim::parse_mipi_dbi_text(text, "fuzz.txt", &bin);
  if (!s.ok()) {
    FXR_FUZZ_CHECK(s.message().rfind("fuzz.txt", 0) == 0,
                   "the error does not name the source: " + s.message());
    return;
  }
  fxr::hal::MipiDbiFirmware fw;
  const fxr::hal::Status parsed = fxr::hal::MipiDbiFirmware::parse(bin.data(), bin.size(), &fw);
  FXR_FUZZ_CHECK(parsed.ok(),
                 "parsed text gave an invalid file, detail " + std::to_string(parsed.detail));
  std::vector<uint8_t> again;
  const fxr::host_sim::Result back =
      fxr::host_sim::parse_mipi_dbi_text(fxr::host_sim::format_mipi_dbi_text(fw), "back", &again);
  FXR_FUZZ_CHECK(back.ok(), "the text form of a valid file does not parse: " + back.message());
  FXR_FUZZ_CHECK(again == bin, "text -> file -> text -> file changed the bytes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) {
    return 0;
  }
  if ((data[0] & 1u) == 0) {
    check_loader(data + 1, size - 1);
  } else {
    check_text(data + 1, size - 1);
  }
  return 0;
}
