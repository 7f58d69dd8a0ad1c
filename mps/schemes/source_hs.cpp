// Higher-order source terms of Khayyer & Gotoh: the time derivative of the number density instead of its
// deviation, so that position noise is not turned into pressure noise.
//   HS  (Khayyer & Gotoh 2009, Coastal Eng. 56):  b_i = (rho_ref / dt) D_i,  D_i = (1/n0) Dn_i/Dt = -div u,
//       Dn_i/Dt = sum_j (dw/dr) (r_ij . u_ij) / r_ij = -sum_j (re / r_ij^3) (r_ij . u_ij)   (w = re/r - 1),
//       r_ij = r_j - r_i, u_ij = u_j - u_i at x*, u* (walls and dummies at rest).
//       The 1/n0 is Khayyer & Gotoh's: on the lattice at re = 2.1 l0 it makes D 1.42 times the divergence of a
//       linear velocity field (tests/unit/improved_schemes_test.cpp); we keep the published constant.
//   HS + ECS (Khayyer & Gotoh 2011, J. Comput. Phys. 230): adds the error-compensating source
//       rho_ref [ |e_i| (1/(n0 dt)) Dn_i/Dt + |dt Dn_i/Dt / n0| (n*_i - n0) / (n0 dt^2) ],  e_i = (n*_i - n0)/n0,
//       which pulls the density back to n0 in proportion to how far it has drifted and how fast it changes.
//   "hs_lattice", "hs_ecs_lattice": the same with the constant 1/n0 replaced by the lattice normalisation
//       1 / sum_j re x_j^2 / r_j^3 over the initial lattice (as the HL Laplacian is normalised), so that D = -div u
//       exactly for a linear velocity field on the lattice. Why: with 1/n0 the pressure of a plunging collapse is
//       1.42 times too high and the minimum-pressure gradient throws near-surface pairs apart, creating energy
//       (energy audit of the dam break, docs/results.md).
// b > 0 for a compressing particle, the sign of the standard PND source (mps/schemes/source_pnd.cpp).
#include <fmt/format.h>

#include <cmath>

#include "mps/kernel.hpp"
#include "mps/operators.hpp"
#include "mps/pressure_source.hpp"

namespace mpsv::mps {
namespace {

class HigherOrderSource : public PressureSource {
 public:
  HigherOrderSource(const Scene& s, bool compensate, bool lattice_normalised = false)
      : rho0_(s.water.density), compensate_(compensate), lattice_normalised_(lattice_normalised) {
    // On the square lattice sum_j re x_j^2 / r_j^3 = (1/2) sum_j re / r_j (x and y are alike), the sum the HL
    // Laplacian is normalised with.
    if (lattice_normalised_)
      lattice_scale_ = 2.0 / latticeConstants(s.mps.l0, s.mps.re_density * s.mps.l0).sum_re_over_r;
  }
  void compute(const StepContext& ctx, std::vector<double>& b) const override {
    const Particles& p = ctx.particles;
    const double re = ctx.kernel.re_n, n0 = ctx.kernel.n0, dt = ctx.dt;
    b.resize(p.size());
    const auto n = static_cast<long>(p.size());
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(0, n)) {
      double dndt = 0.0;
      for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
        const double r = nb.r;
        if (r >= re || r <= 0.0) continue;
        const double ru = (p.vx[nb.j] - p.vx[i]) * nb.dx + (p.vy[nb.j] - p.vy[i]) * nb.dy;
        dndt -= re * ru / (r * r * r);
      }
      const double rate = lattice_normalised_ ? dndt * lattice_scale_ : dndt / n0;  // (1/n0) Dn/Dt or -div u
      double value = rho0_ * rate / dt;
      if (compensate_) {
        const double e = (p.n[i] - n0) / n0;
        value += rho0_ * (std::abs(e) * rate / dt + std::abs(dt * rate) * e / (dt * dt));
      }
      b[i] = value;
    }
  }
  std::string describe() const override {
    const std::string norm = lattice_normalised_ ? ", constant normalised on the lattice" : "";
    return compensate_
               ? "higher-order source (Khayyer & Gotoh 2009) + error-compensating source (Khayyer & Gotoh 2011)" + norm
               : "higher-order source rho/(n0 dt) Dn/Dt (Khayyer & Gotoh 2009)" + norm;
  }

 private:
  double rho0_;
  bool compensate_;
  bool lattice_normalised_;
  double lattice_scale_ = 0.0;  // 1 / sum_j re x_j^2 / r_j^3 on the lattice (lattice_normalised_ only)
};

class Hs final : public HigherOrderSource {
 public:
  explicit Hs(const Scene& s) : HigherOrderSource(s, false) {}
};
class HsEcs final : public HigherOrderSource {
 public:
  explicit HsEcs(const Scene& s) : HigherOrderSource(s, true) {}
};

class HsLattice final : public HigherOrderSource {
 public:
  explicit HsLattice(const Scene& s) : HigherOrderSource(s, false, true) {}
};
class HsEcsLattice final : public HigherOrderSource {
 public:
  explicit HsEcsLattice(const Scene& s) : HigherOrderSource(s, true, true) {}
};

}  // namespace
MPSV_REGISTER_PRESSURE_SOURCE(Hs, "hs", "higher-order source, the time derivative of n (Khayyer & Gotoh 2009)");
MPSV_REGISTER_PRESSURE_SOURCE(HsLattice, "hs_lattice", "HS with its constant normalised on the initial lattice");
MPSV_REGISTER_PRESSURE_SOURCE(HsEcsLattice, "hs_ecs_lattice",
                              "HS + ECS with its constant normalised on the initial lattice");
MPSV_REGISTER_PRESSURE_SOURCE(HsEcs, "hs_ecs", "HS with error-compensating source (Khayyer & Gotoh 2011)");
}  // namespace mpsv::mps
