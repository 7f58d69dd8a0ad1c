#include "mps/simulation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "mps/operators.hpp"

namespace mpsv::mps {
namespace {

// OpenMP's thread limit as the process started (OMP_NUM_THREADS, else the cores): read once, before any
// simulation has set a smaller team size.
int openMpThreadLimit() {
  static const int limit = omp_get_max_threads();
  return limit;
}

class Stopwatch {
 public:
  explicit Stopwatch(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double& sink_;
  std::chrono::steady_clock::time_point start_;
};

std::vector<std::unique_ptr<Effect>> assemble(const Scene& scene) {
  auto& registry = EffectRegistry::instance();
  std::vector<std::unique_ptr<Effect>> pipeline;
  for (const auto& name : scene.effects) {
    auto effect = registry.create(name, scene);
    if (!effect)
      throw SceneError(fmt::format("{}: key 'scene.effects': unknown effect '{}'; expected one of: {}",
                                   scene.file.string(), name, fmt::join(registry.names(), ", ")));
    pipeline.push_back(std::move(effect));
  }
  std::stable_sort(pipeline.begin(), pipeline.end(),
                   [](const auto& a, const auto& b) { return a->stage() < b->stage(); });
  for (const auto& e : pipeline)
    for (Stage needed : e->requiredStages()) {
      const bool present =
          std::any_of(pipeline.begin(), pipeline.end(), [&](const auto& o) { return o->stage() == needed; });
      if (!present)
        throw SceneError(fmt::format("{}: key 'scene.effects': effect '{}' needs an effect of the stage '{}'",
                                     scene.file.string(), e->name(), stageName(needed)));
    }
  return pipeline;
}

}  // namespace

Simulation::Simulation(const Scene& scene)
    : scene_(scene),
      kernel_(KernelSet::make(scene.mps.l0, scene.mps.re_density, scene.mps.re_laplacian)),
      walls_(scene.walls),
      pipeline_(assemble(scene)) {
  addWallParticles(scene_, walls_, particles_);
  addFluidParticles(scene_, walls_, particles_);
  if (particles_.fluidCount() == 0)
    throw SceneError(fmt::format("{}: the scene's column and pools hold no fluid particle at l0 = {} m",
                                 scene.file.string(), scene.mps.l0));
  for (const auto& e : pipeline_) {
    neighbours_at_start_ |= e->needsNeighboursAtStart();
    needs_predicted_state_ |=
        e->stage() == Stage::Correction || e->stage() == Stage::Surface || e->stage() == Stage::Projection;
  }
  times_.effects.assign(pipeline_.size(), 0.0);
  skin_ = kSkin * kernel_.l0;
  // Free fall over the whole domain height is the fastest the scene's energy allows (walls and pressure only
  // redirect it); without gravity there is no such bound.
  const double g = std::hypot(scene_.gravity.x, scene_.gravity.y);
  const double domain_height = scene_.domain.max.y - scene_.domain.min.y;
  speed_bound_ = g > 0.0 ? scene_.mps.max_speed_factor * std::sqrt(2.0 * g * domain_height)
                         : std::numeric_limits<double>::infinity();
  // Unless the user chose (OMP_DYNAMIC set), every step's teams leave out the cores other processes keep busy.
  thread_limit_ = openMpThreadLimit();
  if (std::getenv("OMP_DYNAMIC") == nullptr) teams_.emplace(thread_limit_);
}

double Simulation::meanTeamThreads() const {
  return team_steps_ > 0 ? static_cast<double>(team_thread_steps_) / static_cast<double>(team_steps_)
                         : static_cast<double>(thread_limit_);
}

void Simulation::buildNeighbourList(const Particles& p, const KernelSet& k, NeighbourList& out) {
  const double skin = kSkin * k.l0;
  buildNeighbours(p, std::max(k.re_n, k.re_lap) + skin, out, std::min(k.re_n, k.re_lap), skin);
}

void Simulation::ensureNeighbours() {
  Stopwatch sw(times_.neighbours);
  const Particles& p = particles_;
  bool valid = x_built_.size() == p.size();
  if (valid) {
    double moved2 = 0.0;
    for (std::size_t i = p.firstFluid(); i < p.size(); ++i) {
      const double dx = p.x[i] - x_built_[i], dy = p.y[i] - y_built_[i];
      moved2 = std::max(moved2, dx * dx + dy * dy);
    }
    valid = 2.0 * std::sqrt(moved2) < skin_;
  }
  if (valid) {
    refreshGeometry(p, neighbours_);
    return;
  }
  buildNeighbourList(p, kernel_, neighbours_);
  x_built_ = p.x;
  y_built_ = p.y;
  ++neighbour_builds_;
}

bool Simulation::resumable() const {
  return std::none_of(pipeline_.begin(), pipeline_.end(), [](const auto& e) { return e->carriesState(); });
}

SimulationState Simulation::saveState() const {
  return {particles_, time_, totals_, times_, neighbour_builds_, x_built_, y_built_, neighbours_};
}

void Simulation::restoreState(SimulationState state) {
  const Particles& p = state.particles;
  if (p.firstFluid() != particles_.firstFluid() || p.kind.size() != p.size() || p.id.size() != p.size() ||
      state.times.effects.size() != pipeline_.size() || state.x_built.size() != state.y_built.size() ||
      (!state.x_built.empty() && state.neighbours.near_start.size() != state.x_built.size() + 1))
    throw std::invalid_argument("the saved state does not fit this scene (wall particles, pipeline or lists differ)");
  // The list belongs to the particles of its build (x_built); after a removal it is stale and the next step
  // rebuilds it, as in the uninterrupted run.
  const std::size_t built = state.x_built.size();
  const NeighbourList& list = state.neighbours;
  if (list.far_start.size() != list.near_start.size())
    throw std::invalid_argument("the saved neighbour list's two parts have different numbers of rows");
  for (const auto& [start, part] : {std::pair{&list.near_start, &list.near}, std::pair{&list.far_start, &list.far}}) {
    for (std::size_t i = 0; i + 1 < start->size(); ++i)
      if ((*start)[i] > (*start)[i + 1]) throw std::invalid_argument("the saved neighbour list is not ordered");
    if (!start->empty() && static_cast<std::size_t>(start->back()) != part->size())
      throw std::invalid_argument("the saved neighbour list has the wrong number of pairs");
    for (const Neighbour& nb : *part)
      if (nb.j < 0 || static_cast<std::size_t>(nb.j) >= built)
        throw std::invalid_argument("the saved neighbour list names a particle that does not exist");
  }
  particles_ = std::move(state.particles);
  time_ = state.time;
  totals_ = state.totals;
  times_ = std::move(state.times);
  neighbour_builds_ = state.neighbour_builds;
  x_built_ = std::move(state.x_built);
  y_built_ = std::move(state.y_built);
  neighbours_ = std::move(state.neighbours);
  if (built > 0 && built == particles_.size()) refreshGeometry(particles_, neighbours_);
}

void Simulation::checkReach(const char* part, double dt) const {
  // A fluid particle beyond the domain widened by its own size on every side has moved absurdly far in one step
  // (lost particles leave by a fraction of l0 per step); the neighbour grid, sized by the particles, must never
  // be asked to span it.
  const Box& d = scene_.domain;
  const double wx = d.max.x - d.min.x, wy = d.max.y - d.min.y;
  const Particles& p = particles_;
  for (std::size_t i = p.firstFluid(); i < p.size(); ++i)
    if (!(p.x[i] >= d.min.x - wx && p.x[i] <= d.max.x + wx && p.y[i] >= d.min.y - wy && p.y[i] <= d.max.y + wy))
      throw DivergenceError(fmt::format(
          "step {} at t = {:.6f} s: particle {} (id {}) is at ({:.6g}, {:.6g}) m after {} (dt = {:.3g} s), beyond the "
          "domain widened by its size",
          totals_.steps + 1, time_, i, p.id[i], p.x[i], p.y[i], part, dt));
}

double Simulation::maxSpeed() const {
  double v2 = 0.0;
  for (std::size_t i = particles_.firstFluid(); i < particles_.size(); ++i)
    v2 = std::max(v2, particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i]);
  return std::sqrt(v2);
}

double Simulation::kineticEnergy() const {
  const double area = scene_.mps.l0 * scene_.mps.l0;
  double e = 0.0;
  for (std::size_t i = particles_.firstFluid(); i < particles_.size(); ++i)
    e += 0.5 * particles_.rho[i] * area * (particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i]);
  return e;
}

