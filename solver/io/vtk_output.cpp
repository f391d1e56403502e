#include "io/vtk_output.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/output.hpp"

namespace edem {

namespace fs = std::filesystem;

namespace {

// One <DataArray> in ASCII: `write(o, k)` prints item k (its components space-separated).
template <class F>
void data_array(std::ostream& o, const char* type, const char* name, int components, std::size_t n,
                F write) {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) o << " NumberOfComponents=\"" << components << "\"";
  o << " format=\"ascii\">\n         ";
  for (std::size_t k = 0; k < n; ++k) {
    o << ' ';
    write(o, k);
  }
  o << "\n        </DataArray>\n";
}

}  // namespace

VtkSeries::VtkSeries(fs::path dir) : final_(std::move(dir)) {
  temp_ = final_;
  temp_ += ".partial";
  fs::remove_all(temp_);
  fs::create_directories(temp_);
}

VtkSeries::~VtkSeries() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

namespace {
// A point of the model as VTK's 3 coordinates (z = 0 in 2-D).
template <int D>
void xyz(std::ostream& o, const Vec<D>& v) {
  if constexpr (D == 2)
    o << num(v.x()) << ' ' << num(v.y()) << " 0";
  else
    o << num(v.x()) << ' ' << num(v.y()) << ' ' << num(v.z());
}
}  // namespace

template <int D>
void VtkSeries::write_frame(const Simulation<D>& sim, const Bodies& bodies) {
  const auto& s = sim.state();
  const auto& springs = sim.pore_springs();
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.vtp", frames_.size());
  std::ofstream o(temp_ / name, std::ios::binary);
  if (!o) throw std::runtime_error("cannot write " + (temp_ / name).string());

  // Forces of each pore-spring now (the bond law's, bonds.hpp); zero for a broken one.
  const auto loads = sim.pore_spring_forces();
  std::vector<double> fn(springs.size()), fs_(springs.size()), mr(springs.size());
  for (std::size_t k = 0; k < springs.size(); ++k)
    fn[k] = loads[k].fn, fs_[k] = loads[k].fs, mr[k] = loads[k].moment;

  const std::size_t n = s.size(), m = springs.size();
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    << "  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << m
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(o, "Float64", "radius", 1, n, [&](auto& out, auto i) { out << num(s.radius[i]); });
  data_array(o, "Float64", "velocity", 3, n, [&](auto& out, auto i) { xyz<D>(out, s.v[i]); });
  if constexpr (D == 2) {
    // In 2-D the spin is about z: written as a 3-vector, as in 3-D.
    data_array(o, "Float64", "angular_velocity", 3, n,
               [&](auto& out, auto i) { out << "0 0 " << num(s.omega[i]); });
    data_array(o, "Float64", "rotation", 1, n,
               [&](auto& out, auto i) { out << num(s.rotation[i]); });
  } else {
    data_array(o, "Float64", "angular_velocity", 3, n,
               [&](auto& out, auto i) { xyz<3>(out, s.omega[i]); });
    data_array(o, "Float64", "rotation", 4, n, [&](auto& out, auto i) {
      const auto& q = s.rotation[i];
      out << num(q.w()) << ' ' << num(q.x()) << ' ' << num(q.y()) << ' ' << num(q.z());
    });
  }
  data_array(o, "Int32", "body", 1, n, [&](auto& out, auto i) { out << bodies.body_of[i]; });
  data_array(o, "Int32", "material", 1, n, [&](auto& out, auto i) { out << s.material[i]; });
  data_array(o, "Int32", "cde", 1, n, [&](auto& out, auto i) { out << s.cde[i]; });
  data_array(o, "UInt8", "wall", 1, n, [&](auto& out, auto i) { out << int(s.wall[i]); });
  data_array(o, "Int64", "id", 1, n, [&](auto& out, auto i) { out << s.id[i]; });
  o << "      </PointData>\n      <CellData Scalars=\"normal_force\">\n";
  data_array(o, "Int32", "set", 1, m, [&](auto& out, auto k) { out << springs[k].set; });
  data_array(o, "Float64", "normal_force", 1, m, [&](auto& out, auto k) { out << num(fn[k]); });
  data_array(o, "Float64", "tangential_force", 1, m,
             [&](auto& out, auto k) { out << num(fs_[k]); });
  data_array(o, "Float64", "moment", 1, m, [&](auto& out, auto k) { out << num(mr[k]); });
  data_array(o, "UInt8", "intact", 1, m, [&](auto& out, auto k) { out << int(springs[k].intact); });
  o << "      </CellData>\n      <Points>\n";
  data_array(o, "Float64", "position", 3, n, [&](auto& out, auto i) { xyz<D>(out, s.x[i]); });
  o << "      </Points>\n      <Lines>\n";
  data_array(o, "Int64", "connectivity", 1, m,
             [&](auto& out, auto k) { out << springs[k].i << ' ' << springs[k].j; });
  data_array(o, "Int64", "offsets", 1, m, [&](auto& out, auto k) { out << 2 * (k + 1); });
  o << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  o.close();
  if (!o) throw std::runtime_error("write failed: " + (temp_ / name).string());
  frames_.emplace_back(sim.time(), name);
  dt_ = sim.scene().dt;
  write_contacts(sim);
  if (frames_.size() == 1) write_planar_walls(sim);
}

