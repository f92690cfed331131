// The edits the panel's widgets and `--set` make: typed from the scene table, checked against its ranges and
// choices before they touch the scene.
#include <gtest/gtest.h>

#include "morgana/engine/error.hpp"
#include "morgana/scene/scene_schema.hpp"
#include "scene_edit.hpp"

namespace morgana::demo {
namespace {

TEST(SceneEdit, ParsesEveryTypeOfTheTable) {
  scene::Scene s;
  apply_edit(s, parse_edit("sky.turbidity=8"));
  EXPECT_DOUBLE_EQ(s.sky.turbidity, 8.0);
  apply_edit(s, parse_edit("ocean.fft_size=128"));
  EXPECT_EQ(s.ocean.fft_size, 128u);
  apply_edit(s, parse_edit("ocean.seed=4294967295"));
  EXPECT_EQ(s.ocean.seed, 4294967295ull);
  apply_edit(s, parse_edit("ocean.enabled=false"));
  EXPECT_FALSE(s.ocean.enabled);
  apply_edit(s, parse_edit("tonemap.operator=reinhard"));
  EXPECT_EQ(s.tonemap.op, "reinhard");
  apply_edit(s, parse_edit("atmosphere.profile=duct"));
  EXPECT_EQ(s.atmosphere.profile, "duct");
  apply_edit(s, parse_edit("atmosphere.bands_nm=450,550.5,650"));
  EXPECT_EQ(s.atmosphere.bands_nm, (std::vector<double>{450, 550.5, 650}));
  apply_edit(s, parse_edit("atmosphere.bands_nm="));
  EXPECT_TRUE(s.atmosphere.bands_nm.empty());  // the default bands
  apply_edit(s, parse_edit("sun.date_utc=2026-06-21T19:45:00Z"));
  EXPECT_EQ(s.sun.date_utc.value_or(""), "2026-06-21T19:45:00Z");
  apply_edit(s, parse_edit("sun.date_utc="));
  EXPECT_FALSE(s.sun.date_utc.has_value());
}

TEST(SceneEdit, RefusesWhatTheTableDoesNotAllowAndLeavesTheScene) {
  scene::Scene s;
  const double turbidity = s.sky.turbidity;
  const auto message = [&](const std::string& text) {
    try {
      apply_edit(s, parse_edit(text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("sky.turbidity=11").find("sky.turbidity: 11 is outside the allowed range [1, 10]"), std::string::npos);
  EXPECT_NE(message("ocean.fft_size=100").find("must be one of 64, 128, 256, 512"), std::string::npos);
  EXPECT_NE(message("ocean.cascades=2.5").find("ocean.cascades: must be an integer"), std::string::npos);
  EXPECT_NE(message("ocean.seed=-1").find("outside the allowed range"), std::string::npos);  // before it wraps
  EXPECT_NE(message("tonemap.operator=aces").find("\"aces\" is not one of"), std::string::npos);
  EXPECT_NE(message("ocean.enabled=yes").find("is not true or false"), std::string::npos);
  EXPECT_NE(message("sky.turbidity=high").find("\"high\" is not a number"), std::string::npos);
  EXPECT_NE(message("atmosphere.bands_nm=500,900").find("900 is outside the allowed range [380, 780]"), std::string::npos);
  EXPECT_NE(message("sky.turbidty=3").find("not a scene key"), std::string::npos);
  EXPECT_NE(message("turbidity").find("expected KEY=VALUE"), std::string::npos);
  EXPECT_EQ(s.sky.turbidity, turbidity);
  EXPECT_THROW(apply_edit(s, SceneEdit{"sky.turbidity", true}), InputError);  // a value of the wrong type
}

// Every key of the table goes through the edit path: its default value, as a widget would send it, is accepted.
TEST(SceneEdit, EveryKeyTakesItsDefault) {
  for (const scene::SceneField& f : scene::scene_schema()) {
    scene::Scene defaults, target;
    SceneEdit edit{std::string(f.key), {}};
    std::visit(
        [&](auto* v) {
          using T = std::remove_pointer_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>) edit.value = *v;
          else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<double>>) edit.value = *v;
          else if constexpr (std::is_same_v<T, std::optional<std::string>>) edit.value = v->value_or("");
          else edit.value = double(*v);
        },
        f.ref(defaults));
    EXPECT_NO_THROW(apply_edit(target, edit)) << f.key;
    EXPECT_FALSE(describe(edit).empty());
  }
}

}  // namespace
}  // namespace morgana::demo
