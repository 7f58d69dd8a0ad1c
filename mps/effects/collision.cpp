// Collision model: particles closer than collision_distance * l0 that approach each other exchange an impulse
// with coefficient of restitution e (masses from the particle densities; walls are infinitely heavy).
// Keeps particles from clustering where the pressure gradient alone does not separate them. The impulses are
// applied in Jacobi sweeps (each moves the particles by dt dv) until no pair within the distance approaches, at most
// kMaxPasses of them, so a particle bounced onto a third one collides with it in the same step.
// Wall contact is the same collision with the particle's mirror image behind the wall line: a fluid particle
// whose centre comes closer than half the collision distance to a wall line while moving towards it bounces
// with the same restitution, and a centre that has crossed the line (a splash faster than the wall particles'
// pressure can stop) is put back on the fluid side. So no particle passes through a wall.
#include <fmt/format.h>

#include "mps/effect.hpp"

namespace mpsv::mps {
namespace {

class Collision final : public Effect {
 public:
  Collision(const Scene& scene, const SettingValues& v)
      : distance_(v.number("distance") * scene.mps.l0), restitution_(v.number("restitution")) {}
  static std::vector<SettingSpec> declaredSettings() {
    return {SettingSpec::number("distance", "the distance below which approaching particles collide", "l0")
                .range(0.0, 0.999)
                .byDefault(0.5),
            SettingSpec::number("restitution", "the coefficient of restitution").range(0.0, 1.0).byDefault(0.2)};
  }
  Stage stage() const override { return Stage::Correction; }
  void apply(StepContext& ctx) override {
    Particles& p = ctx.particles;
    const auto n = static_cast<long>(p.size());
    const auto first = static_cast<long>(p.firstFluid());
    int collisions = 0;
    // Passes until no pair within the distance approaches: a pass moves its particles by dt dv, and that can
    // bring a particle within the distance of a third one it did not touch in that pass. A pair left that close
    // and still closing gets a pressure that throws both past the speed bound. Each pass is one Jacobi sweep.
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      const int found = sweep(ctx);
      if (found == 0) break;
      collisions += found;
      moved_.clear();
      for (long i = first; i < n; ++i)
        if (dvx_[i] != 0.0 || dvy_[i] != 0.0) moved_.push_back(static_cast<int>(i));
      refreshGeometryOf(p, ctx.neighbours, moved_);
    }
    const double contact = 0.5 * distance_;
#pragma omp parallel reduction(+ : collisions)
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      const auto near = ctx.walls.nearest({p.x[i], p.y[i]});
      if (near.distance >= contact) continue;
      const double vn = p.vx[i] * near.normal.x + p.vy[i] * near.normal.y;
      if (vn < 0.0) {
        p.vx[i] -= (1.0 + restitution_) * vn * near.normal.x;
        p.vy[i] -= (1.0 + restitution_) * vn * near.normal.y;
        ++collisions;
      }
      if (near.distance < 0.0) {
        p.x[i] += (contact - near.distance) * near.normal.x;
        p.y[i] += (contact - near.distance) * near.normal.y;
      }
    }
    ctx.stats.collisions = collisions;
  }
  std::string describe() const override {
    return fmt::format(
        "impulse between approaching particles closer than {:.4g} m, restitution {}; wall contact at {:.4g} m "
        "from the wall line (mirror particle)",
        distance_, restitution_, 0.5 * distance_);
  }
  nlohmann::json settings() const override { return {{"distance", distance_}, {"restitution", restitution_}}; }

 private:
  // One Jacobi sweep: every change is computed from the velocities before the sweep, so the result does not
  // depend on the thread schedule, and a fluid-fluid pair conserves momentum. Applies dt dv to the positions and
  // returns the number of colliding pairs (each counted from both sides).
  int sweep(StepContext& ctx) {
    Particles& p = ctx.particles;
    const auto n = static_cast<long>(p.size());
    const auto first = static_cast<long>(p.firstFluid());
    dvx_.assign(p.size(), 0.0);
    dvy_.assign(p.size(), 0.0);
    int collisions = 0;
#pragma omp parallel reduction(+ : collisions)
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      for (const Neighbour& nb : ctx.neighbours.within(i, distance_)) {
        if (nb.r >= distance_ || nb.r <= 0.0) continue;
        const int j = nb.j;
        const double ex = nb.dx / nb.r, ey = nb.dy / nb.r;
        const double approach = (p.vx[i] - p.vx[j]) * ex + (p.vy[i] - p.vy[j]) * ey;
        if (approach <= 0.0) continue;
        // Mass share of the impulse: equal masses in a single-density scene, the densities with multi_density.
        const std::vector<double>* rho = ctx.particle_density;
        const double share = p.kind[j] != Kind::Fluid ? 1.0 : rho ? (*rho)[j] / ((*rho)[i] + (*rho)[j]) : 0.5;
        const double dv = (1.0 + restitution_) * share * approach;
        dvx_[i] -= dv * ex;
        dvy_[i] -= dv * ey;
        ++collisions;
      }
    }
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      p.vx[i] += dvx_[i];
      p.vy[i] += dvy_[i];
      p.x[i] += ctx.dt * dvx_[i];
      p.y[i] += ctx.dt * dvy_[i];
    }
    return collisions;
  }

  static constexpr int kMaxPasses = 8;
  double distance_, restitution_;
  std::vector<double> dvx_, dvy_;
  std::vector<int> moved_;
};

}  // namespace
MPSV_REGISTER_EFFECT(Collision, "collision", "inelastic collision of particles closer than a fraction of l0");
}  // namespace mpsv::mps
