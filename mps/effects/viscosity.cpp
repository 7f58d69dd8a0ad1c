// Viscosity: a += nu <lap u>, the MPS Laplacian model at x^n. Walls and dummies have u = 0 (no-slip).
#include <fmt/format.h>

#include "mps/effect.hpp"
#include "mps/operators.hpp"

namespace mpsv::mps {
namespace {

class Viscosity final : public Effect {
 public:
  explicit Viscosity(const Scene& scene) : nu_(scene.water.viscosity), l0_(scene.mps.l0) {}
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
#pragma omp parallel for schedule(static)
    for (long i = static_cast<long>(p.firstFluid()); i < n; ++i) {
      const Grad lap = vectorLaplacianAt(i, ctx.neighbours, p.vx, p.vy, k.re_lap, k.n0_lap, k.lambda);
      ctx.ax[i] += nu_ * lap.x;
      ctx.ay[i] += nu_ * lap.y;
    }
  }
  std::string describe() const override {
    return fmt::format("a += nu <lap u>, nu = {} m2/s, no-slip walls (u = 0 at wall and dummy particles)", nu_);
  }
  nlohmann::json settings() const override { return {{"viscosity", nu_}}; }

 private:
  double nu_, l0_;
};

}  // namespace
MPSV_REGISTER_EFFECT(Viscosity, "viscosity", "kinematic viscosity, Laplacian model, no-slip walls");
}  // namespace mpsv::mps
