// The numeric contract's raster-stage promise (docs/contract.md rules 2-5), core against the exact
// reference on IDENTICAL snapped inputs: 0 coverage mismatches, colour within 1 LSB of 8
// bits, D16 depth within 1 LSB, fragment by fragment (each triangle drawn alone) and in the
// depth-tested frame (ignoring pixels whose depth decision was within 2 LSB).
// Corpus: random triangle lists with slivers, big triangles to the guard band, tiny, on-grid
// ties, axis-aligned edges, shared-edge meshes and fans, degenerate and out-of-band ones,
// flat shading and both cull modes at S = 4..8, plus the built-in scenes' own triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>

#include "corpus.hpp"
#include "fxr/compare/stage_compare.hpp"
#include "fxr/reference/raster.hpp"
#include "fxr/scene/scene.hpp"

namespace {

using fxr::compare::RasterStageReport;

/// The contract's limits for the raster stage.
fxr::compare::Thresholds contract() {
  fxr::compare::Thresholds t;
  t.max_coverage_mismatches = 0;
  t.max_channel_error = 1;
  t.max_depth_error = 1;
  return t;
}

/// Largest errors over every case this process ran (printed at the end of a full run).
struct Totals {
  uint64_t cases = 0;
  uint64_t fragments = 0;
  uint64_t mismatches = 0;
  int64_t colour = 0;
  int64_t depth = 0;
  std::array<fxr::compare::Histogram, 4> histogram{};
  void add(const RasterStageReport& r) {
    ++cases;
    fragments += r.fragments_matched;
    mismatches += r.coverage_mismatches();
    colour = std::max({colour, r.max_error[0], r.max_error[1], r.max_error[2]});
    depth = std::max(depth, r.max_error[3]);
    for (size_t c = 0; c < 4; ++c) {
      for (size_t b = 0; b < histogram[c].size(); ++b) {
        histogram[c][b] += r.histogram[c][b];
      }
    }
  }
};
Totals g_totals;

class TotalsPrinter : public ::testing::Environment {
 public:
  void TearDown() override {
    if (g_totals.cases < 2) {
      return;
    }
    std::cout << "[reference] raster stage over " << g_totals.cases << " cases, "
              << g_totals.fragments << " fragments: " << g_totals.mismatches
              << " coverage mismatches, max colour error " << g_totals.colour
              << " LSB, max D16 depth error " << g_totals.depth << " LSB\n";
    const char* names[4] = {"R", "G", "B", "D16"};
    for (size_t c = 0; c < 4; ++c) {
      std::cout << "[reference]   " << names[c] << " error histogram:";
      for (size_t b = 0; b < g_totals.histogram[c].size(); ++b) {
        std::cout << " " << fxr::compare::histogram_label(static_cast<int>(b)) << ": "
                  << g_totals.histogram[c][b];
      }
      std::cout << "\n";
    }
  }
};
const auto* const g_printer = ::testing::AddGlobalTestEnvironment(new TotalsPrinter);

void expect_contract(const RasterStageReport& r) {
  g_totals.add(r);
  const fxr::compare::Verdict v = fxr::compare::evaluate(r, contract());
  EXPECT_TRUE(v.pass) << fxr::compare::to_text(r, &v);
  // Spelled out as well, so a failure names the figure.
  EXPECT_EQ(r.outcome_mismatches, 0u);
  EXPECT_EQ(r.coverage_mismatches(), 0u);
  EXPECT_LE(std::max({r.max_error[0], r.max_error[1], r.max_error[2]}), 1);
  EXPECT_LE(r.max_error[3], 1);
  EXPECT_EQ(r.fragments_core, r.fragments_reference);
}

std::string test_name(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      c = '_';
    }
  }
  return s;
}

// ---------------------------------------------------------------------------------------

class TriangleListContract : public ::testing::TestWithParam<fxr_test::TriangleList> {};

