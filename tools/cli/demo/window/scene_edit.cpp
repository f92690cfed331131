#include "scene_edit.hpp"

#include <cmath>
#include <sstream>

#include "morgana/engine/error.hpp"
#include "morgana/scene/scene_schema.hpp"

namespace morgana::demo {

namespace {
const scene::SceneField& field_of(const std::string& key) {
  for (const scene::SceneField& f : scene::scene_schema())
    if (f.key == key) return f;
  std::string keys;
  for (const scene::SceneField& f : scene::scene_schema()) keys += (keys.empty() ? "" : ", ") + std::string(f.key);
  throw InputError(key + ": not a scene key (keys: " + keys + ")");
}

[[noreturn]] void wrong_type(const scene::SceneField& f, const char* wanted) {
  throw InputError(std::string(f.key) + ": must be " + wanted);
}

void check(const scene::SceneField& f, const std::string& problem) {
  if (!problem.empty()) throw InputError(std::string(f.key) + ": " + problem);
}

double number(const std::string& key, const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InputError(key + ": \"" + text + "\" is not a number");
  return v;
}
}  // namespace

void apply_edit(scene::Scene& scene, const SceneEdit& edit) {
  const scene::SceneField& f = field_of(edit.key);
  std::visit(
      [&](auto* out) {
        using T = std::remove_pointer_t<decltype(out)>;
        if constexpr (std::is_same_v<T, double> || std::is_same_v<T, uint32_t> || std::is_same_v<T, uint64_t>) {
          const double* v = std::get_if<double>(&edit.value);
          if (!v) wrong_type(f, "a number");
          if (!std::is_same_v<T, double> && std::floor(*v) != *v) wrong_type(f, "an integer");
          check(f, scene::value_problem(f, *v));  // before the conversion, which would wrap
          *out = T(*v);
        } else if constexpr (std::is_same_v<T, bool>) {
          const bool* v = std::get_if<bool>(&edit.value);
          if (!v) wrong_type(f, "true or false");
          *out = *v;
        } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, std::optional<std::string>>) {
          const std::string* v = std::get_if<std::string>(&edit.value);
          if (!v) wrong_type(f, "a string");
          if constexpr (std::is_same_v<T, std::optional<std::string>>) {
            if (v->empty()) {
              out->reset();
              return;
            }
          }
          check(f, scene::choice_problem(f, *v));
          *out = *v;
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          const std::vector<double>* v = std::get_if<std::vector<double>>(&edit.value);
          if (!v) wrong_type(f, "a list of numbers");
          if (!v->empty()) check(f, scene::list_problem(f, v->size()));  // empty: the default
          for (double entry : *v) check(f, scene::value_problem(f, entry));
          *out = *v;
        }
      },
      f.ref(scene));
}

SceneEdit parse_edit(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + text + ": expected KEY=VALUE (e.g. sky.turbidity=8)");
  SceneEdit edit{text.substr(0, eq), {}};
  const std::string value = text.substr(eq + 1);
  scene::Scene probe;  // only to learn the key's type
  std::visit(
      [&](auto* member) {
        using T = std::remove_pointer_t<decltype(member)>;
        if constexpr (std::is_same_v<T, double> || std::is_same_v<T, uint32_t> || std::is_same_v<T, uint64_t>) {
          edit.value = number(edit.key, value);
        } else if constexpr (std::is_same_v<T, bool>) {
          if (value != "true" && value != "false") throw InputError(edit.key + ": \"" + value + "\" is not true or false");
          edit.value = value == "true";
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::vector<double> list;
          std::stringstream entries(value);
          for (std::string entry; std::getline(entries, entry, ',');) list.push_back(number(edit.key, entry));
          edit.value = list;
        } else {
          edit.value = value;
        }
      },
      field_of(edit.key).ref(probe));
  return edit;
}

std::string describe(const SceneEdit& edit) {
  std::ostringstream s;
  s << edit.key << " = ";
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          s << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          for (size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
          if (v.empty()) s << "(default)";
        } else if constexpr (std::is_same_v<T, std::string>) {
          s << '"' << v << '"';
        } else {
          s << v;
        }
      },
      edit.value);
  return s.str();
}

}  // namespace morgana::demo
