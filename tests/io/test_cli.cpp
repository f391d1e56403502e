// The edem binary: exit codes, one-line errors, no half-written output, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "model/critical_step.hpp"
#include "model/setup.hpp"
#include "scene/reader.hpp"
#include "support.hpp"

namespace fs = std::filesystem;

namespace edem {
namespace {

using test::fresh_dir;
using test::slurp;

const std::string kData = EDEM_TEST_DATA;

TEST(Cli, CheckPrintsCountsAndCriticalStep) {
  const auto r = test::run_edem("check " + kData + "/two_disks.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("elements: 3 (3 mobile, 0 wall elements)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("pore-springs: 1"), std::string::npos);
  // Elements 1 and 2 are bonded (one body), element 0 is free; none carries a CDE label.
  EXPECT_NE(r.output.find("CDEs: 0, single elements: 3, bodies: 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("floppy internal modes (of each CDE's own pore-springs): 0 in 0 CDEs"),
            std::string::npos)
      << r.output;
  // The pair estimate in closed form: the tangential mode of two lightest disks (m = rho
  // pi r^2, I = m r^2 / 2) held by the element-spring and the pore-spring in parallel,
  // k = k_es + k_ps, seen through 1/m + 1/m and the two rotations r^2 / I each, damped by
  // eta_es: dt = (2 / w) (sqrt(1 + z^2) - z), w^2 = k inv, z = eta inv / (2 w).
  const double pi = 3.141592653589793, m = 100 * pi * 0.25, I = m * 0.25 / 2;
  const double inv = 2 / m + 2 * 0.25 / I, w = std::sqrt((1.5e5 + 1.5e5) * inv);
  const double z = 100 * inv / (2 * w), pair = 2 / w * (std::sqrt(1 + z * z) - z);
  const auto scene = load_scene<2>(kData + "/two_disks.yaml");
  const auto crit = critical_time_step(scene);
  EXPECT_NEAR(crit.pair_dt, pair, 1e-12 * pair);
  // The assembled bound (block Gershgorin, tested against the dense eigenvalues in
  // tests/model/test_critical_step.cpp) lies below the pair estimate and below the dense
  // undamped system's exact step 0.0132111 s (the dashpots only lower it), within 4 %
  // (3.0 % here: the damping's factor 0.975 and the bound's 0.5 %), and is the step
  // `check` reports.
  const auto state = make_state<2>(scene);
  const auto springs = make_pore_springs(scene, state);
  const double exact = dense_critical_dt(scene, state, PoreSpringView<2>(springs));
  EXPECT_NEAR(exact, 0.0132111, 1e-7);
  EXPECT_LT(crit.assembled_dt, pair);
  EXPECT_LT(crit.assembled_dt, exact);
  EXPECT_GT(crit.assembled_dt, 0.96 * exact);
  std::ostringstream printed;
  printed << "critical time step: " << crit.assembled_dt
          << " s (assembled system: block Gershgorin bound over 1 pore-springs and 1 "
             "element-springs at set-up";
  EXPECT_NE(r.output.find(printed.str()), std::string::npos) << printed.str() << "\n" << r.output;
  printed.str("");
  printed << "assembled bound " << crit.assembled_dt << " s, pair estimate " << pair << " s";
  EXPECT_NE(r.output.find(printed.str()), std::string::npos) << printed.str() << "\n" << r.output;
}

TEST(Cli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const auto out = fresh_dir("bad");
  const auto r = test::run_edem("run " + kData + "/bad_rho.yaml --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "error: " + kData +
                          "/bad_rho.yaml:3:12: key 'materials.m.rho': must be > 0 (got -5)\n");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(test::run_edem("check " + kData + "/missing.yaml").exit_code, 2);
  EXPECT_EQ(test::run_edem("run " + kData + "/two_disks.yaml --out " + out.string() +
                           " --set materials.m.rho=0")
                .exit_code,
            2);
}

// The thresholds the environment may move are whole numbers: anything else is bad input
// naming the variable (not read as 0, which would renumber every scene or write every
// frame on a thread), before any output is made.
TEST(Cli, BadEnvironmentCountsExitTwoNamingTheVariable) {
  for (const char* name : {"EDEM_RENUMBER_FROM", "EDEM_FRAME_THREAD_FROM"})
    for (const char* value : {"abc", "-1", "12x"}) {
      SCOPED_TRACE(std::string(name) + "=" + value);
      const auto out = fresh_dir("badenv");
      setenv(name, value, 1);
      const auto r = test::run_edem("run " + kData + "/two_disks.yaml --out " + out.string());
      unsetenv(name);
      EXPECT_EQ(r.exit_code, 2);
      // The last line (a run logs its critical step first).
      const std::string error = "error: environment: key '" + std::string(name) +
                                "': must be a whole number of elements (got '" + value + "')\n";
      ASSERT_GE(r.output.size(), error.size());
      EXPECT_EQ(r.output.substr(r.output.size() - error.size()), error) << r.output;
      EXPECT_FALSE(fs::exists(out / "summary.json"));
      EXPECT_FALSE(fs::exists(out / "series.csv"));
      fs::remove_all(out);
    }
  setenv("EDEM_RENUMBER_FROM", "", 1);  // empty: as unset
  EXPECT_EQ(test::run_edem("check " + kData + "/two_disks.yaml").exit_code, 0);
  unsetenv("EDEM_RENUMBER_FROM");
}

TEST(Cli, BadCommandLineExitsTwoAndHelpExitsZero) {
  EXPECT_EQ(test::run_edem("run " + kData + "/two_disks.yaml --out /tmp/x --threads 0").exit_code,
            2);
  EXPECT_EQ(test::run_edem("run " + kData + "/two_disks.yaml").exit_code, 2);  // no --out
  EXPECT_EQ(test::run_edem("frobnicate").exit_code, 2);
  const auto help = test::run_edem("run --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("  edem run --resume"), std::string::npos) << help.output;
  for (const char* cmd : {"--help", "check --help"})
    EXPECT_NE(test::run_edem(cmd).output.find("Example: edem"), std::string::npos) << cmd;
  // --resume takes nothing the checkpoint already fixes.
  EXPECT_EQ(test::run_edem("run --resume /tmp/x --out /tmp/y").exit_code, 2);
  EXPECT_EQ(test::run_edem("run " + kData + "/two_disks.yaml --resume /tmp/x").exit_code, 2);
  const auto none = test::run_edem("run --resume " + kData);  // a directory with no checkpoint
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("key '--resume': no checkpoint in"), std::string::npos) << none.output;
}

// What a new user ran into (#15): each answer is one line that says what to do.
TEST(Cli, VersionAndPlainMessages) {
  const auto v = test::run_edem("--version");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_EQ(v.output.rfind("edem ", 0), 0u) << v.output;
  EXPECT_NE(v.output.find("(commit "), std::string::npos) << v.output;
  const std::string scene = kData + "/two_disks.yaml";
  // A zero checkpoint interval: said in words, not as the range of a double.
  const auto zero = test::run_edem("run " + scene + " --out /nonexistent/x --checkpoint-every 0");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.output.find("--checkpoint-every: must be a positive time in simulated seconds"),
            std::string::npos)
      << zero.output;
  EXPECT_LT(zero.output.size(), 200u) << zero.output;
  // A directory given as the scene.
  const auto dir = test::run_edem("check " + kData);
  EXPECT_EQ(dir.exit_code, 2);
  EXPECT_NE(dir.output.find("is a directory, not a scene file"), std::string::npos) << dir.output;
  // Errors in an override are located at the --set argument, not at line 1 of the file.
  const auto bad = test::run_edem("check " + scene + " --set time.dt=abc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("error: --set time.dt=abc: key 'time.dt': must be a number"),
            std::string::npos)
      << bad.output;
  const auto typo = test::run_edem("check " + scene + " --set time.dtt=1");
  EXPECT_NE(typo.output.find("error: --set time.dtt=1: key 'time.dtt': unknown key"),
            std::string::npos)
      << typo.output;
  // A misspelt material is named as such, not as a new material missing its density.
  const auto material = test::run_edem("check " + scene + " --set materials.steel.k_en=3");
  EXPECT_EQ(material.exit_code, 2);
  EXPECT_NE(material.output.find("no materials entry named 'steel' (there are: "),
            std::string::npos)
      << material.output;
}

// CDE labels that no pore-spring joins are said, not silently run as single elements:
// two CDEs and no pore_springs rules (check and run both say so, and run on); with the rule,
// nothing is said.
TEST(Cli, CdesThatNoPoreSpringJoinsAreWarnedOf) {
  const auto dir = test::fresh_dir("unbonded_cdes");
  std::filesystem::create_directories(dir);
  const auto scene = dir / "cdes.yaml";
  const std::string base = R"(time: {dt: 1.0e-4, end: 0.001}
materials:
  m: {rho: 100, k_en: 3.0e5}
pore_spring_sets:
  glue: {k_pn: 3.0e5, beta: 1.5, cohesion: 1.0e6}
generators:
  - lattice: {origin: [0, 0], nx: 3, ny: 1, r: 0.5, material: m, cde: 1}
  - lattice: {origin: [0, 3], nx: 3, ny: 1, r: 0.5, material: m, cde: 2}
)";
  std::ofstream(scene) << base;
  const auto check = test::run_edem("check " + scene.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("warning: 2 of 2 CDEs have no pore-spring between their elements"),
            std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("{pairs: same_cde, set: glue}"), std::string::npos) << check.output;
  const auto run = test::run_edem("run " + scene.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("warning: 2 of 2 CDEs"), std::string::npos) << run.output;
  std::ofstream(scene) << base << "pore_springs:\n  - {pairs: same_cde, set: glue}\n";
  const auto bonded = test::run_edem("check " + scene.string());
  EXPECT_EQ(bonded.output.find("warning"), std::string::npos) << bonded.output;
  std::filesystem::remove_all(dir);
}

// What a user met (issue 44): each refused before the set-up with exit 2 and one line, or
// said once. --out naming a file or a path under one; --resume on a missing folder or on
// the run's checkpoint/ itself; a stage that would end before its checkpoint; more
// threads than cores (a warning, the run goes on).
TEST(Cli, OutputFoldersResumeAndThreadsAreCheckedFirst) {
  const auto dir = fresh_dir("early");
  fs::create_directories(dir);
  const auto file = dir / "a_file";
  std::ofstream(file) << "x\n";
  const std::string scene = kData + "/two_disks.yaml";
  auto r = test::run_edem("run " + scene + " --out " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file.string() + ": key '--out': is a file, not a folder"),
            std::string::npos)
      << r.output;
  r = test::run_edem("run " + scene + " --out " + (file / "sub").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file.string() + " is a file: the folder cannot be made under it"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("critical time step"), std::string::npos) << "refused before set-up";
  r = test::run_edem("run --resume " + (dir / "nothing").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("key '--resume': no such folder"), std::string::npos) << r.output;
  const auto out = dir / "run";
  ASSERT_EQ(test::run_edem("run " + scene + " --out " + out.string() + " -q --final-checkpoint")
                .exit_code,
            0);
  r = test::run_edem("run --resume " + (out / "checkpoint").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.output.find("is a checkpoint, not a run's folder: give the run's folder, " + out.string()),
      std::string::npos)
      << r.output;
  r = test::run_edem("run --resume " + out.string() + " --set time.end=0.01");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--set time.end=0.01: key 'time.end': time.end = 0.01 s is before the "
                          "checkpoint's time 0.05 s"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("critical time step"), std::string::npos) << "refused before set-up";
  // The scene sets both intervals: a later end needs no notice about them.
  r = test::run_edem("run --resume " + out.string() + " --set time.end=0.06");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("output intervals"), std::string::npos) << r.output;
  const int over = static_cast<int>(std::thread::hardware_concurrency()) + 1;
  r = test::run_edem("run " + scene + " --out " + (dir / "threads").string() + " --threads " +
                     std::to_string(over));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + std::to_string(over) + " threads on "), std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

