#include "io/run.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/bodies.hpp"
#include "analysis/laboratory.hpp"
#include "analysis/metrics.hpp"
#include "core/environment.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "io/build_info.hpp"
#include "io/frame_snapshot.hpp"
#include "io/hdf5_tables.hpp"
#include "io/output_tables.hpp"
#include "io/progress.hpp"
#include "io/vtk_output.hpp"

namespace edem {

namespace {

struct SpringCounts {
  std::vector<long> intact, broken;
};

template <int D>
SpringCounts count_springs(const Simulation<D>& sim) {
  const std::size_t n = sim.scene().pore_spring_sets.size();
  SpringCounts c{std::vector<long>(n, 0), std::vector<long>(n, 0)};
  for (const auto& p : sim.pore_springs()) ++(p.intact ? c.intact : c.broken)[p.set];
  return c;
}

// The ledger's couple entries a scene's law has (of `dissipated`; series.csv and
// summary.json): one for each of the rolling and twisting slots it holds.
template <int D>
std::vector<std::pair<const char*, double EnergyLedger::*>> couple_entries(const Scene<D>& scene) {
  const auto& law = scene.contact_law.options;
  std::vector<std::pair<const char*, double EnergyLedger::*>> out;
  if (law.rolling != law::LawOptions::Rolling::Off)
    out.emplace_back("dissipated_rolling", &EnergyLedger::dissipated_rolling);
  if (law.twisting) out.emplace_back("dissipated_twisting", &EnergyLedger::dissipated_twisting);
  return out;
}

// A table's CSV header for the run's scene (io/output_tables.cpp declares the columns).
template <int D>
void write_header(std::ostream& o, std::string_view table, const Scene<D>& scene) {
  o << table::csv_header(table::find(table), table::context_of(scene));
}

template <int D>
void write_series_row(std::ostream& o, const Simulation<D>& sim, const Bodies& bodies,
                      const Laboratory<D>* laboratory) {
  const auto& e = sim.energy();
  o << num_time(sim.time(), sim.scene().dt) << ',' << sim.steps() << ','
    << num(e.kinetic_translational) << ',' << num(e.kinetic_rotational) << ','
    << num(e.gravitational) << ',' << num(e.elastic_element) << ',' << num(e.elastic_pore) << ','
    << num(e.external_work) << ',' << num(e.dissipated) << ',' << num(sim.balance_error());
  for (const auto& [name, entry] : couple_entries(sim.scene())) o << ',' << num(e.*entry);
  const auto c = count_springs(sim);
  for (long k : c.intact) o << ',' << k;
  for (long k : c.broken) o << ',' << k;
  o << ',' << bodies.count << ',' << num(sim.max_speed());
  const auto& scene = sim.scene();
  for (std::size_t w = 0; w < scene.moving_walls.size(); ++w) {
    const auto r = sim.walls().reading(static_cast<int>(w), sim.state(), scene);
    for (int k = 0; k < D; ++k) o << ',' << num(r.position[k]);
    o << ',' << num(r.u) << ',' << num(r.v) << ','
      << num(-r.force.dot(scene.moving_walls[w].direction)) << ',' << num(r.stress) << ','
      << num(r.area) << ',' << r.contacts;
  }
  if (laboratory) {
    const auto lab = laboratory->sample(sim);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) o << ',' << num(lab.stress(a, b));
    o << ',' << lab.elements << ',' << num(lab.porosity) << ',' << num(lab.coordination) << ','
      << lab.rattlers;
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) o << ',' << num(lab.fabric(a, b));
    for (double e : lab.strains) o << ',' << num(e);
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) o << ',' << num(lab.fit_strain(a, b));
    std::array<long, 4> cracks{};
    for (const auto& b : sim.breaks()) ++cracks[static_cast<int>(b.mode)];
    for (long c : cracks) o << ',' << c;
  }
  o << '\n';
}

template <int D>
void write_frame(std::ostream& o, const FrameSnapshot<D>& s) {
  const auto& bodies = s;  // body_of
  const std::string t = num_time(s.time, s.dt);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if constexpr (D == 2) {
      o << t << ',' << s.id[i] << ',' << num(s.x[i].x()) << ',' << num(s.x[i].y()) << ','
        << num(s.rotation[i]) << ',' << num(s.v[i].x()) << ',' << num(s.v[i].y()) << ','
        << num(s.omega[i]) << ',' << bodies.body_of[i] << '\n';
    } else {
      const auto& q = s.rotation[i];
      o << t << ',' << s.id[i];
      for (int k = 0; k < 3; ++k) o << ',' << num(s.x[i][k]);
      o << ',' << num(q.w()) << ',' << num(q.x()) << ',' << num(q.y()) << ',' << num(q.z());
      for (int k = 0; k < 3; ++k) o << ',' << num(s.v[i][k]);
      for (int k = 0; k < 3; ++k) o << ',' << num(s.omega[i][k]);
      o << ',' << bodies.body_of[i] << '\n';
    }
  }
}

// "[a, b]" or "[a, b, c]".
template <int D>
std::string json_vector(const Vec<D>& v) {
  std::string out = "[";
  for (int k = 0; k < D; ++k) out += (k ? ", " : "") + num(v[k]);
  return out + "]";
}

// What does not change during a run: each element's size and labels, each pore-spring's
// pair and set (its break time, if any, is in breaks.csv).
template <int D>
void write_static_tables(std::ostream& el, std::ostream& ps, const Simulation<D>& sim) {
  const auto& s = sim.state();
  const auto& scene = sim.scene();
  write_header(el, "elements", scene);
  const auto& order = sim.input_order();  // the elements as the scene gave them
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t i = order.empty() ? k : static_cast<std::size_t>(order[k]);
    el << s.id[i] << ',' << num(s.radius[i]) << ',' << num(s.mass[i]) << ','
       << scene.materials[s.material[i]].name << ','
       << (s.group[i] >= 0 ? scene.groups[s.group[i]] : std::string()) << ',' << s.cde[i] << ','
       << int(s.wall[i]) << '\n';
  }
  write_header(ps, "pore_springs", scene);
  const auto& springs = sim.pore_springs();
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const auto& p = springs[k];
    ps << k << ',' << s.id[p.i] << ',' << s.id[p.j] << ',' << scene.pore_spring_sets[p.set].name
       << ',' << int(s.cde[p.i] >= 0 && s.cde[p.i] == s.cde[p.j]) << ',' << num(p.d0) << '\n';
  }
}

