// Sand carried as a grain volume fraction (a mixture particle; [column] sand_carrier = "fraction"): every fluid
// particle i holds sand of volume fraction c_i = (rho_i - rho_w) / (rho_s - rho_w), and the grains settle through
// the particles, relative to the mixture, at the hindered settling velocity of Richardson & Zaki (1954)
//   u_s = w (1 - c)^n,  w = Ferguson & Church (2004) single-grain velocity (as in sand_drag),
//   n = 4.65 (Re < 0.2), 4.35 Re^-0.03 (0.2 .. 1), 4.45 Re^-0.1 (1 .. 500), 2.39 (Re > 500),  Re = w d / nu,
// so that a uniform suspension carries the sand flux c w (1 - c)^n along gravity (the drift-flux model of
// sediment transport). Between a pair i -> j with j downstream along gravity (g.e_ij > 0), the sand volume
//   dV = dt (4 / n0) F(c_i, c_j) (g^.e_ij) w(r_ij) / r_ij,  F(a, b) = a w (1 - a)^(n - 1) (1 - b)
// leaves i and enters j: F is the uniform flux c w (1 - c)^n when a = b, and vanishes into a particle full of
// sand (b = 1); 4 / n0 makes a uniform flux F cross every lattice plane normal to g at the rate F per unit length
// (sum over a plane's crossing pairs of (r_y / r)^2 w = n0 / 4). Each pair is one exchange, so sand is conserved
// exactly; no sand enters wall particles (it settles onto them). The particle keeps its volume (sand replaces
// water), its density follows its fraction, and the pressure projection sees the new densities (multi_density).
// Runs after the pressure projection. Why it exists: one particle of solid sand is a 5 mm body, not a grain, and
// does not settle like one (tests/open/sand_settling_test.cpp); a fraction does (tests/scene/sand_suspension_test.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mps/effect.hpp"
#include "mps/grain_settling.hpp"
#include "mps/kernel.hpp"

namespace mpsv::mps {
namespace {

class SandDrift final : public Effect {
 public:
  explicit SandDrift(const Scene& scene)
      : d_(scene.sand.grain_diameter),
        nu_(scene.water.viscosity),
        rho_w_(scene.water.density),
        rho_s_(scene.sand.density),
        g_(scene.gravity) {
    grain::requireGrain(scene, "sand_drift");
    const double g = std::hypot(g_.x, g_.y);
    if (g <= 0.0)
      throw SceneError(
          fmt::format("{}: key 'physics.gravity': the sand_drift effect needs gravity", scene.file.string()));
    gx_ = g_.x / g;
    gy_ = g_.y / g;
    w_ = grain::fergusonChurchVelocity(d_, nu_, rho_w_, rho_s_, g);
    n_ = richardsonZakiExponent(w_ * d_ / nu_);
  }
  Stage stage() const override { return Stage::Interphase; }
  std::vector<Stage> requiredStages() const override { return {Stage::Materials, Stage::Projection}; }

  static double richardsonZakiExponent(double re) {
    if (re < 0.2) return 4.65;
    if (re < 1.0) return 4.35 * std::pow(re, -0.03);
    if (re < 500.0) return 4.45 * std::pow(re, -0.1);
    return 2.39;
  }

  void apply(StepContext& ctx) override {
    Particles& p = ctx.particles;
    const double re = ctx.kernel.re_n, factor = ctx.dt * 4.0 / ctx.kernel.n0, span = rho_s_ - rho_w_;
    const std::size_t first = p.firstFluid(), n = p.size();
    c_.assign(n, 0.0);
    for (std::size_t i = first; i < n; ++i) c_[i] = sandFraction(p.rho[i], rho_w_, rho_s_);
    dc_.assign(n, 0.0);
    out_.assign(n, 0.0);
    // Pass 1: each particle's outflow, scaled down where it would exceed its sand (never in practice: the
    // outflow per step is about 2 w dt / l0 of c, 0.03 at 5 mm and dt = 1e-3 s).
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = first; i < n; ++i) {
        if (c_[i] <= 0.0) continue;
        const double donor = w_ * std::pow(1.0 - c_[i], n_ - 1.0) * c_[i];
        const double scale = pass == 0 ? 1.0 : (out_[i] > c_[i] ? c_[i] / out_[i] : 1.0);
        for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
          const std::size_t j = static_cast<std::size_t>(nb.j);
          if (nb.r >= re || nb.r <= 0.0 || j < first) continue;
          const double along = (gx_ * nb.dx + gy_ * nb.dy) / nb.r;  // g^.e_ij > 0: j lies downstream of i
          if (along <= 0.0) continue;
          const double dv = factor * donor * (1.0 - c_[j]) * along * weight(nb.r, re) / nb.r;
          if (pass == 0) {
            out_[i] += dv;
          } else {
            dc_[i] -= scale * dv;
            dc_[j] += scale * dv;
          }
        }
      }
    for (std::size_t i = first; i < n; ++i) {
      if (dc_[i] == 0.0) continue;
      const double c = std::clamp(c_[i] + dc_[i], 0.0, 1.0);
      p.rho[i] = rho_w_ + c * span;
    }
  }

  std::string describe() const override {
    return fmt::format(
        "sand as a grain volume fraction in every particle (c = (rho - rho_w)/(rho_s - rho_w)), "
        "settling through the particles at the Richardson-Zaki velocity w (1 - c)^n, w = {:.4g} m/s "
        "(Ferguson & Church, d = {} m), n = {:.3g} (Re = {:.3g}); upwind pair exchange, conservative",
        w_, d_, n_, w_ * d_ / nu_);
  }
  nlohmann::json settings() const override {
    return {{"grain_diameter", d_}, {"settling_velocity", w_}, {"richardson_zaki_exponent", n_}};
  }

 private:
  double d_, nu_, rho_w_, rho_s_;
  Vec2 g_;
  double gx_ = 0.0, gy_ = -1.0, w_ = 0.0, n_ = 4.65;
  std::vector<double> c_, dc_, out_;
};

}  // namespace
MPSV_REGISTER_EFFECT(SandDrift, "sand_drift",
                     "sand as a volume fraction in the particles, settling at the Richardson-Zaki hindered velocity");
}  // namespace mpsv::mps
