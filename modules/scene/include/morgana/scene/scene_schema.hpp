#pragma once
// The scene format as one table: every key with its type, allowed range, unit and meaning. The JSON reader, the
// check of scenes built in code (validate_scene) and docs/scene-format.md (scene_format_markdown) all read it, so
// a range is written once. Defaults are the member initialisers in scene.hpp; the table reads them from Scene{}.
//
// Adding a key: the member in scene.hpp, one row in scene_schema.cpp, then regenerate the docs
// (MORGANA_UPDATE_DOCS=1 ctest -R SceneFormat).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "morgana/scene/scene.hpp"

namespace morgana::scene {

// The member of a Scene a key reads into; its type is the key's JSON type.
using FieldRef = std::variant<double*, uint32_t*, uint64_t*, bool*, std::string*, std::optional<std::string>*,
                              std::vector<double>*>;

struct SceneField {
  std::string_view key;              // dotted: "ocean.wind_speed_mps" is "wind_speed_mps" in the "ocean" object
  FieldRef (*ref)(Scene&) = nullptr;  // where the value lives
  double min = 0, max = 0;           // numbers, integers and the entries of a list
  std::vector<std::string> choices;  // strings: the allowed values (empty: any string)
  std::vector<double> values;        // integers: the allowed values when not every one in [min, max] is
  bool zero_is_preset = false;       // numbers and integers: 0 takes the quality preset's value
  size_t max_count = 0;              // lists: 1 to max_count entries in a file (empty in code: the default)
  std::string_view entries;          // lists: what an entry is, for messages ("wavelengths")
  std::string_view unit;
  std::string_view doc;
};

// Every key of the format, in the order of the documentation.
const std::vector<SceneField>& scene_schema();
// The row of `key` ("sky.turbidity"); Error for a key the table does not have.
const SceneField& scene_field(std::string_view key);
// The JSON objects that hold keys ("sun", "sky", ...), in the order they first appear in the table.
std::vector<std::string_view> scene_sections();

// "[min, max]" and "a, b, c" (the allowed strings or integers), as messages and the docs write them.
std::string range_text(const SceneField& field);
std::string choices_text(const SceneField& field);

// What is wrong with a value of `field` (empty: nothing). The message has no key: "11 is outside the allowed range
// [1, 10]". value_problem checks a number or integer (entry of a list included), choice_problem a string,
// list_problem the length of a list.
std::string value_problem(const SceneField& field, double value);
std::string choice_problem(const SceneField& field, const std::string& value);
std::string list_problem(const SceneField& field, size_t count);

// Throws InputError "KEY: MESSAGE" for the first value of a scene built in code that the table does not allow.
void validate_scene(const Scene& scene);

// docs/scene-format.md, generated from the table.
std::string scene_format_markdown();

}  // namespace morgana::scene
