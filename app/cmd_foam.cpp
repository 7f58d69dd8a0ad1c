// `mpsverify foam SCENE --out DIR [--set key=value ...] [--np N] [--force]`: writes the interFoam case of a
// scene, runs it and extracts series.csv and run.json (docs/architecture.md, output contract).
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/command.hpp"
#include "app/common.hpp"
#include "foam_cases/balance.hpp"
#include "foam_cases/case_writer.hpp"
#include "foam_cases/pressure_series.hpp"
#include "foam_cases/runner.hpp"
#include "foam_cases/series.hpp"
#include "scene/output_contract.hpp"

namespace mpsv::app {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct FoamOptions {
  SceneOptions scene;
  std::string out;
  int processes = 1;
  bool force = false;
  bool case_only = false;
  bool quiet = false;
};

json settingsJson(const Scene& s, const std::vector<Override>& overrides, int np) {
  json sets = json::array();
  for (const auto& o : overrides) sets.push_back(o.path + "=" + o.value);
  return {
      {"foam",
       {{"cell", s.foam.cell},
        {"max_co", s.foam.max_co},
        {"max_alpha_co", s.foam.max_alpha_co},
        {"max_delta_t", s.foam.max_delta_t},
        {"air_density", s.foam.air_density},
        {"air_viscosity", s.foam.air_viscosity},
        {"surface_tension", s.foam.surface_tension},
        {"solver", s.foam.solver}}},
      {"time", {{"end", s.time.end}, {"output", s.time.output_interval}, {"snapshot", s.time.snapshot_interval}}},
      {"gravity", {s.gravity.x, s.gravity.y}},
      {"water", {{"density", s.water.density}, {"viscosity", s.water.viscosity}}},
      {"processes", np},
      {"overrides", sets},
  };
}

json meshJson(const foam::MeshPlan& plan) {
  const auto& g = plan.grid;
  return {{"nx", g.nx},
          {"ny", g.ny},
          {"dx", g.dx},
          {"dy", g.dy},
          {"depth", g.depth},
          {"box", {g.x0, g.y0, g.x1(), g.y1()}},
          {"grid_angle_degrees", g.angleDegrees()},
          {"grid_origin", {g.origin.x, g.origin.y}},
          {"grid_cells", g.cells()},
          {"fluid_cells", plan.fluidCells()},
          {"removed_cells", g.cells() - plan.fluidCells()},
          {"staircase_boxes", plan.solid.size()}};
}

void writeJson(const fs::path& file, const json& j) {
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
}

// The function objects' values at the series times, against the series (an independent cross-check).
json crossCheck(const fs::path& dir, const std::vector<foam::SeriesRow>& rows, double depth, bool reservoir) {
  auto at = [](const std::vector<std::pair<double, double>>& fo, double t) -> std::optional<double> {
    for (const auto& [ft, v] : fo)
      if (std::abs(ft - t) <= 1e-7 * std::max(1.0, t)) return v;
    return std::nullopt;
  };
  json out;
  const auto water = foam::readFunctionObject(dir, "waterVolume", "volFieldValue.dat", 0);
  double worst = 0.0;
  int matched = 0;
  for (const auto& r : rows)
    if (auto v = at(water, r.t)) {
      worst = std::max(worst, std::abs(*v / depth - r.m.fluid_volume) / std::max(r.m.fluid_volume, 1e-300));
      ++matched;
    }
  out["water_volume"] = {{"times_matched", matched}, {"max_relative_difference", worst}};
  // fieldExtents on the wall faces: its x max against front_x while the front is the rightmost wet wall face.
  const auto extents = foam::readFunctionObject(dir, "bedExtents", "fieldExtents.dat", 3);
  json fronts = json::array();
  for (const auto& r : rows)
    if (auto v = at(extents, r.t)) fronts.push_back({r.t, r.m.front_x, *v});
  out["front_x_vs_wall_extents"] = fronts;
  if (reservoir) {
    const auto res = foam::readFunctionObject(dir, "reservoirVolume", "volFieldValue.dat", 0);
    double diff = 0.0;
    matched = 0;
    for (const auto& r : rows)
      if (auto v = at(res, r.t)) {
        diff = std::max(diff, std::abs(*v / depth - r.m.overflow_volume));
        ++matched;
      }
    out["overflow_volume"] = {{"times_matched", matched}, {"max_abs_difference_m2", diff}};
  }
  return out;
}

int runFoam(const FoamOptions& o) {
  const auto overrides = o.scene.overrides();
  const Scene scene = o.scene.load();
  const foam::MeshPlan planned = foam::planMesh(scene);  // scene errors before anything is written
  const int np = std::max(1, o.processes);
  if (!o.case_only)
    foam::checkOpenFoam(np, planned, scene.probes.reservoir.has_value() || !scene.probes.pressure.empty(),
                        scene.foam.solver);

  const fs::path dir = o.out;
  claimOutputDirectory(dir, o.force);
  const foam::MeshPlan plan = foam::writeCase(scene, dir, {np});
  fs::copy_file(scene.file, dir / "scene.toml", fs::copy_options::overwrite_existing);
  const auto& g = plan.grid;
  fmt::print("foam: case {} for scene '{}': {} x {} cells of {:.4g} x {:.4g} m, {} removed (staircase), {} left{}\n",
             dir.string(), scene.name, g.nx, g.ny, g.dx, g.dy, g.cells() - plan.fluidCells(), plan.fluidCells(),
             g.turned() ? fmt::format("; grid turned by {:.6g} degrees about ({}, {})", g.angleDegrees(), g.origin.x,
                                      g.origin.y)
                        : std::string());
  if (o.case_only) return 0;

  json run = {{"code", "interFoam"},
              {"scene", scene.name},
              {"scene_file", fs::absolute(scene.file).string()},
              {"cell", scene.foam.cell},
              {"elements", plan.fluidCells()},
              {"mesh", meshJson(plan)},
              {"settings", settingsJson(scene, overrides, np)}};
  foam::RunResult result;
  try {
    result = foam::runCase(dir, scene, plan, {np, !o.quiet});
  } catch (const foam::StageError& e) {
    run[contract::field::kStatus] = contract::kFailed;
    run["failed_stage"] = e.stage();
    run["time_reached"] = e.timeReached();
    run["log"] = e.log().string();
    run["message"] = e.what();
    writeJson(dir / contract::kRunFile, run);
    throw std::runtime_error(fmt::format("{}\n(the partial case stays in {})", e.what(), dir.string()));
  }

  const auto rows = foam::extractSeries(dir, scene, std::min(g.dx, g.dy));
  if (rows.empty()) throw std::runtime_error(fmt::format("{}: no time directory holds alpha.water", dir.string()));
  const double v0 = rows.front().m.fluid_volume;
  if (!(v0 > 0))
    throw std::runtime_error(
        fmt::format("{}: setFields put no water into the mesh: no cell centre lies in the scene's column or pools "
                    "(keys 'column', 'pools'); see {}",
                    scene.file.string(), (dir / "log.setFields").string()));
  foam::writeSeriesCsv(dir / contract::kSeriesFile, rows);

  double balance = 0.0;
  for (const auto& r : rows) balance = std::max(balance, std::abs(r.m.fluid_volume - v0) / v0);
  const double total_wall = result.wall_seconds;
  run[contract::field::kStatus] = contract::kCompleted;
  run["steps"] = result.steps;
  run["wall_seconds"] = total_wall;
  run["solver_wall_seconds"] = result.solver_wall_seconds;
  run["time_reached"] = result.time_reached;
  run["delta_t"] = {{"min", result.min_delta_t}, {"max", result.max_delta_t}};
  run["max_courant"] = result.max_courant;
  run["openfoam_version"] = result.openfoam_version;
  run["series_rows"] = rows.size();
  run["initial_water_volume"] = v0;
  if (scene.column) run["column_volume"] = scene.column->width * scene.column->height;
  run["final_water_volume"] = rows.back().m.fluid_volume;
  run["final_overflow_volume"] = rows.back().m.overflow_volume;
  run["volume_balance_max"] = balance;
  run["volume_balance_final"] = std::abs(rows.back().m.fluid_volume - v0) / v0;
  run["logs"] = result.stages;
  run["crosscheck"] = crossCheck(dir, rows, g.depth, scene.probes.reservoir.has_value());
  // Wall pressure sensors: pressure.csv beside series.csv, and its cross-check against the function objects.
  if (!scene.probes.pressure.empty()) run["crosscheck"]["wall_pressure"] = foam::writePressureSeries(dir, scene);
  // Every step, from the function objects: alpha in [0, 1], and the water in the mesh plus what left over the top.
  const auto bounds = foam::readAlphaBounds(dir);
  const auto water = foam::readWaterBalance(dir, v0, g.depth, foam::alphaFluxOf(scene.foam.solver).volume_per_step);
  if (bounds) run["alpha_bounds"] = bounds->toJson();
  if (water) run["water_balance"] = water->toJson();
  writeJson(dir / contract::kRunFile, run);
  fmt::print("foam: {} steps to t = {} s in {:.1f} s wall ({:.1f} s solver); volume balance {:.3e}; {} rows in {}\n",
             result.steps, result.time_reached, total_wall, result.solver_wall_seconds, balance, rows.size(),
             (dir / contract::kSeriesFile).string());
  if (bounds)
    fmt::print("foam: alpha.water in [{:.3e}, 1 + {:.3e}] over {} steps\n", bounds->min, bounds->max - 1.0,
               bounds->steps);
  if (water)
    fmt::print("foam: water balance with the outflow over the top ({:.3e} of V0): max |V + Q - V0| / V0 = {:.3e}\n",
               water->outflow_fraction, water->max_error);
  return 0;
}

RegisterCommand reg{"foam", "write the OpenFOAM interFoam case of a scene, run it, extract series.csv",
                    [](CLI::App& sub) -> std::function<int()> {
                      auto o = std::make_shared<FoamOptions>();
                      o->scene.add(sub);
                      sub.add_option("--out", o->out, "case / output directory")->required();
                      sub.add_option("--np", o->processes, "MPI processes (decomposePar + mpirun when > 1)")
                          ->check(CLI::Range(1, 1024));
                      sub.add_flag("--force", o->force, "overwrite a non-empty output directory");
                      sub.add_flag("--case-only", o->case_only, "write the case and stop (no OpenFOAM run)");
                      sub.add_flag("--quiet", o->quiet, "no progress lines");
                      return [o] { return runFoam(*o); };
                    }};

}  // namespace
}  // namespace mpsv::app
