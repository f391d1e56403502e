#include "io/vtk_output.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <span>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <vector>

#include "core/output.hpp"
#include "model/planar_wall.hpp"

namespace edem {

namespace fs = std::filesystem;

namespace {

// A PolyData file being written. Its arrays go in VTK's binary form by default: each
// array's bytes appended after the XML (raw, little-endian), compressed in blocks by zlib
// (VTK's vtkZLibDataCompressor: per array a header of UInt64s, the number of blocks, the
// block size, the size of a last partial block or 0, each block's compressed size, then
// the blocks). ASCII (output.vtk_format: ascii) writes every value in the XML, with the
// shortest decimal that reads back to the same double, as the CSVs do.
class VtpFile {
 public:
  VtpFile(const fs::path& path, bool binary, int threads)
      : path_(path), binary_(binary), threads_(threads), o_(path, std::ios::binary) {
    if (!o_) throw std::runtime_error("cannot write " + path.string());
    o_ << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\""
       << (binary ? " header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"" : "") << ">\n";
  }
  std::ostream& xml() { return o_; }

  // One <DataArray> of n items of `components` values of type T: fill(k, out) writes item
  // k's components to out[0 .. components).
  template <class T, class F>
  void array(const char* name, int components, std::size_t n, F&& fill) {
    o_ << "        <DataArray type=\"" << type_name<T>() << "\" Name=\"" << name << "\"";
    if (components > 1) o_ << " NumberOfComponents=\"" << components << "\"";
    // The values in a buffer kept from array to array and file to file (a frame at 1e6
    // elements has arrays of 50 MB: allocated afresh, each would cost its page faults).
    static thread_local std::vector<unsigned char> buffer;
    const std::size_t count = n * static_cast<std::size_t>(components);
    if (buffer.size() < count * sizeof(T)) buffer.resize(count * sizeof(T));
    T* values = reinterpret_cast<T*>(buffer.data());
    for (std::size_t k = 0; k < n; ++k) fill(k, values + k * components);
    if (binary_) {
      o_ << " format=\"appended\" offset=\"" << appended_ << "\"/>\n";
      append(values, count * sizeof(T));
      return;
    }
    o_ << " format=\"ascii\">\n         ";
    for (const T& v : std::span<const T>(values, count)) {
      o_ << ' ';
      if constexpr (std::is_floating_point_v<T>)
        o_ << num(v);
      else
        o_ << +v;  // a UInt8 as its number
    }
    o_ << "\n        </DataArray>\n";
  }

  // The appended data, if any, and the end of the file.
  void finish() {
    if (binary_) {
      o_ << "  <AppendedData encoding=\"raw\">\n   _";
      for (const auto& chunk : chunks_)
        o_.write(reinterpret_cast<const char*>(chunk.bytes.get()),
                 static_cast<std::streamsize>(chunk.size));
      o_ << "\n  </AppendedData>\n";
    }
    o_ << "</VTKFile>\n";
    o_.close();
    if (!o_) throw std::runtime_error("write failed: " + path_.string());
  }

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, double>) return "Float64";
    if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
    if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
    if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
  }
  // Blocks of 1 MiB at zlib's fastest level: at 1e6 elements a frame is about 150 MB of
  // arrays, and level 1 compresses them at about the speed they are formatted, with most
  // of what the higher levels gain (the element ids, connectivity and flags compress
  // well; the doubles' low bits do not at any level).
  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  static constexpr int kLevel = 1;
  void append(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    const std::size_t blocks = (bytes + kBlock - 1) / kBlock;
    std::vector<std::uint64_t> header{blocks, kBlock, bytes % kBlock};
    // The blocks on the run's threads, each compressed alone: the same bytes on any number.
    // Their buffers are not zeroed first (a frame's are hundreds of MB).
    std::vector<Chunk> out(blocks);
    int failed = 0;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(| : failed)
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t size = std::min(kBlock, bytes - b * kBlock);
      uLongf length = compressBound(static_cast<uLong>(size));
      out[b].bytes.reset(new unsigned char[length]);
      failed |= compress2(out[b].bytes.get(), &length, p + b * kBlock, static_cast<uLong>(size),
                          kLevel) != Z_OK;
      out[b].size = length;
    }
    if (failed) throw std::runtime_error("zlib failed on " + path_.string());
    for (const auto& block : out) header.push_back(block.size);
    static_assert(std::endian::native == std::endian::little, "the files say LittleEndian");
    Chunk head{std::make_unique<unsigned char[]>(header.size() * sizeof(std::uint64_t)),
               header.size() * sizeof(std::uint64_t)};
    std::memcpy(head.bytes.get(), header.data(), head.size);
    appended_ += head.size;
    chunks_.push_back(std::move(head));
    for (auto& block : out) {
      appended_ += block.size;
      chunks_.push_back(std::move(block));
    }
  }

