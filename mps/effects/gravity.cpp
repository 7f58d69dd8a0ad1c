// Gravity: the body force of the scene's [physics] gravity vector.
#include <fmt/format.h>

#include "mps/effect.hpp"

namespace mpsv::mps {
namespace {

class Gravity final : public Effect {
 public:
  explicit Gravity(const Scene& scene) : g_(scene.gravity) {}
  Stage stage() const override { return Stage::Forces; }
  void apply(StepContext& ctx) override {
    const auto n = static_cast<long>(ctx.particles.size());
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(static_cast<long>(ctx.particles.firstFluid()), n)) {
      ctx.ax[i] += g_.x;
      ctx.ay[i] += g_.y;
    }
  }
  std::string describe() const override { return fmt::format("a += g = ({}, {}) m/s2", g_.x, g_.y); }
  nlohmann::json settings() const override { return {{"gravity", {g_.x, g_.y}}}; }

 private:
  Vec2 g_;
};

}  // namespace
MPSV_REGISTER_EFFECT(Gravity, "gravity", "body force g");
}  // namespace mpsv::mps