double Simulation::allowedDt() const {
  const MpsNumerics& m = scene_.mps;
  double dt = m.dt_max;
  const double u = maxSpeed();
  if (u > 0.0) dt = std::min(dt, m.courant * m.l0 / u);
  for (const auto& e : pipeline_) dt = std::min(dt, e->maxTimeStep());
  return std::min(dt, pairApproachDt());
}

double Simulation::pairApproachDt() const {
  // The Courant limit bounds each particle's move (courant l0), so a pair may close up to 2 courant l0 per step:
  // a pair already closer than that (a splash, a heavy sand particle in water) can pass through its collision
  // distance within one step, the collision (at x*) no longer sees it approach, and the number density and
  // pressure gradient of the near-overlapping pair (w = re/r - 1) kick both apart at many times the flow speed
  // (the sand run-up, docs/results.md). This limit keeps every pair's gap at x* above (1 - pair_courant) of its
  // gap at x^n.
  const double c = scene_.mps.pair_courant;
  const Particles& p = particles_;
  if (c <= 0.0 || x_built_.size() != p.size()) return std::numeric_limits<double>::infinity();
  const double re = kernel_.re_n;
  double dt = std::numeric_limits<double>::infinity();
  const auto first = static_cast<long>(p.firstFluid()), n = static_cast<long>(p.size());
  // A minimum: the same whatever the thread count.
#pragma omp parallel reduction(min : dt)
  for (const long i : neighbours_.rowsOfThisThread(first, n))
    for (const Neighbour& nb : neighbours_.within(i, re)) {
      if (nb.r >= re || nb.r <= 0.0) continue;
      const int j = nb.j;
      const double approach = ((p.vx[i] - p.vx[j]) * nb.dx + (p.vy[i] - p.vy[j]) * nb.dy) / nb.r;
      if (approach > 0.0) dt = std::min(dt, c * nb.r / approach);
    }
  return dt;
}

