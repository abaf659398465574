#include "textured_manifest.hpp"

#include "render/textured_draw.hpp"

#include <fstream>
#include <sstream>

namespace fxr::test {

std::string textured_data_dir() { return std::string(FXR_TEXTURED_DATA_DIR); }

bool read_textured_manifest(const std::string& path, std::vector<TexturedEntry>* out,
                            std::string* error) {
  const auto& filters = tools::texture_filter_names();
  const auto& wraps = tools::texture_wrap_names();
  const auto& combines = tools::texture_combine_names();
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  out->clear();
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    std::istringstream words(line.substr(0, line.find('#')));
    TexturedEntry e;
    std::string hash;
    if (!(words >> e.name)) {
      continue;
    }
    if (!(words >> hash) || hash.rfind("0x", 0) != 0) {
      *error = where + "expected a name and a 0x hash";
      return false;
    }
    e.hash = std::stoull(hash, nullptr, 16);
    std::string w;
    while (words >> w) {
      if (w == "--perspective" || w == "--mipmap") {
        e.options.push_back(w);
        (w == "--perspective" ? e.perspective : e.mipmap) = true;
        continue;
      }
      std::string value;
      if (!(words >> value)) {
        *error = where + w + " needs a value";
        return false;
      }
      if (w == "--texture") {
        e.texture = value;
        continue;
      }
      e.options.push_back(w);
      e.options.push_back(value);
      if (w == "--filter" && filters.count(value) != 0) {
        e.sampler.filter = filters.at(value);
      } else if (w == "--wrap" && wraps.count(value) != 0) {
        e.sampler.wrap_u = e.sampler.wrap_v = wraps.at(value);
      } else if (w == "--combine" && combines.count(value) != 0) {
        e.sampler.combine = combines.at(value);
      } else {
        *error = where + "unknown option '" + w + " " + value + "'";
        return false;
      }
    }
    out->push_back(e);
  }
  return true;
}

}  // namespace fxr::test
