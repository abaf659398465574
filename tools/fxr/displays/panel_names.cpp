#include "displays/run_display.hpp"
#include "fxr/hal/panels/panel_catalog.hpp"

namespace fxr::tools {

std::string resolve_panel_name(const std::string& name) {
  const std::vector<std::string> names = hal::panel_driver_names();
  for (const std::string& n : names) {
    if (n == name) {
      return n;
    }
  }
  for (const std::string& n : names) {  // a driver name: its first (most common) module
    if (n.size() > name.size() && n.compare(0, name.size(), name) == 0 && n[name.size()] == '-') {
      return n;
    }
  }
  return std::string();
}

}  // namespace fxr::tools