double stepTowards(double remaining, double allowed) {
  // The interval to the next output time is split into equal steps no longer than the allowed one (as OpenFOAM's
  // adjustable time step does towards a write time), instead of allowed steps and a remainder. Why: the PND source
  // b = relax rho (n* - n0)/(n0 dt^2) asks for the same displacement, relax times the density error, in any step,
  // so its velocity dx/dt grows as 1/dt and a tiny remainder step throws particles past the speed bound. Equal
  // steps are never shorter than half the allowed step unless the allowed step itself is.
  if (!(remaining > allowed)) return remaining;
  const double steps = std::ceil(remaining / allowed * (1.0 - 1e-12));
  return remaining / steps;
}

StepStats Simulation::step(double dt_limit) {
  StepStats stats;
  const int team = teams_ ? teams_->update() : omp_get_max_threads();
  if (teams_) omp_set_num_threads(team);
  team_thread_steps_ += team;
  ++team_steps_;
  // The pair limit of the time step reads the pairs at x^n.
  if (neighbours_at_start_ || scene_.mps.pair_courant > 0.0) ensureNeighbours();
  const double dt = stepTowards(dt_limit, allowedDt());
  stats.dt = dt;
  Particles& p = particles_;
  const std::size_t n = p.size(), first = p.firstFluid();

  x_old_.assign(p.x.begin(), p.x.end());
  y_old_.assign(p.y.begin(), p.y.end());
  ax_.assign(n, 0.0);
  ay_.assign(n, 0.0);
  StepContext ctx{scene_, kernel_, walls_, p, neighbours_, ax_, ay_, dt, time_, stats};

  std::size_t e = 0;
  for (; e < pipeline_.size() && pipeline_[e]->stage() <= Stage::Forces; ++e) {  // Materials, then Forces
    Stopwatch sw(times_.effects[e]);
    pipeline_[e]->apply(ctx);
  }
  // The rows of each thread as in the passes over the pairs (NeighbourList::rowsOfThisThread).
#pragma omp parallel
  for (const long i : neighbours_.rowsOfThisThread(static_cast<long>(first), static_cast<long>(n))) {
    p.vx[i] += dt * ax_[i];
    p.vy[i] += dt * ay_[i];
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
  }
  if (needs_predicted_state_) {
    checkReach("the predictor", dt);  // before the neighbour grid is sized by the particles
    ensureNeighbours();
    const bool corrections = e < pipeline_.size() && pipeline_[e]->stage() == Stage::Correction;
    if (corrections) {
      x_predicted_.assign(p.x.begin(), p.x.end());
      y_predicted_.assign(p.y.begin(), p.y.end());
    }
    for (; e < pipeline_.size() && pipeline_[e]->stage() == Stage::Correction; ++e) {
      Stopwatch sw(times_.effects[e]);
      pipeline_[e]->apply(ctx);
    }
    Stopwatch sw(times_.number_density);
    if (corrections) {
      // Corrections move a few particles (collisions, wall contact): only their pairs need new geometry.
      moved_.clear();
      for (std::size_t i = first; i < n; ++i)
        if (p.x[i] != x_predicted_[i] || p.y[i] != y_predicted_[i]) moved_.push_back(static_cast<int>(i));
      refreshGeometryOf(p, neighbours_, moved_);
    }
    numberDensity(p, neighbours_, kernel_.re_n, p.n);
  }
  for (; e < pipeline_.size() && pipeline_[e]->stage() != Stage::Accounting; ++e) {
    Stopwatch sw(times_.effects[e]);
    pipeline_[e]->apply(ctx);
  }

  {
    Stopwatch sw(times_.checks);
    long crossings = 0;
    bool finite = true;
#pragma omp parallel reduction(+ : crossings) reduction(&& : finite)
    for (const long i : neighbours_.rowsOfThisThread(static_cast<long>(first), static_cast<long>(n))) {
      finite &= std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]);
      if (walls_.crosses({x_old_[i], y_old_[i]}, {p.x[i], p.y[i]})) ++crossings;
    }
    if (!finite)
      throw DivergenceError(fmt::format("step {} at t = {:.6f} s: a particle position or velocity is not finite",
                                        totals_.steps + 1, time_));
    checkReach("the step", dt);
    std::size_t fastest = first;
    double fastest_speed2 = -1.0;
    for (std::size_t i = first; i < n; ++i) {
      const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
      if (v2 > fastest_speed2) fastest_speed2 = v2, fastest = i;
    }
    if (fastest_speed2 > speed_bound_ * speed_bound_)
      throw DivergenceError(fmt::format(
          "step {} at t = {:.6f} s: speed bound exceeded: particle {} (id {}) at ({:.6g}, {:.6g}) m moves at {:.4g} "
          "m/s, above {:.4g} m/s (mps.max_speed_factor = {} times the free-fall speed over the domain height)",
          totals_.steps + 1, time_, fastest, p.id[fastest], p.x[fastest], p.y[fastest], std::sqrt(fastest_speed2),
          speed_bound_, scene_.mps.max_speed_factor));
    if (!stats.ppe_converged)
      throw DivergenceError(
          fmt::format("step {} at t = {:.6f} s: the pressure Poisson solve did not converge (residual {:.3g} after {} "
                      "iterations, {} unknowns)",
                      totals_.steps + 1, time_, stats.ppe_residual, stats.ppe_iterations, stats.ppe_unknowns));
    if (crossings > 0 && totals_.wall_crossings == 0)
      spdlog::warn("step {} at t = {:.6f} s: {} particle(s) passed through a wall", totals_.steps + 1, time_,
                   crossings);
    totals_.wall_crossings += crossings;
  }
  for (; e < pipeline_.size(); ++e) {
    Stopwatch sw(times_.effects[e]);
    pipeline_[e]->apply(ctx);
  }

  time_ += dt;
  ++totals_.steps;
  totals_.lost_water += stats.lost_water;
  totals_.lost_sand += stats.lost_sand;
  totals_.ppe_iterations += stats.ppe_iterations;
  totals_.ppe_preconditioner_builds += stats.ppe_preconditioner_built;
  totals_.max_ppe_iterations = std::max(totals_.max_ppe_iterations, stats.ppe_iterations);
  return stats;
}

