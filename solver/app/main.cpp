// edem: run or check an EDEM scene.
//   edem check SCENE.yaml
//   edem run SCENE.yaml --out DIR [--set key.path=value ...]
// Exit codes: 0 done, 1 other failure (I/O), 2 bad input, 3 unstable run.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "edem/config.hpp"
#include "edem/errors.hpp"
#include "edem/integrator.hpp"
#include "edem/run.hpp"
#include "edem/simulation.hpp"

namespace {

int check(const std::string& path, const std::vector<std::string>& overrides) {
  const auto scene = edem::load_scene(path, overrides);
  const edem::Simulation<2> sim(scene);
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
  const auto crit = edem::critical_time_step(scene);
  std::cout << "scene: " << path << "\n"
            << "elements: " << s.size() << " (" << s.size() - walls << " mobile, " << walls
            << " wall elements)\n"
            << "planar walls: " << scene.planar_walls.size() << "\n"
            << "pore-springs: " << sim.pore_springs().size() << "\n"
            << "mass: total " << mass << " kg, element min " << m_min << " kg, max " << m_max
            << " kg\n"
            << "critical time step: " << crit.dt << " s (" << crit.limited_by << ")\n"
            << "time step: " << scene.dt << " s (" << scene.dt / crit.dt << " of critical), "
            << std::llround(scene.t_end / scene.dt) << " steps\n";
  return 0;
}

int run(const std::string& path, const std::string& out, const std::vector<std::string>& overrides,
        bool quiet, int threads) {
  auto resolved = edem::resolve_scene(path, overrides);
  edem::Simulation<2> sim(std::move(resolved.scene));
  sim.set_threads(threads);
  if (!quiet) {
    const auto crit = edem::critical_time_step(sim.scene());
    std::cerr << "edem: critical time step " << crit.dt << " s (" << crit.limited_by << "), dt "
              << sim.scene().dt << " s\n";
  }
  edem::RunOptions opt{out,
                       path,
                       overrides,
                       quiet,
                       ::isatty(STDERR_FILENO) == 1,
                       resolved.source_hash,
                       resolved.yaml,
                       resolved.json};
  edem::run_to_directory(sim, opt, std::cerr);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "edem: Extended Distinct Element Method with Combined Discrete Elements (2-D).\n"
      "Example: edem run configs/examples/settling.yaml --out results/settling "
      "--set time.end=0.5"};
  app.require_subcommand(1);

  std::string scene_path, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  int threads = 1;

  auto* check_cmd = app.add_subcommand(
      "check",
      "Validate a scene; print element, wall and pore-spring counts, masses and the "
      "critical time step.\nExample: edem check configs/examples/settling.yaml");
  check_cmd->add_option("scene", scene_path, "Scene YAML file")->required();
  check_cmd->add_option("--set", overrides, "Override a scene value: key.path=value (YAML)");

  auto* run_cmd =
      app.add_subcommand("run",
                         "Run a scene and write series.csv, frames.csv, breaks.csv, summary.json.\n"
                         "Example: edem run configs/examples/settling.yaml --out results/settling");
  run_cmd->add_option("scene", scene_path, "Scene YAML file")->required();
  run_cmd->add_option("--out", out_dir, "Output directory (created if absent)")->required();
  run_cmd->add_option("--set", overrides,
                      "Override a scene value: key.path=value, value in YAML, e.g. "
                      "--set pore_spring_sets.inside.beta=1.2 (repeatable)");
  run_cmd->add_flag("--quiet,-q", quiet, "Print nothing but errors");
  run_cmd
      ->add_option("--threads,-t", threads,
                   "Threads for the force and integration loops (outputs are identical for a "
                   "given count; they differ in the last bits between counts)")
      ->check(CLI::Range(1, 256));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError that exits 0; every real one is bad input: exit 2.
    return app.exit(e) == 0 ? 0 : edem::kExitBadInput;
  }
  try {
    if (*check_cmd) return check(scene_path, overrides);
    return run(scene_path, out_dir, overrides, quiet, threads);
  } catch (const edem::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return edem::kExitBadInput;
  } catch (const edem::StabilityError& e) {
    std::cerr << "error: " << e.what() << " (no outputs written)\n";
    return edem::kExitUnstable;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
