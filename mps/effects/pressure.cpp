// Pressure projection of semi-implicit MPS: the PPE with the scene's source term, Laplacian and free-surface
// condition, solved by preconditioned CG (each a scheme kind, [mps.<kind>] scheme), negative pressures clipped,
// then u' = -(dt/rho_i) <grad p>_i with the scene's gradient model (rho_i = rho_ref unless the multi_density
// effect supplies per-particle densities), and the positions corrected by dt u'.
#include <fmt/format.h>

#include <algorithm>

#include "mps/effect.hpp"
#include "mps/laplacian_model.hpp"
#include "mps/operators.hpp"
#include "mps/ppe.hpp"
#include "mps/preconditioner.hpp"
#include "mps/pressure_gradient.hpp"
#include "mps/pressure_source.hpp"
#include "mps/surface_condition.hpp"

namespace mpsv::mps {
namespace {

class Pressure final : public Effect {
 public:
  Pressure(const Scene& scene, const SettingValues& v)
      : source_name_(scene.scheme(SchemeKind<PressureSource>::table)),
        source_(PressureSourceRegistry::instance().create(scene)),
        gradient_name_(scene.scheme(SchemeKind<PressureGradient>::table)),
        gradient_(PressureGradientRegistry::instance().create(scene)),
        laplacian_name_(scene.scheme(SchemeKind<LaplacianModel>::table)),
        laplacian_(LaplacianModelRegistry::instance().create(scene)),
        preconditioner_name_(scene.scheme(SchemeKind<Preconditioner>::table)),
        preconditioner_(PreconditionerRegistry::instance().create(scene)),
        surface_name_(scene.scheme(SchemeKind<SurfaceCondition>::table)),
        surface_(SurfaceConditionRegistry::instance().create(scene)),
        compressibility_term_(v.text("compressibility_term")) {
    settings_.laplacian = laplacian_.get();
    settings_.compressibility = v.number("compressibility");
    settings_.compressibility_on_change = compressibility_term_ == "equation_of_state";
    settings_.reference_density = scene.water.density;
    settings_.tolerance = v.number("tolerance");
    settings_.max_iterations = static_cast<int>(v.integer("max_iterations"));
    settings_.preconditioner = preconditioner_.get();
    settings_.surface = surface_.get();
  }
  static std::vector<SettingSpec> declaredSettings() {
    return {
        SettingSpec::number("compressibility", "the artificial compressibility of the PPE", "1/Pa")
            .range(0.0, 1e-3)
            .byDefault(0.45e-9),
        SettingSpec::text("compressibility_term",
                          "what the compressibility acts on: the pressure (damping, it relaxes every pressure towards 0) or its change "
                          "over the step (equation_of_state, rho = rho_ref (1 + kappa p))")
            .oneOf({"damping", "equation_of_state"})
            .byDefault(std::string("damping")),
        SettingSpec::number("tolerance", "the relative residual of the CG solve")
            .range(0.0, 1e-2)
            .above(0.0)
            .byDefault(1e-8),
        SettingSpec::integer("max_iterations", "the CG iteration cap").range(1, 100000).byDefault(std::int64_t{2000})};
  }
  Stage stage() const override { return Stage::Projection; }
  std::vector<Stage> requiredStages() const override { return {Stage::Surface}; }

