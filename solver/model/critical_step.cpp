#include "model/critical_step.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <set>
#include <tuple>
#include <type_traits>
#include <utility>

#include "core/grid.hpp"
#include "model/contact_table.hpp"
#include "model/laws/contact/element_spring.hpp"
#include "model/planar_wall.hpp"
#include "model/setup.hpp"

namespace edem {

namespace {

using law::PairScale;

// The scene's contact law's modes for materials a and b at a pair's scale, with each pair
// of materials' coefficients made once (Tsuji's dashpot solves for its coefficient).
template <int D>
class ContactStiffness {
 public:
  explicit ContactStiffness(const Scene<D>& scene) : scene_(scene), nm_(scene.materials.size()) {
    with_contact_model(scene.contact_law, [&](auto model) {
      using M = typename decltype(model)::type;
      // The pair loops' table (its pairs: a planar wall's own friction moves no mode).
      of_ = [coefs = ContactTable<M, D>(scene).pairs](std::size_t a, std::size_t b, std::size_t nm,
                                                      const PairScale& p) {
        return M::stiffness(coefs[a * nm + b], p);
      };
    });
  }
  PairStiffness operator()(std::size_t a, std::size_t b, const PairScale& p) const {
    return of_(a, b, nm_, p);
  }
  // At the scale of elements of radius ri and rj (rj = infinity: a planar wall), at the
  // largest overlap the scene expects.
  PairScale scale(double ri, double rj) const {
    PairScale p;
    p.r_eff = std::isinf(rj) ? ri : reduced_radius(ri, rj);
    p.overlap = scene_.contact_law.expected_overlap * std::min(ri, rj);
    return p;
  }

