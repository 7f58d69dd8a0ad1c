// The free surface half a spacing outside the surface particles ("half_spacing_out"): a particle stands for the
// area l0^2 around its centre, so the water of a flat surface ends l0/2 above the top row's centres, and that is
// where p = 0 belongs. With p = 0 at the centres (the standard condition) the whole field is short of
// rho |a_n| l0/2: in still water the bottom row carries rho g (h - l0) instead of rho g (h - l0/2), and the
// column of a dam break is driven by a head l0/2 too low (docs/results.md).
// For a fluid surface particle j with outward unit normal n_j (from the number-density gradient, over every
// non-dummy neighbour within re_n), the surface is the line at l0/2 beyond j along n_j; the pair from the unknown
// i through j (unit vector e, cos = e . n_j) meets it at the distance r_ij + d from i, d = (l0/2) / cos, so
// share_ij = r_ij / (r_ij + d). For pairs flatter than 60 degrees to the surface d is capped at l0 (the line is
// known near j only). Where the extrapolation does not apply the condition is the standard one (d = 0, p = 0 at
// j): for cos <= 0 (the pair runs from outside j's surface into the fluid), for a surface particle without a
// clear normal (|sum| < 5 % of n0: a lone particle, a thin sheet) and for wall particles on the surface (dry
// walls: the fluid's edge is not beyond them).
// Why the row rule (extrapolatesRow): without it a particle compressed among surface particles in a splash takes a
// pressure 1/share times the standard one and its neighbours' filled pressures throw it past the speed bound;
// extrapolating also for cos <= 0 and without a normal throws jets over the walls (dam-break sloshing).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mps/surface_condition.hpp"

namespace mpsv::mps {
namespace {

class SurfaceHalfSpacingOut final : public SurfaceCondition {
 public:
  explicit SurfaceHalfSpacingOut(const Scene& s) : half_(0.5 * s.mps.l0) {}

  void prepare(const Particles& p, const NeighbourList& nl, const KernelSet& k) override {
    const auto n = static_cast<long>(p.size());
    nx_.assign(p.size(), 0.0);
    ny_.assign(p.size(), 0.0);
    const double clear = 0.05 * k.n0;
#pragma omp parallel
    for (const long j : nl.rowsOfThisThread(static_cast<long>(p.firstFluid()), n)) {
      if (!p.surface[j]) continue;
      double sx = 0.0, sy = 0.0;
      for (const Neighbour& nb : nl.within(j, k.re_n)) {
        if (nb.r >= k.re_n || nb.r <= 0.0) continue;
        const double w = weight(nb.r, k.re_n) / nb.r;
        sx -= w * nb.dx;  // away from the neighbours
        sy -= w * nb.dy;
      }
      const double norm = std::hypot(sx, sy);
      if (norm < clear) continue;  // no clear normal: the standard condition at j
      nx_[j] = sx / norm;
      ny_[j] = sy / norm;
    }
  }

  double share(const Particles& p, int j, double ex, double ey, double r) const override {
    if (p.kind[j] != Kind::Fluid) return 1.0;        // a dry wall: p = 0 at its centre
    if (nx_[j] == 0.0 && ny_[j] == 0.0) return 1.0;  // no clear normal
    const double cosine = ex * nx_[j] + ey * ny_[j];
    if (cosine <= 0.0) return 1.0;
    return r / (r + half_ / std::max(cosine, 0.5));  // the planar distance, at most l0
  }
  bool extrapolates() const override { return true; }
  // A particle whose coupling goes mostly to surface neighbours is itself at the surface (a splash, a thin
  // jet): its surface neighbours lie on every side, no line l0/2 beyond them bounds the water, and the standard
  // condition applies. Below a flat surface the first interior row sends 30 % of its coupling to the surface row.
  bool extrapolatesRow(double dirichlet, double coupling) const override { return dirichlet <= 0.5 * coupling; }
  std::string describe() const override {
    return fmt::format(
        "p = 0 on the surface l0/2 = {:.4g} m outside the surface particles (ghost-fluid "
        "extrapolation along each pair, normals from the number-density gradient)",
        half_);
  }

 private:
  double half_;
  std::vector<double> nx_, ny_;  // outward unit normal of each fluid surface particle (0, 0: none)
};

}  // namespace
MPSV_REGISTER_SURFACE_CONDITION(SurfaceHalfSpacingOut, "half_spacing_out",
                                "p = 0 half a spacing outside the surface particles (ghost-fluid extrapolation)");
}  // namespace mpsv::mps
