// The standard MPS pressure gradient (Koshizuka & Oka 1996):
//   <grad p>_i = (d/n0) sum_j (p_j - p^_i) / r_ij^2 (r_j - r_i) w(r_ij),  p^_i = min of p over i and its partners
// within re. Always repulsive between particles (keeps them apart without any other term), but in still water
// the minimum adds a background repulsion of about 2 rho g l0 per particle, which makes the square lattice
// unstable to alternating column/row sliding (tests/scene/hydrostatic_test.cpp).
#include <fmt/format.h>

#include "mps/operators.hpp"
#include "mps/pressure_gradient.hpp"

namespace mpsv::mps {
namespace {

class MinimumReferenceGradient final : public PressureGradient {
 public:
  explicit MinimumReferenceGradient(const Scene&) {}
  void compute(const StepContext& ctx, std::vector<double>& gx, std::vector<double>& gy) const override {
    const Particles& p = ctx.particles;
    const auto n = static_cast<long>(p.size());
    gx.assign(p.size(), 0.0);
    gy.assign(p.size(), 0.0);
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(static_cast<long>(p.firstFluid()), n)) {
      const Grad g =
          gradientAt(i, p, ctx.neighbours, p.p, ctx.kernel.re_n, ctx.kernel.n0, Partners::PressureCarrying, true);
      gx[i] = g.x;
      gy[i] = g.y;
    }
  }
  std::string describe() const override { return "minimum-pressure gradient (Koshizuka & Oka 1996)"; }
};

}  // namespace
MPSV_REGISTER_PRESSURE_GRADIENT(MinimumReferenceGradient, "min",
                                "standard gradient against the minimum neighbour pressure (Koshizuka & Oka 1996)");
}  // namespace mpsv::mps
