#include "golden_set.hpp"

#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "fxr/app/frame_hash.hpp"
#include "fxr/scene/fixed_scene.hpp"
#include "fxr/scene/scene_file.hpp"
#include "fxr/scene/scene_renderer.hpp"

namespace fxr::golden {
namespace {

bool parse_size(const std::string& s, int32_t* w, int32_t* h) {
  const size_t x = s.find('x');
  if (x == std::string::npos || x == 0 || x + 1 >= s.size()) {
    return false;
  }
  try {
    size_t used_w = 0;
    size_t used_h = 0;
    const int wv = std::stoi(s.substr(0, x), &used_w);
    const int hv = std::stoi(s.substr(x + 1), &used_h);
    if (used_w != x || used_h != s.size() - x - 1 || wv < 1 || hv < 1) {
      return false;
    }
    *w = wv;
    *h = hv;
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

bool parse_hash(const std::string& s, uint64_t* hash) {
  if (s.size() != 18 || s[0] != '0' || s[1] != 'x') {
    return false;
  }
  uint64_t v = 0;
  for (size_t i = 2; i < s.size(); ++i) {
    const char c = s[i];
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (d < 0) {
      return false;
    }
    v = v << 4 | static_cast<uint64_t>(d);
  }
  *hash = v;
  return true;
}

}  // namespace

bool read_manifest(const std::string& path, std::vector<Entry>* entries, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open the manifest";
    return false;
  }
  std::vector<Entry> out;
  std::set<std::string> names;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const size_t hash_mark = line.find('#');
    std::istringstream words(line.substr(0, hash_mark));
    std::vector<std::string> w;
    for (std::string word; words >> word;) {
      w.push_back(word);
    }
    if (w.empty()) {
      continue;
    }
    Entry e;
    if (w.size() != 5) {
      *error =
          where + "expected 5 fields (name scene frame WxH hash), got " + std::to_string(w.size());
      return false;
    }
    e.name = w[0];
    e.scene = w[1];
    try {
      size_t used = 0;
      const unsigned long f = std::stoul(w[2], &used);
      if (used != w[2].size() || f > 100000) {
        throw std::out_of_range("frame");
      }
      e.frame = static_cast<uint32_t>(f);
    } catch (const std::exception&) {
      *error = where + "frame must be an integer 0..100000, got \"" + w[2] + "\"";
      return false;
    }
    if (!parse_size(w[3], &e.width, &e.height)) {
      *error = where + "size must be WxH, got \"" + w[3] + "\"";
      return false;
    }
    if (!parse_hash(w[4], &e.hash)) {
      *error = where + "hash must be 0x and 16 lower-case hex digits, got \"" + w[4] + "\"";
      return false;
    }
    if (!names.insert(e.name).second) {
      *error = where + "duplicate name \"" + e.name + "\"";
      return false;
    }
    out.push_back(e);
  }
  *entries = std::move(out);
  return true;
}

std::string manifest_file(int profile) { return profile == 32 ? "manifest32.txt" : "manifest.txt"; }

std::string frames_folder(int profile) { return profile == 32 ? "frames32" : "frames"; }

int profile_subpixel_bits(int profile) { return profile == 32 ? kProfile32 : kProfile64; }

std::string manifest_text(const std::vector<Entry>& entries, int profile) {
  std::ostringstream s;
  if (profile == 32) {
    s << "# Golden frames of the 32-bit profile (4 subpixel bits; tests/golden/README.md): name,\n"
         "# scene, frame number, size, FNV-1a 64 of the raw RGB888 frame. The PNG of each entry\n"
         "# is frames32/<name>.png. Regenerate with `fxr_golden update --profile 32`.\n";
  } else {
    s << "# Golden frames (tests/golden/README.md): name, scene (built-in or a path relative to\n"
         "# tests/golden), frame number, size, FNV-1a 64 of the raw RGB888 frame. The PNG of each\n"
         "# entry is frames/<name>.png. Regenerate with `fxr_golden update` (never by the "
         "tests).\n";
  }
  for (const Entry& e : entries) {
    s << std::left << std::setw(22) << e.name << " " << std::setw(30) << e.scene << " "
      << std::setw(4) << e.frame << " " << std::setw(8)
      << (std::to_string(e.width) + "x" + std::to_string(e.height)) << " " << hex64(e.hash) << "\n";
  }
  return s.str();
}

bool load_entry_scene(const std::string& dir, const Entry& entry, scene::Scene* out,
                      std::string* error) {
  if (auto builtin = scene::builtin_scene(entry.scene)) {
    *out = *builtin;
    return true;
  }
  return scene::load_scene_file(dir + "/" + entry.scene, out, error);
}

bool render_golden(const scene::Scene& desc, uint32_t frame, int32_t band_rows, Frame* out,
                   std::string* error, int subpixel_bits) {
  scene::FixedScene fixed;
  if (!fixed.load(desc, error)) {
    return false;
  }
  if (desc.width > max_frame_side(subpixel_bits) || desc.height > max_frame_side(subpixel_bits)) {
    *error = "the frame is larger than the profile's " +
             std::to_string(max_frame_side(subpixel_bits)) + " px a side";
    return false;
  }
  scene::SceneRenderer renderer(fixed, subpixel_bits);
  renderer.prepare(frame);
  const int32_t w = desc.width;
  const int32_t h = desc.height;
  const int32_t rows = band_rows <= 0 || band_rows > h ? h : band_rows;
  const uint32_t stride = FormatRgb888::row_bytes(w, 0);
  std::vector<uint8_t> band(static_cast<size_t>(stride) * static_cast<size_t>(rows));
  std::vector<uint16_t> depth(static_cast<size_t>(w) * static_cast<size_t>(rows));
  out->width = w;
  out->height = h;
  out->rgb.assign(static_cast<size_t>(stride) * static_cast<size_t>(h), 0);
  out->stats = RasterStats{};
  for (int32_t y0 = 0; y0 < h; y0 += rows) {
    RenderTarget<FormatRgb888, DepthD16> rt;
    rt.frame_width = w;
    rt.frame_height = h;
    rt.band_y0 = y0;
    rt.band_rows = std::min(rows, h - y0);
    rt.plane[0] = band.data();
    rt.plane_stride[0] = stride;
    rt.depth = depth.data();
    renderer.draw_band(rt, &out->stats);
    std::copy(band.begin(), band.begin() + static_cast<std::ptrdiff_t>(stride) * rt.band_rows,
              out->rgb.begin() + static_cast<std::ptrdiff_t>(stride) * y0);
  }
  return true;
}

uint64_t hash_rgb(const std::vector<uint8_t>& rgb) {
  app::FrameHash64 h;
  h.add(rgb.data(), static_cast<uint32_t>(rgb.size()));
  return h.value;
}

std::string hex64(uint64_t value) {
  std::string text = "0x";
  for (int shift = 60; shift >= 0; shift -= 4) {
    text += "0123456789abcdef"[(value >> shift) & 0xFu];
  }
  return text;
}

std::string golden_dir() { return FXR_GOLDEN_DIR; }

}  // namespace fxr::golden
