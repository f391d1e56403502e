// edem: run or check an EDEM scene.
//   edem check SCENE.yaml
//   edem run SCENE.yaml --out DIR [--set key.path=value ...] [--checkpoint-every T]
//   edem run --resume DIR
// Exit codes: 0 done, 1 other failure (I/O), 2 bad input, 3 unstable run,
// 128 + signal when SIGINT or SIGTERM stopped it (a checkpoint was written).
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <variant>

#include "analysis/bodies.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "io/build_info.hpp"
#include "io/output_tables.hpp"
#include "io/run.hpp"
#include "scene/keys.hpp"
#include "scene/reader.hpp"

namespace {

// A scene whose CDE labels join nothing: each CDE of two or more mobile elements that no
// pore-spring joins (inside it) moves as single elements, which a label almost never
// means. Said on stderr by `check` and `run`; the run goes on.
template <int D>
void warn_unbonded_cdes(const edem::Simulation<D>& sim, std::ostream& out) {
  const auto& s = sim.state();
  std::map<int, int> members;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.wall[i] && s.cde[i] >= 0) ++members[s.cde[i]];
  std::set<int> bonded;
  for (const auto& p : sim.pore_springs())
    if (s.cde[p.i] >= 0 && s.cde[p.i] == s.cde[p.j]) bonded.insert(s.cde[p.i]);
  int cdes = 0, unbonded = 0;
  for (const auto& [label, n] : members) {
    if (n < 2) continue;
    ++cdes;
    unbonded += !bonded.count(label);
  }
  if (unbonded == 0) return;
  const auto& scene = sim.scene();
  out << "warning: " << unbonded << " of " << cdes
      << " CDEs have no pore-spring between their elements, so each of their elements moves "
         "on its own; "
      << (scene.pore_spring_rules.empty()
              ? std::string("the scene has no pore_springs rules (add one, e.g. {pairs: "
                            "same_cde, set: ") +
                    (scene.pore_spring_sets.empty() ? std::string("NAME")
                                                    : scene.pore_spring_sets[0].name) +
                    "})"
              : std::string("no rule reaches them (a rule's gap smaller than their spacing, "
                            "or its groups?)"))
      << "\n";
}

template <int D>
int check(const std::string& path, const edem::Scene<D>& scene, bool exact_step) {
  const edem::Simulation<D> sim(scene);
  warn_unbonded_cdes(sim, std::cerr);
  const auto& s = sim.state();
  std::size_t walls = 0;
  double mass = 0, m_min = 1e300, m_max = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.wall[i]) {
      ++walls;
      continue;
    }
    mass += s.mass[i];
    m_min = std::min(m_min, s.mass[i]);
    m_max = std::max(m_max, s.mass[i]);
  }
  const auto& crit = sim.critical_step();
  // CDEs (labels of mobile elements), single elements (in no CDE), bodies (joined by
  // pore-springs) and the floppy internal modes of the bodies' bond stiffness.
  std::set<int> labels;
  std::size_t singles = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.wall[i]) continue;
    if (s.cde[i] >= 0)
      labels.insert(s.cde[i]);
    else
      ++singles;
  }
  const auto bodies = edem::find_bodies(sim);
  constexpr std::size_t kLargest = 400;  // a dense eigenvalue problem per CDE
  std::vector<int> cde_of(s.size(), -1);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.wall[i]) cde_of[i] = s.cde[i];
  const int cde_labels = labels.empty() ? 0 : *labels.rbegin() + 1;
  const auto floppy =
      edem::floppy_modes(scene, s, sim.pore_springs(), cde_of, cde_labels, kLargest);
  long floppy_total = 0, floppy_bodies = 0, unchecked = 0;
  for (int f : floppy) {
    if (f < 0) ++unchecked;
    if (f > 0) floppy_total += f, ++floppy_bodies;
  }
  std::cout << "scene: " << path << " (" << D << "-D)\n"
            << "elements: " << s.size() << " (" << s.size() - walls << " mobile, " << walls
            << " wall elements)\n"
            << "planar walls: " << scene.planar_walls.size() << "\n";
  for (const auto& g : scene.generated) {
    std::cout << g.key << ": " << g.elements << " elements, packing fraction " << g.packing_fraction
              << ", largest overlap " << g.max_overlap << " x r after " << g.sweeps
              << " relaxation sweeps";
    if (g.regions > 0)
      std::cout << ", " << g.regions << " regions (" << g.region_moves
                << " elements moved to a neighbouring region or left single)";
    if (g.floaters > 0) std::cout << ", " << g.floaters << " floaters removed";
    std::cout << "\n";
  }
  std::cout << "pore-springs: " << sim.pore_springs().size() << "\n"
            << "mass: total " << mass << " kg, element min " << m_min << " kg, max " << m_max
            << " kg\n"
            << "CDEs: " << labels.size() << ", single elements: " << singles
            << ", bodies: " << bodies.count << "\n"
            << "floppy internal modes (of each CDE's own pore-springs): " << floppy_total << " in "
            << floppy_bodies << " CDEs";
  if (unchecked > 0)
    std::cout << " (" << unchecked << " CDEs over " << kLargest << " elements not checked)";
  std::cout << "\n"
            << "critical time step: " << crit.dt << " s (" << crit.limited_by << ")\n"
            << "  assembled bound " << crit.assembled_dt << " s, pair estimate " << crit.pair_dt
            << " s\n"
            << "time step: " << scene.dt << " s (" << scene.dt / crit.dt << " of critical), "
            << step_count(scene) << " steps\n";
  if (exact_step) {
    // The dense eigenvalues of the same linearised system the assembled bound covers.
    constexpr std::size_t kLargestDense = 4000;  // degrees of freedom: seconds, O(n^3)
    const std::size_t dofs = (D == 2 ? 3 : 6) * s.size();
    if (dofs > kLargestDense) {
      std::cout << "exact step: not computed (" << dofs << " degrees of freedom, more than "
                << kLargestDense << " for a dense eigenvalue problem)\n";
    } else {
      const double exact = edem::dense_critical_dt(scene, s, sim.pore_springs());
      std::cout << "exact step of the linearised set-up system: " << exact
                << " s (assembled bound / exact " << crit.assembled_dt / exact << ")\n";
    }
  }
  return 0;
}

