// ParaView output (VTK XML): one PolyData file (.vtp) per frame time, with the elements
// as points and the pore-springs as lines, and a collection (frames.pvd) giving each
// file's time; per frame also every pair force as a line (contacts_*.vtp, contacts.pvd),
// and the planar walls once (planar_walls.vtp). tools/paraview/open_run.py opens them. The files go
// into `<dir>.partial` and the directory is renamed into place when the run completes, like every
// other output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/frame_snapshot.hpp"

namespace edem {

class VtkSeries {
 public:
  // binary: the arrays appended, zlib-compressed (VTK's binary XML); else ASCII.
  // contacts: also every frame's pair forces as lines (contacts_*.vtp, contacts.pvd).
  VtkSeries(std::filesystem::path dir, bool binary, bool contacts = true);
  VtkSeries(const VtkSeries&) = delete;
  VtkSeries& operator=(const VtkSeries&) = delete;
  ~VtkSeries();

  // Point data: radius, velocity, angular_velocity, rotation (2-D: the angle; 3-D: the
  // orientation quaternion w, x, y, z), body, material (parameter set index), cde, wall,
  // id. Cell data of the lines (one per pore-spring, broken ones included): set,
  // normal_force (compression positive), tangential_force, moment (2-D: about z; 3-D: its
  // magnitude on i), intact.
  template <int D>
  void write_frame(const FrameSnapshot<D>& frame);  // with its loads and forces
  void commit();
  // Checkpoints: the frames written so far into / back from `dir`, as second names
  // for the same files (hard links; copies where the file system has none).
  void save(CheckpointWriter& out, const std::filesystem::path& dir) const;
  void restore(CheckpointReader& in, const std::filesystem::path& dir);

 private:
  std::filesystem::path final_, temp_;
  template <int D>
  void write_contacts(const FrameSnapshot<D>& frame);
  template <int D>
  void write_planar_walls(const FrameSnapshot<D>& frame);
  std::vector<std::pair<double, std::string>> frames_;    // time, file name
  std::vector<std::pair<double, std::string>> contacts_;  // time, file name
  bool binary_;
  bool contacts_on_;
  double dt_ = 0;  // the frames' times are on the step grid (num_time)
  bool committed_ = false;
};

}  // namespace edem
