// Checkpoints of an MPS run: the whole simulation state and where the run's output stands, in one binary file,
// so that `mpsverify mps SCENE --out DIR --resume` continues an interrupted run with the same series.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mps/simulation.hpp"

namespace mpsv::mps {

// A checkpoint that cannot be read or does not belong to the run.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the steps since the last series row add up to (the row's steps, dt, PPE iterations, surface count).
struct SeriesAccumulator {
  long steps = 0;
  long ppe_iterations = 0;
  int surface = 0;
  double dt = 0.0;
};

// Where the run's output stands.
struct RunProgress {
  long next_row = 1;  // the series row the run steps towards
  SeriesAccumulator accumulator;
  int snapshot_index = 0;                                 // the next snapshot's number
  std::uint64_t series_bytes = 0;                         // series.csv up to the last complete row
  std::uint64_t pressure_bytes = 0;                       // pressure.csv likewise (0: the scene has no sensors)
  std::vector<std::pair<double, std::string>> snapshots;  // the .pvd entries so far
  double wall_seconds = 0.0;                              // spent by the run before the checkpoint
  int resumes = 0;                                        // how often the run was resumed before
};

struct Checkpoint {
  std::uint64_t fingerprint = 0;  // runFingerprint() of the run that wrote it
  SimulationState state;
  RunProgress progress;
};

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

// Writes the checkpoint atomically (a temporary file renamed over the old one). Throws CheckpointError.
void writeCheckpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
// Throws CheckpointError naming the file when it is missing, truncated or not a checkpoint.
Checkpoint readCheckpoint(const std::filesystem::path& file);

// A hash of everything that decides a run's series: the effective settings and effects, the time control, the
// probes and the initial particles. Call on a freshly constructed Simulation.
std::uint64_t runFingerprint(const Simulation& sim);

}  // namespace mpsv::mps