struct RunArgs {
  std::string scene, out, resume;
  std::vector<std::string> overrides;
  bool quiet = false, final_checkpoint = false, overwrite = false;
  int threads = 1;
  double checkpoint_every = 0, stop_at = 0;
};

// A run from its resolved scene; on --resume, from the checkpoint `c` read once.
template <int D>
int run(const RunArgs& a, edem::ResolvedScene<D> resolved, const edem::CheckpointedRun* c) {
  edem::Simulation<D> sim(std::move(resolved.scene));
  if (!c) warn_unbonded_cdes(sim, std::cerr);
  edem::RunOptions opt;
  if (c) {
    sim.set_threads(c->threads);
    opt = c->options;
    if (!a.overrides.empty()) {
      opt.overrides.insert(opt.overrides.end(), a.overrides.begin(), a.overrides.end());
      opt.resolved_yaml = resolved.yaml;
      opt.resolved_json = resolved.json;
    }
    if (a.checkpoint_every > 0) opt.checkpoint_every = a.checkpoint_every;
    // The output intervals are the first stage's (its scene, resolved, holds them): a
    // later end does not rescale its end / 100 and end / 10 defaults.
    bool new_end = false, intervals = false;
    for (const auto& o : a.overrides) {
      new_end |= o.rfind("time.end=", 0) == 0;
      intervals |=
          o.rfind("output.series_interval=", 0) == 0 || o.rfind("output.frame_interval=", 0) == 0;
    }
    // Only where the first stage took the defaults (its end / 100 and / 10): a scene that
    // set both intervals keeps them whatever the end, and needs no word.
    const YAML::Node first = YAML::Load(c->options.resolved_yaml);
    const double end0 = first["time"]["end"].as<double>();
    const auto is_default = [&](double interval, double parts) {
      return std::abs(interval - end0 / parts) <= 1e-12 * end0;
    };
    const bool defaults =
        is_default(sim.scene().series_interval, 100) || is_default(sim.scene().frame_interval, 10);
    if (new_end && !intervals && defaults && !a.quiet)
      std::cerr << "edem: the output intervals stay the first stage's: series every "
                << sim.scene().series_interval << " s, frames every " << sim.scene().frame_interval
                << " s (a staged run gives the bytes of one run when both set "
                   "output.series_interval and output.frame_interval)\n";
  } else {
    sim.set_threads(a.threads);
    opt.out_dir = a.out;
    opt.scene_path = a.scene;
    opt.overrides = a.overrides;
    opt.scene_hash = resolved.source_hash;
    opt.resolved_yaml = resolved.yaml;
    opt.resolved_json = resolved.json;
    opt.checkpoint_every = a.checkpoint_every;
  }
  opt.quiet = a.quiet;
  opt.final_checkpoint = a.final_checkpoint;
  opt.overwrite = a.overwrite;
  opt.terminal = ::isatty(STDERR_FILENO) == 1;
  opt.stop_at = a.stop_at;
  if (!a.quiet) {
    const auto& crit = sim.critical_step();
    std::cerr << "edem: critical time step " << crit.dt << " s (" << crit.limited_by << "), dt "
              << sim.scene().dt << " s" << (opt.resume ? ", resuming" : "") << "\n";
  }
  edem::run_to_directory(sim, opt, std::cerr);
  return 0;
}

