// docs/scene-format.md, written from the scene table (scene_schema.cpp); a unit test keeps the committed file equal.
#include <sstream>

#include "morgana/scene/scene_schema.hpp"

namespace morgana::scene {

namespace {
struct Cells {
  std::string type, default_value, range;
};

Cells cells(const SceneField& field, Scene& defaults) {
  return std::visit(
      [&](auto* value) -> Cells {
        using T = std::remove_pointer_t<decltype(value)>;
        std::ostringstream d;
        const std::string preset = field.zero_is_preset ? ", or 0 (preset)" : "";
        if constexpr (std::is_same_v<T, double>) {
          d << *value;
          return {"number", d.str(), range_text(field) + preset};
        } else if constexpr (std::is_same_v<T, uint32_t> || std::is_same_v<T, uint64_t>) {
          return {"integer", std::to_string(*value),
                  (field.values.empty() ? range_text(field) : "one of " + choices_text(field)) + preset};
        } else if constexpr (std::is_same_v<T, bool>) {
          return {"boolean", *value ? "true" : "false", ""};
        } else if constexpr (std::is_same_v<T, std::string>) {
          return {"string", "\"" + *value + "\"", field.choices.empty() ? "" : "one of " + choices_text(field)};
        } else if constexpr (std::is_same_v<T, std::optional<std::string>>) {
          return {"string", value->has_value() ? "\"" + **value + "\"" : "(none)",
                  field.choices.empty() ? "" : "one of " + choices_text(field)};
        } else {
          static_assert(std::is_same_v<T, std::vector<double>>);
          return {"list of numbers", value->empty() ? "(none)" : "", "1 to " + std::to_string(field.max_count) +
                                                                         " entries, each in " + range_text(field)};
        }
      },
      field.ref(defaults));
}

void table(std::ostream& out, std::string_view section, Scene& defaults) {
  out << "| key | type | default | allowed | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const SceneField& field : scene_schema()) {
    const size_t dot = field.key.find('.');
    if ((dot == std::string_view::npos ? std::string_view() : field.key.substr(0, dot)) != section) continue;
    const Cells c = cells(field, defaults);
    out << "| `" << field.key << "` | " << c.type << " | " << c.default_value << " | " << c.range << " | "
        << field.unit << " | " << field.doc << " |\n";
  }
}
}  // namespace

std::string scene_format_markdown() {
  Scene defaults;
  std::ostringstream out;
  out << "# Scene format\n\n"
         "<!-- Generated from modules/scene/src/scene_schema.cpp; do not edit. Regenerate with\n"
         "     MORGANA_UPDATE_DOCS=1 ctest --test-dir build -R SceneFormat -->\n\n"
         "A scene is a JSON object holding everything one picture needs. Every key is optional (the default is\n"
         "used); an unknown key, a value of the wrong type or one outside its allowed range is an error that names\n"
         "the file, the line, the key and what is allowed. Scenes built in code are checked against the same\n"
         "table when they are rendered.\n\n"
         "Built-in scenes:";
  for (const std::string& name : builtin_names()) out << " `" << name << "`";
  out << ".\n\n## Top level\n\n";
  table(out, "", defaults);
  for (const std::string_view section : scene_sections()) {
    out << "\n## `" << section << "`\n\n";
    table(out, section, defaults);
  }
  return out.str();
}

}  // namespace morgana::scene
