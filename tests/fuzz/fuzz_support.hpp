// Shared by the fuzz targets: a reader that turns the fuzzer's bytes into typed values, and
// the property check that stops a run with a message naming the numbers.
//
// Each target defines LLVMFuzzerTestOneInput. With FXR_FUZZ (clang) it links libFuzzer;
// in every other build it links replay_main.cpp, which feeds it the seed corpus (a CTest).
#ifndef FXR_TESTS_FUZZ_FUZZ_SUPPORT_HPP
#define FXR_TESTS_FUZZ_FUZZ_SUPPORT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fxr_fuzz {

/// A property failed: print what and abort, so libFuzzer saves the input as a crash and the
/// replay test fails.
[[noreturn]] inline void property_failed(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s:%d: property violated: %s\n", file, line, what.c_str());
  std::fflush(stderr);
  std::abort();
}

#define FXR_FUZZ_CHECK(cond, what)                                        \
  do {                                                                    \
    if (!(cond)) {                                                        \
      ::fxr_fuzz::property_failed(__FILE__, __LINE__, std::string(what)); \
    }                                                                     \
  } while (false)

/// Consumes the input from the front; past the end every value reads as zero, so any input
/// is a valid program for the target.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  size_t remaining() const { return size_ - pos_; }
  bool empty() const { return pos_ >= size_; }

  uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  uint32_t u32() { return static_cast<uint32_t>(u16()) | (static_cast<uint32_t>(u16()) << 16); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  /// Uniform enough in [lo, hi] (hi - lo < 2^32).
  int64_t range(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int64_t>(u32() % span);
  }
  /// The next `n` bytes (fewer at the end).
  std::string bytes(size_t n) {
    const size_t k = n < remaining() ? n : remaining();
    std::string s(reinterpret_cast<const char*>(data_ + pos_), k);
    pos_ += k;
    return s;
  }
  /// Everything left.
  std::string rest() { return bytes(remaining()); }
  const uint8_t* cursor() const { return data_ + (pos_ < size_ ? pos_ : size_); }
  void skip(size_t n) { pos_ = n < remaining() ? pos_ + n : size_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace fxr_fuzz

#endif  // FXR_TESTS_FUZZ_FUZZ_SUPPORT_HPP