// The scene file, or on --resume the checkpoint, is read and parsed once; its dimension
// picks the solver.
// --out: a folder (made if missing) under a folder this process may write in, checked
// before the set-up (a file named there failed only after 16 s of packing, exit 1).
void check_out_dir(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(out);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    throw edem::ConfigError(out, {}, "--out",
                            "is a file, not a folder (give a folder for the run's outputs)");
  fs::path at = p;  // the nearest part of the path that exists
  while (!at.empty() && !fs::exists(at, ec)) at = at.parent_path();
  if (at.empty()) at = ".";
  if (!fs::is_directory(at, ec))
    throw edem::ConfigError(out, {}, "--out",
                            at.string() + " is a file: the folder cannot be made under it");
  if (::access(at.c_str(), W_OK | X_OK) != 0)
    throw edem::ConfigError(out, {}, "--out", "cannot write in " + at.string());
}

// More threads than cores: the threads take turns at every step's barriers (64 threads
// on 2 cores ran 80 times slower), said once; the count is kept, as outputs depend on it.
void warn_threads_over_cores(int threads) {
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores == 0 || threads <= static_cast<int>(cores)) return;
  std::cerr << "warning: " << threads << " threads on " << cores
            << (cores == 1 ? " core" : " cores")
            << ": they take turns at every step, and the run is slower than on " << cores
            << " (outputs depend on the thread count, not on the cores)\n";
}

int run_any(const RunArgs& a, bool threads_given) {
  if (!a.out.empty()) check_out_dir(a.out);
  if (a.resume.empty()) {
    warn_threads_over_cores(a.threads);
    return std::visit([&](auto&& r) { return run(a, std::move(r), nullptr); },
                      edem::resolve_any_scene(a.scene, a.overrides));
  }
  // A folder that is not there, or a run's checkpoint/ named instead of the run's folder.
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path dir(a.resume);
    if (!fs::is_directory(dir, ec))
      throw edem::ConfigError(a.resume, {}, "--resume",
                              fs::exists(dir, ec) ? "is a file, not a run's folder"
                                                  : "no such folder (give the --out folder of "
                                                    "the run to continue)");
    const auto name = fs::path(a.resume).lexically_normal().filename().string();
    const fs::path run_dir = fs::path(a.resume).lexically_normal().parent_path();
    if ((name == "checkpoint" || name == "checkpoint.old") && fs::exists(dir / "run.bin", ec))
      throw edem::ConfigError(a.resume, {}, "--resume",
                              "is a checkpoint, not a run's folder: give the run's folder, " +
                                  (run_dir.empty() ? std::string(".") : run_dir.string()));
  }
  edem::CheckpointedRun c;
  try {
    c = edem::read_checkpoint_run(a.resume);
  } catch (const std::runtime_error& e) {
    // No checkpoint, another build's, or a damaged one: bad input, like a bad scene.
    throw edem::ConfigError(a.resume, {}, "--resume", e.what());
  }
  warn_threads_over_cores(c.threads);
  if (threads_given && a.threads != c.threads)
    throw edem::ConfigError(a.resume, {}, "--threads",
                            "the run was started on " + std::to_string(c.threads) +
                                (c.threads == 1 ? " thread" : " threads") +
                                "; resume on the same count (outputs depend on it)");
  // A staged run: --set on a resume changes what may change between stages (a later
  // time.end, loads, coefficients, outputs), applied over the checkpoint's resolved scene.
  for (const auto& o : a.overrides) {
    const std::string key = o.substr(0, o.find('='));
    const std::string head = key.substr(0, key.find('.'));
    for (const char* fixed : {"elements", "generators", "pore_springs", "planar_walls", "dimension",
                              "perturb", "neighbor"})
      if (head == fixed)
        throw edem::ConfigError("--set " + o, {}, key,
                                "cannot change on --resume: the model's elements, bonds and "
                                "walls are the checkpoint's");
    if (key == "time.dt")
      throw edem::ConfigError("--set " + o, {}, key,
                              "cannot change on --resume: the step is the checkpoint's");
    // An end before the checkpoint's time, refused before the set-up (a slope's packing
    // may take many seconds).
    if (key == "time.end") {
      double end = 0;
      const YAML::Node v = YAML::Load(o.substr(o.find('=') + 1));
      if (v.IsScalar() && YAML::convert<double>::decode(v, end) && end < c.time) {
        std::ostringstream msg;
        msg << "time.end = " << end << " s is before the checkpoint's time " << c.time
            << " s: a later stage must end later";
        throw edem::ConfigError("--set " + o, {}, key, msg.str());
      }
    }
  }
  return std::visit(
      [&](auto&& r) { return run(a, std::move(r), &c); },
      edem::resolve_any_scene_text(c.options.resolved_yaml, c.options.scene_path, a.overrides));
}

