#include "fxr/hal/panels/init_records.hpp"

#include "fxr/hal/panels/dcs.hpp"

namespace fxr::hal {

Status run_init_records(Bus& bus, Clock& clock, MipiDbiRecordReader records,
                        InitRecordsTrace* trace) {
  MipiDbiRecord r;
  while (records.next(&r)) {
    if (r.is_delay()) {
      FXR_HAL_TRY(delay_ms(clock, r.delay_ms()));
      continue;
    }
    FXR_HAL_TRY(write_command(bus, r.command, r.params, r.param_count));
    if (trace != nullptr && (r.command == dcs::kExitSleep || r.command == dcs::kEnterSleep)) {
      trace->slept_out = r.command == dcs::kExitSleep;
      trace->sleep_changed = true;
      trace->last_sleep_change_us = clock.now_us();
    }
  }
  return kOkStatus;
}

}  // namespace fxr::hal
