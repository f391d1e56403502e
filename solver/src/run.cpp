#include "edem/run.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <ostream>

#include "edem/bodies.hpp"
#include "edem/build_info.hpp"
#include "edem/integrator.hpp"
#include "edem/metrics.hpp"
#include "edem/output.hpp"
#include "edem/progress.hpp"
#include "edem/vtk_output.hpp"

namespace edem {

namespace {

struct SpringCounts {
  std::vector<long> intact, broken;
};

SpringCounts count_springs(const Simulation<2>& sim) {
  const std::size_t n = sim.scene().pore_spring_sets.size();
  SpringCounts c{std::vector<long>(n, 0), std::vector<long>(n, 0)};
  for (const auto& p : sim.pore_springs()) ++(p.intact ? c.intact : c.broken)[p.set];
  return c;
}

void write_series_header(std::ostream& o, const Scene<2>& scene) {
  o << "time,step,ke_translational,ke_rotational,pe_gravity,elastic_element,elastic_pore,"
       "external_work,dissipated,energy_error";
  for (const auto& s : scene.pore_spring_sets) o << ",intact_" << s.name;
  for (const auto& s : scene.pore_spring_sets) o << ",broken_" << s.name;
  o << ",bodies,max_speed\n";
}

void write_series_row(std::ostream& o, const Simulation<2>& sim, const Bodies& bodies) {
  const auto& e = sim.energy();
  o << num(sim.time()) << ',' << sim.steps() << ',' << num(e.kinetic_translational) << ','
    << num(e.kinetic_rotational) << ',' << num(e.gravitational) << ',' << num(e.elastic_element)
    << ',' << num(e.elastic_pore) << ',' << num(e.external_work) << ',' << num(e.dissipated) << ','
    << num(sim.balance_error());
  const auto c = count_springs(sim);
  for (long k : c.intact) o << ',' << k;
  for (long k : c.broken) o << ',' << k;
  o << ',' << bodies.count << ',' << num(sim.max_speed()) << '\n';
}

void write_frame(std::ostream& o, const Simulation<2>& sim, const Bodies& bodies) {
  const auto& s = sim.state();
  const std::string t = num(sim.time());
  for (std::size_t i = 0; i < s.size(); ++i)
    o << t << ',' << s.id[i] << ',' << num(s.x[i].x()) << ',' << num(s.x[i].y()) << ','
      << num(s.rotation[i]) << ',' << num(s.v[i].x()) << ',' << num(s.v[i].y()) << ','
      << num(s.omega[i]) << ',' << bodies.body_of[i] << '\n';
}

// What does not change during a run: each element's size and labels, each pore-spring's
// pair and set (its break time, if any, is in breaks.csv).
void write_static_tables(std::ostream& el, std::ostream& ps, const Simulation<2>& sim) {
  const auto& s = sim.state();
  const auto& scene = sim.scene();
  el << "id,r,mass,material,group,cde,wall\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    el << s.id[i] << ',' << num(s.radius[i]) << ',' << num(s.mass[i]) << ','
       << scene.materials[s.material[i]].name << ','
       << (s.group[i] >= 0 ? scene.groups[s.group[i]] : std::string()) << ',' << s.cde[i] << ','
       << int(s.wall[i]) << '\n';
  ps << "spring,id_i,id_j,set,inside_cde,d0\n";
  const auto& springs = sim.pore_springs();
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const auto& p = springs[k];
    ps << k << ',' << s.id[p.i] << ',' << s.id[p.j] << ',' << scene.pore_spring_sets[p.set].name
       << ',' << int(s.cde[p.i] >= 0 && s.cde[p.i] == s.cde[p.j]) << ',' << num(p.d0) << '\n';
  }
}

RunResult run_into(Simulation<2>& sim, const RunOptions& opt, std::ostream& log) {
  const auto& scene = sim.scene();
  const auto crit = critical_time_step(scene);
  const std::int64_t n_steps = std::llround(scene.t_end / scene.dt);
  const std::int64_t series_every =
      std::max<std::int64_t>(1, std::llround(scene.series_interval / scene.dt));
  const std::int64_t frame_every =
      std::max<std::int64_t>(1, std::llround(scene.frame_interval / scene.dt));

  AtomicFile series(opt.out_dir / "series.csv"), frames(opt.out_dir / "frames.csv"),
      breaks(opt.out_dir / "breaks.csv"), summary(opt.out_dir / "summary.json"),
      metrics_csv(opt.out_dir / "metrics.csv"), cdes_csv(opt.out_dir / "cdes.csv"),
      elements_csv(opt.out_dir / "elements.csv"), springs_csv(opt.out_dir / "pore_springs.csv");
  std::optional<AtomicFile> resolved;
  if (!opt.resolved_yaml.empty()) {
    resolved.emplace(opt.out_dir / "scene.resolved.yaml");
    resolved->out() << opt.resolved_yaml;
  }
  std::optional<VtkSeries> vtk;
  if (scene.vtk) vtk.emplace(opt.out_dir / "vtk");
  write_static_tables(elements_csv.out(), springs_csv.out(), sim);
  write_series_header(series.out(), scene);
  FractureMetrics metrics(sim);
  FractureMetrics::write_header(metrics_csv.out(), cdes_csv.out());
  frames.out() << "time,id,x,y,rotation,vx,vy,omega,body\n";

  RunResult result;
  auto record = [&](bool frame) {
    const Bodies b = find_bodies(sim.state(), sim.pore_springs());
    write_series_row(series.out(), sim, b);
    if (frame) write_frame(frames.out(), sim, b);
    if (frame && vtk) vtk->write_frame(sim, b);
    metrics.sample(sim, b, metrics_csv.out(), frame ? &cdes_csv.out() : nullptr);
    result.max_balance_error = std::max(result.max_balance_error, sim.balance_error());
    result.bodies = b.count;
  };

  const auto start = std::chrono::steady_clock::now();
  Progress progress(log, opt.terminal && !opt.quiet, n_steps, scene.dt, opt.quiet ? 1e300 : 5.0);
  record(true);
  while (sim.steps() < n_steps) {
    sim.step();
    progress.update(sim.steps());
    const bool last = sim.steps() == n_steps;
    const bool frame = last || sim.steps() % frame_every == 0;
    if (frame || sim.steps() % series_every == 0) record(frame);
  }
  progress.finish(sim.steps());
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.steps = sim.steps();
  result.breaks = sim.breaks().size();

  auto& bo = breaks.out();
  bo << "time,step,id_i,id_j,set,mode,ratio,fn,fs\n";
  for (const auto& e : sim.breaks())
    bo << num(e.time) << ',' << e.step << ',' << sim.state().id[e.i] << ',' << sim.state().id[e.j]
       << ',' << scene.pore_spring_sets[e.set].name << ',' << to_string(e.mode) << ','
       << num(e.ratio) << ',' << num(e.fn) << ',' << num(e.fs) << '\n';

  const auto counts = count_springs(sim);
  std::size_t walls = 0;
  for (auto w : sim.state().wall) walls += w;
  auto& js = summary.out();
  const auto& b = kBuildInfo;
  js << "{\n  \"solver\": \"edem\",\n  \"version\": " << json_string(b.version)
     << ",\n  \"build\": {\"git_commit\": " << json_string(b.git_commit)
     << ", \"git_dirty\": " << (b.git_dirty ? "true" : "false")
     << ", \"compiler\": " << json_string(b.compiler)
     << ", \"build_type\": " << json_string(b.build_type)
     << ", \"cxx_flags\": " << json_string(b.cxx_flags)
     << "},\n  \"scene\": " << json_string(opt.scene_path)
     << ",\n  \"scene_hash\": " << json_string(opt.scene_hash) << ",\n  \"overrides\": [";
  for (std::size_t k = 0; k < opt.overrides.size(); ++k)
    js << (k ? ", " : "") << json_string(opt.overrides[k]);
  js << "],\n  \"resolved_scene\": " << (opt.resolved_json.empty() ? "null" : opt.resolved_json)
     << ",\n  \"threads\": " << sim.threads()
     << ",\n  \"dimension\": 2,\n  \"elements\": " << sim.state().size()
     << ",\n  \"wall_elements\": " << walls
     << ",\n  \"planar_walls\": " << scene.planar_walls.size()
     << ",\n  \"planar_wall_geometry\": [";
  for (std::size_t k = 0; k < scene.planar_walls.size(); ++k) {
    const auto& w = scene.planar_walls[k];
    const bool plane = w.kind == PlanarWall<2>::Kind::Plane;
    const auto& second = plane ? w.normal : w.b;
    js << (k ? ", " : "") << "{\"type\": \"" << (plane ? "plane" : "segment") << "\", \""
       << (plane ? "point" : "from") << "\": [" << num(w.a.x()) << ", " << num(w.a.y()) << "], \""
       << (plane ? "normal" : "to") << "\": [" << num(second.x()) << ", " << num(second.y())
       << "]}";
  }
  js << "],\n  \"pore_springs\": " << sim.pore_springs().size() << ",\n  \"gravity\": ["
     << num(scene.gravity.x()) << ", " << num(scene.gravity.y())
     << "],\n  \"dt\": " << num(scene.dt) << ",\n  \"critical_dt\": " << num(crit.dt)
     << ",\n  \"critical_dt_limited_by\": " << json_string(crit.limited_by)
     << ",\n  \"t_end\": " << num(sim.time()) << ",\n  \"steps\": " << result.steps
     << ",\n  \"neighbor_list_builds\": " << sim.neighbors().builds() << ",\n  \"final\": {"
     << "\n    \"bodies\": " << result.bodies << ",\n    \"breaks\": " << result.breaks
     << ",\n    \"max_energy_error\": " << num(result.max_balance_error);
  for (std::size_t k = 0; k < scene.pore_spring_sets.size(); ++k)
    js << ",\n    \"intact_" << scene.pore_spring_sets[k].name << "\": " << counts.intact[k]
       << ",\n    \"broken_" << scene.pore_spring_sets[k].name << "\": " << counts.broken[k];
  const double element_steps = static_cast<double>(sim.state().size()) * result.steps;
  js << "\n  },\n  \"metrics\": ";
  metrics.write_json(js, sim);
  js << ",\n  \"timing\": {\n    \"wall_time_s\": " << num(result.wall_seconds)
     << ",\n    \"element_steps_per_second\": "
     << num(result.wall_seconds > 0 ? element_steps / result.wall_seconds : 0.0) << "\n  }\n}\n";

  // summary.json last: its presence marks a complete run.
  series.commit();
  frames.commit();
  breaks.commit();
  metrics_csv.commit();
  elements_csv.commit();
  springs_csv.commit();
  cdes_csv.commit();
  if (resolved) resolved->commit();
  if (vtk) vtk->commit();
  summary.commit();
  if (!opt.quiet)
    log << "edem: " << result.steps << " steps, " << result.wall_seconds << " s wall, "
        << result.bodies << " bodies, " << result.breaks << " breaks, max energy error "
        << result.max_balance_error << "\n";
  return result;
}

}  // namespace

RunResult run_to_directory(Simulation<2>& sim, const RunOptions& opt, std::ostream& log) {
  namespace fs = std::filesystem;
  const bool created = fs::create_directories(opt.out_dir);
  try {
    return run_into(sim, opt, log);
  } catch (...) {
    // The partial files are gone with their AtomicFiles; a directory this run made goes too.
    std::error_code ec;
    if (created && fs::is_empty(opt.out_dir, ec)) fs::remove(opt.out_dir, ec);
    throw;
  }
}

}  // namespace edem
