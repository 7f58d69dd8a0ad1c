// Own-pressure gradient with dynamic stabilisation ("own_ds"):
//   <grad p>_i = (d/n0) sum_j (p_j - p_i) / r_ij^2 (r_j - r_i) w(r_ij)                       (1)
//              + (d/n0) sum_{j: r_ij < d_A} dP_ij / r_ij^2 (r_j - r_i) w(r_ij),               (2)
//   dP_ij = rho_ij ((d_A - r_ij) / dt)^2,  rho_ij = 2 rho_i rho_j / (rho_i + rho_j) (rho_i for a fixed j),
//   d_A = l0.
// Why: the minimum reference of the standard gradient (mps/schemes/gradient_min.cpp) adds a background
// repulsion of about 2 rho g l0 per particle in still water; on the square lattice a repulsion between all
// neighbours makes alternating column and row sliding grow (about sqrt(0.875 g / l0)), and no PPE source term
// sees that mode. Referencing the particle's own pressure, (1), is exact for a linear field on the lattice and,
// to first order, blind to the sliding modes (the shifted left and right neighbours cancel), so the lattice is
// neutral; but (1) alone has no repulsion between close pairs and particles cluster (Khayyer & Gotoh 2011).
// (2) is the dynamic stabilisation of Tsuruta, Khayyer & Gotoh (2013, Comput. Fluids 82, 158-164): a
// repulsion only between pairs closer than d_A, written as a pressure difference of the size rho du^2 with
// du = (d_A - r_ij)/dt the relative speed that would restore the distance d_A in one step. It is symmetric in
// i and j, so a fluid-fluid pair conserves momentum; it vanishes on the perfect lattice and is of second order
// in a small perturbation, so it does not disturb still water. Term (1) sums over pressure-carrying partners
// (fluid and wall particles), term (2) over every neighbour (a fluid particle pushed into the dummy layers is
// pushed back as well). Our form of dP_ij (a quadratic in the overlap, d_A = l0) follows the paper's idea; its
// exact constants are ours.
//
// "corrected_ds_wet" is "corrected_ds" whose pressure partners are the fluid and the wetted wall particles only:
// a wall particle on the free surface (n* < beta n0) is dry, in the air above the water or beside a thin film,
// and its Dirichlet p = 0 is not a pressure of the fluid next to it. Why: in still water the surface condition sits
// at the centres of the top fluid row, so the linear hydrostatic field is 0 there and -rho g l0 one row higher; the
// side-wall particle one row above the water reads 0, more than the field, and the corrective matrix turns that
// into a push down and away from the wall on the corner particle. Leaving dry walls out keeps a linear field exact
// at the corner (the corrective matrix fills the one-sided neighbourhood; tests/scene/hydrostatic_test.cpp).
//
// "corrected_ds_fluid" takes the fluid particles alone as pressure partners (the dynamic stabilisation still acts
// on every neighbour, so walls keep repelling closer than d_A). Why: the wall row's PPE source (the divergence of u*
// against the fixed wall) and its Laplacian (one-sided: dummies carry no pressure) share the wall's reaction between
// the wall row and the first fluid row in a different ratio from the one a linear field needs, so the solved
// pressure zig-zags next to the bed. With the wall row as a partner the first fluid rows feel the fixed wall lattice
// through it and the rows near the bed slide; with fluid partners only the gradient is blind to where the wall
// lattice lies (still-water tank, docs/results.md). The fluid's own field still holds it up: the corrective matrix
// makes the one-sided gradient exact for a linear field.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mps/operators.hpp"
#include "mps/pressure_gradient.hpp"

