// The stage-by-stage scene report: all three stages and end to end on built-in scenes, its
// verdict under the contract's limits, its text and JSON forms, and that a failing stage
// fails the verdict.
#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "fxr/compare/stage_compare.hpp"
#include "fxr/scene/scene.hpp"

namespace {

fxr::compare::StageThresholds contract() {
  fxr::compare::StageThresholds t;
  t.raster.max_coverage_mismatches = 0;
  t.raster.max_channel_error = 1;
  t.raster.max_depth_error = 1;
  t.max_position_error = 1.75;  // the vertex stage's measured bounds (vertex_stage_test.cpp)
  t.max_colour_error = 0.0175;
  t.formats_bit_exact = true;
  return t;
}

fxr::compare::SceneStageReport run(const char* name, uint32_t frame) {
  const auto scene = fxr::scene::builtin_scene(name);
  EXPECT_TRUE(scene.has_value());
  fxr::compare::SceneStageReport r;
  std::string error;
  EXPECT_TRUE(fxr::compare::compare_scene_stages(*scene, frame, {}, &r, &error)) << error;
  return r;
}

TEST(StageReport, TorusFrameAllStages) {
  const auto r = run("torus-2304", 7);
  const auto v = fxr::compare::evaluate(r, contract());
  const std::string text = fxr::compare::to_text(r, &v);
  EXPECT_TRUE(v.pass) << text;
  std::cout << text;
  EXPECT_NE(text.find("1. vertex stage"), std::string::npos);
  EXPECT_NE(text.find("2. raster stage"), std::string::npos);
  EXPECT_NE(text.find("3. output formats"), std::string::npos);
  EXPECT_NE(text.find("end to end"), std::string::npos);
  EXPECT_EQ(r.formats.size(), 12u);  // 8 formats, 4 of them also dithered
  for (const auto& f : r.formats) {
    EXPECT_TRUE(f.bytes.identical()) << f.name << (f.dither ? " dithered" : "");
  }
  // End to end the frames differ only where the vertex stage moved a vertex: compare
  // coarsely (the exact figures are printed above).
  ASSERT_TRUE(r.end_to_end_image.valid);
  EXPECT_GT(r.end_to_end_image.psnr_db, 30.0);
  EXPECT_LT(r.end_to_end_coverage.mismatches(), r.end_to_end_coverage.covered_a / 50);

  const auto json = nlohmann::json::parse(fxr::compare::to_json(r, &v));
  EXPECT_EQ(json["scene"], "torus-2304");
  EXPECT_EQ(json["frame"], 7);
  EXPECT_TRUE(json["verdict"]["pass"].get<bool>());
  EXPECT_EQ(json["raster_stage"]["coverage"]["mismatches"], 0);
  EXPECT_LE(json["raster_stage"]["errors"]["depth"]["max"].get<int>(), 1);
  EXPECT_EQ(json["formats"].size(), 12u);
  EXPECT_TRUE(json["triangle_list_reproduces_frame"].get<bool>());
  EXPECT_GT(json["vertex_stage"]["compared"].get<int>(), 1000);
  EXPECT_TRUE(json["end_to_end"]["image"]["psnr_db"].is_number());
}

TEST(StageReport, ShapesFrame) {
  const auto r = run("shapes", 11);
  const auto v = fxr::compare::evaluate(r, contract());
  EXPECT_TRUE(v.pass) << fxr::compare::to_text(r, &v);
  EXPECT_GT(r.raster.drawn, 100u);
  EXPECT_GT(r.raster.culled, 100u);
}

TEST(StageReport, AFailingStageFailsTheVerdict) {
  auto r = run("torus-2304", 0);
  ASSERT_TRUE(fxr::compare::evaluate(r, contract()).pass);
  auto broken = r;
  broken.raster.only_core = 1;
  EXPECT_FALSE(fxr::compare::evaluate(broken, contract()).pass);
  broken = r;
  broken.raster.max_error[3] = 2;
  EXPECT_FALSE(fxr::compare::evaluate(broken, contract()).pass);
  broken = r;
  broken.vertex.max_position_error = 5;
  EXPECT_FALSE(fxr::compare::evaluate(broken, contract()).pass);
  broken = r;
  broken.formats[0].bytes.differing = 1;
  const auto v = fxr::compare::evaluate(broken, contract());
  ASSERT_FALSE(v.pass);
  EXPECT_NE(v.failures[0].find("format rgb565"), std::string::npos) << v.failures[0];
}

TEST(StageReport, OddWidthAndClearColourFormatsStage) {
  // An odd width (Gray4's padding nibble) and a grey background behind the shapes.
  auto scene = fxr::scene::builtin_scene("shapes");
  ASSERT_TRUE(scene.has_value());
  scene->width = 101;
  scene->height = 67;
  scene->clear_colour = {90, 140, 200};
  fxr::compare::SceneStageReport r;
  std::string error;
  ASSERT_TRUE(fxr::compare::compare_scene_stages(*scene, 3, {}, &r, &error)) << error;
  const auto v = fxr::compare::evaluate(r, contract());
  EXPECT_TRUE(v.pass) << fxr::compare::to_text(r, &v);
}

TEST(StageReport, RasterStageRejectsBadRequests) {
  const auto r = fxr::compare::compare_raster_stage({}, 0, 10, {});
  EXPECT_FALSE(r.problem.empty());
  EXPECT_FALSE(fxr::compare::evaluate(r, fxr::compare::Thresholds{}).pass);
  fxr::compare::RasterStageOptions o;
  o.subpixel_bits = 9;
  EXPECT_FALSE(fxr::compare::compare_raster_stage({}, 10, 10, o).problem.empty());
}

}  // namespace