volatile std::sig_atomic_t g_stop_signal = 0;

// Set until the run's outputs are first touched (run_to_directory): the set-up, whose
// packing may take many seconds and has nothing to keep.
volatile std::sig_atomic_t g_in_setup = 1;

// During the set-up a SIGINT or SIGTERM stops at once: nothing is written yet, and a
// checkpoint at t = 0 (after a 16 s packing, seen) would keep nothing worth keeping. Once
// the run has begun the first one is acted on between steps (a checkpoint, then exit); a
// second one before that (a stuck step) stops at once: no output has its final name yet,
// and what was half-written stays under a temporary name.
extern "C" void on_stop_signal(int sig) {
  if (g_in_setup) {
    static const char msg[] = "edem: interrupted during the set-up: nothing written\n";
    const auto ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)ignored;
    _exit(128 + sig);
  }
  if (g_stop_signal != 0) _exit(128 + sig);
  g_stop_signal = sig;
}

// 2: the time in the steps; 3: the set-up's element order (renumbering); 4: the ledger's
// account of the rolling and twisting couples; 5: a break's fields in a new order
// (BreakLoad, then when and where).
constexpr char kCheckpointTag[] = "edem-checkpoint-5";

// The outputs that grow during a run (contacts.csv only with output.contacts), by name:
// what a checkpoint keeps of them.
struct GrowingOutputs {
  std::vector<std::pair<std::string, AtomicFile*>> files;
  Hdf5Tables* tables = nullptr;  // output.tables: hdf5 (frames.h5, its tables' lengths)
};
// A table of frames.h5 in a checkpoint's lengths, beside the files.
constexpr const char* kTablesPrefix = "frames.h5/";

// Every pair force at a frame time (output.contacts): element-springs at contacts, with
// planar walls, and intact pore-springs; one row each.
template <int D>
void write_contacts(std::ostream& o, const FrameSnapshot<D>& s) {
  const std::string t = num_time(s.time, s.dt);
  const auto& kinds = table::labels("contacts", "kind");  // in PairForce::Kind's order
  for (const auto& f : s.forces) {
    const bool wall = f.kind == PairForce<D>::Kind::PlanarWall;
    o << t << ',' << kinds[static_cast<int>(f.kind)] << ',' << s.id[f.i] << ','
      << (wall ? -1 - f.j : s.id[f.j]);
    for (int k = 0; k < D; ++k) o << ',' << num(f.point[k]);
    o << ',' << num(f.fn) << ',' << num(f.ft);
    for (int k = 0; k < D; ++k) o << ',' << num(f.on_i[k]);
    o << '\n';
  }
}

// A table's columns as HDF5 datasets (output.tables: hdf5: frames, contacts and the
// frames' index).
std::vector<Hdf5Tables::Column> hdf5_columns(std::string_view name, int dims) {
  using T = Hdf5Tables::Column::Type;
  table::Context c;
  c.dims = dims;
  std::vector<Hdf5Tables::Column> out;
  for (const auto& n : table::columns(table::find(name), c))
    out.push_back({n.name,
                   n.column->kind == table::Kind::Label     ? T::Label
                   : n.column->kind == table::Kind::Integer ? T::Integer
                                                            : T::Real,
                   n.column->labels});
  return out;
}

// One frame's rows (and contacts', with output.contacts) into the tables. The time is the
// CSV's (num_time) as read back, so both forms give a reader the same numbers.
template <int D>
void append_frame(Hdf5Tables& h, const FrameSnapshot<D>& s, bool contacts) {
  const auto& bodies = s;  // body_of
  const std::size_t n = s.size();
  const double t = std::stod(num_time(s.time, s.dt));
  const std::int64_t first = static_cast<std::int64_t>(h.rows("frames"));
  const std::int64_t first_contact = contacts ? static_cast<std::int64_t>(h.rows("contacts")) : -1;
  std::vector<double> time(n, t);
  std::vector<std::int64_t> id(n), body(n);
  constexpr int kReals = D == 2 ? 6 : 13;  // the columns between id and body
  std::vector<std::vector<double>> real(kReals, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = s.id[i], body[i] = bodies.body_of[i];
    int c = 0;
    for (int k = 0; k < D; ++k) real[c++][i] = s.x[i][k];
    if constexpr (D == 2) {
      real[c++][i] = s.rotation[i];
    } else {
      const auto& q = s.rotation[i];
      real[c++][i] = q.w(), real[c++][i] = q.x(), real[c++][i] = q.y(), real[c++][i] = q.z();
    }
    for (int k = 0; k < D; ++k) real[c++][i] = s.v[i][k];
    if constexpr (D == 2)
      real[c++][i] = s.omega[i];
    else
      for (int k = 0; k < 3; ++k) real[c++][i] = s.omega[i][k];
  }
  std::vector<const void*> columns{time.data(), id.data()};
  for (const auto& r : real) columns.push_back(r.data());
  columns.push_back(body.data());
  h.append("frames", n, columns);
  if (contacts) {
    const auto& forces = s.forces;
    const std::size_t m = forces.size();
    std::vector<double> ct(m, t), fn(m), ft(m);
    std::vector<std::vector<double>> at(D, std::vector<double>(m)), on(D, std::vector<double>(m));
    std::vector<std::int64_t> kind(m), id_i(m), id_j(m);
    for (std::size_t k = 0; k < m; ++k) {
      const auto& f = forces[k];
      const bool wall = f.kind == PairForce<D>::Kind::PlanarWall;
      kind[k] = static_cast<int>(f.kind);  // the code of its label (contacts.kind)
      id_i[k] = s.id[f.i], id_j[k] = wall ? -1 - f.j : s.id[f.j];
      for (int a = 0; a < D; ++a) at[a][k] = f.point[a], on[a][k] = f.on_i[a];
      fn[k] = f.fn, ft[k] = f.ft;
    }
    std::vector<const void*> cc{ct.data(), kind.data(), id_i.data(), id_j.data()};
    for (const auto& a : at) cc.push_back(a.data());
    cc.push_back(fn.data());
    cc.push_back(ft.data());
    for (const auto& a : on) cc.push_back(a.data());
    h.append("contacts", m, cc);
  }
  h.append("frame_index", 1, {&t, &first, &first_contact});
}