 private:
  const Scene<D>& scene_;
  std::size_t nm_;
  std::function<PairStiffness(std::size_t, std::size_t, std::size_t, const PairScale&)> of_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();
// The modes a term of the assembled system belongs to, for naming the one that limits.
constexpr int kOtherMode = 0, kRollingMode = 1, kTwistingMode = 2;

// The stiffest spring on the lightest mobile element, for a pair of such elements:
// normal modes see 1/m + 1/m, tangential modes also the two rotations (r^2 / I each),
// the rotational spring 1/I + 1/I. A bonded pair in contact has its element-spring and
// its pore-spring in parallel, so their stiffnesses (and dashpots) add.
template <int D>
CriticalStep pair_estimate(const Scene<D>& scene) {
  CriticalStep out;
  double m = std::numeric_limits<double>::infinity(), r = 0;
  for (const auto& e : scene.elements) {
    if (e.wall) continue;
    const double me = Dim<D>::mass(scene.materials[e.material].rho, e.r);
    if (me < m) m = me, r = e.r;
  }
  if (!std::isfinite(m)) return out;
  out.lightest_mass = m;
  const double I = Dim<D>::inertia(m, r);

  struct Stiffest {
    double k = 0, eta = 0;
    std::string name;
  } contact_n, contact_t, contact_r, contact_w, pore_n, pore_t, pore_r;
  auto keep = [](Stiffest& s, double k, double eta, const std::string& name) {
    if (k > s.k || (k == s.k && eta > s.eta)) s = {k, eta, name};
  };
  // Two lightest elements in contact (R* = r / 2, m* = m / 2), and one on a planar wall
  // (R* = r, m* = m): the normal and tangential modes at the pair's scale (the stiffer
  // per inverse mass); the rolling and twisting modes at both, kept as k / I and eta / I
  // times the pair's inverse inertia in units of 1 / I (2 for a pair, 1 on a wall).
  const ContactStiffness<D> contact(scene);
  PairScale pair = contact.scale(r, r), wall = contact.scale(r, kInf);
  pair.m_eff = 0.5 * m, pair.i_roll = 0.5 * (I + m * r * r);
  wall.m_eff = m, wall.i_roll = I + m * r * r;
  for (std::size_t a = 0; a < scene.materials.size(); ++a)
    for (std::size_t b = 0; b < scene.materials.size(); ++b) {
      const auto &ma = scene.materials[a], &mb = scene.materials[b];
      const PairStiffness law = contact(a, b, pair), on_wall = contact(a, b, wall);
      const std::string name = ma.name == mb.name ? ma.name : ma.name + "/" + mb.name;
      keep(contact_n, law.normal.k, law.normal.c, "element-spring " + name);
      keep(contact_t, law.shear.k, law.shear.c, "element-spring " + name);
      keep(contact_r, 2 * law.rotation.k, 2 * law.rotation.c, "element-spring " + name);
      keep(contact_r, on_wall.rotation.k, on_wall.rotation.c, "element-spring " + name);
      keep(contact_w, 2 * law.twist.k, 2 * law.twist.c, "element-spring " + name);
      keep(contact_w, on_wall.twist.k, on_wall.twist.c, "element-spring " + name);
    }
  if (!scene.pore_spring_rules.empty())
    for (const auto& p : scene.pore_spring_sets) {
      const PairStiffness law = pore_spring_stiffness<D>(p, r, r);
      keep(pore_n, law.normal.k, law.normal.c, "pore-spring " + p.name);
      keep(pore_t, law.shear.k, law.shear.c, "pore-spring " + p.name);
      // The stiffer of the rotations' modes (3-D: bending or twisting; both with eta_pr).
      keep(pore_r, std::max(law.rotation.k, law.twist.k), law.rotation.c, "pore-spring " + p.name);
    }
  auto consider = [&](const Stiffest& c, const Stiffest& p, double inv, const char* mode) {
    const double dt = oscillator_critical_dt(c.k + p.k, inv, c.eta + p.eta);
    if (dt < out.dt) {
      std::string by = c.name;
      if (p.k > 0) by += (by.empty() ? "" : " + ") + p.name;
      out.dt = dt, out.limited_by = std::string(mode) + ": " + by;
    }
  };
  consider(contact_n, pore_n, 2 / m, "normal");
  consider(contact_t, pore_t, 2 / m + 2 * r * r / I, "tangential");
  consider(Stiffest{}, pore_r, 2 / I, "rotational");
  consider(contact_r, Stiffest{}, 1 / I, "rolling");
  consider(contact_w, Stiffest{}, 1 / I, "twisting");
  out.pair_dt = out.dt;
  return out;
}

// Degrees of freedom per element: x, y, rotation (2-D); x, y, z and three rotations (3-D).
template <int D>
constexpr int kDofs = D == 2 ? 3 : 6;

// The rank-one spring terms k g g^T (dashpot c g g^T) of one pair of elements i and j,
// f(dof, g, k, c, mode): normal along n; tangential along t with the lever arms (the
// common point's displacement t.(u_j - u_i) - li theta_i - lj theta_j in 2-D; in 3-D a
// turn theta moves it by theta x (l n), along t by theta.(n x t) l); rotational on the two
// rotations (3-D: bending across the line, twisting about it). A term's overall sign does
// not matter (k g g^T); the signs within it do, for the block bound and the dense one. An
// element-spring's (`contact`) moment modes are tagged rolling and twisting.
template <int D, class F>
void pair_spring_terms(F&& f, int i, int j, const Vec<D>& nv, double li, double lj,
                       const PairStiffness& law, bool contact) {
  constexpr int N = kDofs<D>;
  const int rolling = contact ? kRollingMode : kOtherMode;
  const int twisting = contact ? kTwistingMode : kOtherMode;
  const auto [kn, cn] = law.normal;
  const auto [ks, cs] = law.shear;
  std::array<int, 2 * N> dof{};
  for (int c = 0; c < N; ++c) dof[c] = N * i + c, dof[N + c] = N * j + c;
  if constexpr (D == 2) {
    const Vec<D> t(-nv.y(), nv.x());
    f(dof, std::array<double, 6>{-nv.x(), -nv.y(), 0, nv.x(), nv.y(), 0}, kn, cn, kOtherMode);
    f(dof, std::array<double, 6>{-t.x(), -t.y(), -li, t.x(), t.y(), -lj}, ks, cs, kOtherMode);
    if (law.rotational())
      f(dof, std::array<double, 6>{0, 0, -1, 0, 0, 1}, law.rotation.k, law.rotation.c, rolling);
  } else {
    auto g = [](const Vec<D>& a, const Vec<D>& b, const Vec<D>& c, const Vec<D>& d) {
      return std::array<double, 12>{a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                                    c.x(), c.y(), c.z(), d.x(), d.y(), d.z()};
    };
    const Vec<D> zero = Vec<D>::Zero();
    const Vec<D> t1 = nv.unitOrthogonal(), t2 = nv.cross(t1);
    f(dof, g(-nv, zero, nv, zero), kn, cn, kOtherMode);
    for (const Vec<D>& t : {t1, t2}) {
      const Vec<D> c = nv.cross(t);
      f(dof, g(-t, Vec<D>(-li * c), t, Vec<D>(-lj * c)), ks, cs, kOtherMode);
      if (law.rotational()) f(dof, g(zero, -t, zero, t), law.rotation.k, law.rotation.c, rolling);
    }
    if (law.twisting()) f(dof, g(zero, -nv, zero, nv), law.twist.k, law.twist.c, twisting);
  }
}

// The terms of element e's element-spring with a planar wall at distance d along nv: a
// pair's with the wall fixed (normal, shear with the lever arm d, and a contact law's
// moment modes on the element's rotation alone).
template <int D, class F>
void wall_spring_terms(F&& f, int e, const Vec<D>& nv, double d, const PairStiffness& law) {
  constexpr int N = kDofs<D>;
  const auto [kn, cn] = law.normal;
  const auto [ks, cs] = law.shear;
  std::array<int, N> dof{};
  for (int q = 0; q < N; ++q) dof[q] = N * e + q;
  if constexpr (D == 2) {
    const Vec<D> t(-nv.y(), nv.x());
    f(dof, std::array<double, 3>{nv.x(), nv.y(), 0}, kn, cn, kOtherMode);
    f(dof, std::array<double, 3>{t.x(), t.y(), -d}, ks, cs, kOtherMode);
    if (law.rotational())
      f(dof, std::array<double, 3>{0, 0, 1}, law.rotation.k, law.rotation.c, kRollingMode);
  } else {
    f(dof, std::array<double, 6>{nv.x(), nv.y(), nv.z(), 0, 0, 0}, kn, cn, kOtherMode);
    const Vec<D> t1 = nv.unitOrthogonal(), t2 = nv.cross(t1);
    for (const Vec<D>& t : {t1, t2}) {
      const Vec<D> r = -d * nv.cross(t);
      f(dof, std::array<double, 6>{t.x(), t.y(), t.z(), r.x(), r.y(), r.z()}, ks, cs, kOtherMode);
      if (law.rotational())
        f(dof, std::array<double, 6>{0, 0, 0, t.x(), t.y(), t.z()}, law.rotation.k, law.rotation.c,
          kRollingMode);
    }
    if (law.twisting())
      f(dof, std::array<double, 6>{0, 0, 0, nv.x(), nv.y(), nv.z()}, law.twist.k, law.twist.c,
        kTwistingMode);
  }
}

// Calls f(dof, g, k, c, mode) for each rank-one spring term k g g^T of the linearised
// system at set-up, dof the global degrees of freedom g is over (3 per element in 2-D: x,
// y, rotation): every intact pore-spring's normal, tangential and rotational parts and,
// with `contacts`, the element-springs of the pairs touching now (to round-off) and of the
// elements touching a planar wall. Returns the numbers of pore-springs and element-springs
// visited.
template <int D, class F>
std::pair<std::size_t, std::size_t> spring_terms(const Scene<D>& scene, const State<D>& s,
                                                 PoreSpringView<D> springs, bool contacts, F&& f) {
  std::size_t bonds = 0, touching = 0;
  const ContactStiffness<D> contact(scene);
  std::set<std::pair<int, int>> bonded_without_contact;
  for (const auto& p : springs) {
    if (!p.intact) continue;
    const auto& set = scene.pore_spring_sets[p.set];
    // The bond's line in the state given (at set-up, its rest direction).
    const Vec<D> n = (s.x[p.j] - s.x[p.i]).normalized();
    pair_spring_terms<D>(f, p.i, p.j, n, p.li0, p.lj0(), pore_spring_stiffness(set, p), false);
    ++bonds;
    if (!set.element_springs) bonded_without_contact.emplace(p.i, p.j);
  }
  if (!contacts || s.size() == 0) return {bonds, touching};
  const double touch = 1e-9 * *std::min_element(s.radius.begin(), s.radius.end());
  for (const auto& [i, j] : pairs_within(s, touch)) {
    if (bonded_without_contact.count({i, j})) continue;
    const Vec<D> dx = s.x[j] - s.x[i];
    const double d = dx.norm();
    if (d == 0) continue;
    PairScale p = contact.scale(s.radius[i], s.radius[j]);
    const auto in =
        pair_inertia<D>(zero_spin<D>(), zero_spin<D>(), s.radius[i], s.radius[j], s.inv_mass[i],
                        s.inv_mass[j], s.inv_inertia[i], s.inv_inertia[j]);
    p.m_eff = in.m_eff, p.i_roll = in.i_roll;
    const PairStiffness law = contact(s.material[i], s.material[j], p);
    const double li = 0.5 * (d + s.radius[i] - s.radius[j]);
    pair_spring_terms<D>(f, i, j, Vec<D>(dx / d), li, d - li, law, true);
    ++touching;
  }
  for (const auto& w : scene.planar_walls)
    for (std::size_t e = 0; e < s.size(); ++e) {
      if (s.wall[e]) continue;
      const double d = wall_distance(w, s.x[e]);
      if (d >= s.radius[e] + touch || d <= 0) continue;
      const bool plane = w.kind == PlanarWall<D>::Kind::Plane;
      const Vec<D> nv = plane ? w.normal : Vec<D>((s.x[e] - nearest_point(w, s.x[e])) / d);
      PairScale p = contact.scale(s.radius[e], kInf);
      const auto in = wall_inertia<D>(zero_spin<D>(), s.radius[e], s.inv_mass[e], s.inv_inertia[e]);
      p.m_eff = in.m_eff, p.i_roll = in.i_roll;
      wall_spring_terms<D>(f, static_cast<int>(e), nv, d, contact(w.material, s.material[e], p));
      ++touching;
    }
  return {bonds, touching};
}

// M^-1/2 per degree of freedom (x, y, rotation): 1 / sqrt(mass or inertia), 0 for wall
// elements, which never move.
template <int D>
std::vector<double> mass_scale(const State<D>& s) {
  constexpr int N = kDofs<D>;
  std::vector<double> scale(N * s.size(), 0.0);
  for (std::size_t e = 0; e < s.size(); ++e)
    for (int c = 0; c < N; ++c)
      scale[N * e + c] = std::sqrt(c < D ? s.inv_mass[e] : s.inv_inertia[e]);
  return scale;
}

// The block Gershgorin bound (Feingold & Varga 1962) of a symmetric matrix A assembled
// from rank-one spring terms k h h^T, in blocks of one element's degrees of freedom:
// every eigenvalue lies within sum_j ||A_ij||_2 of an eigenvalue of some diagonal block
// A_ii, so lambda_max <= max_i (lambda_max(A_ii) + sum_(j != i) ||A_ij||_2). A rotation
// of the scene turns each block (translations and rotations alike, 3-D) by R A R^T, which
// leaves both terms unchanged: unlike the scalar row sums, the bound does not depend on
// how a scene is oriented. It is exact for a chain; on the hexagonal lattice of normal
// springs it is 9 k / m against the bulk's 6 k / m (a step 0.82 of the exact one; the
// scalar row sums gave 9.46 k / m); bound() below tightens it with weights. A pair's
// off-diagonal block sums its terms (normal, tangential, rotational) before its norm is
// taken; a bonded pair's element-spring, visited later, is a second block whose norm
// adds (still a bound, by the triangle inequality).
template <int D>
class BlockGershgorin {
 public:
  static constexpr int N = kDofs<D>;
  using Block = Eigen::Matrix<double, N, N>;
  explicit BlockGershgorin(std::size_t elements) : diag_(elements, Block::Zero()) {}