// One thread is "1 thread".
TEST(Cli, ResumeOnAnotherThreadCountSaysThreadInTheSingular) {
  const auto out = fresh_dir("singular");
  ASSERT_EQ(test::run_edem("run " + kData + "/two_disks.yaml --out " + out.string() +
                           " --stop-at 0.01 -q")
                .exit_code,
            0);
  const auto r = test::run_edem("run --resume " + out.string() + " --threads 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("the run was started on 1 thread;"), std::string::npos) << r.output;
  fs::remove_all(out);
}

// output.contacts: every pair force at frame times. A disk resting on a planar floor
// (damped to rest) presses on it with its weight, at the floor; an intact pore-spring is
// listed too; without the key the file has its header only.
TEST(Cli, ContactForcesAtFrameTimes) {
  const auto scene =
      fs::temp_directory_path() / ("contacts_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(scene) << R"(
time: {dt: 1.0e-4, end: 3.0}
output: {frame_interval: 1.5, contacts: true}
gravity: {magnitude: 10}
damping: {translational: 20, rotational: 20}
materials:
  m: {rho: 1000, k_en: 1.0e7, k_es: 5.0e6, eta_en: 5.0e3, mu: 0.5}
pore_spring_sets:
  bond: {k_pn: 1.0e6, k_ps: 5.0e5, beta: 1.5, cohesion: 1.0e9, mu: 1.0}
elements:
  - {id: 1, x: [0, 0.5], r: 0.5, material: m}
  - {id: 2, x: [5, 0.5], r: 0.5, material: m}
  - {id: 3, x: [6.001, 0.5], r: 0.5, material: m}
pore_springs:
  - {list: [[2, 3]], set: bond}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: m}
)";
  const auto out = fresh_dir("contacts");
  const auto r = test::run_edem("run " + scene.string() + " --out " + out.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(slurp(out / "contacts.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,kind,id_i,id_j,x,y,fn,ft,fx,fy");
  const double weight = 1000 * 3.14159265358979 * 0.25 * 10;
  bool floor = false, bond = false;
  while (std::getline(in, line)) {
    if (line.rfind("3,", 0) != 0) continue;  // the last frame
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) c.push_back(f);
    if (c[1] == "planar_wall" && c[2] == "1") {
      floor = true;
      EXPECT_EQ(c[3], "-1");
      EXPECT_NEAR(std::stod(c[6]), weight, 1e-3 * weight) << line;
      EXPECT_NEAR(std::stod(c[5]), 0.0, 1e-3) << "acts at the floor";
      // The force on the element (i): the floor pushes it up, fy = fn.
      EXPECT_NEAR(std::stod(c[9]), std::stod(c[6]), 1e-9 * weight) << line;
    }
    if (c[1] == "pore_spring") bond = true;
    // The vector (on i) has the magnitude of its normal and tangential parts.
    const double fn = std::stod(c[6]), ft = std::stod(c[7]);
    EXPECT_NEAR(std::hypot(std::stod(c[8]), std::stod(c[9])), std::hypot(fn, ft),
                1e-9 * (std::abs(fn) + ft + 1))
        << line;
  }
  EXPECT_TRUE(floor);
  EXPECT_TRUE(bond);
  fs::remove_all(out);
  const auto off = test::run_edem("run " + scene.string() + " --out " + out.string() +
                                  " -q --set output.contacts=false");
  ASSERT_EQ(off.exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "contacts.csv")) << "written only when asked for";
  fs::remove_all(out);
  fs::remove(scene);
}

// Times on the step grid are the exact decimal products of the step count and dt's
// shortest form: 33,000 steps of 2.5e-5 s are 0.825, where the double step x dt prints as
// 0.8250000000000001. Every output that carries a time agrees.
TEST(Cli, TimesAreWrittenAsExactDecimals) {
  const auto out = fresh_dir("times");
  const auto r = test::run_edem("run " + kData + "/two_disks.yaml --out " + out.string() +
                                " -q --set time.dt=2.5e-5 --set time.end=0.825 --set "
                                "output.frame_interval=0.075 --set output.series_interval=0.0375");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_NE(33000 * 2.5e-5, 0.825) << "the case this test is about";
  for (const char* f : {"series.csv", "frames.csv", "metrics.csv", "cdes.csv"}) {
    std::istringstream in(slurp(out / f));
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
      const std::string t = line.substr(0, line.find(','));
      EXPECT_LE(t.size(), 6u) << f << ": " << t;  // n x 2.5e-5 s, n <= 33,000
    }
  }
  EXPECT_NE(slurp(out / "frames.csv").find("\n0.825,"), std::string::npos);
  EXPECT_NE(slurp(out / "series.csv").find("\n0.7875,"), std::string::npos);
  EXPECT_NE(slurp(out / "summary.json").find("\"t_end\": 0.825,"), std::string::npos);
  fs::remove_all(out);
}