// DIR/checkpoint/ is replaced as a whole: written as checkpoint.partial/, then the old
// one is moved aside and the new one renamed into place, so a kill at any moment leaves
// a complete checkpoint (new, or the previous one as checkpoint.old).
// The final checkpoint of a finished run (`final_stage`) is taken before the last
// record and goes into checkpoint.final/ (renamed to checkpoint/ once the outputs are
// committed): instead of copies of the growing outputs it keeps their lengths then, for
// the finished files hold those bytes as their beginning.
template <int D>
void write_checkpoint(const RunOptions& opt, const Simulation<D>& sim,
                      const FractureMetrics<D>& metrics, const RunResult& result,
                      GrowingOutputs& outputs, const std::optional<VtkSeries>& vtk,
                      bool final_stage = false) {
  namespace fs = std::filesystem;
  const fs::path final_dir = opt.out_dir / "checkpoint", old = opt.out_dir / "checkpoint.old",
                 temp = opt.out_dir / (final_stage ? "checkpoint.final" : "checkpoint.partial");
  fs::remove_all(temp);
  fs::create_directories(temp);
  {
    std::ofstream meta(temp / "run.bin", std::ios::binary);
    CheckpointWriter w(meta);
    w.str(kCheckpointTag);
    w.str(kBuildInfo.git_commit);
    w.str(opt.scene_path);
    w.pod(static_cast<std::uint64_t>(opt.overrides.size()));
    for (const auto& o : opt.overrides) w.str(o);
    w.str(opt.scene_hash);
    w.str(opt.resolved_yaml);
    w.str(opt.resolved_json);
    w.pod(opt.checkpoint_every);
    w.pod(sim.threads());
    // The checkpoint's time, so that a resume can refuse an earlier end before its set-up.
    w.pod(sim.time());
    meta.close();
    if (!meta) throw std::runtime_error("cannot write " + (temp / "run.bin").string());
  }
  {
    std::ofstream state(temp / "state.bin", std::ios::binary);
    CheckpointWriter w(state);
    sim.save(w);
    metrics.save(w);
    w.pod(result.max_balance_error);
    w.pod(result.bodies);
    w.pod(result.wall_seconds);
    w.pod(result.step_seconds);
    w.pod(static_cast<std::uint8_t>(vtk.has_value()));
    if (vtk) vtk->save(w, temp / "vtk");
    state.close();
    if (!state) throw std::runtime_error("cannot write " + (temp / "state.bin").string());
  }
  if (final_stage) {
    std::ofstream lengths(temp / "lengths.bin", std::ios::binary);
    CheckpointWriter w(lengths);
    const auto tables =
        outputs.tables ? outputs.tables->lengths() : std::map<std::string, std::uint64_t>{};
    w.pod(static_cast<std::uint64_t>(outputs.files.size() + tables.size()));
    for (auto& [name, f] : outputs.files) {
      w.str(name);
      w.pod(static_cast<std::uint64_t>(fs::file_size(f->flushed())));
    }
    for (const auto& [name, rows] : tables) {
      w.str(kTablesPrefix + name);
      w.pod(rows);
    }
    lengths.close();
    if (!lengths) throw std::runtime_error("cannot write " + (temp / "lengths.bin").string());
    return;
  }
  for (auto& [name, f] : outputs.files) fs::copy_file(f->flushed(), temp / name);
  if (outputs.tables) fs::copy_file(outputs.tables->flushed(), temp / "frames.h5");
  fs::remove_all(old);
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(temp, final_dir);
  fs::remove_all(old);
}

std::filesystem::path checkpoint_dir(const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  // A kill between the two renames of write_checkpoint leaves only checkpoint.old.
  if (fs::exists(out_dir / "checkpoint" / "state.bin")) return out_dir / "checkpoint";
  if (fs::exists(out_dir / "checkpoint.old" / "state.bin")) return out_dir / "checkpoint.old";
  throw std::runtime_error(
      "no checkpoint in " + out_dir.string() +
      " (edem run --stop-at T or --checkpoint-every T writes one, and so do SIGINT and "
      "SIGTERM; --final-checkpoint keeps one at the end of a run)");
}

void append_file(std::ostream& out, const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("checkpoint is missing " + p.string());
  out << in.rdbuf();
}

// Every output file of a run, under its temporary name until commit().
template <int D>
struct RunFiles {
  // Read before any file is made: a bad EDEM_FRAME_THREAD_FROM is bad input (exit 2).
  const std::size_t frame_thread_from = environment_count("EDEM_FRAME_THREAD_FROM", 50000);
  // The tables this run writes as CSV files, by name (io/output_tables.cpp).
  std::map<std::string, AtomicFile, std::less<>> csv;
  AtomicFile summary;
  std::optional<AtomicFile> resolved;
  std::optional<VtkSeries> vtk;
  std::optional<Hdf5Tables> tables;         // output.tables: hdf5, in place of frames.csv
  std::optional<Laboratory<D>> laboratory;  // the scene's `measure`
  GrowingOutputs growing;
  // Last, so that it is destroyed first: a frame in writing ends before its files go.
  FrameWriter writer;

