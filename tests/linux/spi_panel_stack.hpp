// The SPI panel stack the spidev/GPIO tests drive (spidev_gpio_test.cpp and
// spi_fault_injection_test.cpp): the real SpidevTransport, GpiodPins and LinuxClock under an
// ST7789 240x240 driver, a damage-tracking display and the resync wrapper, wired to the panel
// emulator of the rig in spidev_rig.hpp.
#ifndef FXR_TESTS_LINUX_SPI_PANEL_STACK_HPP
#define FXR_TESTS_LINUX_SPI_PANEL_STACK_HPP

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fxr/hal/damage_tracking_display.hpp"
#include "fxr/hal/dc_pin_bus.hpp"
#include "fxr/hal/linux/gpiod_pins.hpp"
#include "fxr/hal/linux/linux_clock.hpp"
#include "fxr/hal/linux/resync_display.hpp"
#include "fxr/hal/linux/spidev_transport.hpp"
#include "fxr/hal/panels/panel_catalog.hpp"
#include "fxr/host_sim/panels/emulator_catalog.hpp"
#include "hal_test_support.hpp"
#include "spidev_rig.hpp"

// ASSERT_HAL_OK with the backend's message.
#define ASSERT_LINUX_OK(expr, message)                                                  \
  do {                                                                                  \
    const ::fxr::hal::Status s_ = (expr);                                               \
    ASSERT_TRUE(s_.ok()) << #expr << " -> " << ::fxr::hal_test::status_text(s_) << ": " \
                         << (message);                                                  \
  } while (false)

namespace fxr::linux_test {

// The stack of `fxr run --display st7789-240x240 --spi /dev/spidev0.0 --dc gpiochip0:24
// --reset gpiochip0:25 --backlight gpiochip0:18 --speed 62500000 --rotate 90`.
struct SpiStack {
  std::unique_ptr<host_sim::PanelEmulator> emulator;
  hal::linux_backend::SpidevTransport spi;
  hal::linux_backend::GpiodPins pins;
  hal::linux_backend::LinuxClock clock;
  std::unique_ptr<hal::DcPinBus> bus;
  std::unique_ptr<hal::PanelDriver> driver;
  std::vector<uint8_t> framebuffer;
  std::unique_ptr<hal::DamageTrackingDisplay> tracking;
  std::unique_ptr<hal::linux_backend::ResyncDisplay> display;
  hal::Rotation rotation = hal::Rotation::k90;
};

// Fatal failures inside: call through ASSERT_NO_FATAL_FAILURE.
inline void build_stack(SpiStack* s) {
  const host_sim::EmulatorModule* module = host_sim::find_emulator_module("st7789-240x240");
  ASSERT_NE(module, nullptr);
  s->emulator = host_sim::make_emulator(*module);
  s->emulator->set_backlight_wired(true);
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    rig().emulator = s->emulator.get();
  }
  ASSERT_LINUX_OK(s->spi.open(default_spi()), s->spi.last_error());
  ASSERT_LINUX_OK(s->pins.open(default_pins()), s->pins.last_error());
  s->bus = std::make_unique<hal::DcPinBus>(s->spi, s->pins);
  hal::PanelOptions options;
  ASSERT_TRUE(hal::default_panel_options("st7789-240x240", &options));
  options.rotation = s->rotation;
  s->driver = hal::make_panel_driver("st7789-240x240",
                                     hal::PanelIo{s->bus.get(), &s->pins, &s->clock}, &options);
  ASSERT_NE(s->driver, nullptr);
  hal::Panel& panel = s->driver->panel();
  ASSERT_LINUX_OK(panel.init(), s->spi.last_error() + s->pins.last_error());
  s->framebuffer.assign(hal::DamageTrackingDisplay::required_bytes(panel), 0);
  s->tracking = std::make_unique<hal::DamageTrackingDisplay>(
      panel, s->framebuffer.data(), static_cast<uint32_t>(s->framebuffer.size()));
  s->display = std::make_unique<hal::linux_backend::ResyncDisplay>(*s->tracking);
}

// The emulated glass against a frame, under the rig's lock (the emulator is fed from
// umockdev's worker thread).
inline hal_test::Comparison glass_vs(const SpiStack& s, const hal_test::TestFrame& f,
                                     const std::string& label) {
  std::lock_guard<std::mutex> lock(rig().mutex);
  return hal_test::compare_glass(*s.emulator, f, s.rotation, label);
}

}  // namespace fxr::linux_test

#endif  // FXR_TESTS_LINUX_SPI_PANEL_STACK_HPP
