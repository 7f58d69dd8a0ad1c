// Sand-water drag from the grain size (past the source study, which models sand by density alone and names
// grain size and water-sand friction as its next step). Each sand particle is a parcel of grains of diameter d
// ([materials.sand] grain_diameter); it is dragged towards the local water velocity u_w (the weighted average
// of its water neighbours within re, weight w = re/r - 1) with the drag per unit sand mass
//   a = beta(s) (u_w - u_s),  beta(s) = (rho_w / rho_s) (3/4) C_D(Re) s / d,  s = |u_s - u_w|,  Re = s d / nu,
// where sqrt(C_D) = (sqrt(C2) + sqrt(C2 + (16/3) C1 / Re)) / 2 is the drag law whose terminal velocity is
// exactly the Ferguson & Church (2004) settling velocity w = R g d^2 / (C1 nu + sqrt(0.75 C2 R g d^3)),
// R = rho_s / rho_w - 1 (natural sand, sieve diameters: C1 = 18, C2 = 1.0).
// The opposite momentum goes to the water neighbours in proportion to their weights, so momentum is conserved.
// It runs after the pressure projection and is implicit (backward Euler on the relative velocity, solved for
// the new relative speed), so it is stable for any time step and, since the buoyancy of the step is already in
// the velocities, a grain in still water settles at the terminal velocity of the law whatever beta dt is.
#include <fmt/format.h>

#include <cmath>

#include "mps/effect.hpp"
#include "mps/grain_settling.hpp"

namespace mpsv::mps {
namespace {

using grain::kC1;
using grain::kC2;

class SandDrag final : public Effect {
 public:
  explicit SandDrag(const Scene& scene)
      : d_(scene.sand.grain_diameter),
        nu_(scene.water.viscosity),
        rho_w_(scene.water.density),
        rho_s_(scene.sand.density),
        g_(std::hypot(scene.gravity.x, scene.gravity.y)) {
    grain::requireGrain(scene, "sand_drag");
  }
  Stage stage() const override { return Stage::Interphase; }
  std::vector<Stage> requiredStages() const override { return {Stage::Materials, Stage::Projection}; }

  // The Ferguson & Church settling velocity of one grain in still water [m/s].
  double settlingVelocity() const { return grain::fergusonChurchVelocity(d_, nu_, rho_w_, rho_s_, g_); }

  // beta(s) [1/s]: s C_D = ((sqrt(C2 s) + sqrt(C2 s + 16 C1 nu / (3 d))) / 2)^2, finite at s = 0 (Stokes).
  double beta(double s, double rho_s) const {
    const double root = 0.5 * (std::sqrt(kC2 * s) + std::sqrt(kC2 * s + 16.0 * kC1 * nu_ / (3.0 * d_)));
    return (rho_w_ / rho_s) * 0.75 * root * root / d_;
  }

  void apply(StepContext& ctx) override {
    Particles& p = ctx.particles;
    const double re = ctx.kernel.re_n, dt = ctx.dt;
    // Serial: neighbouring sand particles share water neighbours; each exchange sees the previous ones
    // (Gauss-Seidel), and each is a contraction of its own relative velocity.
    for (std::size_t i = p.firstFluid(); i < p.size(); ++i) {
      if (p.material[i] != kSand) continue;
      double wsum = 0.0, w2sum = 0.0, ux = 0.0, uy = 0.0;
      for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
        if (!isWater(p, nb.j) || nb.r >= re) continue;
        const double w = weight(nb.r, re);
        wsum += w;
        w2sum += w * w;
        ux += w * p.vx[nb.j];
        uy += w * p.vy[nb.j];
      }
      if (wsum <= 0.0) continue;  // no water around: nothing to drag against
      ux /= wsum;
      uy /= wsum;
      const double rx = p.vx[i] - ux, ry = p.vy[i] - uy, s0 = std::hypot(rx, ry);
      if (s0 == 0.0) continue;
      // The water parcel's velocity u_w moves by -(m_s / M_w) du_s when the sand gains du_s, with
      // 1/M_w = sum_j alpha_j^2 / m_j (alpha_j = w_j / sum w; equal particle volumes).
      const double mass_ratio = (p.rho[i] / rho_w_) * w2sum / (wsum * wsum);
      const double s = implicitRelativeSpeed(s0, p.rho[i], mass_ratio, dt);
      const double factor = (s / s0 - 1.0) / (1.0 + mass_ratio);  // du_s = factor (u_s - u_w)
      const double dvx = factor * rx, dvy = factor * ry;
      p.vx[i] += dvx;
      p.vy[i] += dvy;
      p.x[i] += dt * dvx;
      p.y[i] += dt * dvy;
      for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
        if (!isWater(p, nb.j) || nb.r >= re) continue;
        const double share = -(p.rho[i] / p.rho[nb.j]) * weight(nb.r, re) / wsum;
        p.vx[nb.j] += share * dvx;
        p.vy[nb.j] += share * dvy;
        p.x[nb.j] += dt * share * dvx;
        p.y[nb.j] += dt * share * dvy;
      }
    }
  }

  std::string describe() const override {
    return fmt::format(
        "sand dragged to the local water velocity, grain d = {} m, Ferguson & Church C1 = {}, C2 = {} "
        "(settling velocity {:.4g} m/s), implicit, momentum to water neighbours",
        d_, kC1, kC2, settlingVelocity());
  }
  nlohmann::json settings() const override {
    return {{"grain_diameter", d_}, {"C1", kC1}, {"C2", kC2}, {"settling_velocity", settlingVelocity()}};
  }

 private:
  static bool isWater(const Particles& p, int j) { return p.kind[j] == Kind::Fluid && p.material[j] == kWater; }

  // Backward Euler on the relative velocity: s (1 + beta(s) (1 + mass_ratio) dt) = s0. The left side grows
  // with s (s beta(s) does), so the root in (0, s0] is unique; bisection to a relative 1e-9.
  double implicitRelativeSpeed(double s0, double rho_s, double mass_ratio, double dt) const {
    double lo = 0.0, hi = s0;
    for (int k = 0; k < 32; ++k) {
      const double mid = 0.5 * (lo + hi);
      (mid * (1.0 + beta(mid, rho_s) * (1.0 + mass_ratio) * dt) > s0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }

  double d_, nu_, rho_w_, rho_s_, g_;
};

}  // namespace
MPSV_REGISTER_EFFECT(SandDrag, "sand_drag",
                     "sand-water drag from the grain diameter (Ferguson & Church 2004 settling velocity), implicit");
}  // namespace mpsv::mps
