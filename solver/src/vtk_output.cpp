#include "edem/vtk_output.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "edem/output.hpp"
#include "edem/pore_spring.hpp"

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

void VtkSeries::write_frame(const Simulation<2>& sim, const Bodies& bodies) {
  const auto& s = sim.state();
  const auto& springs = sim.pore_springs();
  const auto& sets = sim.scene().pore_spring_sets;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.vtp", frames_.size());
  std::ofstream o(temp_ / name, std::ios::binary);
  if (!o) throw std::runtime_error("cannot write " + (temp_ / name).string());

  // Forces of each pore-spring now; zero for a broken one.
  std::vector<double> fn(springs.size(), 0.0), fs_(springs.size(), 0.0), mr(springs.size(), 0.0);
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const auto& p = springs[k];
    if (!p.intact) continue;
    const auto f = pair_frame<2>(s.x[p.i], s.x[p.j], s.v[p.i], s.v[p.j], s.omega[p.i], s.omega[p.j],
                                 s.radius[p.i], s.radius[p.j]);
    const auto load = pore_spring_load<2>(sets[p.set], p, f, s.rotation[p.i], s.rotation[p.j],
                                          s.omega[p.i], s.omega[p.j]);
    fn[k] = load.fn;
    fs_[k] = load.tangential.dot(load.t);
    mr[k] = load.moment;
  }

  const std::size_t n = s.size(), m = springs.size();
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    << "  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << m
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(o, "Float64", "radius", 1, n, [&](auto& out, auto i) { out << num(s.radius[i]); });
  data_array(o, "Float64", "velocity", 3, n,
             [&](auto& out, auto i) { out << num(s.v[i].x()) << ' ' << num(s.v[i].y()) << " 0"; });
  // In 2-D the spin is about z: written as a 3-vector, as it will be in 3-D.
  data_array(o, "Float64", "angular_velocity", 3, n,
             [&](auto& out, auto i) { out << "0 0 " << num(s.omega[i]); });
  data_array(o, "Float64", "rotation", 1, n, [&](auto& out, auto i) { out << num(s.rotation[i]); });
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
  data_array(o, "Float64", "position", 3, n,
             [&](auto& out, auto i) { out << num(s.x[i].x()) << ' ' << num(s.x[i].y()) << " 0"; });
  o << "      </Points>\n      <Lines>\n";
  data_array(o, "Int64", "connectivity", 1, m,
             [&](auto& out, auto k) { out << springs[k].i << ' ' << springs[k].j; });
  data_array(o, "Int64", "offsets", 1, m, [&](auto& out, auto k) { out << 2 * (k + 1); });
  o << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  o.close();
  if (!o) throw std::runtime_error("write failed: " + (temp_ / name).string());
  frames_.emplace_back(sim.time(), name);
}

void VtkSeries::save(CheckpointWriter& out, const fs::path& dir) const {
  fs::create_directories(dir);
  out.pod(static_cast<std::uint64_t>(frames_.size()));
  for (const auto& [t, file] : frames_) {
    out.pod(t);
    out.str(file);
    fs::copy_file(temp_ / file, dir / file, fs::copy_options::overwrite_existing);
  }
}

void VtkSeries::restore(CheckpointReader& in, const fs::path& dir) {
  const auto n = in.pod<std::uint64_t>();
  frames_.clear();
  for (std::uint64_t k = 0; k < n; ++k) {
    const double t = in.pod<double>();
    const std::string file = in.str(64);
    if (file.find('/') != std::string::npos) throw std::runtime_error("checkpoint is corrupt");
    fs::copy_file(dir / file, temp_ / file, fs::copy_options::overwrite_existing);
    frames_.emplace_back(t, file);
  }
}

void VtkSeries::commit() {
  {
    std::ofstream o(temp_ / "frames.pvd", std::ios::binary);
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    for (const auto& [t, file] : frames_)
      o << "    <DataSet timestep=\"" << num(t) << "\" part=\"0\" file=\"" << file << "\"/>\n";
    o << "  </Collection>\n</VTKFile>\n";
    o.close();
    if (!o) throw std::runtime_error("write failed: " + (temp_ / "frames.pvd").string());
  }
  fs::remove_all(final_);
  fs::rename(temp_, final_);
  committed_ = true;
}

}  // namespace edem
