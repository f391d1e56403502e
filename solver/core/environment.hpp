// Counts the environment may set: the thresholds a test or a user moves without a scene
// key (EDEM_RENUMBER_FROM, EDEM_FRAME_THREAD_FROM).
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "core/errors.hpp"

namespace edem {

// The variable's whole number, or `fallback` where it is unset or empty; anything else
// is bad input (exit 2), named by the variable, not taken as 0.
inline std::size_t environment_count(const char* name, std::size_t fallback) {
  const char* text = std::getenv(name);
  if (!text || !*text) return fallback;
  std::size_t value = 0;
  const char* end = text + std::strlen(text);
  const auto [stop, ec] = std::from_chars(text, end, value);
  if (ec != std::errc() || stop != end)
    throw ConfigError("environment", {}, name,
                      "must be a whole number of elements (got '" + std::string(text) + "')");
  return value;
}

}  // namespace edem
