// Particle shifting after the projection: each fluid particle moves down the gradient of the particle
// concentration C = n / n0 by a Fickian step, so that the distribution stays near the lattice instead of forming
// the clusters and voids that turn into pressure noise (Lind et al. 2012, J. Comput. Phys. 231, 1499-1523;
// diffusion coefficient D = A l0 |u_i| dt of Skillen et al. 2013, Comput. Methods Appl. Mech. Eng. 265, 163-173):
//   dr_i = -D grad C_i,  grad C_i = (1/n0) sum_j w'(r_ij) (r_i - r_j) / r_ij,  w' = -re / r^2,  r_ij < re_n,
// at the positions after the projection (pairs from the neighbour list, wall and dummy particles included).
// Particles at or next to the free surface (a surface particle or one with n* < thin n0, or one with such a fluid
// neighbour) are not shifted: C falls there because the fluid ends, not because it is disordered. The number-density
// test holds whatever the surface criterion: under one that keeps thinned particles in the pressure solve, shifting
// them outward expands the fluid, which clipped pressures cannot pull back (docs/results.md). Lind et al. shift
// them along the surface instead; that diverged at the foot of the advancing front on the impact scene.
// Each shift is capped at max_shift l0, and a shift that would cross a wall line is dropped. The velocity follows
// the particle to first order, u_i += (dr_i . grad) u_i, with the MPS gradient of u (fixed particles at rest).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mps/effect.hpp"
#include "mps/operators.hpp"

namespace mpsv::mps {
namespace {

class ParticleShifting final : public Effect {
 public:
  ParticleShifting(const Scene& scene, const SettingValues& v)
      : coefficient_(v.number("coefficient")),
        max_shift_(v.number("max_shift") * scene.mps.l0),
        correct_velocity_(v.flag("correct_velocity")),
        thin_(v.number("thin")),
        l0_(scene.mps.l0) {}
  static std::vector<SettingSpec> declaredSettings() {
    return {SettingSpec::number("coefficient", "A of the diffusion coefficient D = A l0 |u| dt")
                .range(0.0, 20.0)
                .above(0.0)
                .byDefault(2.0),
            SettingSpec::number("max_shift", "the largest shift of one particle in one step", "l0")
                .range(0.0, 0.5)
                .above(0.0)
                .byDefault(0.2),
            SettingSpec::flag("correct_velocity", "carry the velocity with the shift to first order (Taylor)")
                .byDefault(true),
            SettingSpec::number("thin",
                                "a particle with n* < thin n0, or next to one, is not shifted, as a surface particle")
                .range(0.0, 1.0)
                .below(1.0)
                .byDefault(0.97)};
  }
  Stage stage() const override { return Stage::Regularisation; }
  std::vector<Stage> requiredStages() const override { return {Stage::Surface}; }

  void apply(StepContext& ctx) override {
    Particles& p = ctx.particles;
    const double re = ctx.kernel.re_n, n0 = ctx.kernel.n0, thin = thin_ * n0;
    const auto n = static_cast<long>(p.size());
    const auto first = static_cast<long>(p.firstFluid());
    // Every shift from the positions before any is applied, so the result does not depend on the thread count.
    for (auto* v : {&shift_x_, &shift_y_, &dvx_, &dvy_}) v->assign(p.size(), 0.0);
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      if (p.kind[i] != Kind::Fluid || p.surface[i] || p.n[i] < thin) continue;
      const double d = coefficient_ * l0_ * std::hypot(p.vx[i], p.vy[i]) * ctx.dt;
      if (d == 0.0) continue;
      double gx = 0.0, gy = 0.0;
      double uxx = 0.0, uxy = 0.0, uyx = 0.0, uyy = 0.0;  // sums of the MPS velocity gradient
      bool near_surface = false;
      for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
        const double dx = p.x[nb.j] - p.x[i], dy = p.y[nb.j] - p.y[i];
        const double r2 = dx * dx + dy * dy;
        if (r2 >= re * re || r2 <= 0.0) continue;
        if (p.kind[nb.j] == Kind::Fluid && (p.surface[nb.j] || p.n[nb.j] < thin)) {
          near_surface = true;
          break;
        }
        const double r = std::sqrt(r2);
        const double f = re / (r2 * r);  // w'(r) (r_i - r_j) / r = re (r_j - r_i) / r^3
        gx += f * dx;
        gy += f * dy;
        const double w = (re / r - 1.0) / r2;
        const double dux = p.vx[nb.j] - p.vx[i], duy = p.vy[nb.j] - p.vy[i];  // fixed particles are at rest
        uxx += dux * dx * w;
        uxy += dux * dy * w;
        uyx += duy * dx * w;
        uyy += duy * dy * w;
      }
      if (near_surface) continue;
      double sx = -d * gx / n0, sy = -d * gy / n0;
      const double s = std::hypot(sx, sy);
      if (s == 0.0) continue;
      if (s > max_shift_) {
        sx *= max_shift_ / s;
        sy *= max_shift_ / s;
      }
      if (ctx.walls.crosses({p.x[i], p.y[i]}, {p.x[i] + sx, p.y[i] + sy})) continue;
      shift_x_[i] = sx;
      shift_y_[i] = sy;
      if (correct_velocity_) {
        dvx_[i] = kDim / n0 * (uxx * sx + uxy * sy);
        dvy_[i] = kDim / n0 * (uyx * sx + uyy * sy);
      }
    }
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      p.x[i] += shift_x_[i];
      p.y[i] += shift_y_[i];
      p.vx[i] += dvx_[i];
      p.vy[i] += dvy_[i];
    }
  }

  std::string describe() const override {
    return fmt::format(
        "particle shifting dr = -D grad(n/n0), D = {} l0 |u| dt (Lind et al. 2012, Skillen et al. 2013), none at or "
        "next to the surface or n* < {} n0, at most {} l0 a step{}",
        coefficient_, thin_, max_shift_ / l0_, correct_velocity_ ? ", velocity carried to first order" : "");
  }
  nlohmann::json settings() const override {
    return {{"coefficient", coefficient_},
            {"max_shift", max_shift_ / l0_},
            {"correct_velocity", correct_velocity_},
            {"thin", thin_}};
  }

 private:
  double coefficient_, max_shift_;
  bool correct_velocity_;
  double thin_, l0_;
  std::vector<double> shift_x_, shift_y_, dvx_, dvy_;  // per particle, applied after every one is known
};

}  // namespace
MPSV_REGISTER_EFFECT(ParticleShifting, "particle_shifting",
                     "Fickian particle shifting after the projection (Lind et al. 2012), away from the free surface");
}  // namespace mpsv::mps
