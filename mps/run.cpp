#include "mps/run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "compare/definitions.hpp"
#include "compare/pressure_sensors.hpp"
#include "mps/checkpoint.hpp"
#include "mps/output.hpp"
#include "mps/simulation.hpp"
#include "scene/output_contract.hpp"
#include "util/progress.hpp"

namespace mpsv::mps {
namespace {

compare::ParticleSample sampleOf(const Simulation& sim) {
  const Particles& p = sim.particles();
  compare::ParticleSample s;
  const Scene& scene = sim.scene();
  s.spacing = scene.mps.l0;
  // A mixture particle (sand_carrier = "fraction") holds the sand its density says; a sand particle is all sand.
  const bool fractions = scene.column && scene.column->sand_as_fraction;
  for (std::size_t i = p.firstFluid(); i < p.size(); ++i) {
    s.position.push_back({p.x[i], p.y[i]});
    double share = p.material[i] == kSand ? 1.0 : 0.0;
    if (fractions && share == 0.0 && scene.sand.density > scene.water.density)
      share = sandFraction(p.rho[i], scene.water.density, scene.sand.density);
    s.sand_share.push_back(share);
  }
  return s;
}

// One row of pressure.csv: the time and every sensor's reading of the fluid particles' pressure, at the positions
// of the row's sample (the fluid particles in order).
std::string pressureRow(const Simulation& sim, const compare::ParticleSample& sample) {
  const Particles& p = sim.particles();
  const Scene& scene = sim.scene();
  const std::vector<double> pressure(p.p.begin() + static_cast<std::ptrdiff_t>(p.firstFluid()), p.p.end());
  const double band = scene.probes.pressure_band * scene.mps.l0;
  std::string row = fmt::format("{:.6f}", sim.time());
  for (const PressureSensor& sensor : scene.probes.pressure)
    row += fmt::format(",{:.6g}", compare::particleSensorPressure(sensor, sample.position, pressure, band));
  row += '\n';
  return row;
}

std::string pressureHeader(const Scene& scene) {
  std::string header = "t";
  for (const PressureSensor& sensor : scene.probes.pressure) header.append(",").append(sensor.name);
  header += '\n';
  return header;
}

// Reopens a row file of an interrupted run at its size at the checkpoint: rows written after it go.
void reopenAt(const std::filesystem::path& file, std::uint64_t bytes, std::ofstream& stream) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size < bytes)
    throw CheckpointError(
        fmt::format("{}: shorter than at the checkpoint ({} bytes); cannot resume", file.string(), bytes));
  std::filesystem::resize_file(file, bytes);
  stream.open(file, std::ios::app);
}

const std::string kSeriesHeader = contract::seriesHeader(
    "lost,particles,kinetic_energy,max_speed,steps,dt,ppe_iterations,surface_particles,wall_crossings,sand_volume");

}  // namespace

