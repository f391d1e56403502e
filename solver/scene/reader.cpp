#include "scene/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "scene/resolved.hpp"
#include "scene/scene_builder.hpp"
#include "scene/values.hpp"

namespace edem {

namespace {

// YAML text is Unicode: the first byte that does not continue valid UTF-8, as a line and
// column, or none (a scene that is not UTF-8 could not be written back as it was read).
std::optional<SourceMark> invalid_utf8(const std::string& s) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < s.size(); ++column) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t extra;  // continuation bytes of this character
    if (c < 0x80)
      extra = 0;
    else if (c >= 0xC2 && c <= 0xDF)
      extra = 1;
    else if (c >= 0xE0 && c <= 0xEF)
      extra = 2;
    else if (c >= 0xF0 && c <= 0xF4)
      extra = 3;
    else
      return SourceMark{line, column};
    if (i + extra >= s.size() && extra > 0) return SourceMark{line, column};
    for (std::size_t k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return SourceMark{line, column};
    if (c == '\n') ++line, column = 0;
    i += extra + 1;
  }
  return std::nullopt;
}

// A key given twice in one mapping, or a YAML merge key: either makes the file mean two
// things. yaml-cpp keeps both entries of a duplicate (a lookup finds the first, a YAML
// reader of the resolved scene the last: a run used damping 2 and its record said 5), and
// reads a merge key `<<` as a plain key (it does not merge). Walked with a stack, each
// node with its key path.
void refuse_ambiguous_keys(const YAML::Node& root, const std::string& name) {
  std::vector<std::pair<YAML::Node, std::string>> todo{{root, ""}};
  while (!todo.empty()) {
    const auto [n, path] = todo.back();
    todo.pop_back();
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i)
        todo.emplace_back(n[i], path + "[" + std::to_string(i) + "]");
    } else if (n.IsMap()) {
      std::vector<std::pair<std::string, SourceMark>> seen;
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) continue;  // a key that is no string is refused by name later
        const std::string k = kv.first.Scalar(), key = Reader::join(path, k);
        if (k == "<<" && kv.first.Tag() != "!")
          throw ConfigError(name, mark_of(kv.first), key,
                            "YAML merge keys ('<<: *anchor') are not supported: write the keys "
                            "out (an anchor and its alias alone, '*anchor', are)");
        const auto first =
            std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == k; });
        if (first != seen.end())
          throw ConfigError(name, mark_of(kv.first), key,
                            "given twice in one mapping (first at line " +
                                std::to_string(first->second.line) +
                                "): give it once (a reader would take one and the record "
                                "could say the other)");
        seen.emplace_back(k, mark_of(kv.first));
        todo.emplace_back(kv.second, key);
      }
    }
  }
}

// The scene tree with the overrides applied, and where each overridden node came from.
struct SceneTree {
  YAML::Node root;
  std::vector<OverrideOrigin> origins;
};

SceneTree load_tree(const std::string& yaml_text, const std::string& name,
                    const std::vector<std::string>& overrides) {
  if (const auto bad = invalid_utf8(yaml_text))
    throw ConfigError(name, *bad, "", "the file is not valid UTF-8 text");
  for (const auto& o : overrides)
    if (invalid_utf8(o)) throw ConfigError(name, {}, "--set", "the override is not valid UTF-8");
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    // YAML indents with spaces only: a tab in a line's indentation at or before the error
    // is the likely cause, and is named where it is.
    std::istringstream lines(yaml_text);
    std::string line;
    for (int k = 1; std::getline(lines, line) && k <= e.mark.line + 1; ++k) {
      const auto indent = line.find_first_not_of(" \t");
      const auto tab = line.find('\t');
      if (tab != std::string::npos && (indent == std::string::npos || tab < indent))
        throw ConfigError(name, {k, static_cast<int>(tab) + 1}, "",
                          "invalid YAML: a tab in the indentation (YAML indents with spaces "
                          "only)");
    }
    throw ConfigError(name, {e.mark.line + 1, e.mark.column + 1}, "", "invalid YAML: " + e.msg);
  }
  // A second document is refused rather than ignored. Found by its marker, a line that
  // begins with "---" after the first document's content (at column 1 it always starts a
  // document), not by YAML::LoadAll, which loops for ever on some malformed input (a
  // fuzzer's, tests/fuzz/regressions/loadall_hang.yaml).
  {
    std::istringstream lines(yaml_text);
    std::string line;
    bool content = false;
    for (int k = 1; std::getline(lines, line); ++k) {
      const bool marker = line.rfind("---", 0) == 0 && (line.size() == 3 || line[3] == ' ' ||
                                                        line[3] == '\t' || line[3] == '\r');
      if (marker && content)
        throw ConfigError(name, {k, 1}, "",
                          "a second YAML document (after '---'): a scene file holds one, and "
                          "the rest would be ignored");
      const auto first = line.find_first_not_of(" \t\r");
      content |= !marker && first != std::string::npos && line[first] != '#';
    }
  }
  if (!root.IsMap()) throw ConfigError(name, mark_of(root), "", "a scene must be a YAML mapping");
  refuse_ambiguous_keys(root, name);
  std::vector<OverrideOrigin> origins;
  for (const auto& o : overrides) apply_override(root, o, name, origins);
  // Escapes ("\xA0") can put bytes into a string that are not UTF-8 text; such a scene
  // could not be written back as it was read. Walk the tree with a stack (no recursion).
  std::vector<YAML::Node> todo{root};
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (n.IsScalar() && invalid_utf8(n.Scalar()))
      throw ConfigError(name, mark_of(n), "", "a string is not valid UTF-8 (check its escapes)");
    if (n.IsSequence())
      for (const auto& item : n) todo.push_back(item);
    if (n.IsMap())
      for (const auto& kv : n) todo.push_back(kv.first), todo.push_back(kv.second);
  }
  return {root, std::move(origins)};
}

