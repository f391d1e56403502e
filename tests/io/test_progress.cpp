// The progress line: what a pipe and a terminal get.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <thread>

#include "io/progress.hpp"

namespace edem {
namespace {

TEST(Progress, PipeGetsWholeLinesAtTheIntervalAndNoCarriageReturns) {
  std::ostringstream log;
  Progress p(log, false, 1000, 1e-3, 0.0);  // interval 0: a line at every clock check
  for (int s = 1; s <= 1000; ++s) p.update(s);
  p.finish(1000);
  const std::string out = log.str();
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1000 / 64);  // clock read every 64 steps
  EXPECT_NE(out.find("edem:  51.2 % of 1 s simulated"), std::string::npos) << out;  // step 512
  EXPECT_NE(out.find(" left\n"), std::string::npos);
}

TEST(Progress, TerminalRedrawsOneLineAndEndsIt) {
  std::ostringstream log;
  Progress p(log, true, 640, 1e-3);
  p.update(64);  // before the first 0.25 s: nothing
  EXPECT_EQ(log.str(), "");
  Progress q(log, true, 640, 1e-3, 0.0);
  q.update(64);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  q.update(640);
  q.finish(640);
  const std::string out = log.str();
  EXPECT_EQ(out.front(), '\r');
  EXPECT_NE(out.find("100.0 %"), std::string::npos) << out;
  EXPECT_EQ(out.back(), '\n');
}

TEST(Progress, ShortRunPrintsNothing) {
  std::ostringstream log;
  Progress p(log, false, 640, 1e-3, 5.0);
  for (int s = 1; s <= 640; ++s) p.update(s);
  p.finish(640);
  EXPECT_EQ(log.str(), "");
}

}  // namespace
}  // namespace edem