namespace {

/// The torus with another shading model: the reference's per-pixel modes against the core's.
fxr::compare::SceneStageReport torus_with(fxr::ShadeModel shade, bool perspective, uint32_t frame) {
  auto scene = fxr::scene::builtin_scene("torus-2304");
  EXPECT_TRUE(scene.has_value());
  scene->shading = shade;
  scene->perspective_correct = perspective;
  fxr::compare::StageOptions o;
  o.formats = false;
  fxr::compare::SceneStageReport r;
  std::string error;
  EXPECT_TRUE(fxr::compare::compare_scene_stages(*scene, frame, o, &r, &error)) << error;
  return r;
}

TEST(StageReport, PerPixelShadingModesEndToEnd) {
  struct Mode {
    fxr::ShadeModel shade;
    bool perspective;
    const char* name;
  };
  for (const Mode& m : {Mode{fxr::ShadeModel::kPhong, false, "Phong"},
                        Mode{fxr::ShadeModel::kPhong, true, "Phong, perspective-correct"},
                        Mode{fxr::ShadeModel::kGouraud, true, "Gouraud, perspective-correct"},
                        Mode{fxr::ShadeModel::kFlat, false, "flat"}}) {
    const auto r = torus_with(m.shade, m.perspective, 5);
    const auto v = fxr::compare::evaluate(r, contract());
    EXPECT_TRUE(v.pass) << m.name << "\n" << fxr::compare::to_text(r, &v);
    EXPECT_EQ(r.raster_colour_compared, m.shade != fxr::ShadeModel::kPhong && !m.perspective);
    ASSERT_TRUE(r.end_to_end_image.valid);
    std::cout << "[reference] torus-2304 frame 5, " << m.name << ": end to end PSNR "
              << r.end_to_end_image.psnr_db << " dB, max error " << r.end_to_end_image.max_abs
              << " LSB, " << r.end_to_end_image.differing_pixels << " differing pixels, "
              << r.end_to_end_coverage.mismatches() << " coverage mismatches\n";
    EXPECT_GT(r.end_to_end_image.psnr_db, 40.0) << m.name;
  }
}

}  // namespace
