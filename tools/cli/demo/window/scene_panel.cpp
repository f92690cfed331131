#include "scene_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "morgana/scene/scene_schema.hpp"

namespace morgana::demo {

namespace {
constexpr float kPanelWidth = 360.0f;
constexpr double kDragRange = 1e5;  // wider ranges (time, seed) drag instead of sliding

std::string tooltip(const scene::SceneField& f) {
  std::string text(f.doc);
  if (!f.unit.empty()) text += "\nunit: " + std::string(f.unit);
  if (f.max > f.min) text += "\nrange: " + scene::range_text(f);
  if (!f.choices.empty() || !f.values.empty()) text += "\none of: " + scene::choices_text(f);
  return text;
}

// A slider within the table's range; Ctrl+click types a value, which AlwaysClamp keeps in the range too.
template <typename T>
bool ranged(const char* label, ImGuiDataType type, T& value, const scene::SceneField& f, const char* format) {
  const T lo = T(f.min), hi = T(f.max);
  if (f.max - f.min > kDragRange)
    return ImGui::DragScalar(label, type, &value, 1.0f, &lo, &hi, format, ImGuiSliderFlags_AlwaysClamp);
  const bool logarithmic = f.min > 0 && f.max / f.min >= 1000;
  return ImGui::SliderScalar(label, type, &value, &lo, &hi, format,
                             ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0));
}

bool combo(const char* label, std::string& value, const std::vector<std::string>& choices) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const std::string& c : choices)
      if (ImGui::Selectable(c.c_str(), c == value)) {
        changed = c != value;
        value = c;
      }
    ImGui::EndCombo();
  }
  return changed;
}

// Applied on Enter, so a half-typed name is not sent to the renderer.
bool text(const char* label, std::string& value, const char* hint) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%s", value.c_str());
  if (!ImGui::InputTextWithHint(label, hint, buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
  value = buffer;
  return true;
}

// The widget of one key, from its row's type; the edit when the user changed it.
std::optional<SceneEdit> widget(const scene::SceneField& f, scene::Scene& copy) {
  const std::string key(f.key);
  const std::string label = key.substr(key.find('.') + 1);  // npos + 1 == 0: a top-level key
  std::optional<SceneEdit> edit;
  std::visit(
      [&](auto* v) {
        using T = std::remove_pointer_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) {
          if (ranged(label.c_str(), ImGuiDataType_Double, *v, f, "%.4g")) edit = SceneEdit{key, *v};
        } else if constexpr (std::is_same_v<T, uint32_t> || std::is_same_v<T, uint64_t>) {
          constexpr ImGuiDataType type = std::is_same_v<T, uint32_t> ? ImGuiDataType_U32 : ImGuiDataType_U64;
          if (!f.values.empty()) {  // a combo of the allowed values
            std::vector<std::string> names;
            for (double value : f.values) names.push_back(std::to_string(uint64_t(value)));
            std::string current = std::to_string(*v);
            if (combo(label.c_str(), current, names)) edit = SceneEdit{key, std::stod(current)};
          } else if (ranged(label.c_str(), type, *v, f, std::is_same_v<T, uint32_t> ? "%u" : "%llu")) {
            edit = SceneEdit{key, double(*v)};
          }
        } else if constexpr (std::is_same_v<T, bool>) {
          if (ImGui::Checkbox(label.c_str(), v)) edit = SceneEdit{key, *v};
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (f.choices.empty() ? text(label.c_str(), *v, "name or file (Enter)") : combo(label.c_str(), *v, f.choices))
            edit = SceneEdit{key, *v};
        } else if constexpr (std::is_same_v<T, std::optional<std::string>>) {
          std::string value = v->value_or("");
          if (text(label.c_str(), value, "unset (Enter applies)")) edit = SceneEdit{key, value};
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          ImGui::TextUnformatted(v->empty() ? (label + ": default").c_str() : label.c_str());
          for (size_t i = 0; i < v->size(); ++i) {
            ImGui::PushID(int(i));
            if (ranged(("##" + std::to_string(i)).c_str(), ImGuiDataType_Double, (*v)[i], f, "%.1f")) edit = SceneEdit{key, *v};
            ImGui::PopID();
          }
          if (v->size() < f.max_count && ImGui::SmallButton("+")) {
            v->push_back(v->empty() ? 0.5 * (f.min + f.max) : v->back());
            edit = SceneEdit{key, *v};
          }
          if (!v->empty()) {
            ImGui::SameLine();
            if (ImGui::SmallButton("-")) {
              v->pop_back();
              edit = SceneEdit{key, *v};
            }
          }
        }
      },
      f.ref(copy));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip(f).c_str());
  return edit;
}

void timings_table(const std::vector<PassTime>& timings) {
  if (timings.empty()) {
    ImGui::TextDisabled("GPU times: no completed timed frame yet");
    return;
  }
  if (!ImGui::BeginTable("gpu", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
  for (const PassTime& t : timings) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(t.name == "frame" ? "GPU frame" : t.name.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.2f ms", t.ms);
  }
  ImGui::EndTable();
}
}  // namespace

PanelActions draw_scene_panel(const PanelInput& in) {
  PanelActions actions;
  ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({kPanelWidth, ImGui::GetIO().DisplaySize.y - 16}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  if (!ImGui::Begin("morgana (H hides)")) {
    ImGui::End();
    return actions;
  }
  ImGui::Text("%s  %ux%u", in.frame_time.c_str(), in.scene.width, in.scene.height);
  actions.screenshot = ImGui::Button("Screenshot (PNG)");
  ImGui::SameLine();
  actions.exr = ImGui::Button("Capture EXR");
  ImGui::SameLine();
  actions.hide = ImGui::Button("Hide");
  if (!in.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.4f, 0.3f, 1.0f});
    ImGui::TextWrapped("%s", in.error.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::CollapsingHeader("GPU times", ImGuiTreeNodeFlags_DefaultOpen)) timings_table(in.timings);

  scene::Scene copy = in.scene;  // the widgets edit a copy; the demo applies their edits
  const auto add = [&](const scene::SceneField& f) {
    ImGui::PushID(f.key.data(), f.key.data() + f.key.size());
    if (std::optional<SceneEdit> e = widget(f, copy)) actions.edits.push_back(std::move(*e));
    ImGui::PopID();
  };
  ImGui::PushItemWidth(-175.0f);  // room for the longest key
  if (ImGui::CollapsingHeader("picture")) {
    for (const scene::SceneField& f : scene::scene_schema())
      if (f.key.find('.') == std::string_view::npos) add(f);
  }
  for (std::string_view section : scene::scene_sections()) {
    const std::string name(section);
    const bool open_by_default = section == "sun" || section == "tonemap";
    if (!ImGui::CollapsingHeader(name.c_str(), open_by_default ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
    for (const scene::SceneField& f : scene::scene_schema())
      if (f.key.size() > section.size() && f.key.substr(0, section.size() + 1) == name + ".") add(f);
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return actions;
}

}  // namespace morgana::demo
