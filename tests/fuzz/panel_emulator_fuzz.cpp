// Fuzz target: the panel emulators (host_sim/panels), fed arbitrary byte streams with
// arbitrary D/C levels, reset and backlight changes and times.
// Input: byte 0 picks the module (every entry of the catalog), then operations:
//   op & 3 == 0 / 1: a chunk of command / data bytes (length = next byte, then the bytes)
//   op & 3 == 2:     a pin change (bit 2: reset or backlight, bit 3: level)
//   op & 3 == 3:     time passes: (op >> 2) * 2^(next byte & 31) ns
// Properties: every byte is counted once; errors are capped at kMaxErrors with the total
// counted and name offsets of bytes that arrived; the glass has the module's size; and the
// same stream delivered one byte per call gives the same glass and the same errors (bytes
// of one call share their arrival time, so chunking must not matter).
#include <memory>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fxr/host_sim/panels/emulator_catalog.hpp"

namespace hs = fxr::host_sim;
namespace hal = fxr::hal;

namespace {

void run(hs::PanelEmulator* panel, const uint8_t* data, size_t size, bool byte_by_byte,
         uint64_t* sent) {
  fxr_fuzz::ByteReader in(data, size);
  uint64_t time_ns = 0;
  *sent = 0;
  while (!in.empty()) {
    const uint8_t op = in.u8();
    switch (op & 3) {
      case 0:
      case 1: {
        const hal::DcLevel dc = (op & 3) == 0 ? hal::DcLevel::kCommand : hal::DcLevel::kData;
        const std::string bytes = in.bytes(in.u8());
        const auto* p = reinterpret_cast<const uint8_t*>(bytes.data());
        if (byte_by_byte) {
          for (size_t i = 0; i < bytes.size(); ++i) {
            panel->receive(dc, p + i, 1, time_ns);
          }
        } else {
          panel->receive(dc, p, bytes.size(), time_ns);
        }
        *sent += bytes.size();
        break;
      }
      case 2:
        panel->set_pin((op & 4) != 0 ? hal::Pin::kReset : hal::Pin::kBacklight,
                       (op & 8) != 0 ? hal::Level::kHigh : hal::Level::kLow, time_ns);
        break;
      default: {
        const uint64_t step = static_cast<uint64_t>(op >> 2) << (in.u8() & 31);
        time_ns += step;  // < 2^38 per step and at most ~2^20 steps: no wrap
        break;
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0 || size > 8192) {
    return 0;  // large inputs only slow the search (each pixel costs the same)
  }
  const auto& modules = hs::emulator_modules();
  const hs::EmulatorModule& module = modules[data[0] % modules.size()];
  const bool wired = (data[0] & 0x80) != 0;
  std::unique_ptr<hs::PanelEmulator> chunked = hs::make_emulator(module);
  std::unique_ptr<hs::PanelEmulator> single = hs::make_emulator(module);
  chunked->set_backlight_wired(wired);
  single->set_backlight_wired(wired);
  uint64_t sent = 0;
  uint64_t sent_again = 0;
  run(chunked.get(), data + 1, size - 1, false, &sent);
  run(single.get(), data + 1, size - 1, true, &sent_again);

  FXR_FUZZ_CHECK(chunked->bytes_received() == sent,
                 module.name + ": " + std::to_string(chunked->bytes_received()) +
                     " bytes counted, " + std::to_string(sent) + " sent");
  FXR_FUZZ_CHECK(chunked->errors().size() <= hs::PanelEmulator::kMaxErrors &&
                     chunked->error_count() >= chunked->errors().size(),
                 module.name + ": " + std::to_string(chunked->errors().size()) + " errors kept, " +
                     std::to_string(chunked->error_count()) + " counted");
  for (const hs::ProtocolError& e : chunked->errors()) {
    FXR_FUZZ_CHECK(e.offset <= sent, module.name + ": error at offset " + std::to_string(e.offset) +
                                         " of " + std::to_string(sent) + " bytes: " + e.message);
    FXR_FUZZ_CHECK(!e.message.empty(), module.name + ": an error without a message");
  }
  const hs::Image a = chunked->glass();
  const hs::Image b = single->glass();
  FXR_FUZZ_CHECK(
      a.valid() && a.width == chunked->glass_width() && a.height == chunked->glass_height(),
      module.name + ": glass " + std::to_string(a.width) + "x" + std::to_string(a.height));
  FXR_FUZZ_CHECK(a.data == b.data, module.name + ": the glass depends on how bytes are chunked");
  FXR_FUZZ_CHECK(chunked->error_report() == single->error_report() &&
                     chunked->error_count() == single->error_count(),
                 module.name + ": errors depend on chunking:\n" + chunked->error_report() +
                     "---\n" + single->error_report());
  return 0;
}
