// What a frame's outputs read of a run (frames.csv or frames.h5, contacts, the ParaView
// files), copied out of the simulation at the frame's step: the writers take this copy,
// so that a large frame can be formatted, compressed and written on another thread while
// the run steps on (FrameWriter). The per-element arrays have State's names.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include "analysis/bodies.hpp"
#include "engine/simulation.hpp"

namespace edem {

template <int D>
struct FrameSnapshot {
  std::vector<Vec<D>> x, v;
  std::vector<Spin<D>> omega;
  std::vector<Rotation<D>> rotation;
  std::vector<double> radius;
  std::vector<int> material, cde;
  std::vector<std::uint8_t> wall;
  std::vector<std::int64_t> id;
  std::vector<int> body_of;
  std::vector<PoreSpring<D>> springs;
  std::vector<typename Bonds<D>::Output> loads;  // each spring's forces (with ParaView)
  std::vector<PairForce<D>> forces;              // every pair force (ParaView, contacts)
  double time = 0, dt = 0;
  int threads = 1;
  const Scene<D>* scene = nullptr;
  std::size_t size() const { return x.size(); }
};

// The frame now; the spring loads and the pair forces only where a writer reads them. A
// renumbered run's elements (Simulation::input_order) are copied in the scene's order,
// and the springs' and pair forces' element indices follow them, so that the writers
// list elements as the scene gave them.
template <int D>
FrameSnapshot<D> snapshot(const Simulation<D>& sim, const Bodies& bodies, bool loads, bool forces) {
  const auto& s = sim.state();
  const auto& order = sim.input_order();
  auto copy = [&order](auto& to, const auto& from) {
    if (order.empty()) {
      to.assign(from.begin(), from.end());
      return;
    }
    to.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) to[k] = from[order[k]];
  };
  FrameSnapshot<D> f;
  copy(f.x, s.x);
  copy(f.v, s.v);
  copy(f.omega, s.omega);
  copy(f.rotation, s.rotation);
  copy(f.radius, s.radius);
  copy(f.material, s.material);
  copy(f.cde, s.cde);
  copy(f.wall, s.wall);
  copy(f.id, s.id);
  copy(f.body_of, bodies.body_of);
  f.springs.assign(sim.pore_springs().begin(), sim.pore_springs().end());
  if (loads) f.loads = sim.pore_spring_forces();
  if (forces) f.forces = sim.pair_forces();
  if (!order.empty()) {
    std::vector<int> place(order.size());  // an element's place in the scene's order
    for (std::size_t k = 0; k < order.size(); ++k) place[order[k]] = static_cast<int>(k);
    for (auto& p : f.springs) p.i = place[p.i], p.j = place[p.j];
    for (auto& p : f.forces) {
      p.i = place[p.i];
      if (p.kind != PairForce<D>::Kind::PlanarWall) p.j = place[p.j];
    }
  }
  f.time = sim.time(), f.dt = sim.scene().dt;
  f.threads = sim.threads();
  f.scene = &sim.scene();
  return f;
}

// One frame's writing at a time on a thread of its own: submit() waits for the previous
// frame (and passes on its error), then starts the next; wait() before anything reads the
// files (a checkpoint, the commit). The frames are written in order, so the files are
// the same bytes as when written in the run's own thread.
class FrameWriter {
 public:
  FrameWriter() = default;
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  ~FrameWriter() {
    if (thread_.joinable()) thread_.join();  // an error here is the run's error already
  }
  void submit(std::function<void()> job) {
    wait();
    thread_ = std::thread([this, job = std::move(job)] {
      try {
        job();
      } catch (...) {
        error_ = std::current_exception();
      }
    });
  }
  void wait() {
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  std::thread thread_;
  std::exception_ptr error_;
};

}  // namespace edem
