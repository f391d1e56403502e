// The property the fuzzer checks, shared with the regression test: for any bytes, the
// scene parser either returns a scene whose resolved form parses back to the same scene,
// or throws a ConfigError. Anything else (another exception, a crash, a sanitizer report)
// is a bug. A first line "#set key=value" is passed as a --set override.
#pragma once

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/errors.hpp"
#include "scene/reader.hpp"

namespace edem::fuzz {

// The scene of either dimension, read and parsed once (its `dimension` picks which), and
// its resolved form read back: the same dimension, element count and resolved JSON.
inline bool resolved_scene_reads_back(const std::string& text,
                                      const std::vector<std::string>& overrides,
                                      const SceneLimits& limits) {
  const auto r = resolve_any_scene_text(text, "fuzz.yaml", overrides, limits);
  const auto yaml = std::visit([](const auto& s) { return s.yaml; }, r);
  const auto again = resolve_any_scene_text(yaml, "fuzz.resolved.yaml", {}, limits);
  if (again.index() != r.index()) return false;
  return std::visit(
      [&](const auto& a) {
        const auto& b = std::get<std::decay_t<decltype(a)>>(again);
        return b.scene.elements.size() == a.scene.elements.size() && b.json == a.json;
      },
      r);
}

// Returns false when the resolved scene does not reproduce the scene (2-D or 3-D, as the
// input's `dimension` says).
inline bool scene_input_is_handled(const std::string& text) {
  std::vector<std::string> overrides;
  if (text.rfind("#set ", 0) == 0) {
    const auto end = text.find('\n');
    overrides.push_back(text.substr(5, end == std::string::npos ? std::string::npos : end - 5));
  }
  SceneLimits limits;
  limits.max_elements = 5000;  // larger scenes are refused, not built, while fuzzing
  // Random packings relaxed for a few seconds at most under the fuzz build's sanitizers
  // (15 to 20 us a disk-sweep there; the lab scenes' packings, 6e5 to 1.5e6 disk-sweeps,
  // took 11 to 66 s at the old 2e6, past libFuzzer's 10 s timeout).
  limits.max_packing_work = 2e5;
  try {
    return resolved_scene_reads_back(text, overrides, limits);
  } catch (const ConfigError&) {
    return true;  // the expected answer to bad input
  }
}

}  // namespace edem::fuzz
