// Reading typed values out of a scene's YAML tree: every failure names the file, line,
// column and key (or the --set argument that put the value there).
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/geometry.hpp"

namespace edem {

inline SourceMark mark_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

// The nodes a --set put into the tree, with the argument that did: an error in one of
// them is located at that argument, not at a line of the scene file.
struct OverrideOrigin {
  YAML::Node node;
  std::string argument;
};

// Reads typed values out of the tree; every failure names file, line, column and key.
class Reader {
 public:
  explicit Reader(std::string file, std::vector<OverrideOrigin> origins = {})
      : file_(std::move(file)), origins_(std::move(origins)) {}
  const std::string& file() const { return file_; }

  // Where node n came from: its --set argument, or the file and its line and column.
  ValueOrigin origin(const YAML::Node& n) const {
    for (const auto& o : origins_)
      if (o.node.is(n)) return {"--set " + o.argument, {}};
    return {file_, mark_of(n)};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& msg) const {
    const auto at = origin(n);
    throw ConfigError(at.file, at.mark, key, msg);
  }
  [[noreturn]] void fail(SourceMark m, const std::string& key, const std::string& msg) const {
    throw ConfigError(file_, m, key, msg);
  }

  void expect_map(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, key, "must be a mapping");
  }
  void expect_list(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, "must be a list");
  }
  // Unknown keys are errors: a typo must not silently fall back to a default.
  void only_keys(const YAML::Node& map, const std::string& key,
                 std::initializer_list<const char*> allowed) const {
    only_keys(map, key, std::vector<const char*>(allowed));
  }
  void only_keys(const YAML::Node& map, const std::string& key,
                 const std::vector<const char*>& allowed) const {
    expect_map(map, key);
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        const std::string near = nearest(k, allowed);
        fail(kv.first, join(key, k),
             "unknown key" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                 " (expected one of: " + list + ")");
      }
    }
  }
  // The allowed key a misspelling most likely meant: the nearest by edit distance
  // (Levenshtein: insertions, deletions, substitutions; a swap of neighbours counts one),
  // if within a third of its length (at least 1); none otherwise.
  static std::string nearest(const std::string& k, const std::vector<const char*>& allowed) {
    std::string best;
    std::size_t best_d = std::max<std::size_t>(1, k.size() / 3) + 1;
    for (const char* a : allowed) {
      const std::string s = a;
      std::vector<std::vector<std::size_t>> d(k.size() + 1, std::vector<std::size_t>(s.size() + 1));
      for (std::size_t i = 0; i <= k.size(); ++i) d[i][0] = i;
      for (std::size_t j = 0; j <= s.size(); ++j) d[0][j] = j;
      for (std::size_t i = 1; i <= k.size(); ++i)
        for (std::size_t j = 1; j <= s.size(); ++j) {
          d[i][j] = std::min(
              {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (k[i - 1] == s[j - 1] ? 0 : 1)});
          if (i > 1 && j > 1 && k[i - 1] == s[j - 2] && k[i - 2] == s[j - 1])
            d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
      if (d[k.size()][s.size()] < best_d) best_d = d[k.size()][s.size()], best = s;
    }
    return best;
  }
  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "must be a number (got '" + n.Scalar() + "')");
    }
    if (!std::isfinite(v)) fail(n, key, "must be finite (got '" + n.Scalar() + "')");
    return v;
  }
  double number(const YAML::Node& map, const std::string& parent, const char* k) const {
    const YAML::Node n = map[k];
    if (!n) fail(map, join(parent, k), "is required");
    return number(n, join(parent, k));
  }
  double number_or(const YAML::Node& map, const std::string& parent, const char* k,
                   double fallback) const {
    const YAML::Node n = map[k];
    return n ? number(n, join(parent, k)) : fallback;
  }
  double positive(const YAML::Node& map, const std::string& parent, const char* k) const {
    const double v = number(map, parent, k);
    if (v <= 0) fail(map[k], join(parent, k), "must be > 0 (got " + map[k].Scalar() + ")");
    return v;
  }
  double non_negative_or(const YAML::Node& map, const std::string& parent, const char* k,
                         double fallback) const {
    const double v = number_or(map, parent, k, fallback);
    if (v < 0) fail(map[k], join(parent, k), "must be >= 0 (got " + map[k].Scalar() + ")");
    return v;
  }
  std::int64_t integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be an integer");
    try {
      return n.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      fail(n, key, "must be an integer (got '" + n.Scalar() + "')");
    }
  }
  bool boolean(const YAML::Node& map, const std::string& parent, const char* k,
               bool fallback) const {
    const YAML::Node n = map[k];
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, join(parent, k), "must be true or false (got '" + n.Scalar() + "')");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a string");
    return n.Scalar();
  }
  Eigen::Vector2d vec2(const YAML::Node& n, const std::string& key) const { return vec<2>(n, key); }
  // A point or vector of the scene's dimension; a 2-vector in a 3-D scene (or the other
  // way round) names the dimension.
  template <int D>
  Vec<D> vec(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != D)
      fail(n, key,
           D == 2 ? "must be a list of 2 numbers [x, y] (this is a 2-D scene)"
                  : "must be a list of 3 numbers [x, y, z] (this is a 3-D scene, dimension: 3)");
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = number(n[k], key + "[" + std::to_string(k) + "]");
    return v;
  }

 private:
  std::string file_;
  std::vector<OverrideOrigin> origins_;
};

template <class T>
int index_by_name(const std::vector<T>& items, const std::string& name) {
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].name == name) return static_cast<int>(k);
  return -1;
}

// Apply "a.b.0.c=value" to the tree (an override, --set): missing map keys are created
// (validation then rejects the unknown ones), list indices must exist. A name under
// materials or pore_spring_sets must exist unless the whole entry is given: a misspelt name
// would otherwise become a new, incomplete entry. The value's nodes are recorded in
// `origins`.
void apply_override(YAML::Node root, const std::string& item, const std::string& file,
                    std::vector<OverrideOrigin>& origins);

}  // namespace edem