// --set with a list index into a list the scene file does not have (a scene built by
// generators has no `elements`) says what is there, not "must be a list".
TEST(Cli, SetIntoAListTheSceneLacksSaysWhatIsThere) {
  const auto r = test::run_edem("check " + test::kFig10 + " --set elements.0.r=0.4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "error: --set elements.0.r=0.4: key 'elements': the scene has no list 'elements' for "
            "index 0 to reach (keys there: description, time, output, gravity, materials, "
            "pore_spring_sets, generators, planar_walls, pore_springs); its elements come from "
            "generators: set a generator's key, e.g. generators.0.KEY\n");
}

// time.stop_at_rest against the exact decay of a damped free element, v = v0 exp(-c t):
// it falls below 0.01 m/s at t* = ln(100) / 4 = 1.1513 s, so the run ends at the next
// series sample, 1.16 s, with its last frame there. Later than `after` only; never when
// the element keeps moving (no damping: time.end, ended_at_rest false).
TEST(Cli, StopAtRestEndsAtTheFirstSeriesSampleWhereTheMediumIsAtRest) {
  const auto scene = fs::temp_directory_path() / ("rest_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(scene) << R"(
time: {dt: 1.0e-4, end: 2.0, stop_at_rest: {speed: 0.01, fraction: 0.5}}
output: {series_interval: 0.02, frame_interval: 0.5}
damping: {translational: 4.0}
materials:
  m: {rho: 1000, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m, v: [0.6, 0.8]}
)";
  const auto out = fresh_dir("rest");
  auto end_of = [&](const std::string& extra) {
    const auto r = test::run_edem("run " + scene.string() + " --out " + out.string() +
                                  " --overwrite " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  const auto log = end_of("");
  EXPECT_NE(log.find("at rest at t = 1.16 s"), std::string::npos) << log;
  std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"t_end\": 1.16,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"ended_at_rest\": true"), std::string::npos);
  const std::string frames = slurp(out / "frames.csv");
  EXPECT_NE(frames.find("\n1.16,"), std::string::npos) << frames;
  const std::string series = slurp(out / "series.csv");
  EXPECT_NE(series.find("\n1.14,"), std::string::npos);
  EXPECT_EQ(series.find("\n1.18,"), std::string::npos) << "nothing after the end";
  // The resolved scene carries the key, and reruns to the same bytes.
  const auto rerun = fresh_dir("rest_rerun");
  ASSERT_EQ(test::run_edem("run -q " + (out / "scene.resolved.yaml").string() + " --out " +
                           rerun.string())
                .exit_code,
            0);
  EXPECT_EQ(slurp(rerun / "series.csv"), series);
  fs::remove_all(rerun);
  end_of("-q --set time.stop_at_rest.after=1.5");
  EXPECT_NE(slurp(out / "summary.json").find("\"t_end\": 1.5,"), std::string::npos);
  end_of("-q --set damping.translational=0");
  summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"t_end\": 2,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"ended_at_rest\": false"), std::string::npos);
  const auto bad =
      test::run_edem("check " + scene.string() + " --set time.stop_at_rest.fraction=2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("time.stop_at_rest.fraction"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("must be in (0, 1]"), std::string::npos) << bad.output;
  fs::remove_all(out);
  fs::remove(scene);
}

