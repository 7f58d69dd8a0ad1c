// Free-surface detection by number density and by the arrangement of the neighbours: a particle with
// n* < beta n0 is on the surface only where its neighbours lie to one side, |F| >= alpha F0, with
// F = sum_j w(r_ij) (r_j - r_i) / r_ij over the number-density radius and F0 its value at a flat surface of the
// initial lattice, or where n* < definite n0 (spray). Under the number-density criterion alone a particle inside the
// fluid whose number density has dropped a few per cent (a settling, rarefied pool) takes p = 0, and its neighbours
// are drawn onto it; an inner particle has a nearly symmetric arrangement of neighbours (the criterion of Khayyer,
// Gotoh & Shao 2009, Appl. Ocean Res. 31, 111-131), so it keeps its pressure unknown.
#include <fmt/format.h>

#include <cmath>

#include "mps/effect.hpp"
#include "mps/kernel.hpp"

namespace mpsv::mps {
namespace {

// |F| of a particle at the flat top of the initial square lattice: its neighbours fill the half plane below it
// and its own row, whose pulls cancel sideways.
double flatSurfaceAsymmetry(double l0, double re) {
  const int reach = static_cast<int>(std::ceil(re / l0));
  double f = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b < 0; ++b) {
      const double r = std::hypot(a * l0, b * l0);
      f += weight(r, re) * (-b * l0) / r;
    }
  return f;
}

class SurfaceByAsymmetry final : public Effect {
 public:
  SurfaceByAsymmetry(const Scene& scene, const SettingValues& v)
      : beta_(v.number("beta")), definite_(v.number("definite")), alpha_(v.number("alpha")) {
    if (definite_ > beta_)
      throw SceneError(
          fmt::format("{}: key 'mps.surface_asymmetry.definite': {} is above beta = {} (expected "
                      "definite <= beta)",
                      scene.file.string(), definite_, beta_));
  }
  static std::vector<SettingSpec> declaredSettings() {
    return {SettingSpec::number("beta", "a particle with n < beta n0 may be on the surface")
                .range(0.5, 1.0)
                .above(0.5)
                .below(1.0)
                .byDefault(0.97),
            SettingSpec::number("definite", "a particle with n < definite n0 is on the surface whatever its neighbours")
                .range(0.0, 1.0)
                .below(1.0)
                .byDefault(0.8),
            SettingSpec::number("alpha",
                                "between definite and beta, on the surface where the neighbours' asymmetry |F| is at "
                                "least alpha times that of a flat surface")
                .range(0.0, 2.0)
                .above(0.0)
                .byDefault(0.5)};
  }
  Stage stage() const override { return Stage::Surface; }
  void apply(StepContext& ctx) override {
    Particles& p = ctx.particles;
    const double re = ctx.kernel.re_n;
    const double candidate = beta_ * ctx.kernel.n0, definite = definite_ * ctx.kernel.n0;
    const double threshold2 = std::pow(alpha_ * flatSurfaceAsymmetry(ctx.kernel.l0, re), 2);
    const auto n = static_cast<long>(p.size());
    int count = 0;
#pragma omp parallel reduction(+ : count)
    for (const long i : ctx.neighbours.rowsOfThisThread(0, n)) {
      bool surface = p.kind[i] != Kind::Dummy && p.n[i] < candidate;
      if (surface && p.n[i] >= definite) {
        double fx = 0.0, fy = 0.0;
        for (const Neighbour& nb : ctx.neighbours.within(i, re)) {
          const double w = weight(nb.r, re) / nb.r;
          fx += w * nb.dx;
          fy += w * nb.dy;
        }
        surface = fx * fx + fy * fy >= threshold2;
      }
      p.surface[i] = surface;
      count += surface;
    }
    ctx.stats.surface_particles = count;
  }
  std::string describe() const override {
    return fmt::format(
        "surface where n* < {} n0 and the neighbours lie to one side (|F| >= {} of a flat surface's), or n* < {} n0",
        beta_, alpha_, definite_);
  }
  nlohmann::json settings() const override { return {{"beta", beta_}, {"definite", definite_}, {"alpha", alpha_}}; }

 private:
  double beta_, definite_, alpha_;
};

}  // namespace
MPSV_REGISTER_EFFECT(SurfaceByAsymmetry, "surface_asymmetry",
                     "free surface where n < beta n0 and the neighbours lie to one side (or n < definite n0)");
}  // namespace mpsv::mps