template <int D>
Scene<D> build_scene(const SceneTree& tree, const std::string& name, const SceneLimits& limits) {
  try {
    return SceneBuilder<D>(tree.root, name, limits, tree.origins).build();
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp rejects that the checks above did not name.
    throw ConfigError(name, {e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path, {}, "", "is a directory, not a scene file (give its .yaml file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, {}, "", "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a, 64 bit: a stable fingerprint of the scene file (not a security hash).
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + buf;
}

int dimension_of(const SceneTree& tree) {
  const YAML::Node d = tree.root["dimension"];
  // Anything but a 3 is read as 2-D, whose reader then names what is wrong with it.
  return d && d.IsScalar() && d.Scalar() == "3" ? 3 : 2;
}

template <int D>
ResolvedScene<D> resolve_tree(const SceneTree& loaded, const std::string& text,
                              const std::string& name, const std::vector<std::string>& overrides,
                              const SceneLimits& limits) {
  ResolvedScene<D> r{build_scene<D>(loaded, name, limits), fnv1a64(text), {}, {}};
  const YAML::Node tree = resolved_tree(YAML::Clone(loaded.root), r.scene);
  YAML::Emitter e;
  e.SetIndent(2);
  e << tree;
  std::string head = "# Resolved by edem from " + name;
  for (const auto& o : overrides) head += " --set " + o;
  r.yaml = head + "\n# (" + r.source_hash +
           "). Every parameter is written out; `edem run` on this file repeats the run.\n" +
           e.c_str() + "\n";
  std::ostringstream js;
  to_json(js, tree);
  r.json = js.str();
  return r;
}

template <int D>
ResolvedScene<D> resolve(const std::string& text, const std::string& name,
                         const std::vector<std::string>& overrides, const SceneLimits& limits) {
  return resolve_tree<D>(load_tree(text, name, overrides), text, name, overrides, limits);
}

AnyResolvedScene resolve_any(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides, const SceneLimits& limits) {
  const SceneTree loaded = load_tree(text, name, overrides);
  if (dimension_of(loaded) == 3) return resolve_tree<3>(loaded, text, name, overrides, limits);
  return resolve_tree<2>(loaded, text, name, overrides, limits);
}

}  // namespace

template <int D>
Scene<D> parse_scene(const std::string& yaml_text, const std::string& name,
                     const std::vector<std::string>& overrides, const SceneLimits& limits) {
  return build_scene<D>(load_tree(yaml_text, name, overrides), name, limits);
}

template <int D>
Scene<D> load_scene(const std::string& path, const std::vector<std::string>& overrides,
                    const SceneLimits& limits) {
  return parse_scene<D>(read_file(path), path, overrides, limits);
}

template <int D>
ResolvedScene<D> resolve_scene_text(const std::string& yaml_text, const std::string& name,
                                    const std::vector<std::string>& overrides,
                                    const SceneLimits& limits) {
  return resolve<D>(yaml_text, name, overrides, limits);
}

template <int D>
ResolvedScene<D> resolve_scene(const std::string& path, const std::vector<std::string>& overrides,
                               const SceneLimits& limits) {
  return resolve<D>(read_file(path), path, overrides, limits);
}

AnyResolvedScene resolve_any_scene(const std::string& path,
                                   const std::vector<std::string>& overrides,
                                   const SceneLimits& limits) {
  return resolve_any(read_file(path), path, overrides, limits);
}

AnyResolvedScene resolve_any_scene_text(const std::string& yaml_text, const std::string& name,
                                        const std::vector<std::string>& overrides,
                                        const SceneLimits& limits) {
  return resolve_any(yaml_text, name, overrides, limits);
}

int scene_dimension_text(const std::string& yaml_text, const std::string& name,
                         const std::vector<std::string>& overrides) {
  return dimension_of(load_tree(yaml_text, name, overrides));
}

int scene_dimension(const std::string& path, const std::vector<std::string>& overrides) {
  return scene_dimension_text(read_file(path), path, overrides);
}

#define EDEM_SCENE_READERS(D)                                                                     \
  template Scene<D> parse_scene<D>(const std::string&, const std::string&,                        \
                                   const std::vector<std::string>&, const SceneLimits&);          \
  template Scene<D> load_scene<D>(const std::string&, const std::vector<std::string>&,            \
                                  const SceneLimits&);                                            \
  template ResolvedScene<D> resolve_scene_text<D>(const std::string&, const std::string&,         \
                                                  const std::vector<std::string>&,                \
                                                  const SceneLimits&);                            \
  template ResolvedScene<D> resolve_scene<D>(const std::string&, const std::vector<std::string>&, \
                                             const SceneLimits&);
EDEM_SCENE_READERS(2)
EDEM_SCENE_READERS(3)
#undef EDEM_SCENE_READERS

}  // namespace edem
