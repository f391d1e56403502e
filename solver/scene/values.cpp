#include "scene/values.hpp"

#include <sstream>

namespace edem {

namespace {

// The keys of a mapping, for messages ("a, b, c").
std::string key_list(const YAML::Node& map) {
  std::string list;
  if (map.IsMap())
    for (const auto& kv : map) list += (list.empty() ? "" : ", ") + kv.first.as<std::string>();
  return list.empty() ? "none" : list;
}

}  // namespace

void apply_override(YAML::Node root, const std::string& item, const std::string& file,
                    std::vector<OverrideOrigin>& origins) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + item, {}, "", "expected key.path=value");
  const std::string path = item.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(item.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + item, {}, path, "value is not valid YAML: " + e.msg);
  }
  // Where in the scene file the path went wrong.
  auto at = [&](const YAML::Node& n) {
    const auto m = mark_of(n);
    return m.line
               ? " (" + file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column) + ")"
               : std::string();
  };
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  // The value and everything in it came from this argument.
  std::vector<YAML::Node> todo{value};
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    origins.push_back({n, item});
    if (n.IsSequence())
      for (const auto& v : n) todo.push_back(v);
    if (n.IsMap())
      for (const auto& kv : n) todo.push_back(kv.first), todo.push_back(kv.second);
  }
  if (parts.size() > 2 && (parts[0] == "materials" || parts[0] == "pore_spring_sets") &&
      root[parts[0]] && root[parts[0]].IsMap() && !root[parts[0]][parts[1]])
    throw ConfigError("--set " + item, {}, parts[0] + "." + parts[1],
                      "no " + parts[0] + " entry named '" + parts[1] +
                          "' (there are: " + key_list(root[parts[0]]) + ")");
  YAML::Node cur = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& p = parts[k];
    const bool last = k + 1 == parts.size();
    if (p.empty()) throw ConfigError("--set " + item, {}, path, "empty key in path");
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        std::size_t used = 0;
        idx = std::stoul(p, &used);
        if (used != p.size()) throw std::invalid_argument(p);
      } catch (const std::exception&) {
        throw ConfigError("--set " + item, {}, path, "'" + p + "' is not a list index" + at(cur));
      }
      if (idx >= cur.size())
        throw ConfigError("--set " + item, {}, path,
                          "index " + p + " is past the end of the list" + at(cur));
      if (last) {
        cur[idx] = value;
        return;
      }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        throw ConfigError("--set " + item, {}, path,
                          "'" + p + "' is not inside a mapping" + at(cur));
      const bool created = !cur[p];
      // An index into a list the file does not have would make a mapping, and the scene
      // would then fail as "must be a list": say what is there instead.
      if (created && !last && !parts[k + 1].empty() &&
          parts[k + 1].find_first_not_of("0123456789") == std::string::npos) {
        std::string prefix;
        for (std::size_t j = 0; j <= k; ++j) prefix += (j ? "." : "") + parts[j];
        std::string why = "the scene has no list '" + prefix + "' for index " + parts[k + 1] +
                          " to reach (keys there: " + key_list(cur) + ")";
        if (k == 0 && p == "elements" && cur["generators"])
          why +=
              "; its elements come from generators: set a generator's key, e.g. "
              "generators.0.KEY";
        throw ConfigError("--set " + item, {}, prefix, why);
      }
      if (last)
        cur[p] = value;
      else if (created)
        cur[p] = YAML::Node(YAML::NodeType::Map);
      // A key this argument made is located at it too (an unknown key, say).
      if (created)
        for (const auto& kv : cur)
          if (kv.first.Scalar() == p) origins.push_back({kv.first, item});
      if (last) return;
      YAML::Node next = cur[p];
      cur.reset(next);
    }
  }
}

}  // namespace edem
