// Runs a generated case through OpenFOAM: blockMesh, topoSet/subsetMesh (staircase), topoSet (reservoir zone,
// pressure sensor zones), setFields, interFoam (serial, or decomposePar + mpirun + reconstructPar), each with its
// log in the case.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "foam_cases/case_writer.hpp"

namespace mpsv::foam {

// A stage that failed. The message names the stage, the simulated time reached and the log file.
class StageError : public std::runtime_error {
 public:
  StageError(std::string stage, double time_reached, std::filesystem::path log, const std::string& message)
      : std::runtime_error(message), stage_(std::move(stage)), time_(time_reached), log_(std::move(log)) {}
  const std::string& stage() const { return stage_; }
  double timeReached() const { return time_; }
  const std::filesystem::path& log() const { return log_; }

 private:
  std::string stage_;
  double time_;
  std::filesystem::path log_;
};

struct RunOptions {
  int processes = 1;
  bool show_progress = true;
};

struct RunResult {
  long steps = 0;             // solver time steps
  double time_reached = 0.0;  // s, simulated
  double wall_seconds = 0.0;  // all stages
  double solver_wall_seconds = 0.0;
  double min_delta_t = 0.0, max_delta_t = 0.0;
  double max_courant = 0.0;
  std::string openfoam_version;
  std::vector<std::string> stages;  // in the order run, each with its log file
};

// What the solver log says so far (also used by the tests on logs of real runs).
struct SolverLogState {
  double time = 0.0;
  double delta_t = 0.0;
  double min_delta_t = 0.0, max_delta_t = 0.0;
  double courant_max = 0.0;       // the last step's
  double courant_max_seen = 0.0;  // over the run
  long steps = 0;
  bool fpe = false;   // floating point exception trapped
  std::string fatal;  // the first FOAM FATAL ERROR paragraph
  std::string version;
  void parse(const std::string& text);  // feeds complete lines; keeps an incomplete last line for later
 private:
  std::string pending_;
  bool in_fatal_ = false;
  int fatal_lines_ = 0;
};

// The executables a run needs (`solver`: the scene's foam.solver), looked up on PATH, and OpenFOAM's installation
// (WM_PROJECT_DIR, set to /usr/share/openfoam when unset and present). Throws StageError (stage "OpenFOAM") saying
// what is missing.
void checkOpenFoam(int processes, const MeshPlan& plan, bool needs_zones, const std::string& solver = "interFoam");

// Runs the case written by writeCase. On failure throws StageError; the partial case stays on disk.
RunResult runCase(const std::filesystem::path& dir, const Scene& scene, const MeshPlan& plan,
                  const RunOptions& options);

}  // namespace mpsv::foam
