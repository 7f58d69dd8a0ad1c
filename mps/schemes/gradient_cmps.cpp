// Corrected MPS gradient (CMPS, Khayyer & Gotoh 2008, Coastal Eng. 55):
//   <grad p>_i = (d/n0) sum_j ((p_i + p_j) - (p^_i + p^_j)) / r_ij^2 (r_j - r_i) w(r_ij),
// p^ the minimum pressure over a particle and its pressure-carrying partners. The pair term is antisymmetric,
// so a fluid-fluid pair exchanges equal and opposite momentum (the standard gradient does not), while the
// minimum reference keeps every pair repulsive like the standard model.
#include <algorithm>

#include "mps/kernel.hpp"
#include "mps/operators.hpp"
#include "mps/pressure_gradient.hpp"

namespace mpsv::mps {
namespace {

class CorrectedMpsGradient final : public PressureGradient {
 public:
  explicit CorrectedMpsGradient(const Scene&) {}
  void compute(const StepContext& ctx, std::vector<double>& gx, std::vector<double>& gy) const override {
    const Particles& p = ctx.particles;
    const NeighbourList& nl = ctx.neighbours;
    const double re = ctx.kernel.re_n, c = kDim / ctx.kernel.n0;
    const auto n = static_cast<long>(p.size());
    minimum_.assign(p.size(), 0.0);
#pragma omp parallel
    for (const long i : nl.rowsOfThisThread(0, n)) {
      if (!p.carriesPressure(i)) continue;
      double m = p.p[i];
      for (const Neighbour& nb : nl.within(i, re))
        if (nb.r < re && p.carriesPressure(nb.j)) m = std::min(m, p.p[nb.j]);
      minimum_[i] = m;
    }
    gx.assign(p.size(), 0.0);
    gy.assign(p.size(), 0.0);
#pragma omp parallel
    for (const long i : nl.rowsOfThisThread(static_cast<long>(p.firstFluid()), n)) {
      double sx = 0.0, sy = 0.0;
      for (const Neighbour& nb : nl.within(i, re)) {
        const int j = nb.j;
        if (nb.r >= re || nb.r <= 0.0 || !p.carriesPressure(j)) continue;
        const double f = (p.p[i] + p.p[j] - minimum_[i] - minimum_[j]) * weight(nb.r, re) / (nb.r * nb.r);
        sx += f * nb.dx;
        sy += f * nb.dy;
      }
      gx[i] = c * sx;
      gy[i] = c * sy;
    }
  }
  std::string describe() const override { return "CMPS antisymmetric gradient (Khayyer & Gotoh 2008)"; }

 private:
  mutable std::vector<double> minimum_;
};

}  // namespace
MPSV_REGISTER_PRESSURE_GRADIENT(CorrectedMpsGradient, "cmps",
                                "corrected MPS gradient, antisymmetric pair term (Khayyer & Gotoh 2008)");
}  // namespace mpsv::mps
