// The scene table drives the reader and the check of scenes built in code alike: each row reads into its own
// member, and a value just outside a row's range gives the same message from a file and from code.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "morgana/engine/error.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/scene/scene_schema.hpp"
#include "test_paths.hpp"

using namespace morgana::scene;

namespace {
using json = nlohmann::json;

// {"ocean": {"fft_size": value}} for the key "ocean.fft_size".
std::string file_with(const SceneField& field, const json& value) {
  const size_t dot = field.key.find('.');
  json root = json::object();
  if (dot == std::string_view::npos)
    root[std::string(field.key)] = value;
  else
    root[std::string(field.key.substr(0, dot))][std::string(field.key.substr(dot + 1))] = value;
  // The rules across keys: with automatic exposure, ev is a compensation within [-10, 10]; the eye must be above
  // half the significant wave height (a calm sea lets it down to the table's 0.5 m).
  if (field.key == "tonemap.ev") root["tonemap"]["auto_exposure"] = false;
  if (field.key == "camera.height_m") root["ocean"]["wind_speed_mps"] = 0;
  return root.dump();
}

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const morgana::InputError& e) {
    return e.what();
  }
  return "";
}

bool is_numeric(const SceneField& field, Scene& s) {
  return std::holds_alternative<double*>(field.ref(s)) || std::holds_alternative<uint32_t*>(field.ref(s)) ||
         std::holds_alternative<uint64_t*>(field.ref(s));
}

double numeric(const SceneField& field, Scene& s) {
  return std::visit(
      [](auto* v) -> double {
        if constexpr (std::is_arithmetic_v<std::remove_pointer_t<decltype(v)>>) return double(*v);
        return NAN;
      },
      field.ref(s));
}
}  // namespace

TEST(SceneSchema, EveryNumericRowReadsItsOwnMemberAtBothEndsOfItsRange) {
  int checked = 0;
  for (const SceneField& field : scene_schema()) {
    Scene probe;
    if (!is_numeric(field, probe)) continue;
    for (const double end : {field.min, field.max}) {
      const double value = field.values.empty() ? end : (end == field.min ? field.values.front() : field.values.back());
      Scene s = parse_scene(file_with(field, value), "s.json");
      EXPECT_EQ(numeric(field, s), value) << field.key;
      ++checked;
    }
  }
  EXPECT_GE(checked, 2 * 23);
}

TEST(SceneSchema, JustOutsideTheRangeTheFileAndTheCodeSayTheSame) {
  int checked = 0;
  for (const SceneField& field : scene_schema()) {
    Scene s;
    if (!is_numeric(field, s)) continue;
    const double outside = field.max + std::max(1.0, std::abs(field.max) * 1e-3);
    std::visit(
        [&](auto* v) {
          using T = std::remove_pointer_t<decltype(v)>;
          if constexpr (std::is_arithmetic_v<T>) *v = T(outside);
        },
        field.ref(s));
    const std::string from_code = error_of([&] { validate_scene(s); });
    const std::string from_file = error_of([&] { parse_scene(file_with(field, numeric(field, s)), "s.json"); });
    EXPECT_EQ(from_code, std::string(field.key) + ": " + value_problem(field, numeric(field, s)));
    EXPECT_EQ(from_file, "s.json:1: " + from_code);
    EXPECT_NE(from_code.find("is outside the allowed range " + range_text(field)), std::string::npos) << from_code;
    ++checked;
  }
  EXPECT_GE(checked, 23);
}

TEST(SceneSchema, ScenesBuiltInCodeAreCheckedLikeFiles) {
  for (const std::string& name : builtin_names()) EXPECT_NO_THROW(validate_scene(builtin_scene(name))) << name;
  EXPECT_NO_THROW(validate_scene(Scene{}));
  Scene s;
  s.ocean.spectrum = "foo";  // once silently Pierson-Moskowitz
  EXPECT_EQ(error_of([&] { validate_scene(s); }), "ocean.spectrum: \"foo\" is not one of jonswap, pm");
  s = Scene{};
  s.tonemap.op = "aces";
  EXPECT_EQ(error_of([&] { validate_scene(s); }),
            "tonemap.operator: \"aces\" is not one of hue_preserving, pbr_neutral, uncharted2, reinhard, reinhard_white, "
            "linear");
  s = Scene{};
  s.ocean.fft_size = 100;
  EXPECT_EQ(error_of([&] { validate_scene(s); }), "ocean.fft_size: must be one of 64, 128, 256, 512 (or 0: the quality preset's)");
  s = Scene{};
  s.sky.turbidity = NAN;
  EXPECT_EQ(error_of([&] { validate_scene(s); }), "sky.turbidity: nan is outside the allowed range [1, 10]");
  s = Scene{};
  s.atmosphere.bands_nm = {450, 900};
  EXPECT_EQ(error_of([&] { validate_scene(s); }), "atmosphere.bands_nm.1: 900 is outside the allowed range [380, 780]");
  s.atmosphere.bands_nm.assign(17, 550);
  EXPECT_EQ(error_of([&] { validate_scene(s); }), "atmosphere.bands_nm: must be a list of 1 to 16 wavelengths in nm");
  s.atmosphere.bands_nm.clear();  // the atmosphere module's default bands
  EXPECT_NO_THROW(validate_scene(s));
}

TEST(SceneSchema, UnknownEnumStringsInFilesNameTheAllowedValues) {
  EXPECT_EQ(error_of([] { parse_scene(R"({"ocean": {"spectrum": "foo"}})", "s.json"); }),
            "s.json:1: ocean.spectrum: \"foo\" is not one of jonswap, pm");
  EXPECT_EQ(error_of([] { parse_scene(R"({"ocean": {"spectrum": 3}})", "s.json"); }),
            "s.json:1: ocean.spectrum: must be one of jonswap, pm");
}

// docs/scene-format.md is generated from the table; MORGANA_UPDATE_DOCS=1 rewrites it.
TEST(SceneFormat, CommittedDocMatchesTheTable) {
  const std::string path = morgana::test::data_dir() + "/../../docs/scene-format.md";
  const std::string generated = scene_format_markdown();
  if (const char* update = std::getenv("MORGANA_UPDATE_DOCS"); update && std::string(update) == "1") {
    std::ofstream(path, std::ios::binary) << generated;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " is missing: run with MORGANA_UPDATE_DOCS=1";
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), generated) << path << " is stale: run with MORGANA_UPDATE_DOCS=1";
  for (const SceneField& field : scene_schema())
    EXPECT_NE(generated.find("`" + std::string(field.key) + "`"), std::string::npos) << field.key;
}
