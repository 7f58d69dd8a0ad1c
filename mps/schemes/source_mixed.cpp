// Mixed source term (Tanaka & Masunaga 2010): the velocity divergence of the predicted field, which removes
// the divergence without converting position noise into velocity, plus a small PND term that keeps the
// density from drifting:
//   b_i = -rho_ref <div u*>_i / dt + relax rho_ref (n*_i - n0) / (n0 dt^2),
// <div u>_i = (d/n0) sum_j (u_j - u_i).(r_j - r_i) / r_ij^2 w(r_ij) over all neighbours (walls and dummies
// have u = 0).
#include <fmt/format.h>

#include "mps/kernel.hpp"
#include "mps/operators.hpp"
#include "mps/pressure_source.hpp"

namespace mpsv::mps {
namespace {

class MixedSource final : public PressureSource {
 public:
  MixedSource(const Scene& s, const SettingValues& v) : relax_(v.number("relaxation")), rho0_(s.water.density) {}
  static std::vector<SettingSpec> declaredSettings() {
    return {SettingSpec::number("relaxation", "the relaxation of the source's PND term")
                .range(0.0, 1.0)
                .above(0.0)
                .byDefault(0.2)};
  }
  void compute(const StepContext& ctx, std::vector<double>& b) const override {
    const Particles& p = ctx.particles;
    const KernelSet& k = ctx.kernel;
    const double dt = ctx.dt, f = relax_ * rho0_ / (k.n0 * dt * dt);
    b.resize(p.size());
    const auto n = static_cast<long>(p.size());
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(0, n)) {
      double div = 0.0;
      for (const Neighbour& nb : ctx.neighbours.within(i, k.re_n)) {
        if (nb.r >= k.re_n) continue;
        const double du = (p.vx[nb.j] - p.vx[i]) * nb.dx + (p.vy[nb.j] - p.vy[i]) * nb.dy;
        div += du * weight(nb.r, k.re_n) / (nb.r * nb.r);
      }
      div *= kDim / k.n0;
      b[i] = -rho0_ * div / dt + f * (p.n[i] - k.n0);
    }
  }
  std::string describe() const override {
    return fmt::format("mixed source -rho div(u*)/dt + relax rho (n* - n0)/(n0 dt^2), relax = {}", relax_);
  }

 private:
  double relax_, rho0_;
};

}  // namespace
MPSV_REGISTER_PRESSURE_SOURCE(MixedSource, "mixed",
                              "velocity-divergence source plus a small PND term (Tanaka & Masunaga 2010)");
}  // namespace mpsv::mps