  // A term k h h^T, h over the dofs of one element (N) or of a pair (2 N, element i's
  // first): its diagonal blocks go straight in; a pair's off-diagonal block collects until
  // the next pair's term comes.
  template <std::size_t M>
  void add(const std::array<int, M>& dof, const std::array<double, M>& h, double k) {
    if (k == 0) return;
    const int i = dof[0] / N;
    Eigen::Map<const Eigen::Matrix<double, N, 1>> hi(h.data());
    diag_[i].noalias() += k * hi * hi.transpose();
    if constexpr (M == 2 * N) {
      const int j = dof[N] / N;
      Eigen::Map<const Eigen::Matrix<double, N, 1>> hj(h.data() + N);
      diag_[j].noalias() += k * hj * hj.transpose();
      if (i != pair_i_ || j != pair_j_) flush(), pair_i_ = i, pair_j_ = j;
      pair_.noalias() += k * hi * hj.transpose();
    }
  }
  // Each element's row of the bound, and the bound: lambda_max <= rho(N) <= max_i
  // (N w)_i / w_i for any w > 0 (Collatz-Wielandt), N the matrix of block norms (N_ii =
  // lambda_max(A_ii), N_ij = ||A_ij||_2; lambda_max(A) <= rho(N) since x^T A x <= y^T N
  // y with y_i = ||x_i||). w = 1 is the block Gershgorin bound; a few power iterations
  // w <- N w move w toward N's Perron vector and the bound down toward rho(N), which
  // helps where elements differ (polydisperse packings, walls).
  struct Result {
    double lambda = 0;
    std::size_t element = 0;  // whose row sets it
  };
  Result bound(int iterations) {
    flush();
    const std::size_t n = diag_.size();
    std::vector<double> self(n);
    for (std::size_t e = 0; e < n; ++e) self[e] = largest_eigenvalue(diag_[e]);
    std::vector<double> w(n, 1.0), y(n);
    Result best{std::numeric_limits<double>::infinity(), 0};
    int stalled = 0;
    for (int it = 0; it <= iterations; ++it) {
      for (std::size_t e = 0; e < n; ++e) y[e] = self[e] * w[e];
      for (const auto& p : pairs_) y[p.i] += p.norm * w[p.j], y[p.j] += p.norm * w[p.i];
      Result r;
      double top = 0;
      for (std::size_t e = 0; e < n; ++e) {
        top = std::max(top, y[e]);
        if (y[e] > 0 && y[e] > r.lambda * w[e]) r = {y[e] / w[e], e};
      }
      if (top == 0) return {0, 0};
      // Done when three iterations in a row no longer lower the bound (a uniform
      // lattice's is its interior's from the start: four passes).
      stalled = r.lambda >= best.lambda * (1 - 1e-6) ? stalled + 1 : 0;
      if (r.lambda < best.lambda) best = r;
      if (stalled == 3) break;
      // The next w, kept positive (a row with no terms has y = 0: any w is fine there).
      for (std::size_t e = 0; e < n; ++e) w[e] = std::max(y[e] / top, 1e-6);
    }
    // Round-off in the sums: the bound is kept a bound.
    best.lambda *= 1 + 1e-12;
    return best;
  }