  RunFiles(const Simulation<D>& sim, const RunOptions& opt)
      : summary(opt.out_dir / "summary.json") {
    const auto& scene = sim.scene();
    if (scene.tables_hdf5) {
      // frames.h5 in place of frames.csv and contacts.csv.
      tables.emplace(opt.out_dir / "frames.h5");
      const std::size_t n = sim.state().size();
      tables->define("frames", hdf5_columns("frames", D), n);
      if (scene.contacts) tables->define("contacts", hdf5_columns("contacts", D), 3 * n);
      tables->define("frame_index", hdf5_columns("frame_index", D), 64);
      growing.tables = &*tables;
    }
    // Each CSV table's file; the growing ones a checkpoint keeps, in the schema's order
    // (those in frames.h5 kept with it).
    for (const auto& t : table::tables()) {
      if (!table::written_as_csv(t, scene.contacts, scene.tables_hdf5)) continue;
      auto& f = csv.try_emplace(std::string(t.name), opt.out_dir / t.file).first->second;
      if (t.grows) growing.files.emplace_back(std::string(t.file), &f);
    }
    if (!opt.resolved_yaml.empty()) {
      resolved.emplace(opt.out_dir / "scene.resolved.yaml");
      resolved->out() << opt.resolved_yaml;
    }
    if (sim.scene().vtk)
      vtk.emplace(opt.out_dir / "vtk", sim.scene().vtk_binary, sim.scene().vtk_contacts);
    if (sim.scene().measure.on) laboratory.emplace(sim);
    write_static_tables(file("elements").out(), file("pore_springs").out(), sim);
  }

  AtomicFile& file(std::string_view table) { return csv.find(table)->second; }
  AtomicFile* file_if(std::string_view table) {
    const auto it = csv.find(table);
    return it == csv.end() ? nullptr : &it->second;
  }

  // The growing outputs' headers, for a run from its start.
  void write_headers(const Scene<D>& scene) {
    for (const auto& t : table::tables())
      if (AtomicFile* f = file_if(t.name); f && t.grows) write_header(f->out(), t.name, scene);
  }
  // id_j of a planar wall is -1 - its index in planar_walls.
  void write_contacts_header(const Scene<D>& scene) {
    write_header(file("contacts").out(), "contacts", scene);
  }

  // One sample of the state: a row of the series and the metrics, and at frame times the
  // frames, the contacts (output.contacts), the ParaView files and the CDEs.
  void record(const Simulation<D>& sim, FractureMetrics<D>& metrics, RunResult& result,
              bool frame) {
    const Bodies b = find_bodies(sim);
    write_series_row(file("series").out(), sim, b, laboratory ? &*laboratory : nullptr);
    if (frame) write_frame_files(sim, b);
    metrics.sample(sim, b, file("metrics").out(), frame ? &file("cdes").out() : nullptr);
    result.max_balance_error = std::max(result.max_balance_error, sim.balance_error());
    result.bodies = b.count;
  }
  // A frame's files: its rows (frames.csv and contacts.csv with output.contacts, or
  // frames.h5's tables) and its ParaView files, from a copy of the frame. A large frame
  // (50,000 elements and more; the environment's EDEM_FRAME_THREAD_FROM may say another
  // count) is written on the writer's thread while the run steps on: the same bytes.
  void write_frame_files(const Simulation<D>& sim, const Bodies& b) {
    const bool contacts = sim.scene().contacts;
    auto frame = std::make_shared<const FrameSnapshot<D>>(
        snapshot(sim, b, vtk.has_value(), vtk.has_value() || contacts));
    auto job = [this, frame, contacts] {
      if (tables) {
        append_frame(*tables, *frame, contacts);
      } else {
        write_frame(file("frames").out(), *frame);
        if (AtomicFile* c = file_if("contacts")) write_contacts(c->out(), *frame);
      }
      if (vtk) vtk->write_frame(*frame);
    };
    if (frame->size() >= frame_thread_from)
      writer.submit(job);
    else
      job();
  }
  // Every frame written (before a checkpoint reads the files, and the commit).
  void wait_for_frames() { writer.wait(); }
  // A frame alone, where the series has its row already (a stop between frames).
  void record_frame(const Simulation<D>& sim) {
    const Bodies b = find_bodies(sim);
    write_frame_files(sim, b);
  }

  // Every file into place, summary.json last: its presence marks a complete run. An
  // older stage's summary.json or stopped.json goes first, so that no mix of old and new
  // files ever looks complete. The finished run's final checkpoint (--final-checkpoint)
  // takes the place of any earlier one; without it the run's checkpoints are removed.
  void commit(const std::filesystem::path& out_dir) {
    namespace fs = std::filesystem;
    wait_for_frames();
    commit_outputs(out_dir);
    summary.commit();
    fs::remove_all(out_dir / "checkpoint");
    fs::remove_all(out_dir / "checkpoint.old");
    if (fs::exists(out_dir / "checkpoint.final"))
      fs::rename(out_dir / "checkpoint.final", out_dir / "checkpoint");
  }

  // A stopped run (--stop-at, SIGINT, SIGTERM): the outputs up to the stop, and
  // stopped.json (written into `summary`'s place as another file) in place of
  // summary.json, which a stopped run never has. The checkpoint stays, for --resume.
  void commit_stopped(const std::filesystem::path& out_dir, const std::string& stopped_json) {
    wait_for_frames();
    commit_outputs(out_dir);
    AtomicFile stopped(out_dir / "stopped.json");
    stopped.out() << stopped_json;
    stopped.commit();
  }

 private:
  // Every output but the marker into place, an earlier stage's marker (and its
  // contacts.csv, if this stage has none) gone first.
  void commit_outputs(const std::filesystem::path& out_dir) {
    namespace fs = std::filesystem;
    fs::remove(out_dir / "summary.json");
    fs::remove(out_dir / "stopped.json");
    // An earlier stage's file of a table this one does not write (contacts.csv; frames.csv
    // or frames.h5 where the form changed) goes.
    for (const auto& t : table::tables())
      if (t.file != "frames.h5" && !csv.count(t.name)) fs::remove(out_dir / t.file);
    if (tables)
      tables->commit();
    else
      fs::remove(out_dir / "frames.h5");
    for (auto& [name, f] : csv) f.commit();
    if (resolved) resolved->commit();
    if (vtk) vtk->commit();
  }
};