// A positive simulated time, said in words (CLI11's PositiveNumber prints the range of a
// double).
CLI::Validator positive_time() {
  return CLI::Validator(
      [](std::string& s) {
        try {
          std::size_t used = 0;
          const double v = std::stod(s, &used);
          if (used == s.size() && v > 0 && std::isfinite(v)) return std::string();
        } catch (const std::exception&) {
        }
        return "must be a positive time in simulated seconds (got '" + s + "')";
      },
      "SECONDS > 0");
}

// `edem check`'s arguments and options.
struct CheckArgs {
  std::string scene;
  std::vector<std::string> overrides;
  bool exact_step = false;
};
CLI::App* add_check(CLI::App& app, CheckArgs& a) {
  auto* cmd = app.add_subcommand(
      "check",
      "Validate a scene; print element, wall and pore-spring counts, masses and the "
      "critical time step.\nExample: edem check configs/examples/settling.yaml");
  cmd->add_option("scene", a.scene, "Scene YAML file")->required();
  cmd->add_option("--set", a.overrides, "Override a scene value: key.path=value (YAML)");
  cmd->add_flag("--exact-step", a.exact_step,
                "Also compute the exact critical step of the linearised set-up system "
                "(dense eigenvalues; up to 4,000 degrees of freedom)");
  return cmd;
}

// `edem run`'s arguments and options; `threads_opt` is --threads (given or not).
CLI::App* add_run(CLI::App& app, RunArgs& ra, CLI::Option*& threads_opt) {
  auto* run_cmd = app.add_subcommand(
      "run",
      "Run a scene and write its outputs (series.csv, frames.csv, breaks.csv, metrics.csv,\n"
      "cdes.csv, elements.csv, pore_springs.csv, scene.resolved.yaml, summary.json) into\n"
      "--out. SIGINT/SIGTERM write a checkpoint and the outputs so far (stopped.json) and\n"
      "stop; --resume continues.\n"
      "Examples:\n"
      "  edem run configs/examples/settling.yaml --out results/settling\n"
      "  edem run configs/scenes/fig10_irregular.yaml --out r/f10 --checkpoint-every 0.5\n"
      "  edem run --resume r/f10");
  run_cmd->add_option("scene", ra.scene, "Scene YAML file");
  auto* out_opt = run_cmd->add_option("--out", ra.out, "Output directory (created if absent)");
  run_cmd->add_option("--set", ra.overrides,
                      "Override a scene value: key.path=value, value in YAML, e.g. "
                      "--set pore_spring_sets.inside.beta=1.2 (repeatable)");
  run_cmd->add_flag("--quiet,-q", ra.quiet, "Print nothing but errors");
  threads_opt =
      run_cmd
          ->add_option("--threads,-t", ra.threads,
                       "Threads for the force and integration loops (outputs are identical for "
                       "a given count; they differ in the last bits between counts)")
          ->check(CLI::Range(1, 256));
  run_cmd
      ->add_option("--checkpoint-every", ra.checkpoint_every,
                   "Write a checkpoint (DIR/checkpoint/) every this many simulated seconds")
      ->check(positive_time());
  run_cmd
      ->add_option("--stop-at", ra.stop_at,
                   "Stop at this simulated time: a checkpoint, and the outputs so far with "
                   "stopped.json in place of summary.json")
      ->check(positive_time());
  run_cmd->add_flag("--final-checkpoint", ra.final_checkpoint,
                    "Keep the finished run's state in DIR/checkpoint/, so that a later stage can "
                    "continue it (--resume DIR --set time.end=...)");
  run_cmd->add_flag("--overwrite", ra.overwrite,
                    "Remove an earlier run's outputs from DIR (default: move them to "
                    "DIR/previous/)");
  auto* resume_opt = run_cmd->add_option(
      "--resume", ra.resume,
      "Continue the run checkpointed in this output directory (scene, overrides and thread "
      "count come from the checkpoint; --set changes what may change between stages: a later "
      "time.end, loads, coefficients, outputs)");
  resume_opt->excludes(out_opt);
  run_cmd->callback([&] {
    if (ra.resume.empty() && (ra.scene.empty() || ra.out.empty()))
      throw CLI::ValidationError("run", "needs SCENE and --out DIR, or --resume DIR");
    if (!ra.resume.empty() && !ra.scene.empty())
      throw CLI::ValidationError("--resume", "takes no SCENE: it comes from the checkpoint");
  });

  return run_cmd;
}

