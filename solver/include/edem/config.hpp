// YAML scene file -> validated Scene. Every problem is a ConfigError naming the file,
// line, column and key; nothing is computed from a scene that did not validate.
#pragma once

#include <string>
#include <vector>

#include "edem/scene.hpp"

namespace edem {

// `overrides` are "key.path=value" strings (value in YAML syntax), applied to the file's
// tree before validation: the way a sweep changes one parameter without a new file.
Scene<2> load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same, from YAML text (`name` stands in for the file in messages).
Scene<2> parse_scene(const std::string& yaml_text, const std::string& name,
                     const std::vector<std::string>& overrides = {});

}  // namespace edem
