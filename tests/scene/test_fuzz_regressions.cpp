// Inputs the parser must survive: every file under tests/fuzz/regressions/ (crash inputs
// the fuzzer found, and hand-made extremes: deep nesting, NaN and inf, huge numbers and
// counts, binary garbage), and a file name of 1 GB.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "fuzz/scene_check.hpp"
#include "scene/reader.hpp"

namespace edem {
namespace {

TEST(ParserRobustness, EveryRegressionInputIsHandled) {
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(EDEM_FUZZ_REGRESSIONS)) {
    std::ifstream in(f.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_TRUE(fuzz::scene_input_is_handled(text.str())) << f.path();
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(ParserRobustness, NanInfAndHugeValuesAreRefusedWithTheirKey) {
  const std::string base =
      "time: {dt: 1.0e-4, end: 1}\nmaterials: {m: {rho: 1, k_en: 1}}\n"
      "elements:\n  - {id: 1, x: [0, 0], r: 0.1, material: m}\n";
  for (const char* set :
       {"time.dt=.nan", "time.end=.inf", "materials.m.rho=-.inf", "materials.m.k_en=1e999",
        "elements.0.r=1e300", "elements.0.x=[1e300, 0]"}) {
    try {
      parse_scene(base, "s.yaml", {set});
      ADD_FAILURE() << set << " was accepted";
    } catch (const ConfigError& e) {
      const std::string key = std::string(set).substr(0, std::string(set).find('='));
      const std::string leaf = key.substr(key.rfind('.') + 1);
      EXPECT_NE(std::string(e.what()).find(leaf), std::string::npos) << e.what();
    }
  }
}

TEST(ParserRobustness, AOneGigabyteFileNameGivesAShortError) {
  const std::string name(std::size_t{1} << 30, 'a');
  try {
    load_scene(name);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
    EXPECT_NE(std::string(e.what()).find("1073741824 characters"), std::string::npos);
  }
}

}  // namespace
}  // namespace edem