// A resumed run: the state goes back where the checkpoint has it; the growing outputs get
// their bytes so far. Returns whether it was a finished run's final checkpoint.
template <int D>
bool resume(Simulation<D>& sim, FractureMetrics<D>& metrics, RunResult& result, RunFiles<D>& files,
            const RunOptions& opt, std::int64_t n_steps) {
  const auto& scene = sim.scene();
  const auto dir = checkpoint_dir(opt.out_dir);
  std::ifstream state(dir / "state.bin", std::ios::binary);
  CheckpointReader r(state);
  sim.restore(r);
  metrics.restore(r);
  r.pod(result.max_balance_error);
  r.pod(result.bodies);
  r.pod(result.wall_seconds);
  r.pod(result.step_seconds);
  if (r.pod<std::uint8_t>() != (files.vtk ? 1 : 0))
    throw std::runtime_error("checkpoint does not match the scene (output.vtk)");
  if (files.vtk) files.vtk->restore(r, dir / "vtk");
  if (sim.steps() > n_steps) {
    std::ostringstream msg;
    msg << "time.end = " << scene.t_end << " s is before the checkpoint's time " << sim.time()
        << " s: a later stage must end later";
    throw ConfigError(opt.out_dir.string(), {}, "time.end", msg.str());
  }
  // An output a later stage turns on (output.contacts) starts at its header.
  auto& growing = files.growing.files;
  // The frames' form stays as the run began (frames.csv or frames.h5).
  const bool had_tables = std::filesystem::exists(dir / "lengths.bin")
                              ? !std::filesystem::exists(opt.out_dir / "frames.csv")
                              : std::filesystem::exists(dir / "frames.h5");
  if (had_tables != files.tables.has_value())
    throw ConfigError(opt.out_dir.string(), {}, "output.tables",
                      std::string("the checkpoint's frames are in ") +
                          (had_tables ? "frames.h5" : "frames.csv") +
                          "; a later stage keeps output.tables as the run began");
  if (!std::filesystem::exists(dir / "lengths.bin")) {
    if (files.tables) files.tables->restore(dir / "frames.h5");
    for (auto& [name, f] : growing) {
      if (name == "contacts.csv" && !std::filesystem::exists(dir / name))
        files.write_contacts_header(scene);
      else
        append_file(f->out(), dir / name);
    }
    return false;
  }
  // A finished run's final checkpoint: the outputs so far are the beginnings of its
  // finished files, and the new stage must go past its end.
  if (sim.steps() >= n_steps) {
    std::ostringstream msg;
    msg << "the run already ended at t = " << sim.time()
        << " s; continue it with a later time.end (--set time.end=...)";
    throw ConfigError(opt.out_dir.string(), {}, "time.end", msg.str());
  }
  std::ifstream lengths(dir / "lengths.bin", std::ios::binary);
  CheckpointReader lr(lengths);
  std::map<std::string, std::uint64_t> length;
  const auto n_files = lr.pod<std::uint64_t>();
  if (n_files > 16) throw std::runtime_error("checkpoint is corrupt");
  for (std::uint64_t k = 0; k < n_files; ++k) {
    const std::string name = lr.str(64);
    length[name] = lr.pod<std::uint64_t>();
  }
  if (files.tables) {
    std::map<std::string, std::uint64_t> rows;
    for (const auto& [name, n] : length)
      if (name.rfind(kTablesPrefix, 0) == 0)
        rows[name.substr(std::string(kTablesPrefix).size())] = n;
    files.tables->restore(opt.out_dir / "frames.h5", rows);
  }
  for (auto& [name, f] : growing) {
    if (!length.count(name)) {
      files.write_contacts_header(scene);  // the one output a stage can turn on
      continue;
    }
    std::ifstream in(opt.out_dir / name, std::ios::binary);
    std::string head(length[name], '\0');
    if (!in.read(head.data(), static_cast<std::streamsize>(head.size())))
      throw std::runtime_error("the finished run's " + name +
                               " is shorter than its checkpoint says");
    f->out() << head;
  }
  return true;
}

// breaks.csv: every break of the run, in the order they happened.
template <int D>
void write_breaks(std::ostream& bo, const Simulation<D>& sim) {
  write_header(bo, "breaks", sim.scene());
  for (const auto& e : sim.breaks()) {
    bo << num_time(e.time, sim.scene().dt) << ',' << e.step << ',' << sim.state().id[e.i] << ','
       << sim.state().id[e.j] << ',' << sim.scene().pore_spring_sets[e.set].name << ','
       << to_string(e.mode) << ',' << num(e.ratio) << ',' << num(e.fn) << ',' << num(e.fs);
    for (int a = 0; a < D; ++a) bo << ',' << num(e.at[a]);
    bo << '\n';
  }
}