  fs::path path_;
  bool binary_;
  int threads_;
  std::ofstream o_;
  struct Chunk {
    std::unique_ptr<unsigned char[]> bytes;
    std::size_t size = 0;
  };
  std::vector<Chunk> chunks_;  // the appended section, in order
  std::size_t appended_ = 0;   // its bytes so far
};

// A point of the model as VTK's 3 coordinates (z = 0 in 2-D).
template <int D>
void xyz(double* out, const Vec<D>& v) {
  out[0] = v.x(), out[1] = v.y();
  if constexpr (D == 3)
    out[2] = v.z();
  else
    out[2] = 0;
}

}  // namespace

VtkSeries::VtkSeries(fs::path dir, bool binary, bool contacts)
    : final_(std::move(dir)), binary_(binary), contacts_on_(contacts) {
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

template <int D>
void VtkSeries::write_frame(const FrameSnapshot<D>& frame) {
  const auto& s = frame;
  const auto& springs = frame.springs;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.vtp", frames_.size());
  // Forces of each pore-spring (the bond law's, bonds.hpp); zero for a broken one.
  const auto& loads = frame.loads;
  const auto& bodies = frame;  // body_of
  const std::size_t n = s.size(), m = springs.size();
  VtpFile f(temp_ / name, binary_, frame.threads);
  f.xml() << "  <PolyData>\n"
          << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << m
          << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
          << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  using I32 = std::int32_t;
  using I64 = std::int64_t;
  using U8 = std::uint8_t;
  f.array<double>("radius", 1, n, [&](auto i, double* o) { o[0] = s.radius[i]; });
  f.array<double>("velocity", 3, n, [&](auto i, double* o) { xyz<D>(o, s.v[i]); });
  if constexpr (D == 2) {
    // In 2-D the spin is about z: written as a 3-vector, as in 3-D.
    f.array<double>("angular_velocity", 3, n,
                    [&](auto i, double* o) { o[0] = o[1] = 0, o[2] = s.omega[i]; });
    f.array<double>("rotation", 1, n, [&](auto i, double* o) { o[0] = s.rotation[i]; });
  } else {
    f.array<double>("angular_velocity", 3, n, [&](auto i, double* o) { xyz<3>(o, s.omega[i]); });
    f.array<double>("rotation", 4, n, [&](auto i, double* o) {
      const auto& q = s.rotation[i];
      o[0] = q.w(), o[1] = q.x(), o[2] = q.y(), o[3] = q.z();
    });
  }
  f.array<I32>("body", 1, n, [&](auto i, I32* o) { o[0] = bodies.body_of[i]; });
  f.array<I32>("material", 1, n, [&](auto i, I32* o) { o[0] = s.material[i]; });
  f.array<I32>("cde", 1, n, [&](auto i, I32* o) { o[0] = s.cde[i]; });
  f.array<U8>("wall", 1, n, [&](auto i, U8* o) { o[0] = s.wall[i] ? 1 : 0; });
  f.array<I64>("id", 1, n, [&](auto i, I64* o) { o[0] = s.id[i]; });
  f.xml() << "      </PointData>\n      <CellData Scalars=\"normal_force\">\n";
  f.array<I32>("set", 1, m, [&](auto k, I32* o) { o[0] = springs[k].set; });
  f.array<double>("normal_force", 1, m, [&](auto k, double* o) { o[0] = loads[k].fn; });
  f.array<double>("tangential_force", 1, m, [&](auto k, double* o) { o[0] = loads[k].fs; });
  f.array<double>("moment", 1, m, [&](auto k, double* o) { o[0] = loads[k].moment; });
  f.array<U8>("intact", 1, m, [&](auto k, U8* o) { o[0] = springs[k].intact ? 1 : 0; });
  f.xml() << "      </CellData>\n      <Points>\n";
  f.array<double>("position", 3, n, [&](auto i, double* o) { xyz<D>(o, s.x[i]); });
  f.xml() << "      </Points>\n      <Lines>\n";
  f.array<I64>("connectivity", 1, 2 * m,
               [&](auto q, I64* o) { o[0] = q % 2 ? springs[q / 2].j : springs[q / 2].i; });
  f.array<I64>("offsets", 1, m, [&](auto k, I64* o) { o[0] = static_cast<I64>(2 * (k + 1)); });
  f.xml() << "      </Lines>\n    </Piece>\n  </PolyData>\n";
  f.finish();
  frames_.emplace_back(frame.time, name);
  dt_ = frame.dt;
  if (contacts_on_) write_contacts(frame);
  if (frames_.size() == 1) write_planar_walls(frame);
}

namespace {
// A PolyData file of line segments: two points each, one cell each, with cell data.
template <int D>
struct Segments {
  std::vector<Vec<D>> points;
  std::vector<std::int64_t> ends;  // line k joins points ends[2k] and ends[2k + 1]
  std::vector<std::pair<const char*, std::vector<double>>> reals;
  std::vector<std::pair<const char*, std::vector<int>>> ints;
  // A line between two new points.
  void add(const Vec<D>& a, const Vec<D>& b) {
    ends.push_back(static_cast<std::int64_t>(points.size()));
    points.push_back(a);
    ends.push_back(static_cast<std::int64_t>(points.size()));
    points.push_back(b);
  }
};

template <int D>
void write_segments(const fs::path& path, const Segments<D>& s, bool binary, int threads) {
  const std::size_t m = s.ends.size() / 2;
  VtpFile f(path, binary, threads);
  f.xml() << "  <PolyData>\n"
          << "    <Piece NumberOfPoints=\"" << s.points.size()
          << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << m
          << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
          << "      <CellData>\n";
  // Pairs, not structured bindings: a lambda may not capture those before clang 16.
  for (const auto& column : s.ints) {
    const auto& values = column.second;
    f.array<std::int32_t>(column.first, 1, m, [&](auto k, std::int32_t* o) { o[0] = values[k]; });
  }
  for (const auto& column : s.reals) {
    const auto& values = column.second;
    f.array<double>(column.first, 1, m, [&](auto k, double* o) { o[0] = values[k]; });
  }
  f.xml() << "      </CellData>\n      <Points>\n";
  f.array<double>("position", 3, s.points.size(),
                  [&](auto q, double* o) { xyz<D>(o, s.points[q]); });
  f.xml() << "      </Points>\n      <Lines>\n";
  f.array<std::int64_t>("connectivity", 1, 2 * m,
                        [&](auto q, std::int64_t* o) { o[0] = s.ends[q]; });
  f.array<std::int64_t>("offsets", 1, m, [&](auto k, std::int64_t* o) {
    o[0] = static_cast<std::int64_t>(2 * (k + 1));
  });
  f.xml() << "      </Lines>\n    </Piece>\n  </PolyData>\n";
  f.finish();
}
}  // namespace

// Every pair force of the frame as a line (centre to centre; to the contact point for a
// planar wall): kind 0 element-spring, 1 planar wall, 2 pore-spring; forces as in
// contacts.csv. The points are the elements' centres (point k is element k), then one
// per planar-wall contact: each centre once, not once per line (a contact file at 1e6
// elements is half the size and takes half the time).
template <int D>
void VtkSeries::write_contacts(const FrameSnapshot<D>& frame) {
  const auto& s = frame;
  Segments<D> seg;
  std::vector<int> kind, id_i, id_j;
  std::vector<double> fn, ft;
  const auto& forces = frame.forces;
  seg.points.assign(s.x.begin(), s.x.end());
  seg.ends.reserve(2 * forces.size());
  for (auto* v : {&kind, &id_i, &id_j}) v->reserve(forces.size());
  for (auto* v : {&fn, &ft}) v->reserve(forces.size());
  for (const auto& f : forces) {
    const bool wall = f.kind == PairForce<D>::Kind::PlanarWall;
    seg.ends.push_back(f.i);
    if (wall) {
      seg.ends.push_back(static_cast<std::int64_t>(seg.points.size()));
      seg.points.push_back(f.point);
    } else {
      seg.ends.push_back(f.j);
    }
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
  write_segments(temp_ / name, seg, binary_, frame.threads);
  contacts_.emplace_back(frame.time, name);
}

// The planar walls once, as line segments: a segment as itself, a plane as a line through
// its point along it, twice as long as the model is wide; in 3-D a plane, rectangle or
// triangle as its outline (a plane's a square about the model's centre).
template <int D>
void VtkSeries::write_planar_walls(const FrameSnapshot<D>& frame) {
  const auto& s = frame;
  Vec<D> lo = s.x[0], hi = s.x[0];
  for (const auto& x : s.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double reach = 2 * (hi - lo).norm() + 1;
  Segments<D> seg;
  std::vector<int> index, material;
  const auto& walls = frame.scene->planar_walls;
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
        const Vec<3> foot = nearest_point(wall, centre);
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
      seg.add(outline[e], outline[(e + 1) % outline.size()]);
      index.push_back(static_cast<int>(w));
      material.push_back(wall.material);
    }
  }
  seg.ints = {{"wall", index}, {"material", material}};
  write_segments(temp_ / "planar_walls.vtp", seg, binary_, 1);
}

namespace {
// A frame file into a checkpoint or back: a second name for the same file where the file
// system allows it (a frame is never rewritten once written, so the two stay the same
// bytes), a copy where not. A checkpoint so holds no copy of the ParaView output.
void share(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}
}  // namespace

void VtkSeries::save(CheckpointWriter& out, const fs::path& dir) const {
  fs::create_directories(dir);
  out.pod(static_cast<std::uint64_t>(frames_.size()));
  // Each frame's file and its contacts' file at that time ("" where a stage wrote none).
  std::size_t c = 0;
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    out.pod(frames_[k].first);
    out.str(frames_[k].second);
    share(temp_ / frames_[k].second, dir / frames_[k].second);
    const bool has = c < contacts_.size() && contacts_[c].first == frames_[k].first;
    out.str(has ? contacts_[c].second : std::string());
    if (has) share(temp_ / contacts_[c].second, dir / contacts_[c].second), ++c;
  }
  if (fs::exists(temp_ / "planar_walls.vtp"))
    share(temp_ / "planar_walls.vtp", dir / "planar_walls.vtp");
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
      if (file.empty() && list == &contacts_) continue;  // a stage that wrote no contacts
      if (file.empty()) throw std::runtime_error("checkpoint is corrupt");
      share(dir / file, temp_ / file);
      list->emplace_back(t, file);
    }
  }
  if (fs::exists(dir / "planar_walls.vtp"))
    share(dir / "planar_walls.vtp", temp_ / "planar_walls.vtp");
}

void VtkSeries::commit() {
  for (const auto& [list, pvd] :
       {std::pair{&frames_, "frames.pvd"}, {&contacts_, "contacts.pvd"}}) {
    if (list == &contacts_ && contacts_.empty() && !contacts_on_) continue;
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

template void VtkSeries::write_frame<2>(const FrameSnapshot<2>&);
template void VtkSeries::write_frame<3>(const FrameSnapshot<3>&);

}  // namespace edem
