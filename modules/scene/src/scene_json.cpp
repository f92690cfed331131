// Scene JSON: every key optional (defaults in scene.hpp), unknown keys and out-of-range values are errors that
// name the file, the line and the key with its allowed range. The keys, types and ranges come from the table in
// scene_schema.cpp.
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "morgana/engine/error.hpp"
#include "morgana/engine/json_lines.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/scene/scene_schema.hpp"
#include "morgana/scene/sea_state.hpp"

namespace morgana::scene {

namespace {
using json = nlohmann::json;

class Reader {
 public:
  Reader(const std::string& text, std::string source) : source_(std::move(source)), lines_(json_value_lines(text)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    auto it = lines_.find(pointer);
    std::ostringstream msg;
    msg << source_;
    if (it != lines_.end()) msg << ":" << it->second;
    msg << ": " << key_name(pointer) << ": " << message;
    throw InputError(msg.str());
  }

  // Checks that `object` is an object with only `keys`.
  void object(const json& object, const std::string& pointer, const std::set<std::string>& keys) const {
    if (!object.is_object()) fail(pointer, "must be an object");
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!keys.count(it.key())) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        fail(pointer + "/" + it.key(), "unknown key (allowed here: " + list + ")");
      }
  }

  // Reads `field` from `object` (the JSON object of its section at `pointer`) into the scene, if present.
  void read(const json& object, const std::string& pointer, const SceneField& field, Scene& scene) const {
    const std::string_view key = field.key.substr(field.key.find('.') + 1);  // npos + 1 == 0: a top-level key
    const std::string name(key);
    if (!object.contains(name)) return;
    const json& v = object[name];
    const std::string p = pointer + "/" + name;
    const std::string range = range_text(field);
    std::visit(
        [&](auto* out) {
          using T = std::remove_pointer_t<decltype(out)>;
          if constexpr (std::is_same_v<T, double>) {
            if (!v.is_number()) fail(p, "must be a number in " + range);
            check(p, value_problem(field, v.get<double>()));
            *out = v.get<double>();
          } else if constexpr (std::is_same_v<T, uint32_t> || std::is_same_v<T, uint64_t>) {
            if (!v.is_number_integer() && !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
              fail(p, "must be an integer in " + range);
            check(p, value_problem(field, v.get<double>()));  // before the conversion, which would wrap
            *out = T(v.get<double>());
          } else if constexpr (std::is_same_v<T, bool>) {
            if (!v.is_boolean()) fail(p, "must be true or false");
            *out = v.get<bool>();
          } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, std::optional<std::string>>) {
            if (!v.is_string())
              fail(p, field.choices.empty() ? "must be a string" : "must be one of " + choices_text(field));
            check(p, choice_problem(field, v.get<std::string>()));
            *out = v.get<std::string>();
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            check(p, list_problem(field, v.is_array() ? v.size() : 0));
            out->clear();
            for (size_t i = 0; i < v.size(); ++i) {
              const std::string entry = p + "/" + std::to_string(i);
              if (!v[i].is_number()) fail(entry, "must be a number in " + range);
              check(entry, value_problem(field, v[i].get<double>()));
              out->push_back(v[i].get<double>());
            }
          }
        },
        field.ref(scene));
  }

 private:
  void check(const std::string& pointer, const std::string& problem) const {
    if (!problem.empty()) fail(pointer, problem);
  }
  static std::string key_name(const std::string& pointer) {
    std::string name = pointer.substr(pointer.empty() ? 0 : 1);
    for (char& c : name)
      if (c == '/') c = '.';
    return name.empty() ? "scene" : name;
  }
  std::string source_;
  std::map<std::string, int> lines_;
};
}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source + ":" + std::to_string(line_of_byte(text, e.byte)) + ": not valid JSON (" + e.what() + ")");
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  const Reader r(text, source);
  // The keys each object allows, from the table; "" is the top level, which also holds the sections.
  std::map<std::string, std::set<std::string>> keys;
  for (const std::string_view section : scene_sections()) keys[""].insert(std::string(section));
  for (const SceneField& field : scene_schema()) {
    const size_t dot = field.key.find('.');
    const std::string section(dot == std::string_view::npos ? "" : field.key.substr(0, dot));
    keys[section].insert(std::string(field.key.substr(dot + 1)));
  }
  r.object(root, "", keys[""]);
  for (const std::string_view section : scene_sections()) {
    const std::string name(section);
    if (root.contains(name)) r.object(root[name], "/" + name, keys[name]);
  }
  Scene s;
  for (const SceneField& field : scene_schema()) {
    const size_t dot = field.key.find('.');
    if (dot == std::string_view::npos) {
      r.read(root, "", field, s);
    } else if (const std::string section(field.key.substr(0, dot)); root.contains(section)) {
      r.read(root[section], "/" + section, field, s);
    }
  }
  if (s.sun.date_utc && (root.at("sun").contains("elevation_deg") || root.at("sun").contains("azimuth_deg")))
    r.fail("/sun/date_utc", "give either date_utc (with latitude_deg, longitude_deg) or elevation_deg/azimuth_deg");
  if (s.tonemap.auto_exposure && std::abs(s.tonemap.ev) > 10.0)
    r.fail("/tonemap/ev", "an exposure compensation (auto_exposure) must lie in [-10, 10]");
  if (const std::string problem =
          eye_among_the_crests(s.camera.height_m, lowest_eye_height_m(s.ocean), s.ocean.wind_speed_mps);
      !problem.empty())
    r.fail("/camera/height_m", problem);
  return s;
}

Scene load_scene(const std::string& name_or_file) {
  for (const std::string& name : builtin_names())
    if (name == name_or_file) return builtin_scene(name);
  std::ifstream in(name_or_file, std::ios::binary);
  if (!in) {
    std::string names;
    for (const auto& n : builtin_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("scene " + name_or_file + ": no such file, and not a built-in scene (" + names + ")");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), name_or_file);
}

}  // namespace morgana::scene
