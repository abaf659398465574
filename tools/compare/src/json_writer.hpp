// A minimal JSON writer for the reports (no dependency): objects, arrays, strings with the
// required escapes, integers exactly, doubles with 9 significant digits, non-finite
// doubles as null. Output is indented by two spaces per level.
#ifndef FXR_COMPARE_JSON_WRITER_HPP
#define FXR_COMPARE_JSON_WRITER_HPP

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fxr::compare::detail {

class JsonWriter {
 public:
  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }

  JsonWriter& key(const std::string& k) {
    separator();
    string_literal(k);
    out_ += ": ";
    after_key_ = true;
    return *this;
  }

  JsonWriter& value(const std::string& s) {
    separator();
    string_literal(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(bool b) {
    separator();
    out_ += b ? "true" : "false";
    return *this;
  }
  JsonWriter& value(int64_t v) {
    separator();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(uint64_t v) {
    separator();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(int v) { return value(static_cast<int64_t>(v)); }
  JsonWriter& value(uint32_t v) { return value(static_cast<uint64_t>(v)); }
  JsonWriter& value(double v) {
    separator();
    if (!std::isfinite(v)) {
      out_ += "null";
      return *this;
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    out_ += buf;
    return *this;
  }
  JsonWriter& null() {
    separator();
    out_ += "null";
    return *this;
  }

  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }

  const std::string& str() const { return out_; }

 private:
  size_t depth() const { return first_.size(); }

  JsonWriter& open(char c) {
    separator();
    out_ += c;
    first_.push_back(1);
    return *this;
  }
  JsonWriter& close(char c) {
    const bool empty = first_.empty() || first_.back();
    if (!first_.empty()) {
      first_.pop_back();
    }
    if (!empty) {
      newline();
    }
    out_ += c;
    return *this;
  }
  void newline() {
    out_ += '\n';
    out_.append(2 * depth(), ' ');
  }
  void separator() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (first_.empty()) {
      return;
    }
    if (!first_.back()) {
      out_ += ',';
    }
    first_.back() = 0;
    newline();
  }
  void string_literal(const std::string& s) {
    out_ += '"';
    for (unsigned char c : s) {
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\r':
          out_ += "\\r";
          break;
        case '\t':
          out_ += "\\t";
          break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out_ += buf;
          } else {
            out_ += static_cast<char>(c);
          }
      }
    }
    out_ += '"';
  }

  std::string out_;
  std::vector<char> first_;  // per open level: no element written yet
  bool after_key_ = false;
};

}  // namespace fxr::compare::detail

#endif  // FXR_COMPARE_JSON_WRITER_HPP