 private:
  static double largest_eigenvalue(const Block& a) {
    if (a.isZero(0)) return 0;
    if constexpr (N == 3) {
      Eigen::SelfAdjointEigenSolver<Block> eig;
      eig.computeDirect(a, Eigen::EigenvaluesOnly);
      // computeDirect's closed form is accurate to a few ulps of the largest eigenvalue;
      // the margin keeps the bound a bound.
      return eig.eigenvalues().maxCoeff() * (1 + 1e-12);
    } else {
      const Eigen::SelfAdjointEigenSolver<Block> eig(a, Eigen::EigenvaluesOnly);
      return eig.eigenvalues().maxCoeff() * (1 + 1e-12);
    }
  }
  void flush() {
    if (pair_i_ >= 0 && !pair_.isZero(0)) {
      // ||B||_2 = sqrt(lambda_max(B^T B)).
      pairs_.push_back(
          {pair_i_, pair_j_, std::sqrt(largest_eigenvalue(pair_.transpose() * pair_))});
    }
    pair_.setZero();
    pair_i_ = pair_j_ = -1;
  }
  std::vector<Block, Eigen::aligned_allocator<Block>> diag_;
  struct PairNorm {
    int i, j;
    double norm;
  };
  std::vector<PairNorm> pairs_;
  Block pair_ = Block::Zero();
  int pair_i_ = -1, pair_j_ = -1;
};

// Power iterations of the bound (each a pass over the pairs).
constexpr int kBoundIterations = 20;

}  // namespace

template <int D>
CriticalStep critical_time_step(const Scene<D>& scene, const State<D>& s,
                                PoreSpringView<D> springs) {
  CriticalStep out = pair_estimate(scene);
  const std::size_t n = s.size();
  if (n == 0) return out;
  // The mass-scaled stiffness M^-1/2 K M^-1/2 and damping, h = M^-1/2 g (zero on wall
  // elements, which never move), each bounded by blocks.
  BlockGershgorin<D> stiffness(n), damping(n);
  // Each element's shares of the scalar row sums k |h_a| sum_b |h_b| from all terms and
  // from the element-springs' rolling and twisting modes: only to name the mode that
  // limits.
  constexpr int N = kDofs<D>;
  std::vector<double> share(n, 0.0), share_rolling(n, 0.0), share_twisting(n, 0.0);
  const auto scale = mass_scale(s);
  const auto [bonds, touching] = spring_terms(
      scene, s, springs, true, [&](const auto& dof, const auto& g, double k, double c, int mode) {
        constexpr std::size_t M = std::tuple_size_v<std::decay_t<decltype(dof)>>;
        std::array<double, M> h{};
        double sum = 0;
        for (std::size_t a = 0; a < M; ++a) {
          h[a] = g[a] * scale[dof[a]];
          sum += std::abs(h[a]);
        }
        stiffness.add(dof, h, k);
        damping.add(dof, h, c);
        for (std::size_t a = 0; a < M; ++a) {
          const double part = k * std::abs(h[a]) * sum;
          share[dof[a] / N] += part;
          if (mode == kRollingMode) share_rolling[dof[a] / N] += part;
          if (mode == kTwistingMode) share_twisting[dof[a] / N] += part;
        }
      });
  const auto k_bound = stiffness.bound(kBoundIterations);
  const double lambda_k = k_bound.lambda;
  const double lambda_c = damping.bound(kBoundIterations).lambda;
  if (lambda_k <= 0) {
    out.limited_by = "pair estimate, " + out.limited_by;
    return out;
  }
  out.assembled_dt = 2 / (std::sqrt(lambda_k + 0.25 * lambda_c * lambda_c) + 0.5 * lambda_c);
  if (out.assembled_dt < out.dt) {
    const auto e = k_bound.element;
    out.dt = out.assembled_dt;
    out.limited_by = "assembled system: block Gershgorin bound over " + std::to_string(bonds) +
                     " pore-springs and " + std::to_string(touching) +
                     " element-springs at set-up, largest block: element " +
                     std::to_string(s.id[e]);
    // Said when the contact law's moment modes make most of that element's terms.
    if (share_rolling[e] > 0.5 * share[e]) out.limited_by += " (element-spring rolling mode)";
    if (share_twisting[e] > 0.5 * share[e]) out.limited_by += " (element-spring twisting mode)";
  } else {
    out.limited_by = "pair estimate, " + out.limited_by;
  }
  return out;
}

template <int D>
double dense_critical_dt(const Scene<D>& scene, const State<D>& s, PoreSpringView<D> springs) {
  const auto m = static_cast<Eigen::Index>(kDofs<D> * s.size());
  const auto scale = mass_scale(s);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);  // M^-1/2 K M^-1/2
  spring_terms(scene, s, springs, true, [&](const auto& dof, const auto& g, double k, double, int) {
    for (std::size_t a = 0; a < dof.size(); ++a)
      for (std::size_t b = 0; b < dof.size(); ++b)
        A(dof[a], dof[b]) += k * g[a] * g[b] * scale[dof[a]] * scale[dof[b]];
  });
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  const double top = eig.eigenvalues().maxCoeff();
  return top > 0 ? 2 / std::sqrt(top) : std::numeric_limits<double>::infinity();
}

template <int D>
std::vector<int> floppy_modes(const Scene<D>& scene, const State<D>& s, PoreSpringView<D> springs,
                              const std::vector<int>& label_of, int labels, std::size_t max_size) {
  const auto& body_of = label_of;
  const int bodies = labels;
  std::vector<std::vector<int>> members(bodies);
  for (std::size_t e = 0; e < s.size(); ++e)
    if (body_of[e] >= 0) members[body_of[e]].push_back(static_cast<int>(e));
  // Local index of each element's degrees of freedom within its body.
  std::vector<int> local(s.size(), -1);
  std::vector<Eigen::MatrixXd> K(bodies);
  for (int b = 0; b < bodies; ++b) {
    if (members[b].size() > max_size) continue;
    for (std::size_t q = 0; q < members[b].size(); ++q) local[members[b][q]] = static_cast<int>(q);
    const auto m = static_cast<Eigen::Index>(kDofs<D> * members[b].size());
    K[b] = Eigen::MatrixXd::Zero(m, m);
  }
  // Bond terms only, in length-scaled coordinates (rotations times the element radius) so
  // that the eigenvalues share one unit. A term whose two elements carry different labels
  // (a bond between CDEs, or to a wall element) is left out: each group counts as free.
  constexpr int N = kDofs<D>;
  spring_terms(scene, s, springs, false,
               [&](const auto& dof, const auto& g, double k, double, int) {
                 const int e0 = dof[0] / N, e1 = dof[N] / N;
                 const int b = body_of[e0];
                 if (b < 0 || b != body_of[e1] || K[b].size() == 0 || k <= 0) return;
                 Eigen::Matrix<double, 2 * N, 1> v;
                 std::array<Eigen::Index, 2 * N> at{};
                 for (int a = 0; a < 2 * N; ++a) {
                   const int e = dof[a] / N, c = dof[a] % N;
                   v[a] = g[a] * (c >= D ? 1 / s.radius[e] : 1.0);
                   at[a] = N * local[e] + c;
                 }
                 for (int a = 0; a < 2 * N; ++a)
                   for (int c = 0; c < 2 * N; ++c) K[b](at[a], at[c]) += k * v[a] * v[c];
               });
  std::vector<int> out(bodies, -1);
  for (int b = 0; b < bodies; ++b) {
    if (K[b].size() == 0) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K[b], Eigen::EigenvaluesOnly);
    const auto& ev = eig.eigenvalues();
    const double tol = 1e-9 * std::max(ev.maxCoeff(), 1e-300);
    int zero = 0;
    for (Eigen::Index a = 0; a < ev.size(); ++a) zero += ev[a] < tol;
    out[b] = zero - (D == 2 ? 3 : 6);  // a free body's rigid motions
  }
  return out;
}

template <int D>
CriticalStep critical_time_step(const Scene<D>& scene) {
  const auto state = make_state<D>(scene);
  return critical_time_step(scene, state, make_pore_springs(scene, state));
}

template CriticalStep critical_time_step<2>(const Scene<2>&);
template CriticalStep critical_time_step<2>(const Scene<2>&, const State<2>&, PoreSpringView<2>);
template CriticalStep critical_time_step<3>(const Scene<3>&);
template CriticalStep critical_time_step<3>(const Scene<3>&, const State<3>&, PoreSpringView<3>);
template double dense_critical_dt<2>(const Scene<2>&, const State<2>&, PoreSpringView<2>);
template double dense_critical_dt<3>(const Scene<3>&, const State<3>&, PoreSpringView<3>);
template std::vector<int> floppy_modes<2>(const Scene<2>&, const State<2>&, PoreSpringView<2>,
                                          const std::vector<int>&, int, std::size_t);
template std::vector<int> floppy_modes<3>(const Scene<3>&, const State<3>&, PoreSpringView<3>,
                                          const std::vector<int>&, int, std::size_t);

}  // namespace edem