// A later stage keeps the first stage's output intervals, and says so where the first
// stage took the defaults (end / 100 and / 10; a scene that sets both gets no notice:
// Cli.OutputFoldersResumeAndThreadsAreCheckedFirst).
TEST(Cli, AResumedRunSaysWhichOutputIntervalsApply) {
  const auto out = fresh_dir("intervals");
  const auto scene = out.string() + ".yaml";
  std::string text = slurp(kData + "/two_disks.yaml");
  const std::string line = "output: {series_interval: 0.005, frame_interval: 0.01}\n";
  ASSERT_NE(text.find(line), std::string::npos);
  std::ofstream(scene) << text.replace(text.find(line), line.size(), "");
  ASSERT_EQ(test::run_edem("run " + scene + " --out " + out.string() +
                           " -q --set time.end=0.05 --stop-at 0.02")
                .exit_code,
            0);
  const auto r = test::run_edem("run --resume " + out.string() + " --set time.end=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the output intervals stay the first stage's: series every 0.0005 s, "
                          "frames every 0.005 s"),
            std::string::npos)
      << r.output;
  fs::remove_all(out);
  fs::remove(scene);
}

TEST(Cli, UnstableRunExitsThreeAndLeavesNoOutputs) {
  const auto out = fresh_dir("unstable");
  const auto r = test::run_edem("run " + kData + "/two_disks.yaml --out " + out.string() +
                                " --set time.dt=0.05 --set time.force_dt=true --set time.end=100");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("unstable"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "series.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out));  // not even the directory it would have made
}

TEST(Cli, SameSceneGivesByteIdenticalOutputs) {
  const auto a = fresh_dir("det_a"), b = fresh_dir("det_b");
  ASSERT_EQ(test::run_edem("run -q " + kData + "/two_disks.yaml --out " + a.string()).exit_code, 0);
  ASSERT_EQ(test::run_edem("run -q " + kData + "/two_disks.yaml --out " + b.string()).exit_code, 0);
  for (const char* f : {"series.csv", "frames.csv", "breaks.csv"}) {
    EXPECT_FALSE(slurp(a / f).empty()) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  // summary.json differs only in its timing block.
  auto strip = [](std::string s) { return s.substr(0, s.find("\"timing\"")); };
  EXPECT_EQ(strip(slurp(a / "summary.json")), strip(slurp(b / "summary.json")));
  const auto series = slurp(a / "series.csv");
  EXPECT_EQ(series.substr(0, series.find('\n')),
            "time,step,ke_translational,ke_rotational,pe_gravity,elastic_element,elastic_pore,"
            "external_work,dissipated,energy_error,intact_bond,broken_bond,bodies,max_speed");
  fs::remove_all(a);
  fs::remove_all(b);
}

// A law with a rolling slot adds its share of the dissipation to the series and the
// summary (only then: the header above has none); the last row is the summary's.
TEST(Cli, RollingSlotAddsItsDissipationToSeriesAndSummary) {
  const auto out = fresh_dir("rolling_ledger");
  ASSERT_EQ(test::run_edem("run -q " + kData + "/two_disks.yaml --out " + out.string() +
                           " --set contact_law.rolling=elastic_plastic --set materials.m.mu_r=0.3 "
                           "--set time.end=0.2")
                .exit_code,
            0);
  const auto series = slurp(out / "series.csv");
  const std::string header = series.substr(0, series.find('\n'));
  EXPECT_NE(header.find(",energy_error,dissipated_rolling,intact_bond,"), std::string::npos)
      << header;
  EXPECT_EQ(header.find("dissipated_twisting"), std::string::npos) << header;
  // The last row's dissipated and dissipated_rolling (columns 9 and 11).
  std::string last = series.substr(0, series.size() - 1);
  last = last.substr(last.rfind('\n') + 1);
  std::vector<std::string> cells;
  for (std::size_t p = 0, q; p != std::string::npos; p = q == std::string::npos ? q : q + 1)
    cells.push_back(last.substr(p, (q = last.find(',', p)) - p));
  ASSERT_GT(cells.size(), 11u);
  const double dissipated = std::stod(cells[8]), rolling = std::stod(cells[10]);
  EXPECT_GT(rolling, 0.0);  // disk 0 arrives spinning: the pair rolls against its couple
  EXPECT_LT(rolling, dissipated);
  const auto summary = slurp(out / "summary.json");
  const auto at = summary.find("\"dissipated_rolling\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(std::stod(summary.substr(at + 22)), rolling);
  fs::remove_all(out);
}

// Threads: the same count gives the same bytes (static chunks, sums in thread order).
TEST(Cli, TwoThreadsGiveByteIdenticalOutputsRunToRun) {
  const auto a = fresh_dir("thr_a"), b = fresh_dir("thr_b");
  const std::string scene = std::string(EDEM_CONFIGS) + "/scenes/fig10_irregular.yaml";
  for (const auto& d : {a, b})
    ASSERT_EQ(test::run_edem("run -q " + scene + " --out " + d.string() +
                             " --threads 2 --set time.end=0.5")
                  .exit_code,
              0);
  for (const char* f : {"series.csv", "frames.csv", "breaks.csv", "metrics.csv"}) {
    EXPECT_FALSE(slurp(a / f).empty()) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  EXPECT_NE(slurp(a / "summary.json").find("\"threads\": 2"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

// Provenance: the resolved scene (every default written out, overrides applied) reruns
// to the same bytes without the overrides; summary.json names the build and the scene.
TEST(Cli, ResolvedSceneReproducesTheRunAndSummaryHoldsProvenance) {
  const auto a = fresh_dir("res_a"), b = fresh_dir("res_b");
  const std::string scene = std::string(EDEM_CONFIGS) + "/scenes/fig5_medium.yaml";
  ASSERT_EQ(test::run_edem("run -q " + scene + " --out " + a.string() +
                           " --set time.end=0.3 --set pore_spring_sets.between.beta=1.001")
                .exit_code,
            0);
  const std::string resolved = slurp(a / "scene.resolved.yaml");
  // Defaults that fig5_medium.yaml does not write are there, and so is the override.
  for (const char* key : {"safety:", "force_dt:", "energy_growth:", "max_overlap:", "skin:",
                          "translational:", "vtk:", "beta: 1.001"})
    EXPECT_NE(resolved.find(key), std::string::npos) << key << "\n" << resolved;
  ASSERT_EQ(
      test::run_edem("run -q " + (a / "scene.resolved.yaml").string() + " --out " + b.string())
          .exit_code,
      0);
  for (const char* f : {"series.csv", "frames.csv", "breaks.csv", "metrics.csv", "cdes.csv"}) {
    EXPECT_FALSE(slurp(a / f).empty()) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  EXPECT_EQ(slurp(b / "scene.resolved.yaml")
                .substr(slurp(b / "scene.resolved.yaml").find("\ndescription")),
            resolved.substr(resolved.find("\ndescription")));
  const std::string summary = slurp(a / "summary.json");
  for (const char* key :
       {"\"git_commit\": \"", "\"compiler\": \"", "\"cxx_flags\": \"", "\"scene_hash\": \"fnv1a64:",
        "\"overrides\": [\"time.end=0.3\", \"pore_spring_sets.between.beta=1.001\"]",
        "\"resolved_scene\": {", "\"threads\": 1"})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  fs::remove_all(a);
  fs::remove_all(b);
}

// Progress: in a pipe one line every few seconds at most (none for a short run), and
// --quiet prints nothing at all.
TEST(Cli, ProgressInAPipeIsSparseAndQuietSilencesIt) {
  const auto a = fresh_dir("prog");
  const std::string scene = std::string(EDEM_CONFIGS) + "/scenes/fig10_irregular.yaml";
  const auto quiet =
      test::run_edem("run -q " + scene + " --out " + a.string() + " --set time.end=0.2");
  ASSERT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "");
  const auto loud = test::run_edem("run " + scene + " --out " + a.string() + " --set time.end=0.2");
  ASSERT_EQ(loud.exit_code, 0);
  EXPECT_EQ(loud.output.find('\r'), std::string::npos) << "a pipe gets no carriage returns";
  EXPECT_EQ(loud.output.find("% of"), std::string::npos) << "a run under 5 s prints no progress";
  EXPECT_NE(loud.output.find("edem: 4000 steps"), std::string::npos) << loud.output;
  fs::remove_all(a);
}

}  // namespace
}  // namespace edem