TEST_P(TriangleListContract, CoreMatchesTheExactReference) {
  const fxr_test::TriangleList& list = GetParam();
  fxr::compare::RasterStageOptions o;
  o.subpixel_bits = list.subpixel_bits;
  o.cull = list.cull;
  o.shade = list.shade;
  const RasterStageReport r =
      fxr::compare::compare_raster_stage(list.vertices, list.width, list.height, o);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  if (list.name.rfind("degenerate", 0) != 0) {
    EXPECT_GT(r.fragments_matched, 0u) << "the list draws nothing";
  }
  expect_contract(r);
}

INSTANTIATE_TEST_SUITE_P(Corpus, TriangleListContract,
                         ::testing::ValuesIn(fxr_test::triangle_corpus()),
                         [](const ::testing::TestParamInfo<fxr_test::TriangleList>& p) {
                           return test_name(p.param.name);
                         });

TEST(TriangleListContract, CorpusExercisesEveryOutcome) {
  // Classified on the snapped grid as the contract does (no pixels needed for this).
  uint64_t drawn = 0;
  uint64_t culled = 0;
  uint64_t degenerate = 0;
  uint64_t outside = 0;
  for (const auto& list : fxr_test::triangle_corpus()) {
    const int64_t limit = int64_t{2048} << list.subpixel_bits;
    for (size_t i = 0; i + 3 <= list.vertices.size(); i += 3) {
      fxr::reference::SnappedTriangle t;
      bool inside = true;
      for (size_t k = 0; k < 3; ++k) {
        t[k] = fxr::compare::to_reference(list.vertices[i + k]);
        inside = inside && t[k].x >= -limit && t[k].x < limit && t[k].y >= -limit && t[k].y < limit;
      }
      const int64_t area2 = fxr::reference::twice_area(t);
      if (!inside) {
        ++outside;
      } else if (area2 == 0) {
        ++degenerate;
      } else if ((list.cull == fxr::CullMode::kCw && area2 > 0) ||
                 (list.cull == fxr::CullMode::kCcw && area2 < 0)) {
        ++culled;
      } else {
        ++drawn;
      }
    }
  }
  EXPECT_GT(drawn, 4000u);
  EXPECT_GT(culled, 100u);
  EXPECT_GT(degenerate, 100u);
  EXPECT_GT(outside, 100u);
}

// ---------------------------------------------------------------------------------------

struct SceneFrame {
  std::string scene;
  uint32_t frame;
};
void PrintTo(const SceneFrame& f, std::ostream* os) { *os << f.scene << " frame " << f.frame; }

/// Every built-in scene (builtin_scene_names(), so new ones join automatically), frames
/// 0, 4, ..., 96: one full turn of torus-2304 about y.
std::vector<SceneFrame> scene_frames() {
  std::vector<SceneFrame> v;
  for (const std::string& name : fxr::scene::builtin_scene_names()) {
    for (uint32_t k = 0; k < 100; k += 4) {
      v.push_back({name, k});
    }
  }
  return v;
}

class SceneContract : public ::testing::TestWithParam<SceneFrame> {};

TEST_P(SceneContract, RasterStageOnTheCoresOwnTriangles) {
  const auto scene = fxr::scene::builtin_scene(GetParam().scene);
  ASSERT_TRUE(scene.has_value());
  fxr::compare::StageOptions o;
  o.formats = false;
  o.end_to_end = false;
  fxr::compare::SceneStageReport r;
  std::string error;
  ASSERT_TRUE(fxr::compare::compare_scene_stages(*scene, GetParam().frame, o, &r, &error)) << error;
  // Stage 2 saw exactly what the core draws.
  EXPECT_TRUE(r.triangle_list_reproduces_frame);
  EXPECT_GT(r.raster.fragments_matched, 1000u);
  expect_contract(r.raster);
}

INSTANTIATE_TEST_SUITE_P(Builtin, SceneContract, ::testing::ValuesIn(scene_frames()),
                         [](const ::testing::TestParamInfo<SceneFrame>& p) {
                           return test_name(p.param.scene + "_frame" +
                                            std::to_string(p.param.frame));
                         });

}  // namespace
