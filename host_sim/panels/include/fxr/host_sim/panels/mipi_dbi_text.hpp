// The text form of panel-mipi-dbi firmware files, as notro's mipi-dbi-cmd tool reads and
// writes it: one record per line, "command 0xNN [0xPP ...]" or "delay N", '#' starts a
// comment; numbers are decimal or 0x-hex, 0..255. Plus loading a .bin with a clear message.
#ifndef FXR_HOST_SIM_PANELS_MIPI_DBI_TEXT_HPP
#define FXR_HOST_SIM_PANELS_MIPI_DBI_TEXT_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fxr/hal/mipi_dbi_firmware.hpp"
#include "fxr/host_sim/result.hpp"

namespace fxr::host_sim {

/// Text to a firmware file (header included). Errors name `source` and the line.
Result parse_mipi_dbi_text(const std::string& text, const std::string& source,
                           std::vector<uint8_t>* firmware);

/// A validated firmware file back to text (delays as "delay N", the rest as commands).
std::string format_mipi_dbi_text(const hal::MipiDbiFirmware& firmware);

/// The largest .bin file read: a real init sequence is a few hundred bytes (a record is at
/// most 257), 64 KiB holds over 250 of the longest records.
constexpr std::size_t kMaxMipiDbiFileBytes = std::size_t{1} << 16;

/// Read and validate a .bin file (a regular file of at most kMaxMipiDbiFileBytes); the error
/// names the file and the byte offset.
Result load_mipi_dbi_file(const std::string& path, std::vector<uint8_t>* bytes);

}  // namespace fxr::host_sim

#endif  // FXR_HOST_SIM_PANELS_MIPI_DBI_TEXT_HPP
