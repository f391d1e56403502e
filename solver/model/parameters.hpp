// How one coefficient of a law is declared: its key, kind, checks, unit and one-line doc,
// once, beside the law that reads it (YADE's YADE_CLASS_BASE_DOC_ATTRS keeps a
// parameter, its default and its doc together so). The scene reader's allowed keys, its
// checks, the resolved writer, `edem keys` and the key table of docs/scene-reference.md all come
// from these declarations. A key absent from a file keeps the struct's default (its member
// initialiser), which is what `edem keys` prints.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

namespace edem {

enum class ParameterKind { Number, Flag, NumberOrAuto };

// The contact-law options a key belongs to (Scene::ContactLaw::features): a key with
// `law` 0 belongs to every law; otherwise only a scene whose law has one of its bits takes
// it (a rolling key on a scene without a rolling slot is an error).
inline constexpr int kLawLinear = 1, kLawHertz = 2, kLawRolling = 4, kLawTwisting = 8,
                     kLawAdhesion = 16;
inline constexpr int kLawAll = kLawLinear | kLawHertz | kLawRolling | kLawTwisting | kLawAdhesion;

template <class T>
struct ParameterKey {
  using Kind = ParameterKind;
  const char* name;
  Kind kind;
  double T::*number = nullptr;  // Number, NumberOrAuto: the value
  bool T::*flag = nullptr;      // Flag: the value; NumberOrAuto: true when `auto`
  bool required = false;
  double min = 0;             // the smallest value allowed ...
  bool above_min = false;     // ... exclusive (> min) rather than inclusive (>= min)
  const char* why = nullptr;  // said instead of the value when out of range
  int dimensions = 4 | 8;     // the scenes that take it: bit 1 << D
  const char* unit = "";      // SI, as the scene file gives it ("" for a number or a flag)
  const char* doc = "";       // what it is, in one line
  // Where it stands among a parameter set's keys (stiffnesses, then dashpots, then
  // friction and strengths): a set composed of several laws lists its keys in this
  // order, each law's in its own order within a rank.
  int rank = 0;
  int law = 0;  // the contact-law options that take it (kLaw* bits), 0: every law

  // The same key on a struct U that holds T as a base (a set composed of laws' parameters).
  template <class U>
  constexpr ParameterKey<U> on() const {
    return {name, kind,       number, flag, required, min, above_min,
            why,  dimensions, unit,   doc,  rank,     law};
  }
};

// The keys of several laws' parameters as one table on U, by rank (stable: a law's keys
// keep their order within a rank).
template <class U, class... Tables>
constexpr auto parameter_table(const Tables&... tables) {
  constexpr std::size_t n = (std::tuple_size_v<Tables> + ... + 0);
  std::array<ParameterKey<U>, n> out{};
  std::size_t k = 0;
  ((std::for_each(tables.begin(), tables.end(),
                  [&](const auto& key) { out[k++] = key.template on<U>(); })),
   ...);
  // Stable, by insertion (std::stable_sort is not constexpr).
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = i; j > 0 && out[j - 1].rank > out[j].rank; --j)
      std::swap(out[j - 1], out[j]);
  return out;
}

}  // namespace edem
