// Viscosity: a += nu <lap u>, the MPS Laplacian model at x^n, with no-slip (or Navier slip) walls. The wall
// particles lie half a spacing and more behind the wall line, the fluid half a spacing and more in front of it. With u = 0 at every wall
// particle ("at_rest") the velocity seen through the wall flattens to zero instead of changing sign, and the no-slip
// plane of the discrete operator lies behind the wall line (tests/scene/wall_friction_test.cpp).
// "mirrored" gives a wall particle at depth d_w, seen from a fluid particle at distance d_i in front of the wall, the
// velocity -(d_w / d_i) u_i, the linear continuation of a profile that vanishes on the wall line (Morris, Fox & Zhu
// 1997, J. Comput. Phys. 136, 214-226, without their cap on the ratio); d_i is taken as at least half a spacing,
// the first row's distance, so that a particle pressed against the wall is not braked without bound.
// With a Navier slip length b (physics.wall_slip_length) the profile is continued to vanish at b behind the wall
// line instead: u_w = ((b - d_w) / (d_i + b)) u_i, so that u = b du/dn on the wall line.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mps/effect.hpp"
#include "mps/geometry.hpp"
#include "mps/kernel.hpp"
#include "mps/operators.hpp"

namespace mpsv::mps {
namespace {

class Viscosity final : public Effect {
 public:
  Viscosity(const Scene& scene, const SettingValues& v)
      : nu_(scene.water.viscosity),
        l0_(scene.mps.l0),
        slip_(scene.wall_slip_length),
        mirrored_(v.text("wall_velocity") == "mirrored") {
    if (slip_ > 0.0 && !mirrored_)
      throw SceneError(fmt::format(
          "{}: key 'physics.wall_slip_length': {} m needs mps.viscosity.wall_velocity = \"mirrored\" (wall "
          "particles at rest set no slip length of their own choosing; expected 0 or wall_velocity = \"mirrored\")",
          scene.file.string(), slip_));
  }
  static std::vector<SettingSpec> declaredSettings() {
    return {SettingSpec::text("wall_velocity",
                              "the velocity the wall particles carry in the viscous term: at_rest (u = 0) or mirrored "
                              "(u_w = -(d_w / d_i) u_i, the no-slip plane on the wall line)")
                .oneOf({"at_rest", "mirrored"})
                .byDefault(std::string("at_rest"))};
  }
  Stage stage() const override { return Stage::Forces; }
  bool needsNeighboursAtStart() const override { return true; }
  // Explicit diffusion: diffusion number nu dt / l0^2 <= 0.1.
  double maxTimeStep() const override {
    return nu_ > 0.0 ? 0.1 * l0_ * l0_ / nu_ : std::numeric_limits<double>::infinity();
  }
  void apply(StepContext& ctx) override {
    const Particles& p = ctx.particles;
    const KernelSet& k = ctx.kernel;
    const auto n = static_cast<long>(p.size());
    const auto first = static_cast<long>(p.firstFluid());
    if (!mirrored_) {
#pragma omp parallel
      for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
        const Grad lap = vectorLaplacianAt(i, ctx.neighbours, p.vx, p.vy, k.re_lap, k.n0_lap, k.lambda);
        ctx.ax[i] += nu_ * lap.x;
        ctx.ay[i] += nu_ * lap.y;
      }
      return;
    }
    if (static_cast<long>(wall_depth_.size()) != first) {  // the wall particles do not move
      wall_depth_.resize(first);
      for (long j = 0; j < first; ++j) wall_depth_[j] = std::max(0.0, -ctx.walls.signedDistance({p.x[j], p.y[j]}));
    }
    const double re = k.re_lap, c = 2.0 * kDim / (k.lambda * k.n0_lap), closest = 0.5 * l0_;
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      // Over the wall particles, sum (u_w - u_i) w = -u_i sum ((d_i + d_w) / (d_i + b)) w.
      double su = 0.0, sv = 0.0, wall_w = 0.0, wall_wd = 0.0;
      for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
        if (nb.r >= re) continue;
        const double w = weight(nb.r, re);
        if (nb.j >= first) {
          su += (p.vx[nb.j] - p.vx[i]) * w;
          sv += (p.vy[nb.j] - p.vy[i]) * w;
        } else {
          wall_w += w;
          wall_wd += w * wall_depth_[nb.j];
        }
      }
      if (wall_w > 0.0) {
        const double d_i = std::max(closest, ctx.walls.signedDistance({p.x[i], p.y[i]}));
        // b = 0 keeps the no-slip arithmetic of the runs recorded with it, to the last bit.
        const double brake = slip_ > 0.0 ? (wall_w * d_i + wall_wd) / (d_i + slip_) : wall_w + wall_wd / d_i;
        su -= brake * p.vx[i];
        sv -= brake * p.vy[i];
      }
      ctx.ax[i] += nu_ * c * su;
      ctx.ay[i] += nu_ * c * sv;
    }
  }
  std::string describe() const override {
    if (slip_ > 0.0)
      return fmt::format("a += nu <lap u>, nu = {} m2/s, Navier slip walls, slip length {} m", nu_, slip_);
    return fmt::format("a += nu <lap u>, nu = {} m2/s, no-slip walls ({})", nu_,
                       mirrored_ ? "wall particles carry the fluid velocity mirrored through the wall line"
                                 : "u = 0 at wall and dummy particles");
  }
  nlohmann::json settings() const override {
    return {{"viscosity", nu_}, {"wall_velocity", mirrored_ ? "mirrored" : "at_rest"}, {"wall_slip_length", slip_}};
  }

 private:
  double nu_, l0_, slip_;
  bool mirrored_;
  std::vector<double> wall_depth_;  // of each wall and dummy particle behind the wall line
};

}  // namespace
MPSV_REGISTER_EFFECT(Viscosity, "viscosity", "kinematic viscosity, Laplacian model, no-slip walls");
}  // namespace mpsv::mps
