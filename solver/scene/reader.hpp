// YAML scene file -> validated Scene. Every problem is a ConfigError naming the file,
// line, column and key; nothing is computed from a scene that did not validate.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "model/scene.hpp"

namespace edem {

// What a scene may ask for: checked before anything is built, so that no input makes the
// parser allocate without bound.
struct SceneLimits {
  std::size_t max_elements = 20'000'000;  // about 6 GB of run state
  // A random packing's relaxation, in disk-sweeps (disks x sweeps; in 2-D weighted by
  // 1 + the region's edges / 8): unbounded but for the sweeps' own cap by default; the
  // fuzzer bounds it.
  double max_packing_work = 1e300;
};

// `overrides` are "key.path=value" strings (value in YAML syntax), applied to the file's
// tree before validation: the way a sweep changes one parameter without a new file.
// D is the scene's `dimension` (2 when absent); a file of the other dimension is an error
// naming it (scene_dimension says which to ask for).
template <int D = 2>
Scene<D> load_scene(const std::string& path, const std::vector<std::string>& overrides = {},
                    const SceneLimits& limits = {});

// The same, from YAML text (`name` stands in for the file in messages).
template <int D = 2>
Scene<D> parse_scene(const std::string& yaml_text, const std::string& name,
                     const std::vector<std::string>& overrides = {},
                     const SceneLimits& limits = {});

// The scene's `dimension` (3 when it says 3, else 2), after the overrides; the YAML
// errors of load_scene.
int scene_dimension(const std::string& path, const std::vector<std::string>& overrides = {});
int scene_dimension_text(const std::string& yaml_text, const std::string& name,
                         const std::vector<std::string>& overrides = {});

// A scene as it will run, with its provenance: the validated Scene; the scene file's
// hash; and the fully resolved scene (overrides applied, every parameter's default written
// out) as YAML, which `edem run` saves beside the outputs and which reproduces the run,
// and as JSON for summary.json.
template <int D = 2>
struct ResolvedScene {
  Scene<D> scene;
  std::string source_hash;  // "fnv1a64:" + 16 hex digits of the file's bytes
  std::string yaml;
  std::string json;
};

template <int D = 2>
ResolvedScene<D> resolve_scene(const std::string& path, const std::vector<std::string>& overrides,
                               const SceneLimits& limits = {});
template <int D = 2>
ResolvedScene<D> resolve_scene_text(const std::string& yaml_text, const std::string& name,
                                    const std::vector<std::string>& overrides = {},
                                    const SceneLimits& limits = {});

// The scene of either dimension, its file read and parsed once: the alternative its
// `dimension` names (3 when it says 3, else 2). What `edem run` and `edem check` use.
using AnyResolvedScene = std::variant<ResolvedScene<2>, ResolvedScene<3>>;
AnyResolvedScene resolve_any_scene(const std::string& path,
                                   const std::vector<std::string>& overrides = {},
                                   const SceneLimits& limits = {});
AnyResolvedScene resolve_any_scene_text(const std::string& yaml_text, const std::string& name,
                                        const std::vector<std::string>& overrides = {},
                                        const SceneLimits& limits = {});

}  // namespace edem