// summary.json: provenance, the scene as it ran, the counts, the stepping, the final
// state and the fracture metrics, and the run's cost (docs/scene-reference.md, "Outputs").
template <int D>
void write_summary(std::ostream& js, const Simulation<D>& sim, const RunOptions& opt,
                   const RunResult& result, const FractureMetrics<D>& metrics) {
  // "ok" (finished), or "stopped" (stopped.json: the outputs up to the stop; --resume goes
  // on). The workflow writes other values for runs that failed.
  const char* status = result.stopped ? "stopped" : "ok";
  const auto& scene = sim.scene();
  const auto& crit = sim.critical_step();
  const auto counts = count_springs(sim);
  std::size_t walls = 0;
  for (auto w : sim.state().wall) walls += w;
  const auto& b = kBuildInfo;
  js << "{\n  \"solver\": \"edem\",\n  \"status\": \"" << status
     << "\",\n  \"version\": " << json_string(b.version)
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
     << ",\n  \"threads\": " << sim.threads() << ",\n  \"pair_kernels\": "
     << (sim.lanes() == 8     ? "\"avx512\""
         : sim.simd_kernels() ? "\"avx2\""
                              : "\"scalar\"")
     << ",\n  \"dimension\": " << D << ",\n  \"elements\": " << sim.state().size()
     << ",\n  \"renumbered\": " << (sim.input_order().empty() ? "false" : "true")
     << ",\n  \"wall_elements\": " << walls << ",\n  \"planar_walls\": "
     << scene.planar_walls.size()
     // Where the planar walls are at the end (a moving wall's last place).
     << ",\n  \"planar_wall_geometry\": [";
  for (std::size_t k = 0; k < scene.planar_walls.size(); ++k) {
    const auto& w = scene.planar_walls[k];
    using Kind = typename PlanarWall<D>::Kind;
    js << (k ? ", " : "");
    switch (w.kind) {
      case Kind::Plane:
        js << "{\"type\": \"plane\", \"point\": " << json_vector<D>(w.a)
           << ", \"normal\": " << json_vector<D>(w.normal) << "}";
        break;
      case Kind::Segment:
        js << "{\"type\": \"segment\", \"from\": " << json_vector<D>(w.a)
           << ", \"to\": " << json_vector<D>(w.b) << "}";
        break;
      case Kind::Rectangle:
        js << "{\"type\": \"rectangle\", \"corner\": " << json_vector<D>(w.a) << ", \"edges\": ["
           << json_vector<D>(w.b) << ", " << json_vector<D>(w.c) << "]}";
        break;
      case Kind::Triangle:
        js << "{\"type\": \"triangle\", \"vertices\": [" << json_vector<D>(w.a) << ", "
           << json_vector<D>(w.b) << ", " << json_vector<D>(w.c) << "]}";
        break;
    }
  }
  // What the reporting generators made (random_packing): counts and packing fractions.
  js << "],\n  \"generated\": [";
  for (std::size_t k = 0; k < scene.generated.size(); ++k) {
    const auto& g = scene.generated[k];
    js << (k ? ", " : "") << "{\"generator\": " << json_string(g.key)
       << ", \"elements\": " << g.elements << ", \"packing_fraction\": " << num(g.packing_fraction)
       << ", \"max_overlap\": " << num(g.max_overlap) << ", \"regions\": " << g.regions
       << ", \"region_moves\": " << g.region_moves << ", \"floaters\": " << g.floaters << "}";
  }
  js << "],\n  \"pore_springs\": " << sim.pore_springs().size()
     << ",\n  \"gravity\": " << json_vector<D>(scene.gravity) << ",\n  \"dt\": " << num(scene.dt)
     << ",\n  \"critical_dt\": " << num(crit.dt)
     << ",\n  \"critical_dt_limited_by\": " << json_string(crit.limited_by)
     << ",\n  \"t_end\": " << num_time(sim.time(), scene.dt)
     << ",\n  \"t_end_requested\": " << num(scene.t_end)
     << ",\n  \"ended_at_rest\": " << (result.at_rest ? "true" : "false")
     << ",\n  \"steps\": " << result.steps
     << ",\n  \"neighbor_list_builds\": " << sim.contacts().builds() << ",\n  \"final\": {"
     << "\n    \"bodies\": " << result.bodies << ",\n    \"breaks\": " << result.breaks
     << ",\n    \"max_energy_error\": " << num(result.max_balance_error)
     << ",\n    \"dissipated\": " << num(sim.energy().dissipated);
  for (const auto& [name, entry] : couple_entries(scene))
    js << ",\n    \"" << name << "\": " << num(sim.energy().*entry);
  for (std::size_t k = 0; k < scene.pore_spring_sets.size(); ++k)
    js << ",\n    \"intact_" << scene.pore_spring_sets[k].name << "\": " << counts.intact[k]
       << ",\n    \"broken_" << scene.pore_spring_sets[k].name << "\": " << counts.broken[k];
  const double element_steps = static_cast<double>(sim.state().size()) * result.steps;
  js << "\n  },\n  \"metrics\": ";
  metrics.write_json(js, sim);
  js << ",\n  \"timing\": {\n    \"wall_time_s\": " << num(result.wall_seconds)
     << ",\n    \"element_steps_per_second\": "
     << num(result.wall_seconds > 0 ? element_steps / result.wall_seconds : 0.0)
     << ",\n    \"step_time_s\": " << num(result.step_seconds)
     << ",\n    \"output_time_s\": " << num(result.wall_seconds - result.step_seconds)
     << "\n  }\n}\n";
}

// When a run does what, in steps: its end, its output intervals, its checkpoints (0:
// none) and its stop (-1: none), and the next step at which the state is read.
struct Schedule {
  std::int64_t n_steps, series_every, frame_every, checkpoint_every, stop_step, check_every;
  template <int D>
  static Schedule of(const Scene<D>& scene, const RunOptions& opt) {
    auto steps_of = [&](double interval) {
      return std::max<std::int64_t>(1, std::llround(interval / scene.dt));
    };
    return {step_count(scene),
            steps_of(scene.series_interval),
            steps_of(scene.frame_interval),
            opt.checkpoint_every > 0 ? steps_of(opt.checkpoint_every) : 0,
            opt.stop_at > 0 ? std::llround(opt.stop_at / scene.dt) : -1,
            scene.check_every};
  }
  // The next moment after step `now` that the state is read (an output, a checkpoint, a
  // stop, or a stability check, so that a signal waits at most check_every steps).
  std::int64_t next(std::int64_t now) const {
    auto next_multiple = [now](std::int64_t every) { return (now / every + 1) * every; };
    std::int64_t next = std::min({n_steps, next_multiple(series_every), next_multiple(frame_every),
                                  next_multiple(check_every)});
    if (checkpoint_every) next = std::min(next, next_multiple(checkpoint_every));
    if (stop_step > now) next = std::min(next, stop_step);
    return next;
  }
};

