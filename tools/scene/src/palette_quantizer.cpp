#include "fxr/scene/palette_quantizer.hpp"

#include <algorithm>
#include <map>

namespace fxr::scene {
namespace {

struct Counted {
  Rgb colour;
  uint64_t count;
};

/// A box of distinct colours, [begin, end) of the working array.
struct Box {
  size_t begin;
  size_t end;
};

int channel_range(const std::vector<Counted>& colours, const Box& box, int channel) {
  int lo = 255;
  int hi = 0;
  for (size_t i = box.begin; i < box.end; ++i) {
    lo = std::min<int>(lo, colours[i].colour[static_cast<size_t>(channel)]);
    hi = std::max<int>(hi, colours[i].colour[static_cast<size_t>(channel)]);
  }
  return hi - lo;
}

/// The widest channel of a box and its range.
std::pair<int, int> widest(const std::vector<Counted>& colours, const Box& box) {
  int best = 0;
  int range = -1;
  for (int c = 0; c < 3; ++c) {
    const int r = channel_range(colours, box, c);
    if (r > range) {
      range = r;
      best = c;
    }
  }
  return {best, range};
}

Rgb mean_colour(const std::vector<Counted>& colours, const Box& box) {
  uint64_t sum[3] = {0, 0, 0};
  uint64_t total = 0;
  for (size_t i = box.begin; i < box.end; ++i) {
    for (size_t c = 0; c < 3; ++c) {
      sum[c] += colours[i].colour[c] * colours[i].count;
    }
    total += colours[i].count;
  }
  Rgb out{};
  for (size_t c = 0; c < 3; ++c) {
    out[c] = static_cast<uint8_t>((2 * sum[c] + total) / (2 * total));  // half up
  }
  return out;
}

uint32_t distance2(const Rgb& a, const Rgb& b) {
  uint32_t d = 0;
  for (size_t c = 0; c < 3; ++c) {
    const int e = int{a[c]} - int{b[c]};
    d += static_cast<uint32_t>(e * e);
  }
  return d;
}

}  // namespace

Palette quantize_palette(const std::vector<Rgb>& texels, uint32_t size) {
  std::map<Rgb, uint64_t> counts;  // ordered by (r, g, b)
  for (const Rgb& t : texels) {
    ++counts[t];
  }
  std::vector<Counted> colours;
  colours.reserve(counts.size());
  for (const auto& [colour, count] : counts) {
    colours.push_back(Counted{colour, count});
  }
  Palette palette;
  if (colours.size() <= size) {
    for (const Counted& c : colours) {
      palette.entries.push_back(c.colour);
    }
  } else {
    std::vector<Box> boxes = {Box{0, colours.size()}};
    while (boxes.size() < size) {
      size_t pick = boxes.size();
      int pick_range = 0;
      int pick_channel = 0;
      for (size_t b = 0; b < boxes.size(); ++b) {
        const auto [channel, range] = widest(colours, boxes[b]);
        if (range > pick_range) {
          pick = b;
          pick_range = range;
          pick_channel = channel;
        }
      }
      if (pick == boxes.size()) {
        break;  // every box holds one colour
      }
      Box& box = boxes[pick];
      const auto first = colours.begin() + static_cast<std::ptrdiff_t>(box.begin);
      const auto last = colours.begin() + static_cast<std::ptrdiff_t>(box.end);
      const auto c = static_cast<size_t>(pick_channel);
      std::sort(first, last, [c](const Counted& a, const Counted& b) {
        return a.colour[c] != b.colour[c] ? a.colour[c] < b.colour[c] : a.colour < b.colour;
      });
      uint64_t total = 0;
      for (size_t i = box.begin; i < box.end; ++i) {
        total += colours[i].count;
      }
      uint64_t running = 0;
      size_t split = box.begin;
      while (split < box.end - 1) {
        running += colours[split].count;
        ++split;
        if (2 * running >= total) {
          break;
        }
      }
      const Box upper{split, box.end};
      box.end = split;
      boxes.insert(boxes.begin() + static_cast<std::ptrdiff_t>(pick) + 1, upper);
    }
    for (const Box& box : boxes) {
      palette.entries.push_back(mean_colour(colours, box));
    }
  }
  palette.indices.reserve(texels.size());
  for (const Rgb& t : texels) {
    uint32_t best = 0;
    uint32_t best_d = UINT32_MAX;
    for (uint32_t i = 0; i < palette.entries.size(); ++i) {
      const uint32_t d = distance2(t, palette.entries[i]);
      if (d < best_d) {
        best = i;
        best_d = d;
      }
    }
    palette.indices.push_back(static_cast<uint8_t>(best));
  }
  return palette;
}

}  // namespace fxr::scene
