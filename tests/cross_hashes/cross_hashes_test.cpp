// The cross-target frame set (frame_set.hpp) against the hashes committed in
// frame_hashes.txt: the same bytes on x86-64, armhf and aarch64. One CTest case per frame
// source (scene and frame, or triangle list), every format and band height inside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "frame_set.hpp"

namespace fxr::cross {
namespace {

struct Expected {
  std::string line;
  int line_number = 0;
};

/// frame_hashes.txt by case id. Comments (#) and blank lines are skipped.
const std::map<std::string, Expected>& expected_hashes() {
  static const std::map<std::string, Expected> table = [] {
    std::map<std::string, Expected> t;
    std::ifstream in(FXR_CROSS_HASHES_FILE);
    EXPECT_TRUE(in.good()) << "cannot read " << FXR_CROSS_HASHES_FILE;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (line.empty() || line[0] == '#') {
        continue;
      }
      const std::string id = line.substr(0, line.find(' '));
      EXPECT_TRUE(t.emplace(id, Expected{line, n}).second)
          << FXR_CROSS_HASHES_FILE << ":" << n << ": " << id << " listed twice";
    }
    return t;
  }();
  return table;
}

/// The cases of one frame source: the id without its last part (the format).
std::string group_of(const FrameCase& c) {
  const std::string id = c.id();
  return id.substr(0, id.rfind('/'));
}

std::vector<std::string> groups() {
  std::vector<std::string> out;
  for (const FrameCase& c : frame_set()) {
    if (std::find(out.begin(), out.end(), group_of(c)) == out.end()) {
      out.push_back(group_of(c));
    }
  }
  return out;
}

class CrossHashes : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossHashes, FramesMatchTheCommittedHashes) {
  const std::map<std::string, Expected>& expected = expected_hashes();
  int checked = 0;
  for (const FrameCase& c : frame_set()) {
    if (group_of(c) != GetParam()) {
      continue;
    }
    ++checked;
    const FrameHashes h = render_case(c);
    ASSERT_TRUE(h.error.empty()) << c.id() << ": " << h.error;
    for (const int band : h.band_mismatches) {
      ADD_FAILURE() << c.id() << ": --band-height " << band << " changed the bytes";
    }
    const auto it = expected.find(c.id());
    if (it == expected.end()) {
      ADD_FAILURE() << c.id() << ": no committed hash in " << FXR_CROSS_HASHES_FILE
                    << " (regenerate it with fxr_print_cross_hashes on x86-64); this target "
                       "gives\n  "
                    << hash_line(c.id(), h);
      continue;
    }
    EXPECT_EQ(hash_line(c.id(), h), it->second.line)
        << "line " << it->second.line_number << " of " << FXR_CROSS_HASHES_FILE;
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Sources, CrossHashes, ::testing::ValuesIn(groups()),
                         [](const auto& param_info) {
                           std::string name;
                           for (const char ch : param_info.param) {
                             const bool word = std::isalnum(static_cast<unsigned char>(ch)) != 0;
                             name += word ? ch : '_';
                           }
                           return name;
                         });

// Every committed line names a case of the set: a renamed or dropped case cannot leave a
// stale hash that nothing checks.
TEST(CrossHashesFile, ListsExactlyTheFrameSet) {
  std::set<std::string> ids;
  for (const FrameCase& c : frame_set()) {
    EXPECT_TRUE(ids.insert(c.id()).second) << c.id() << " is in the set twice";
  }
  for (const auto& [id, e] : expected_hashes()) {
    EXPECT_EQ(ids.count(id), 1u) << FXR_CROSS_HASHES_FILE << ":" << e.line_number << ": " << id
                                 << " is not a case of frame_set()";
  }
  EXPECT_EQ(expected_hashes().size(), ids.size());
}

// The hash itself, so a committed value means what the header says (FNV-1a 64 test
// vectors).
TEST(CrossHashesFile, Fnv1a64KnownValues) {
  EXPECT_EQ(fnv1a64({}), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64({'a'}), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64({'f', 'o', 'o', 'b', 'a', 'r'}), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace fxr::cross