namespace {
// A PolyData file of line segments: two points each, one cell each, with cell data.
template <int D>
struct Segments {
  std::vector<Vec<D>> a, b;
  std::vector<std::pair<const char*, std::vector<double>>> reals;
  std::vector<std::pair<const char*, std::vector<int>>> ints;
};

template <int D>
void write_segments(const fs::path& path, const Segments<D>& s) {
  std::ofstream o(path, std::ios::binary);
  if (!o) throw std::runtime_error("cannot write " + path.string());
  const std::size_t m = s.a.size();
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    << "  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << 2 * m << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << m
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    << "      <CellData>\n";
  // Pairs, not structured bindings: a lambda may not capture those before clang 16.
  for (const auto& column : s.ints) {
    const auto& values = column.second;
    data_array(o, "Int32", column.first, 1, m, [&](auto& out, auto k) { out << values[k]; });
  }
  for (const auto& column : s.reals) {
    const auto& values = column.second;
    data_array(o, "Float64", column.first, 1, m, [&](auto& out, auto k) { out << num(values[k]); });
  }
  o << "      </CellData>\n      <Points>\n";
  data_array(o, "Float64", "position", 3, 2 * m,
             [&](auto& out, auto q) { xyz<D>(out, q % 2 ? s.b[q / 2] : s.a[q / 2]); });
  o << "      </Points>\n      <Lines>\n";
  data_array(o, "Int64", "connectivity", 1, m,
             [&](auto& out, auto k) { out << 2 * k << ' ' << 2 * k + 1; });
  data_array(o, "Int64", "offsets", 1, m, [&](auto& out, auto k) { out << 2 * (k + 1); });
  o << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  o.close();
  if (!o) throw std::runtime_error("write failed: " + path.string());
}
}  // namespace

// Every pair force of the frame as a line (centre to centre; to the contact point for a
// planar wall): kind 0 element-spring, 1 planar wall, 2 pore-spring; forces as in
// contacts.csv.
template <int D>
void VtkSeries::write_contacts(const Simulation<D>& sim) {
  const auto& s = sim.state();
  Segments<D> seg;
  std::vector<int> kind, id_i, id_j;
  std::vector<double> fn, ft;
  for (const auto& f : sim.pair_forces()) {
    const bool wall = f.kind == PairForce<D>::Kind::PlanarWall;
    seg.a.push_back(s.x[f.i]);
    seg.b.push_back(wall ? f.point : s.x[f.j]);
    kind.push_back(static_cast<int>(f.kind));
    id_i.push_back(static_cast<int>(s.id[f.i]));
    id_j.push_back(wall ? -1 - f.j : static_cast<int>(s.id[f.j]));
    fn.push_back(f.fn);
    ft.push_back(f.ft);
  }
  seg.ints = {{"kind", kind}, {"id_i", id_i}, {"id_j", id_j}};
  seg.reals = {{"normal_force", fn}, {"tangential_force", ft}};
  char name[32];
  std::snprintf(name, sizeof name, "contacts_%06zu.vtp", frames_.size() - 1);
  write_segments(temp_ / name, seg);
  contacts_.emplace_back(sim.time(), name);
}

