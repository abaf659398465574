// fxr_golden: maintain the golden-frame set (tests/golden/README.md).
//
//   fxr_golden hashes [--dir D] [--profile P]   render every entry, print name, size, hash and
//                                               whether it equals the manifest (exit 1 if not)
//   fxr_golden update [--dir D] [--profile P]   re-render every entry: rewrite frames/*.png
//                                               and the manifest's sizes and hashes
//   fxr_golden firmware-source OUT.cpp [--dir D]  the set as constexpr data for firmware
//
// D defaults to the source folder of tests/golden. P is the numeric profile, 64 (the
// default: manifest.txt, frames/) or 32 (manifest32.txt, frames32/). The tests never call
// `update`.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "firmware_source.hpp"
#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/image.hpp"
#include "fxr/host_sim/image_file.hpp"
#include "golden_set.hpp"

namespace {

using fxr::golden::Entry;

int usage() {
  std::cerr << "usage: fxr_golden hashes|update [--dir D] [--profile 64|32]\n"
               "       fxr_golden firmware-source OUT.cpp [--dir D]\n";
  return 2;
}

bool render(const std::string& dir, const Entry& e, int profile, fxr::golden::Frame* frame) {
  fxr::scene::Scene scene;
  std::string error;
  if (!fxr::golden::load_entry_scene(dir, e, &scene, &error) ||
      !fxr::golden::render_golden(scene, e.frame, 0, frame, &error,
                                  fxr::golden::profile_subpixel_bits(profile))) {
    std::cerr << "fxr_golden: " << e.name << ": " << error << "\n";
    return false;
  }
  return true;
}

int hashes(const std::string& dir, const std::vector<Entry>& entries, int profile) {
  int status = 0;
  for (const Entry& e : entries) {
    fxr::golden::Frame f;
    if (!render(dir, e, profile, &f)) {
      return 1;
    }
    const uint64_t h = fxr::golden::hash_rgb(f.rgb);
    std::cout << "golden: " << e.name << " " << f.width << "x" << f.height << " hash "
              << fxr::golden::hex64(h) << (h == e.hash ? " ok" : " DIFFERS from the manifest")
              << "\n";
    status = h == e.hash ? status : 1;
  }
  return status;
}

int update(const std::string& dir, std::vector<Entry> entries, int profile) {
  // Render everything first, so a failing scene leaves every file as it was.
  std::vector<fxr::host_sim::Image> images;
  for (Entry& e : entries) {
    fxr::golden::Frame f;
    if (!render(dir, e, profile, &f)) {
      return 1;
    }
    const uint64_t h = fxr::golden::hash_rgb(f.rgb);
    std::cout << "golden: " << e.name << " " << f.width << "x" << f.height << " "
              << fxr::golden::hex64(h) << (h == e.hash ? " (unchanged)" : " (new)") << "\n";
    e.hash = h;
    e.width = f.width;
    e.height = f.height;
    fxr::host_sim::Image img = fxr::host_sim::Image::make(f.width, f.height, 3, 8);
    img.data = f.rgb;
    images.push_back(std::move(img));
  }
  const std::string frames = dir + "/" + fxr::golden::frames_folder(profile);
  std::error_code made;
  std::filesystem::create_directories(frames, made);
  for (size_t i = 0; i < entries.size(); ++i) {
    const fxr::host_sim::Result s =
        fxr::host_sim::write_image(frames + "/" + entries[i].name + ".png", images[i]);
    if (!s.ok()) {
      std::cerr << "fxr_golden: " << s.message() << "\n";
      return 1;
    }
  }
  const std::string text = fxr::golden::manifest_text(entries, profile);
  const std::string manifest = dir + "/" + fxr::golden::manifest_file(profile);
  const fxr::host_sim::Result s = fxr::host_sim::write_file_atomic(
      manifest, reinterpret_cast<const uint8_t*>(text.data()), text.size());
  if (!s.ok()) {
    std::cerr << "fxr_golden: " << s.message() << "\n";
    return 1;
  }
  std::cout << "golden: wrote " << entries.size() << " frames and " << manifest << "\n";
  return 0;
}

int firmware_source(const std::string& dir, const std::vector<Entry>& entries,
                    const std::string& out_path) {
  std::ostringstream text;
  std::string error;
  if (!fxr::golden::write_firmware_source(entries, dir, text, &error)) {
    std::cerr << "fxr_golden: " << error << "\n";
    return 1;
  }
  const std::string s = text.str();
  const fxr::host_sim::Result st = fxr::host_sim::write_file_atomic(
      out_path, reinterpret_cast<const uint8_t*>(s.data()), s.size());
  if (!st.ok()) {
    std::cerr << "fxr_golden: " << st.message() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string dir = fxr::golden::golden_dir();
  std::vector<std::string> positional;
  int profile = 64;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--dir" && i + 1 < args.size()) {
      dir = args[++i];
    } else if (args[i] == "--profile" && i + 1 < args.size()) {
      const std::string p = args[++i];
      if (p != "64" && p != "32") {
        std::cerr << "fxr_golden: --profile takes 64 or 32, not '" << p << "'\n";
        return 2;
      }
      profile = std::stoi(p);
    } else if (!args[i].empty() && args[i][0] == '-') {
      return usage();
    } else {
      positional.push_back(args[i]);
    }
  }
  if (positional.empty()) {
    return usage();
  }
  std::vector<Entry> entries;
  std::string error;
  // The 32-bit set starts as the 64-bit one's entries: `update --profile 32` writes it.
  const std::string manifest = dir + "/" + fxr::golden::manifest_file(profile);
  const bool first_32 =
      profile == 32 && positional[0] == "update" && !std::filesystem::exists(manifest);
  if (!fxr::golden::read_manifest(first_32 ? dir + "/manifest.txt" : manifest, &entries, &error)) {
    std::cerr << "fxr_golden: " << error << "\n";
    return 1;
  }
  const std::string& command = positional[0];
  if (command == "hashes" && positional.size() == 1) {
    return hashes(dir, entries, profile);
  }
  if (command == "update" && positional.size() == 1) {
    return update(dir, entries, profile);
  }
  if (command == "firmware-source" && positional.size() == 2) {
    return firmware_source(dir, entries, positional[1]);
  }
  return usage();
}