  void apply(StepContext& ctx) override {
    Particles& p = ctx.particles;
    const KernelSet& k = ctx.kernel;
    source_->compute(ctx, b_);
    settings_.particle_density = ctx.particle_density;  // null unless the scene names multi_density
    const PpeResult r = ppe_.solve(p, ctx.neighbours, k, ctx.dt, b_, settings_);
    ctx.stats.ppe_iterations = r.iterations;
    ctx.stats.ppe_residual = r.residual;
    ctx.stats.ppe_converged = r.converged;
    ctx.stats.ppe_unknowns = r.unknowns;
    assemble_s_ += r.assemble_seconds;
    preconditioner_s_ += r.preconditioner_seconds;
    cg_s_ += r.cg_seconds;
    ctx.stats.ppe_preconditioner_built = r.preconditioner_built;
    for (double& v : p.p) v = std::max(v, 0.0);

    const auto n = static_cast<long>(p.size());
    const auto first = static_cast<long>(p.firstFluid());
    gradient_->compute(ctx, dux_, duy_);
    const std::vector<double>* density = ctx.particle_density;
    const double rho0 = settings_.reference_density;
#pragma omp parallel
    for (const long i : ctx.neighbours.rowsOfThisThread(first, n)) {
      const double rho = density ? (*density)[i] : rho0;  // per-particle density only with multi_density
      dux_[i] *= -ctx.dt / rho;
      duy_[i] *= -ctx.dt / rho;
      p.vx[i] += dux_[i];
      p.vy[i] += duy_[i];
      const Vec2 from{p.x[i], p.y[i]}, to{p.x[i] + ctx.dt * dux_[i], p.y[i] + ctx.dt * duy_[i]};
      if (ctx.walls.crosses(from, to)) {
        // A pressure kick large enough to carry a particle through a wall line within one step (an impact at a
        // large Courant number): the particle stays where the collision stage left it, on the fluid side, and
        // keeps only the velocity along the wall.
        const auto near = ctx.walls.nearest(from);
        const double vn = p.vx[i] * near.normal.x + p.vy[i] * near.normal.y;
        if (vn < 0.0) {
          p.vx[i] -= vn * near.normal.x;
          p.vy[i] -= vn * near.normal.y;
        }
        continue;
      }
      p.x[i] = to.x;
      p.y[i] = to.y;
    }
  }

  bool carriesState() const override { return !preconditioner_->startsAfresh(); }

  nlohmann::json timings() const override {
    return {{"ppe_assembly", assemble_s_}, {"ppe_preconditioner", preconditioner_s_}, {"ppe_cg", cg_s_}};
  }

  std::string describe() const override {
    return fmt::format(
        "PPE with {} and the {} (compressibility {} 1/Pa, {}), {}, CG preconditioned by the {} to relative residual {} "
        "(at most {} iterations), p < 0 clipped; u' = -(dt/rho) grad p ({})",
        source_->describe(), laplacian_->describe(), settings_.compressibility,
        compressibility_term_,
        surface_->describe(),
        preconditioner_->describe(), settings_.tolerance, settings_.max_iterations, gradient_->describe());
  }
  nlohmann::json settings() const override {
    return {{"source", source_name_},
            {"source_term", source_->describe()},
            {"gradient", gradient_name_},
            {"gradient_model", gradient_->describe()},
            {"laplacian", laplacian_name_},
            {"laplacian_model", laplacian_->describe()},
            {"compressibility", settings_.compressibility},
            {"compressibility_term", compressibility_term_},
            {"surface_condition", surface_name_},
            {"surface_condition_model", surface_->describe()},
            {"solver", "deterministic parallel preconditioned CG"},
            {"preconditioner", preconditioner_name_},
            {"preconditioner_model", preconditioner_->describe()},
            {"tolerance", settings_.tolerance},
            {"max_iterations", settings_.max_iterations}};
  }

 private:
  std::string source_name_;
  std::unique_ptr<PressureSource> source_;
  std::string gradient_name_;
  std::unique_ptr<PressureGradient> gradient_;
  std::string laplacian_name_;
  std::unique_ptr<LaplacianModel> laplacian_;
  std::string preconditioner_name_;
  std::unique_ptr<Preconditioner> preconditioner_;
  std::string surface_name_;
  std::unique_ptr<SurfaceCondition> surface_;
  std::string compressibility_term_;  // "damping" or "equation_of_state" (PpeSettings::compressibility_on_change)
  std::vector<double> b_;
  PpeSettings settings_;
  PressurePoisson ppe_;
  std::vector<double> dux_, duy_;
  double assemble_s_ = 0.0, preconditioner_s_ = 0.0, cg_s_ = 0.0;
};

}  // namespace
MPSV_REGISTER_EFFECT(Pressure, "pressure", "semi-implicit pressure projection (scene source term, preconditioned CG)");
}  // namespace mpsv::mps
