// libFuzzer target on the scene parser and validator (see scene_check.hpp for the
// property). Build and run (clang, ASan + UBSan):
//   cmake --preset fuzz && cmake --build --preset fuzz
//   build/fuzz/tests/fuzz/edem_fuzz_scene -max_total_time=60 CORPUS configs/scenes \
//       tests/fuzz/regressions
// A crash input found goes into tests/fuzz/regressions/, which the unit tests replay.
#include <cstddef>
#include <cstdint>

#include "scene_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!edem::fuzz::scene_input_is_handled(std::string(reinterpret_cast<const char*>(data), size)))
    __builtin_trap();
  return 0;
}