// What the log says at a run's end: whether it came to rest before time.end, and its
// steps, time, bodies, breaks and worst energy error.
template <int D>
void log_run_end(std::ostream& log, const Simulation<D>& sim, const RunResult& result) {
  const auto& scene = sim.scene();
  if (result.at_rest)
    log << "edem: at rest at t = " << num_time(sim.time(), scene.dt) << " s (fewer than "
        << scene.stop_at_rest.fraction << " of the elements faster than "
        << scene.stop_at_rest.speed << " m/s): the run ends before time.end = " << scene.t_end
        << " s\n";
  log << "edem: " << result.steps << " steps, " << result.wall_seconds << " s wall, "
      << result.bodies << " bodies, " << result.breaks << " breaks, max energy error "
      << result.max_balance_error << "\n";
}

// The run loop: from the start (or a checkpoint) to time.end, recording at the output
// intervals, checkpointing when asked, stopping at --stop-at or on a signal.
template <int D>
RunResult run_into(Simulation<D>& sim, const RunOptions& opt, std::ostream& log) {
  const auto& scene = sim.scene();
  const Schedule when = Schedule::of(scene, opt);
  const std::int64_t n_steps = when.n_steps, series_every = when.series_every,
                     frame_every = when.frame_every, checkpoint_every = when.checkpoint_every,
                     stop_step = when.stop_step;

  RunFiles<D> files(sim, opt);
  FractureMetrics<D> metrics(sim);
  RunResult result;
  bool resumed_final = false;  // from a finished run's final checkpoint
  if (opt.resume)
    resumed_final = resume(sim, metrics, result, files, opt, n_steps);
  else
    files.write_headers(scene);
  // Wall time is summed over the parts of a resumed run (the checkpoint carries the
  // earlier parts'), so that the rate divides all the steps by all their time.
  const double wall_before = result.wall_seconds;
  const auto start = std::chrono::steady_clock::now();
  auto wall_now = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto checkpoint = [&] {
    files.wait_for_frames();
    result.wall_seconds = wall_now();
    write_checkpoint(opt, sim, metrics, result, files.growing, files.vtk);
  };
  if (!opt.resume && !opt.quiet && std::abs(n_steps * scene.dt - scene.t_end) > 1e-9 * scene.t_end)
    log << "edem: time.end = " << scene.t_end << " s is not a whole number of steps of " << scene.dt
        << " s: the run ends at " << n_steps * scene.dt << " s (" << n_steps << " steps)\n";
  Progress progress(log, opt.terminal && !opt.quiet, n_steps, scene.dt, opt.quiet ? 1e300 : 5.0);
  // A stop's outputs: what was recorded up to it, with the state at the stop as the last
  // record (marked by stopped.json; the checkpoint, taken first, holds the outputs
  // without it, so that a resumed run records as one run would).
  auto write_stopped = [&] {
    result.stopped = true;
    result.steps = sim.steps();
    result.breaks = sim.breaks().size();
    result.wall_seconds = wall_now();
    progress.finish(sim.steps());
    if (sim.steps() % frame_every != 0) {
      if (sim.steps() % series_every == 0)
        files.record_frame(sim);
      else
        files.record(sim, metrics, result, true);
    }
    write_breaks(files.file("breaks").out(), sim);
    std::ostringstream js;
    write_summary(js, sim, opt, result, metrics);
    files.commit_stopped(opt.out_dir, js.str());
  };
  if (!opt.resume) files.record(sim, metrics, result, true);
  // The final checkpoint was taken before the finished run's last record; a longer run
  // records there only where its intervals fall.
  if (resumed_final) {
    const bool frame = sim.steps() % frame_every == 0;
    if (frame || sim.steps() % series_every == 0) files.record(sim, metrics, result, frame);
  }
  while (sim.steps() < n_steps) {
    // A signal is acted on between whole steps, when the state and outputs agree.
    if (const int sig = g_stop_signal) {
      checkpoint();
      write_stopped();
      std::ostringstream msg;
      msg << (sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)")
          << " at t = " << sim.time() << " s (step " << sim.steps() << "); checkpoint in "
          << (opt.out_dir / "checkpoint").string() << "; continue with: edem run --resume "
          << opt.out_dir.string();
      throw Interrupted(sig, msg.str());
    }
    if (sim.steps() == stop_step) {
      checkpoint();
      write_stopped();
      if (!opt.quiet)
        log << "edem: stopped at t = " << sim.time() << " s (step " << sim.steps()
            << "); the outputs so far are in " << opt.out_dir.string()
            << " with stopped.json; continue with: edem run --resume " << opt.out_dir.string()
            << "\n";
      return result;
    }
    // Steps up to the next moment the state is read run as one advance(), whose inner
    // steps fuse their half-kicks.
    const std::int64_t now = sim.steps();
    const std::int64_t next = when.next(now);
    const auto stepping = std::chrono::steady_clock::now();
    sim.advance(next - now);
    result.step_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - stepping).count();
    progress.update(sim.steps());
    // time.stop_at_rest, read at the series samples only, so that where a run ends does
    // not depend on how it was staged or checkpointed.
    const auto& rest = scene.stop_at_rest;
    result.at_rest = rest.on && sim.steps() < n_steps && sim.steps() % series_every == 0 &&
                     sim.time() >= rest.after * (1 - 1e-12) &&
                     sim.moving_fraction(rest.speed) < rest.fraction;
    const bool last = sim.steps() == n_steps || result.at_rest;
    const bool frame = last || sim.steps() % frame_every == 0;
    // The state a later stage continues from: before the last record, which a longer run
    // would write only where its intervals fall.
    if (last && opt.final_checkpoint) {
      files.wait_for_frames();
      result.wall_seconds = wall_now();
      write_checkpoint(opt, sim, metrics, result, files.growing, files.vtk, true);
    }
    if (frame || sim.steps() % series_every == 0) files.record(sim, metrics, result, frame);
    if (checkpoint_every && !last && sim.steps() % checkpoint_every == 0) checkpoint();
    if (result.at_rest) break;
  }
  progress.finish(sim.steps());
  files.wait_for_frames();  // the last frame's writing is the run's time too
  result.wall_seconds = wall_now();
  result.steps = sim.steps();
  result.breaks = sim.breaks().size();
  write_breaks(files.file("breaks").out(), sim);
  write_summary(files.summary.out(), sim, opt, result, metrics);
  files.commit(opt.out_dir);
  if (!opt.quiet) log_run_end(log, sim, result);
  return result;
}

}  // namespace