// f() with the exit codes of its failures: bad input 2, a signal 128 + its number, an
// unstable run 3 (no outputs written), anything else 1.
template <class F>
int with_exit_codes(F&& f) {
  try {
    return f();
  } catch (const edem::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return edem::kExitBadInput;
  } catch (const edem::Interrupted& e) {
    std::cerr << "edem: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const edem::StabilityError& e) {
    std::cerr << "error: " << e.what() << " (no outputs written)\n";
    return edem::kExitUnstable;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // From the start: a signal during the set-up stops it at once (run.cpp on_stop_signal).
  edem::install_stop_handlers();
  // A test's handshake (tests/io/test_restart.cpp): once the handlers are in place the file
  // EDEM_SIGNALS_READY names is created, so that a signal sent after it is seen reaches
  // them, not the default action (which gives the same exit code, 128 + the signal).
  if (const char* ready = std::getenv("EDEM_SIGNALS_READY"); ready && *ready)
    std::ofstream(ready) << "ready\n";
  CLI::App app{
      "edem: Extended Distinct Element Method with Combined Discrete Elements (2-D and 3-D).\n"
      "Example: edem run configs/examples/settling.yaml --out results/settling "
      "--set time.end=0.5"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("edem ") + edem::kBuildInfo.version + " (commit " +
                                        edem::kBuildInfo.git_commit +
                                        (edem::kBuildInfo.git_dirty ? ", modified" : "") + "; " +
                                        edem::kBuildInfo.compiler + ", " +
                                        edem::kBuildInfo.build_type + ")");
  CheckArgs ca;
  auto* check_cmd = add_check(app, ca);
  auto* keys_cmd = app.add_subcommand(
      "keys",
      "Print every parameter of the laws a scene's materials and pore_spring_sets take: key,\n"
      "unit, default, the dimensions that take it and what it is (a Markdown table); then\n"
      "the keys of each of the scene's own sections (time, output, moving_walls[], ...).");

  bool outputs_json = false;
  auto* outputs_cmd = app.add_subcommand(
      "outputs",
      "Print the output tables a run writes: each table's file and columns, their units, "
      "kinds,\nthe dimensions that have them and when they are written (a Markdown table; "
      "--json: the schema\nthat python/edem/outputs.json holds).");
  outputs_cmd->add_flag("--json", outputs_json, "The schema as JSON");

  RunArgs ra;
  CLI::Option* threads_opt = nullptr;
  add_run(app, ra, threads_opt);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError that exits 0; every real one is bad input: exit 2.
    return app.exit(e) == 0 ? 0 : edem::kExitBadInput;
  }
  return with_exit_codes([&] {
    if (*keys_cmd) {
      edem::write_key_table(std::cout);
      edem::write_scene_keys(std::cout);
      return 0;
    }
    if (*outputs_cmd) {
      outputs_json ? edem::table::write_json(std::cout) : edem::table::write_markdown(std::cout);
      return 0;
    }
    if (*check_cmd) {
      // Nothing to checkpoint: a signal stops a check at once.
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      return std::visit([&](const auto& r) { return check(ca.scene, r.scene, ca.exact_step); },
                        edem::resolve_any_scene(ca.scene, ca.overrides));
    }
    return run_any(ra, threads_opt->count() > 0);
  });
}
