#pragma once
// `--quality auto|low|high|reference`: the command line beats the scene's `quality` key (quality.hpp).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "morgana/scene/quality.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/scene/scene_waves.hpp"

namespace morgana::cli {

inline void add_quality_option(CLI::App* cmd, std::optional<std::string>& quality, const std::string& absent) {
  cmd->add_option("--quality", quality,
                  "quality preset: auto (low on a CPU device, high on a GPU), low, high, reference; beats the "
                  "scene's `quality` (absent from both: " + absent + ")")
      ->check(CLI::IsMember({"auto", "low", "high", "reference"}));
}

// The option's preset into the scene; with neither, `absent`.
inline void apply_quality_option(scene::Scene& scene, const std::optional<std::string>& quality,
                                 const std::string& absent) {
  if (quality)
    scene.quality = *quality;
  else if (!scene.quality)
    scene.quality = absent;
}

// The waves of a scene as `morgana render` draws them (absent a preset: high), for the CPU surface queries.
inline ocean::OceanWavesSettings rendered_waves(const std::string& scene_name, const std::optional<std::string>& quality) {
  scene::Scene s = scene::load_scene(scene_name);
  apply_quality_option(s, quality, "high");
  return scene::waves_settings(scene::with_quality(s, scene::scene_quality(s, scene::Quality::high)).ocean);
}

}  // namespace morgana::cli