std::string Simulation::explain() const {
  std::string out = fmt::format("scene {} ({})\n", scene_.name, scene_.file.string());
  out += fmt::format("particles: {} fluid, {} fixed (wall + dummy), l0 = {} m\n", particles_.fluidCount(),
                     particles_.firstFluid(), scene_.mps.l0);
  std::size_t sand = 0;
  for (std::size_t i = particles_.firstFluid(); i < particles_.size(); ++i) sand += particles_.material[i] == kSand;
  if (scene_.column && scene_.column->sand_as_fraction && scene_.column->sand_fraction > 0.0)
    out += fmt::format(
        "materials: water (rho = {} kg/m3); the column's particles carry sand (rho = {} kg/m3) as a grain "
        "volume fraction c0 = {} (sand_carrier = \"fraction\")\n",
        scene_.water.density, scene_.sand.density, scene_.column->sand_fraction);
  else if (sand > 0)
    out += fmt::format("materials: {} water (rho = {} kg/m3), {} sand (rho = {} kg/m3) placed with seed {}\n",
                       particles_.fluidCount() - sand, scene_.water.density, sand, scene_.sand.density,
                       scene_.column ? scene_.column->seed : 0);
  else
    out += fmt::format("materials: water only (rho = {} kg/m3){}\n", scene_.water.density,
                       scene_.hasEffect("multi_density") ? "" : "; single density: no step reads a particle density");
  out += fmt::format(
      "kernel: w = re/r - 1; re = {:.3g} l0 (n, grad): n0 = {:.6g}; re = {:.3g} l0 (Laplacian): "
      "n0 = {:.6g}, lambda = {:.6g} m2\n",
      scene_.mps.re_density, kernel_.n0, scene_.mps.re_laplacian, kernel_.n0_lap, kernel_.lambda);
  out += fmt::format("time step: min(dt_max = {} s, Courant {} * l0 / max|u|", scene_.mps.dt_max, scene_.mps.courant);
  if (scene_.mps.pair_courant > 0.0)
    out += fmt::format(", {} * r_ij / approach speed of every pair within re", scene_.mps.pair_courant);
  for (const auto& e : pipeline_)
    if (std::isfinite(e->maxTimeStep())) out += fmt::format(", {} limit {:.3g} s", e->name(), e->maxTimeStep());
  out += "); the interval to the next output time in equal steps of at most that (no short remainder step)\n";
  out += fmt::format(
      "neighbour search: cell list with a {:.3g} l0 skin (rebuilt when a particle has moved half of "
      "it; candidates tested {}), used ",
      skin_ / scene_.mps.l0, neighbourSearchHasAvx512() ? "eight at a time with AVX-512" : "one at a time");
  out += neighbours_at_start_ ? "at x^n and at x*\n" : (needs_predicted_state_ ? "at x*\n" : "nowhere\n");
  out += "step:\n";
  int k = 1;
  bool predictor_shown = false, density_shown = false;
  for (const auto& e : pipeline_) {
    if (!predictor_shown && e->stage() >= Stage::Correction) {
      out += fmt::format("  {}. [core] predictor u* = u^n + dt a, x* = x^n + dt u*; neighbours at x*\n", k++);
      predictor_shown = true;
    }
    if (!density_shown && e->stage() >= Stage::Surface) {
      out += fmt::format("  {}. [core] number density n* (re = {:.3g} l0)\n", k++, scene_.mps.re_density);
      density_shown = true;
    }
    out += fmt::format("  {}. {:<16} {:<32} {}\n", k++, e->name(), fmt::format("[{}]", stageName(e->stage())),
                       e->describe());
  }
  out += fmt::format(
      "checks every step: finite state, speed below {:.3g} m/s, pressure solve converged, no particle "
      "through a wall\n",
      speed_bound_);
  out += "settings of each part (docs/scene-reference.md):\n";
  for (const SettingValues& v : activeParts()) {
    std::vector<std::string> items;
    for (const auto& [key, value] : v.listing()) items.push_back(key + " = " + value);
    out += fmt::format("  [{}] {}\n", v.table(),
                       items.empty() ? "(no settings)" : fmt::format("{}", fmt::join(items, ", ")));
  }
  return out;
}