// The planar walls once, as line segments: a segment as itself, a plane as a line through
// its point along it, twice as long as the model is wide; in 3-D a plane, rectangle or
// triangle as its outline (a plane's a square about the model's centre).
template <int D>
void VtkSeries::write_planar_walls(const Simulation<D>& sim) {
  const auto& s = sim.state();
  Vec<D> lo = s.x[0], hi = s.x[0];
  for (const auto& x : s.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double reach = 2 * (hi - lo).norm() + 1;
  Segments<D> seg;
  std::vector<int> index, material;
  const auto& walls = sim.scene().planar_walls;
  using Kind = typename PlanarWall<D>::Kind;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const auto& wall = walls[w];
    std::vector<Vec<D>> outline;  // a closed loop, or two ends
    if constexpr (D == 2) {
      if (wall.kind == Kind::Plane) {
        const Vec<2> along(-wall.normal.y(), wall.normal.x());
        const Vec<2> centre = 0.5 * (lo + hi);
        const Vec<2> foot = wall.a + along * along.dot(centre - wall.a);
        outline = {foot - reach * along, foot + reach * along};
      } else {
        outline = {wall.a, wall.b};
      }
    } else {
      if (wall.kind == Kind::Plane) {
        const Vec<3> centre = 0.5 * (lo + hi);
        const Vec<3> foot = centre - (centre - wall.a).dot(wall.normal) * wall.normal;
        const Vec<3> e1 = wall.normal.unitOrthogonal(), e2 = wall.normal.cross(e1);
        for (const auto& [p, q] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
          outline.push_back(foot + reach * (p * e1 + q * e2));
      } else if (wall.kind == Kind::Rectangle) {
        outline = {wall.a, wall.a + wall.b, wall.a + wall.b + wall.c, wall.a + wall.c};
      } else {
        outline = {wall.a, wall.b, wall.c};
      }
    }
    const std::size_t edges = outline.size() == 2 ? 1 : outline.size();
    for (std::size_t e = 0; e < edges; ++e) {
      seg.a.push_back(outline[e]);
      seg.b.push_back(outline[(e + 1) % outline.size()]);
      index.push_back(static_cast<int>(w));
      material.push_back(wall.material);
    }
  }
  seg.ints = {{"wall", index}, {"material", material}};
  write_segments(temp_ / "planar_walls.vtp", seg);
}

void VtkSeries::save(CheckpointWriter& out, const fs::path& dir) const {
  fs::create_directories(dir);
  out.pod(static_cast<std::uint64_t>(frames_.size()));
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    out.pod(frames_[k].first);
    for (const auto& file : {frames_[k].second, contacts_[k].second}) {
      out.str(file);
      fs::copy_file(temp_ / file, dir / file, fs::copy_options::overwrite_existing);
    }
  }
  if (fs::exists(temp_ / "planar_walls.vtp"))
    fs::copy_file(temp_ / "planar_walls.vtp", dir / "planar_walls.vtp",
                  fs::copy_options::overwrite_existing);
}

void VtkSeries::restore(CheckpointReader& in, const fs::path& dir) {
  const auto n = in.pod<std::uint64_t>();
  frames_.clear();
  contacts_.clear();
  for (std::uint64_t k = 0; k < n; ++k) {
    const double t = in.pod<double>();
    for (auto* list : {&frames_, &contacts_}) {
      const std::string file = in.str(64);
      if (file.find('/') != std::string::npos) throw std::runtime_error("checkpoint is corrupt");
      fs::copy_file(dir / file, temp_ / file, fs::copy_options::overwrite_existing);
      list->emplace_back(t, file);
    }
  }
  if (fs::exists(dir / "planar_walls.vtp"))
    fs::copy_file(dir / "planar_walls.vtp", temp_ / "planar_walls.vtp",
                  fs::copy_options::overwrite_existing);
}

void VtkSeries::commit() {
  for (const auto& [list, pvd] :
       {std::pair{&frames_, "frames.pvd"}, {&contacts_, "contacts.pvd"}}) {
    std::ofstream o(temp_ / pvd, std::ios::binary);
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    for (const auto& [t, file] : *list)
      o << "    <DataSet timestep=\"" << num_time(t, dt_) << "\" part=\"0\" file=\"" << file
        << "\"/>\n";
    o << "  </Collection>\n</VTKFile>\n";
    o.close();
    if (!o) throw std::runtime_error("write failed: " + (temp_ / pvd).string());
  }
  fs::remove_all(final_);
  fs::rename(temp_, final_);
  committed_ = true;
}

template void VtkSeries::write_frame<2>(const Simulation<2>&, const Bodies&);
template void VtkSeries::write_frame<3>(const Simulation<3>&, const Bodies&);

}  // namespace edem
