#include "report_parts.hpp"

#include <cmath>
#include <cstdio>

namespace fxr::compare::detail {

std::string format_double(double v, int digits) {
  if (std::isinf(v)) {
    return v > 0 ? "inf" : "-inf";
  }
  if (std::isnan(v)) {
    return "nan";
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void write_json(JsonWriter& w, const Histogram& h) {
  w.begin_object();
  for (int i = 0; i < kHistogramBins; ++i) {
    w.field(histogram_label(i), h[static_cast<size_t>(i)]);
  }
  w.end_object();
}

void write_json(JsonWriter& w, const ImageDiff& d) {
  w.begin_object();
  w.field("valid", d.valid);
  if (!d.valid) {
    w.field("problem", d.problem);
    w.end_object();
    return;
  }
  w.field("width", d.width).field("height", d.height).field("channels", d.channels);
  w.field("pixels", d.pixels).field("ignored", d.ignored);
  w.field("differing_pixels", d.differing_pixels).field("max_abs_error", d.max_abs);
  w.key("per_channel").begin_array();
  for (int c = 0; c < d.channels; ++c) {
    const ChannelStats& cs = d.channel[static_cast<size_t>(c)];
    w.begin_object();
    w.field("differing", cs.differing).field("max_abs", cs.max_abs).field("mean_abs", cs.mean_abs);
    w.key("histogram");
    write_json(w, cs.histogram);
    w.end_object();
  }
  w.end_array();
  w.key("histogram");
  write_json(w, d.histogram);
  w.field("mse", d.mse);
  w.field("psnr_db", d.psnr_db);  // null when identical
  w.field("identical", d.differing_pixels == 0);
  w.key("worst").begin_array();
  for (const PixelError& e : d.worst) {
    w.begin_object();
    w.field("x", e.x).field("y", e.y).field("error", e.error);
    w.key("a").begin_array();
    for (int c = 0; c < d.channels; ++c) {
      w.value(e.a[static_cast<size_t>(c)]);
    }
    w.end_array();
    w.key("b").begin_array();
    for (int c = 0; c < d.channels; ++c) {
      w.value(e.b[static_cast<size_t>(c)]);
    }
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

void write_json(JsonWriter& w, const CoverageDiff& d) {
  w.begin_object();
  w.field("valid", d.valid);
  if (!d.valid) {
    w.field("problem", d.problem);
    w.end_object();
    return;
  }
  w.field("covered_a", d.covered_a).field("covered_b", d.covered_b);
  w.field("only_a", d.only_a).field("only_b", d.only_b).field("mismatches", d.mismatches());
  w.key("first_mismatches").begin_array();
  for (const auto& p : d.first_mismatches) {
    w.begin_array().value(p[0]).value(p[1]).end_array();
  }
  w.end_array();
  w.end_object();
}

void write_json(JsonWriter& w, const DepthDiff& d) {
  w.begin_object();
  w.field("valid", d.valid);
  if (!d.valid) {
    w.field("problem", d.problem);
    w.end_object();
    return;
  }
  w.field("compared", d.compared).field("ignored", d.ignored).field("differing", d.differing);
  w.field("max_abs_error", d.max_abs).field("mean_abs_error", d.mean_abs);
  w.key("histogram");
  write_json(w, d.histogram);
  w.key("worst").begin_array();
  for (const DepthError& e : d.worst) {
    w.begin_object();
    w.field("x", e.x).field("y", e.y).field("error", e.error).field("a", e.a).field("b", e.b);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

void write_json(JsonWriter& w, const Verdict& v) {
  w.begin_object();
  w.field("pass", v.pass);
  w.key("failures").begin_array();
  for (const std::string& f : v.failures) {
    w.value(f);
  }
  w.end_array();
  w.end_object();
}

std::string histogram_text(const Histogram& h) {
  std::string s;
  for (int i = 0; i < kHistogramBins; ++i) {
    s += std::string(i == 0 ? "" : "  ") + histogram_label(i) + ": " +
         std::to_string(h[static_cast<size_t>(i)]);
  }
  return s;
}

std::string text(const ImageDiff& d, const std::string& in) {
  if (!d.valid) {
    return in + "not compared: " + d.problem + "\n";
  }
  static const char* const kNames[3] = {"R", "G", "B"};
  std::string s = in + std::to_string(d.width) + "x" + std::to_string(d.height) + ", " +
                  std::to_string(d.channels) + " channel(s), " + std::to_string(d.pixels) +
                  " pixels compared";
  if (d.ignored != 0) {
    s += ", " + std::to_string(d.ignored) + " ignored";
  }
  s += "\n" + in + "differing pixels: " + std::to_string(d.differing_pixels) +
       ", max error: " + std::to_string(d.max_abs) + " LSB, PSNR: " + format_double(d.psnr_db, 2) +
       " dB\n";
  for (int c = 0; c < d.channels; ++c) {
    const ChannelStats& cs = d.channel[static_cast<size_t>(c)];
    s += in + (d.channels == 1 ? "Y" : kNames[c]) + ": max " + std::to_string(cs.max_abs) +
         ", mean " + format_double(cs.mean_abs, 5) + ", differing " + std::to_string(cs.differing) +
         "\n";
  }
  s += in + "histogram (pixels by max channel error): " + histogram_text(d.histogram) + "\n";
  if (!d.worst.empty()) {
    s += in + "worst pixels:\n";
    for (const PixelError& e : d.worst) {
      s += in + "  (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ") error " +
           std::to_string(e.error) + ": ";
      for (int k = 0; k < 2; ++k) {
        const auto& v = k == 0 ? e.a : e.b;
        s += k == 0 ? "a " : " vs b ";
        for (int c = 0; c < d.channels; ++c) {
          s += (c == 0 ? "" : ",") + std::to_string(v[static_cast<size_t>(c)]);
        }
      }
      s += "\n";
    }
  }
  return s;
}

std::string text(const CoverageDiff& d, const std::string& in) {
  if (!d.valid) {
    return in + "not compared: " + d.problem + "\n";
  }
  std::string s = in + "covered: a " + std::to_string(d.covered_a) + ", b " +
                  std::to_string(d.covered_b) + "; mismatches: " + std::to_string(d.mismatches()) +
                  " (only a " + std::to_string(d.only_a) + ", only b " + std::to_string(d.only_b) +
                  ")\n";
  if (!d.first_mismatches.empty()) {
    s += in + "first mismatches:";
    for (const auto& p : d.first_mismatches) {
      s += " (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ")";
    }
    s += "\n";
  }
  return s;
}

std::string text(const DepthDiff& d, const std::string& in) {
  if (!d.valid) {
    return in + "not compared: " + d.problem + "\n";
  }
  std::string s = in + std::to_string(d.compared) + " values compared";
  if (d.ignored != 0) {
    s += ", " + std::to_string(d.ignored) + " ignored";
  }
  s += "; differing " + std::to_string(d.differing) + ", max error " + std::to_string(d.max_abs) +
       " LSB, mean " + format_double(d.mean_abs, 5) + "\n";
  s += in + "histogram: " + histogram_text(d.histogram) + "\n";
  if (!d.worst.empty()) {
    s += in + "worst:";
    for (const DepthError& e : d.worst) {
      s += " (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ") " + std::to_string(e.a) +
           " vs " + std::to_string(e.b) + ";";
    }
    s += "\n";
  }
  return s;
}

std::string text(const Verdict& v, const std::string& in) {
  std::string s = in + (v.pass ? "PASS" : "FAIL") + "\n";
  for (const std::string& f : v.failures) {
    s += in + "  " + f + "\n";
  }
  return s;
}

}  // namespace fxr::compare::detail