nlohmann::json Simulation::settings() const {
  nlohmann::json effects = nlohmann::json::array();
  for (const auto& e : pipeline_)
    effects.push_back({{"name", e->name()}, {"stage", stageName(e->stage())}, {"settings", e->settings()}});
  const MpsNumerics& m = scene_.mps;
  return {{"l0", m.l0},
          {"courant", m.courant},
          {"dt_max", m.dt_max},
          {"pair_courant", m.pair_courant},
          {"re_density", m.re_density},
          {"re_laplacian", m.re_laplacian},
          {"n0", kernel_.n0},
          {"n0_laplacian", kernel_.n0_lap},
          {"lambda", kernel_.lambda},
          {"wall_layers", m.wall_layers},
          {"initial_jitter", m.initial_jitter},
          {"jitter_seed", m.jitter_seed},
          {"schemes", scene_.schemes},
          {"parts", partSettingsJson()},
          {"effects", effects}};
}

// The tables that configure this run: every named effect's and every chosen scheme's, in that order.
std::vector<SettingValues> Simulation::activeParts() const {
  std::vector<SettingValues> out;
  const PartRegistry& registry = PartRegistry::instance();
  for (const std::string& effect : scene_.effects) out.push_back(scene_.partSettings(registry.effect(effect)));
  for (const auto& [kind, declaration] : registry.kinds())
    if (const TableDeclaration* t = registry.scheme(kind, scene_.scheme(kind))) out.push_back(scene_.partSettings(*t));
  return out;
}

nlohmann::json Simulation::partSettingsJson() const {
  nlohmann::json out = nlohmann::json::object();
  for (const SettingValues& v : activeParts()) {
    nlohmann::json table = nlohmann::json::object();
    for (const auto& [key, value] : v.listing()) table[key] = value;
    out[v.table()] = table;
  }
  return out;
}

}  // namespace mpsv::mps