CheckpointedRun read_checkpoint_run(const std::filesystem::path& out_dir) {
  const auto dir = checkpoint_dir(out_dir);
  std::ifstream meta(dir / "run.bin", std::ios::binary);
  if (!meta) throw std::runtime_error("cannot read " + (dir / "run.bin").string());
  CheckpointReader r(meta);
  if (r.str(64) != kCheckpointTag)
    throw std::runtime_error((dir / "run.bin").string() + " is not an edem checkpoint");
  const std::string commit = r.str(64);
  if (commit != kBuildInfo.git_commit)
    throw std::runtime_error("the checkpoint in " + dir.string() + " was written by edem " +
                             commit + ", this is " + kBuildInfo.git_commit +
                             ": resume with the binary that started the run");
  CheckpointedRun c;
  c.options.out_dir = out_dir;
  c.options.scene_path = r.str();
  const auto n = r.pod<std::uint64_t>();
  if (n > 100000) throw std::runtime_error("checkpoint is corrupt");
  for (std::uint64_t k = 0; k < n; ++k) c.options.overrides.push_back(r.str());
  c.options.scene_hash = r.str();
  c.options.resolved_yaml = r.str();
  c.options.resolved_json = r.str();
  r.pod(c.options.checkpoint_every);
  r.pod(c.threads);
  r.pod(c.time);
  c.options.resume = true;
  return c;
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// A fresh run into a directory that holds an earlier run's outputs (finished, stopped or
// cut short): before anything is written they move into DIR/previous/, an older previous/
// into DIR/previous.old/, which goes only when this run succeeds (retire_older_outputs): so
// a run that fails (exit 3, say) loses no result, and leaves nothing at the top that looks
// like its own. With --overwrite the earlier outputs are removed instead, previous/ and
// previous.old/ with them (the folder is the caller's: the workflow's).
void retire_earlier_outputs(const RunOptions& opt, std::ostream& log) {
  namespace fs = std::filesystem;
  const fs::path previous = opt.out_dir / "previous", older = opt.out_dir / "previous.old",
                 staging = opt.out_dir / "previous.partial";
  std::vector<fs::path> found;
  for (const std::string& name : table::run_outputs())
    for (const std::string suffix : {"", ".partial"}) {
      const fs::path p = opt.out_dir / (name + suffix);
      if (fs::exists(fs::symlink_status(p))) found.push_back(p);
    }
  if (opt.overwrite) {
    std::vector<std::string> kept;
    for (const auto& p : {previous, older})
      if (fs::exists(fs::symlink_status(p))) fs::remove_all(p), kept.push_back(p.filename());
    for (const auto& p : found) fs::remove_all(p);
    if (!opt.quiet && (!found.empty() || !kept.empty())) {
      log << "edem: removed the outputs of an earlier run from " << opt.out_dir.string();
      for (const auto& k : kept) log << (k == kept.front() ? " and its " : " and ") << k << "/";
      log << " (--overwrite)\n";
    }
    return;
  }
  if (found.empty()) return;
  const bool finished = fs::exists(opt.out_dir / "summary.json");
  const char* what = finished                                   ? "a finished run"
                     : fs::exists(opt.out_dir / "stopped.json") ? "a stopped run"
                                                                : "an unfinished run";
  // summary.json and stopped.json come first (table::run_outputs()' order): a kill part-way leaves
  // no complete-looking set.
  fs::remove_all(staging);
  fs::create_directory(staging);
  for (const auto& p : found) fs::rename(p, staging / p.filename());
  if (fs::exists(previous)) {
    if (fs::exists(older)) {
      // Two earlier sets are kept at most: the oldest goes, with a word.
      log << "warning: " << older.string() << " (the oldest kept outputs) is replaced\n";
      fs::remove_all(older);
    }
    fs::rename(previous, older);
  }
  fs::rename(staging, previous);
  if (!opt.quiet)
    log << "edem: the outputs of " << what << " in " << opt.out_dir.string() << " are moved to "
        << previous.string()
        << (fs::exists(older) ? " (the run before it in previous.old/, until this one succeeds)"
                              : "")
        << " (--overwrite removes them instead)\n";
}

// A run that succeeded: the set before the earlier one (previous.old/) goes.
void retire_older_outputs(const RunOptions& opt, std::ostream& log) {
  namespace fs = std::filesystem;
  const fs::path older = opt.out_dir / "previous.old";
  std::error_code ec;
  if (!fs::exists(older, ec)) return;
  fs::remove_all(older, ec);
  if (!opt.quiet)
    log << "edem: removed " << older.string()
        << " (the run before the earlier one): this run finished\n";
}

template <int D>
RunResult run_to_directory(Simulation<D>& sim, const RunOptions& opt, std::ostream& log) {
  namespace fs = std::filesystem;
  g_in_setup = 0;  // from here a signal is acted on between steps (a checkpoint, then exit)
  const bool created = fs::create_directories(opt.out_dir);
  if (!opt.resume) retire_earlier_outputs(opt, log);
  try {
    RunResult result = run_into(sim, opt, log);
    if (!opt.resume) retire_older_outputs(opt, log);
    return result;
  } catch (...) {
    // The partial files are gone with their AtomicFiles; a directory this run made goes too.
    std::error_code ec;
    if (created && fs::is_empty(opt.out_dir, ec)) fs::remove(opt.out_dir, ec);
    throw;
  }
}

template RunResult run_to_directory<2>(Simulation<2>&, const RunOptions&, std::ostream&);
template RunResult run_to_directory<3>(Simulation<3>&, const RunOptions&, std::ostream&);

}  // namespace edem