namespace mpsv::mps {
namespace {

class OwnReferenceStabilisedGradient : public PressureGradient {
 public:
  // Which pressure-carrying neighbours are partners of term (1).
  enum class Partners { All, WetWalls, FluidOnly };
  OwnReferenceStabilisedGradient(const Scene& s, bool corrected, Partners partners = Partners::All)
      : d_a_(s.mps.l0), rho0_(s.water.density), corrected_(corrected), partners_(partners) {}
  void compute(const StepContext& ctx, std::vector<double>& gx, std::vector<double>& gy) const override {
    const Particles& p = ctx.particles;
    const NeighbourList& nl = ctx.neighbours;
    const double re = ctx.kernel.re_n, c = kDim / ctx.kernel.n0, inv_dt2 = 1.0 / (ctx.dt * ctx.dt);
    const auto n = static_cast<long>(p.size());
    const std::vector<double>* density = ctx.particle_density;  // null: one density (no multi_density effect)
    gx.assign(p.size(), 0.0);
    gy.assign(p.size(), 0.0);
#pragma omp parallel
    for (const long i : nl.rowsOfThisThread(static_cast<long>(p.firstFluid()), n)) {
      double sx = 0.0, sy = 0.0, tx = 0.0, ty = 0.0, mxx = 0.0, mxy = 0.0, myy = 0.0;
      for (const Neighbour& nb : nl.within(i, re)) {
        const double r = nb.r;
        if (r >= re || r <= 0.0) continue;
        const int j = nb.j;
        const double wr2 = weight(r, re) / (r * r);
        if (isPartner(p, j)) {
          const double f = (p.p[j] - p.p[i]) * wr2;
          sx += f * nb.dx;
          sy += f * nb.dy;
          mxx += wr2 * nb.dx * nb.dx;
          mxy += wr2 * nb.dx * nb.dy;
          myy += wr2 * nb.dy * nb.dy;
        }
        if (r < d_a_) {
          double rho = rho0_;
          if (density) {
            const double ri = (*density)[i], rj = (*density)[j];
            rho = p.kind[j] == Kind::Fluid ? 2.0 * ri * rj / (ri + rj) : ri;
          }
          const double f = rho * (d_a_ - r) * (d_a_ - r) * inv_dt2 * wr2;
          tx += f * nb.dx;
          ty += f * nb.dy;
        }
      }
      double ox = c * sx, oy = c * sy;
      if (corrected_) {
        // M = (1/n0) sum w r r^T / r^2 is I/d on the full lattice; C = M^-1 where M is well conditioned.
        const double n0 = ctx.kernel.n0;
        mxx /= n0, mxy /= n0, myy /= n0;
        const double tr = mxx + myy, det = mxx * myy - mxy * mxy;
        const double lmin = 0.5 * tr - std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
        if (lmin > kMinEigen) {
          const double ax = sx / n0, ay = sy / n0;
          ox = (myy * ax - mxy * ay) / det;
          oy = (mxx * ay - mxy * ax) / det;
        }
      }
      gx[i] = ox + c * tx;
      gy[i] = oy + c * ty;
    }
  }
  std::string describe() const override {
    return fmt::format(
        "{}own-pressure gradient{} + dynamic stabilisation (Tsuruta, Khayyer & Gotoh 2013) below d_A = "
        "{:.4g} m",
        corrected_ ? "corrective-matrix (Khayyer & Gotoh 2011) " : "",
        partners_ == Partners::WetWalls    ? " (partners: fluid and wetted walls; walls on the surface are dry)"
        : partners_ == Partners::FluidOnly ? " (partners: fluid only)"
                                           : "",
        d_a_);
  }

 private:
  // Below this smallest eigenvalue of M (lattice value 1/d = 0.5) the neighbourhood is too one-sided to invert
  // (splashes, isolated particles): the uncorrected form is used there.
  static constexpr double kMinEigen = 0.1;
  bool isPartner(const Particles& p, int j) const {
    if (!p.carriesPressure(j)) return false;
    switch (partners_) {
      case Partners::WetWalls:
        return !(p.kind[j] == Kind::Wall && p.surface[j]);  // a dry wall is no partner
      case Partners::FluidOnly:
        return p.kind[j] == Kind::Fluid;
      case Partners::All:
        break;
    }
    return true;
  }
  double d_a_, rho0_;
  bool corrected_;
  Partners partners_;
};

class OwnDs final : public OwnReferenceStabilisedGradient {
 public:
  explicit OwnDs(const Scene& s) : OwnReferenceStabilisedGradient(s, false) {}
};
class CorrectedDs final : public OwnReferenceStabilisedGradient {
 public:
  explicit CorrectedDs(const Scene& s) : OwnReferenceStabilisedGradient(s, true) {}
};

class CorrectedDsWet final : public OwnReferenceStabilisedGradient {
 public:
  explicit CorrectedDsWet(const Scene& s) : OwnReferenceStabilisedGradient(s, true, Partners::WetWalls) {}
};

class CorrectedDsFluid final : public OwnReferenceStabilisedGradient {
 public:
  explicit CorrectedDsFluid(const Scene& s) : OwnReferenceStabilisedGradient(s, true, Partners::FluidOnly) {}
};

}  // namespace
MPSV_REGISTER_PRESSURE_GRADIENT(OwnDs, "own_ds",
                                "own-pressure gradient with dynamic stabilisation (Tsuruta, Khayyer & Gotoh 2013)");
MPSV_REGISTER_PRESSURE_GRADIENT(CorrectedDs, "corrected_ds",
                                "the own_ds gradient with the first-order correction matrix");
MPSV_REGISTER_PRESSURE_GRADIENT(CorrectedDsWet, "corrected_ds_wet",
                                "the corrected_ds gradient with wet walls only as pressure partners");
MPSV_REGISTER_PRESSURE_GRADIENT(CorrectedDsFluid, "corrected_ds_fluid",
                                "the corrected_ds gradient with the fluid only as pressure partners");
}  // namespace mpsv::mps