namespace {

// run.json of an MPS run (the output contract's fields, then the MPS diagnostics and the effective settings).
nlohmann::json runRecord(const Simulation& sim, double wall, const std::string& status, int resumes) {
  const Scene& scene = sim.scene();
  const Particles& p = sim.particles();
  const auto& tot = sim.totals();
  const auto& times = sim.times();
  nlohmann::json stage_times = {
      {"neighbour_search", times.neighbours}, {"number_density", times.number_density}, {"checks", times.checks}};
  for (std::size_t e = 0; e < sim.pipeline().size(); ++e) {
    const auto& effect = *sim.pipeline()[e];
    stage_times[effect.name()] = times.effects[e];
    const nlohmann::json parts = effect.timings();
    for (const auto& [part, seconds] : parts.items()) stage_times[effect.name() + "." + part] = seconds;
  }
  const long particle_steps_fluid = tot.steps * static_cast<long>(p.fluidCount());
  nlohmann::json run = {
      {"code", "mps"},
      {"scene", scene.name},
      {"scene_file", scene.file.string()},
      {"l0", scene.mps.l0},
      {"elements", p.size()},
      {"fluid_particles", p.fluidCount()},
      {"fixed_particles", p.firstFluid()},
      {"steps", tot.steps},
      {"neighbour_builds", sim.neighbourBuilds()},
      {"end_time", sim.time()},
      {"wall_seconds", wall},
      {"threads", sim.threadLimit()},
      {"mean_team_threads", sim.meanTeamThreads()},
      {"particle_steps_per_second", wall > 0 ? static_cast<double>(tot.steps) * p.size() / wall : 0.0},
      {"fluid_particle_steps_per_second", wall > 0 ? particle_steps_fluid / wall : 0.0},
      {"lost_particles", {{"water", tot.lost_water}, {"sand", tot.lost_sand}}},
      {"wall_crossings", tot.wall_crossings},
      {"ppe",
       {{"mean_iterations", tot.steps ? static_cast<double>(tot.ppe_iterations) / tot.steps : 0.0},
        {"max_iterations", tot.max_ppe_iterations},
        {"preconditioner_builds", tot.ppe_preconditioner_builds}}},
      {"stage_seconds", stage_times},
      {"status", status},
      {"resumes", resumes},
      {"settings", sim.settings()},
  };
  return run;
}

// Restores the state of an interrupted run from its checkpoint and reopens its output where the checkpoint left it.
void resumeOutput(Simulation& sim, const std::filesystem::path& out, std::uint64_t fingerprint,
                  RunProgress& progress_state, std::ofstream& series, std::ofstream& pressure, PvdIndex& pvd) {
  namespace fs = std::filesystem;
  const Scene& scene = sim.scene();
  const fs::path checkpoint_file = out / kCheckpointFile;
  Checkpoint c = readCheckpoint(checkpoint_file);
  if (c.fingerprint != fingerprint)
    throw CheckpointError(
        fmt::format("{}: the checkpoint belongs to another scene or other settings (--set) than "
                    "this run; resume with the same scene and --set values",
                    checkpoint_file.string()));
  try {
    sim.restoreState(std::move(c.state));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(fmt::format("{}: {}", checkpoint_file.string(), e.what()));
  }
  progress_state = std::move(c.progress);
  reopenAt(out / contract::kSeriesFile, progress_state.series_bytes, series);
  if (!scene.probes.pressure.empty()) reopenAt(out / contract::kPressureFile, progress_state.pressure_bytes, pressure);
  for (const auto& [t, name] : progress_state.snapshots) pvd.add(t, name);
  ++progress_state.resumes;
  spdlog::info("resuming {} at t = {:.6f} s, step {}", scene.name, sim.time(), sim.totals().steps);
}

// Starts the output of a new run: the fixed particles, the series header (and the pressure sensors' header).
void startOutput(const Simulation& sim, const std::filesystem::path& out, RunProgress& progress_state,
                 std::ofstream& series, std::ofstream& pressure) {
  std::filesystem::create_directories(out / "snapshots");
  writeVtu(out / "snapshots" / "walls.vtu", sim.particles(), ParticleGroup::Fixed);
  series.open(out / contract::kSeriesFile);
  series << kSeriesHeader;
  progress_state.series_bytes = kSeriesHeader.size();
  if (sim.scene().probes.pressure.empty()) return;
  const std::string header = pressureHeader(sim.scene());
  pressure.open(out / contract::kPressureFile);
  pressure << header;
  progress_state.pressure_bytes = header.size();
}

}  // namespace

nlohmann::json runMps(const Scene& scene, const std::filesystem::path& out, const RunOptions& options) {
  Simulation sim(scene);
  return runMps(sim, out, options);
}

