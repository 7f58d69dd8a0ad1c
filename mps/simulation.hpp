// One MPS simulation: the particles of a scene and the step assembled from the scene's effects.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mps/effect.hpp"
#include "util/load_aware_teams.hpp"

namespace mpsv::mps {

// A run that can no longer be trusted (NaN, a failed pressure solve, a particle through a wall).
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Wall time spent per part of the step, in seconds.
struct StageTimes {
  double neighbours = 0.0;
  double number_density = 0.0;
  std::vector<double> effects;  // parallel to the pipeline
  double checks = 0.0;
};

struct Totals {
  long steps = 0;
  long lost_water = 0;
  long lost_sand = 0;
  long wall_crossings = 0;
  long ppe_iterations = 0;
  int max_ppe_iterations = 0;
  long ppe_failures = 0;
  long ppe_preconditioner_builds = 0;
};

// Everything a step reads from earlier steps, for checkpoints (mps/checkpoint.hpp): restored into a Simulation
// of the same scene, the following steps are bitwise those of the uninterrupted run. The PPE's warm start is the
// pressure in the particles. What an effect keeps from step to step (the multigrid hierarchy the pressure solve
// reuses) is not saved: a state is taken only where no effect carries anything into the next step
// (Simulation::resumable, Effect::carriesState).
struct SimulationState {
  Particles particles;
  double time = 0.0;
  Totals totals;
  StageTimes times;
  long neighbour_builds = 0;
  std::vector<double> x_built, y_built;  // positions at the last neighbour build (the Verlet reference)
  NeighbourList neighbours;              // the pairs of that build, in its order (sums follow it)
};

// The step towards an output time `remaining` ahead when the numerics allow `allowed`: remaining itself when it
// fits, else remaining split into ceil(remaining / allowed) equal steps.
double stepTowards(double remaining, double allowed);

class Simulation {
 public:
  // The neighbour list's skin in l0: built that far beyond the largest radius, it serves until some particle has
  // moved half of it.
  static constexpr double kSkin = 0.25;
  // The list as every step builds it: the largest radius plus the skin, the near part at the smaller radius.
  static void buildNeighbourList(const Particles& p, const KernelSet& k, NeighbourList& out);

  explicit Simulation(const Scene& scene);

  // Advances one step towards dt_limit ahead (an output time): of dt_limit / ceil(dt_limit / allowedDt()), so
  // that the interval is covered by equal steps, none longer than allowed and no short remainder step
  // (stepTowards). Throws DivergenceError.
  StepStats step(double dt_limit);
  // The time step the scene's numerics allow now.
  double allowedDt() const;

  // The assembled pipeline, human-readable (mpsverify explain).
  std::string explain() const;
  nlohmann::json settings() const;

  const Scene& scene() const { return scene_; }
  const KernelSet& kernel() const { return kernel_; }
  const WallGeometry& walls() const { return walls_; }
  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  const std::vector<std::unique_ptr<Effect>>& pipeline() const { return pipeline_; }
  const StageTimes& times() const { return times_; }
  // The most threads a step may use (OpenMP's limit), and the mean team size of the steps so far: unless OMP_DYNAMIC
  // is set, each step's teams take only the cores the machine's other processes leave free (util/load_aware_teams.hpp).
  int threadLimit() const { return thread_limit_; }
  double meanTeamThreads() const;
  const Totals& totals() const { return totals_; }
  double time() const { return time_; }
  double maxSpeed() const;
  // The pair limit of the time step (mps.pair_courant): min over approaching pairs of pair_courant r_ij / approach
  // speed, from the current neighbour list (infinity when off, or when the list is not that of these particles).
  double pairApproachDt() const;
  long neighbourBuilds() const { return neighbour_builds_; }
  double kineticEnergy() const;  // per unit width, J/m

  // True where no effect carries anything into the next step: a state saved now resumes bit for bit.
  bool resumable() const;
  SimulationState saveState() const;
  // Throws std::invalid_argument when the state does not fit this scene's particles.
  void restoreState(SimulationState state);

 private:
  std::vector<SettingValues> activeParts() const;
  nlohmann::json partSettingsJson() const;
  Scene scene_;
  KernelSet kernel_;
  WallGeometry walls_;
  Particles particles_;
  std::vector<std::unique_ptr<Effect>> pipeline_;
  bool neighbours_at_start_ = false;
  bool needs_predicted_state_ = false;
  // Verlet list: built with a skin beyond the largest radius and reused (geometry refreshed) until some
  // particle has moved half the skin since the build.
  void ensureNeighbours();
  void checkReach(const char* part, double dt) const;  // throws DivergenceError
  NeighbourList neighbours_;
  double skin_ = 0.0;
  std::vector<double> x_built_, y_built_;
  long neighbour_builds_ = 0;
  std::vector<double> ax_, ay_, x_old_, y_old_, x_predicted_, y_predicted_;
  std::vector<int> moved_;
  StageTimes times_;
  Totals totals_;
  double time_ = 0.0;
  double speed_bound_ = 0.0;  // m/s, from mps.max_speed_factor
  int thread_limit_ = 1;
  std::optional<LoadAwareTeams> teams_;
  long team_thread_steps_ = 0, team_steps_ = 0;
};

}  // namespace mpsv::mps
