// Running an init sequence in panel-mipi-dbi record form (see mipi_dbi_firmware.hpp): the
// drivers' built-in sequences and user firmware files go through this one interpreter.
#ifndef FXR_HAL_PANELS_INIT_RECORDS_HPP
#define FXR_HAL_PANELS_INIT_RECORDS_HPP

#include <stdint.h>

#include "fxr/hal/bus.hpp"
#include "fxr/hal/clock.hpp"
#include "fxr/hal/mipi_dbi_firmware.hpp"

namespace fxr::hal {

/// What running a sequence saw, for the driver's own bookkeeping.
struct InitRecordsTrace {
  bool slept_out = false;             ///< the sequence sent SLPOUT (and no SLPIN after it)
  uint64_t last_sleep_change_us = 0;  ///< clock time of its last SLPOUT/SLPIN, if any
  bool sleep_changed = false;
};

/// Send every record: a delay record waits on `clock`, any other record is a command with its
/// parameters (D/C low, then high).
Status run_init_records(Bus& bus, Clock& clock, MipiDbiRecordReader records,
                        InitRecordsTrace* trace = nullptr);

}  // namespace fxr::hal

#endif  // FXR_HAL_PANELS_INIT_RECORDS_HPP