nlohmann::json runMps(Simulation& sim, const std::filesystem::path& out, const RunOptions& options) {
  namespace fs = std::filesystem;
  const auto wall_start = std::chrono::steady_clock::now();
  const Scene& scene = sim.scene();
  if (sim.totals().steps != 0) throw std::logic_error("runMps: the simulation has already stepped");
  const std::uint64_t fingerprint = runFingerprint(sim);
  const fs::path checkpoint_file = out / kCheckpointFile;
  const Particles& p = sim.particles();

  RunProgress progress_state;
  std::ofstream series, pressure;
  PvdIndex pvd(out / "particles.pvd");
  if (options.resume)
    resumeOutput(sim, out, fingerprint, progress_state, series, pressure, pvd);
  else
    startOutput(sim, out, progress_state, series, pressure);
  if (!series) throw std::runtime_error(fmt::format("{}: cannot write {}", out.string(), contract::kSeriesFile));
  const bool sensors = !scene.probes.pressure.empty();
  if (sensors && !pressure)
    throw std::runtime_error(fmt::format("{}: cannot write {}", out.string(), contract::kPressureFile));

  SeriesAccumulator& acc = progress_state.accumulator;
  auto writeRow = [&] {
    const compare::ParticleSample sample = sampleOf(sim);
    const auto m = compare::measureParticles(sample, scene.probes);
    const auto& tot = sim.totals();
    const std::string row = fmt::format("{},{},{},{:.6g},{:.6g},{},{:.4g},{:.4g},{},{},{:.10g}\n",
                                        compare::particleSeriesColumns(sim.time(), m), tot.lost_water + tot.lost_sand,
                                        p.fluidCount(), sim.kineticEnergy(), sim.maxSpeed(), tot.steps, acc.dt,
                                        acc.steps ? static_cast<double>(acc.ppe_iterations) / acc.steps : 0.0,
                                        acc.surface, tot.wall_crossings, m.sand_volume);
    series << row;
    series.flush();
    progress_state.series_bytes += row.size();
    acc = {};
    if (!sensors) return;
    const std::string pressure_row = pressureRow(sim, sample);
    pressure << pressure_row;
    pressure.flush();
    progress_state.pressure_bytes += pressure_row.size();
  };
  auto writeSnapshot = [&](const Particles& particles, double time) {
    const std::string name = fmt::format("snapshots/particles_{:05d}.vtu", progress_state.snapshot_index++);
    writeVtu(out / name, particles, ParticleGroup::Fluid);
    pvd.add(time, name);
    progress_state.snapshots.emplace_back(time, name);
    return name;
  };
  auto wallSeconds = [&] {
    return progress_state.wall_seconds +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };

  const double end = scene.time.end;
  const double interval = scene.time.output_interval;
  const auto rows_per_snapshot =
      std::max<long>(1, std::lround(scene.time.snapshot_interval / scene.time.output_interval));
  const long rows = static_cast<long>(std::ceil(end / interval - 1e-9));
  Progress progress(fmt::format("mps {}", scene.name), end);
  if (!options.resume) {
    writeRow();
    writeSnapshot(p, sim.time());
  }

  std::string failure;
  nlohmann::json last_good_snapshot;
  int stop_signal = 0;
  // The state before the step under way: a step that fails has already moved the particles, and the
  // snapshot of a diverged run shows the last state that passed every check.
  Particles last_good;
  double last_good_time = 0.0;
  try {
    for (long& k = progress_state.next_row; k <= rows && stop_signal == 0; ++k) {
      const double target = std::min(end, static_cast<double>(k) * interval);
      while (sim.time() < target - 1e-12 * std::max(1.0, target)) {
        last_good = p;
        last_good_time = sim.time();
        const StepStats st = sim.step(target - sim.time());
        ++acc.steps;
        acc.ppe_iterations += st.ppe_iterations;
        acc.surface = st.surface_particles;
        acc.dt = st.dt;
        if (options.progress)
          progress.update(sim.time(), sim.totals().steps, fmt::format("{} particles", p.fluidCount()));
        // A stop waits for a step after which no effect carries anything over (at most a few steps), so that the
        // checkpoint resumes bit for bit.
        if (options.stop != nullptr && *options.stop != 0 && sim.resumable()) {
          stop_signal = *options.stop;
          break;
        }
      }
      if (stop_signal != 0 && sim.time() < target - 1e-12 * std::max(1.0, target)) break;  // row k unfinished
      writeRow();
      if (k % rows_per_snapshot == 0 || k == rows) writeSnapshot(p, sim.time());
      if (stop_signal != 0) {
        ++k;  // row k is written: the resumed run starts at the next
        break;
      }
    }
  } catch (const DivergenceError& e) {
    failure = e.what();
    const std::string name = writeSnapshot(last_good, last_good_time);
    last_good_snapshot = {{"file", name}, {"time", last_good_time}, {"step", sim.totals().steps}};
    spdlog::error("{}; the last good state (t = {:.6f} s) is in {}", failure, last_good_time, (out / name).string());
  }
  const double wall = wallSeconds();
  const auto& tot = sim.totals();
  if (options.progress) progress.finish(sim.time(), tot.steps, fmt::format("{} particles", p.fluidCount()));

  std::string status = contract::kCompleted;
  if (!failure.empty()) status = contract::kDiverged;
  if (stop_signal != 0) {
    status = contract::kInterrupted;
    progress_state.wall_seconds = wall;
    writeCheckpoint(checkpoint_file, {fingerprint, sim.saveState(), progress_state});
  }

  nlohmann::json run = runRecord(sim, wall, status, progress_state.resumes);
  if (!failure.empty()) run["failure"] = failure;
  if (!last_good_snapshot.is_null()) run["last_good_snapshot"] = last_good_snapshot;
  if (stop_signal != 0) run["checkpoint"] = kCheckpointFile;
  std::ofstream(out / contract::kRunFile) << run.dump(2) << "\n";
  if (tot.lost_water + tot.lost_sand > 0)
    spdlog::info("{} particles left the domain and were removed ({} water, {} sand)", tot.lost_water + tot.lost_sand,
                 tot.lost_water, tot.lost_sand);
  if (tot.wall_crossings > 0) spdlog::warn("{} particle moves passed through a wall", tot.wall_crossings);
  if (!failure.empty()) throw DivergenceError(failure);
  if (stop_signal != 0)
    throw Interrupted(stop_signal, fmt::format("stopped by signal {} at t = {:.6f} s (step {}); checkpoint {}",
                                               stop_signal, sim.time(), tot.steps, checkpoint_file.string()));
  fs::remove(checkpoint_file);  // a finished run has nothing to resume
  return run;
}

}  // namespace mpsv::mps
