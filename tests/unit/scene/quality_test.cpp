// Quality presets: what each fills in, an explicit key beating the preset, and bad preset names.
#include <gtest/gtest.h>

#include "morgana/engine/error.hpp"
#include "morgana/scene/quality.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/scene/scene_schema.hpp"
#include "morgana/scene/scene_waves.hpp"

using namespace morgana::scene;

TEST(Quality, EachPresetFillsTheSettingsTheSceneLeavesOpen) {
  const Scene open = parse_scene("{}", "s.json");  // 1280x720
  EXPECT_FALSE(open.quality.has_value());
  const Scene low = with_quality(open, Quality::low);
  EXPECT_EQ(low.ocean.fft_size, 128u);
  EXPECT_EQ(low.ocean.cascades, 2u);
  EXPECT_DOUBLE_EQ(low.ocean.grid_cell_px, 10.0);
  EXPECT_EQ(low.ocean.shading, "vertex");
  EXPECT_EQ(low.sky.shading, "automatic");
  EXPECT_EQ(low.quality, "low");
  const Scene high = with_quality(open, Quality::high);
  EXPECT_EQ(high.ocean.fft_size, 256u);
  EXPECT_EQ(high.ocean.cascades, 4u);
  EXPECT_DOUBLE_EQ(high.ocean.grid_cell_px, 6.0);
  EXPECT_EQ(high.ocean.shading, "pixel");
  const Scene reference = with_quality(open, Quality::reference);
  EXPECT_EQ(reference.ocean.fft_size, 512u);
  EXPECT_DOUBLE_EQ(reference.ocean.grid_cell_px, 2.0);
  EXPECT_EQ(reference.sky.shading, "per-pixel");
  // Every preset's scene passes the table's checks, and its waves are defined.
  for (const Scene& s : {low, high, reference}) {
    EXPECT_NO_THROW(validate_scene(s));
    EXPECT_EQ(waves_settings(s.ocean).size, s.ocean.fft_size);
  }
}

TEST(Quality, SmallPicturesKeepThirtySixGridRows) {
  Scene small = parse_scene(R"({"width": 160, "height": 90})", "s.json");
  EXPECT_DOUBLE_EQ(with_quality(small, Quality::low).ocean.grid_cell_px, 2.5);
  EXPECT_DOUBLE_EQ(with_quality(small, Quality::reference).ocean.grid_cell_px, 2.0);
  small.height = 36;
  EXPECT_DOUBLE_EQ(with_quality(small, Quality::high).ocean.grid_cell_px, 2.0);
  small.height = 360;
  EXPECT_DOUBLE_EQ(with_quality(small, Quality::low).ocean.grid_cell_px, 10.0);
  small.ocean.grid_cell_px = 16.0;  // given: kept
  EXPECT_DOUBLE_EQ(with_quality(small, Quality::low).ocean.grid_cell_px, 16.0);
}

TEST(Quality, AnExplicitKeyBeatsThePreset) {
  const Scene s = parse_scene(R"({"quality": "low", "ocean": {"fft_size": 512, "shading": "pixel"}})", "s.json");
  EXPECT_EQ(scene_quality(s, Quality::high), Quality::low);
  const Scene drawn = with_quality(s, scene_quality(s, Quality::high));
  EXPECT_EQ(drawn.ocean.fft_size, 512u);       // given
  EXPECT_EQ(drawn.ocean.shading, "pixel");     // given
  EXPECT_EQ(drawn.ocean.cascades, 2u);         // low's
  EXPECT_DOUBLE_EQ(drawn.ocean.grid_cell_px, 10.0);
}

TEST(Quality, AutoAndAbsentTakeTheHostsChoice) {
  EXPECT_EQ(scene_quality(parse_scene("{}", "s.json"), Quality::high), Quality::high);
  EXPECT_EQ(scene_quality(parse_scene(R"({"quality": "auto"})", "s.json"), Quality::low), Quality::low);
  EXPECT_EQ(scene_quality(parse_scene(R"({"quality": "reference"})", "s.json"), Quality::low), Quality::reference);
}

TEST(Quality, UnknownPresetsAndUnresolvedWavesAreErrors) {
  try {
    parse_scene("{\n \"quality\": \"ultra\"\n}", "s.json");
    FAIL();
  } catch (const morgana::InputError& e) {
    EXPECT_STREQ(e.what(), "s.json:2: quality: \"ultra\" is not one of auto, low, high, reference");
  }
  Scene code;
  code.quality = "ultra";
  EXPECT_THROW(validate_scene(code), morgana::InputError);
  EXPECT_THROW(scene_quality(code, Quality::low), morgana::InputError);
  // The waves of a scene whose preset was not applied are refused, not drawn with a 0² grid.
  EXPECT_THROW(waves_settings(Scene{}.ocean), morgana::Error);
  try {
    parse_scene(R"({"ocean": {"grid_cell_px": 1}})", "s.json");
    FAIL();
  } catch (const morgana::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the allowed range [2, 64] (or 0: the quality preset's)"),
              std::string::npos)
        << e.what();
  }
}
