// Writes an interFoam case from a scene (see case_writer.hpp).
#include "foam_cases/case_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

#include "compare/pressure_sensors.hpp"
#include "foam_cases/templates.hpp"

namespace mpsv::foam {
namespace fs = std::filesystem;
namespace {

// Numbers as OpenFOAM reads them back exactly.
std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;  // rounding residue of grid lines through zero
  return fmt::format("{:.12g}", v);
}

void writeFile(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
  out << text << "\n// ************************************************************************* //\n";
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", file.string()));
}

void writeDict(const fs::path& dir, const std::string& location, const std::string& object, const std::string& cls,
               const std::string& body) {
  writeFile(dir / location / object, templates::header(cls, object, location) + body);
}

double signedArea(const std::vector<Vec2>& loop) {
  double a = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec2 p = loop[k], q = loop[(k + 1) % loop.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

// Winding number of the closed loop around p (non-zero: inside).
int winding(const std::vector<Vec2>& loop, Vec2 p) {
  int w = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec2 a = loop[k], b = loop[(k + 1) % loop.size()];
    const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y) {
      if (b.y > p.y && side > 0) ++w;
    } else if (b.y <= p.y && side < 0) {
      --w;
    }
  }
  return w;
}

// A wall polyline closed over the open top (see onFluidSide).
std::vector<Vec2> closedLoop(const Wall& wall, double top) {
  std::vector<Vec2> loop = wall.points;
  const Vec2 first = loop.front(), last = loop.back();
  if (first.x == last.x && first.y == last.y) {
    loop.pop_back();
    return loop;
  }
  loop.push_back({last.x, top});
  loop.push_back({first.x, top});
  return loop;
}

// The fields written at every output time: alpha.water and U for series.csv, p for pressure.csv when the scene
// has wall pressure sensors.
std::string seriesFieldsObject(const Scene& s) {
  const bool sensors = !s.probes.pressure.empty();
  return fmt::format(R"(    // {1} at every output time: series.csv is computed from {2}.
    seriesFields
    {{
        type            writeObjects;
        libs            ("libutilityFunctionObjects.so");
        objects         (alpha.water U{3});
        writeControl    adjustableRunTime;
        writeInterval   {0};
    }}
)",
                     num(s.time.output_interval), sensors ? "alpha.water, U and p" : "alpha.water and U",
                     sensors ? "alpha.water and U, pressure.csv from p" : "these fields", sensors ? " p" : "");
}

std::string bedExtentsObject(const Scene& s) {
  return fmt::format(R"(
    // Extent of alpha.water >= 0.5 on the wall faces (zeroGradient: the values of the cells along the walls).
    // Its x max is the front while the water touches no wall further right.
    bedExtents
    {{
        type            fieldExtents;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.water);
        threshold       0.5;
        internalField   no;
        patches         ({1});
        writeControl    adjustableRunTime;
        writeInterval   {0};
    }}
)",
                     num(s.time.output_interval), kWallPatch);
}

// The every-step measures of the volume balance and the boundedness (foam_cases/balance.hpp).
std::string balanceObjects(double depth, const std::string& solver) {
  return fmt::format(R"(
    // Water volume of the whole domain [m3 for a depth of {0} m] at every time step: the volume balance
    // (foam_cases/balance.hpp), and the cross-check of series.csv at the output times.
    waterVolume
    {{
        type            volFieldValue;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.water);
        operation       volIntegrate;
        regionType      all;
        writeFields     false;
        log             false;
        writeControl    timeStep;
        writeInterval   1;
    }}

    // Water leaving over the open top at every time step: the summed alpha flux that the solver advanced alpha
    // with (positive outward; a rate or the step's volume, case_writer.hpp), summed over the steps by the balance.
    atmosphereOutflow
    {{
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        fields          ({2});
        operation       sum;
        regionType      patch;
        name            {1};
        writeFields     false;
        log             false;
        writeControl    timeStep;
        writeInterval   1;
    }}

    // Smallest and largest alpha.water over all cells at every time step: boundedness in [0, 1].
    alphaBounds
    {{
        type            fieldMinMax;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.water);
        mode            component;  // the signed value (a scalar has one component)
        location        false;
        log             false;
        writeControl    timeStep;
        writeInterval   1;
    }}
)",
                     num(depth), kTopPatch, alphaFluxOf(solver).field);
}

std::string reservoirObject(const Scene& s) {
  return fmt::format(R"(
    // Water volume in the reservoir cell zone (cells whose centre lies in probes.reservoir): the overflow.
    reservoirVolume
    {{
        type            volFieldValue;
        libs            ("libfieldFunctionObjects.so");
        fields          (alpha.water);
        operation       volIntegrate;
        regionType      cellZone;
        name            {1};
        writeFields     false;
        log             false;
        writeControl    adjustableRunTime;
        writeInterval   {0};
    }}
)",
                     num(s.time.output_interval), kReservoirZone);
}

// The area mean of p at every output time over the atmosphere patch (the gauge reference) and over each
// sensor's face zone: OpenFOAM's own reading of the sensors, against pressure.csv (foam_cases/pressure_series.hpp).
std::string pressureObjects(const Scene& s) {
  const std::string every = num(s.time.output_interval);
  auto areaAverage = [&](const std::string& name, const char* region, const std::string& on) {
    return fmt::format(R"(    {0}
    {{
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        fields          (p);
        operation       areaAverage;
        regionType      {1};
        name            {2};
        writeFields     false;
        log             false;
        writeControl    adjustableRunTime;
        writeInterval   {3};
    }}
)",
                       name, region, on, every);
  };
  std::string f = "\n    // The gauge reference of the wall pressure sensors: the area mean of p over the open top.\n" +
                  areaAverage(kAtmospherePressure, "patch", kTopPatch);
  for (const PressureSensor& sensor : s.probes.pressure)
    f += fmt::format("\n    // Sensor {}: the area mean of p over the wall faces it covers.\n", sensor.name) +
         areaAverage(sensorObject(sensor), "faceZone", sensorZone(sensor));
  return f;
}

// The function objects of the cross-check (OpenFOAM's own measures, independent of compare/).
std::string functionObjects(const Scene& s, double depth) {
  std::string f = seriesFieldsObject(s) + bedExtentsObject(s) + balanceObjects(depth, s.foam.solver);
  if (s.probes.reservoir) f += reservoirObject(s);
  if (!s.probes.pressure.empty()) f += pressureObjects(s);
  return f;
}

// A boundary face of the walls patch, from the plan: between a fluid cell and a removed cell or the block's sides
// and bottom (the block's top is the atmosphere).
struct PlanFace {
  Vec2 centre;
  double length = 0.0;
};

std::vector<PlanFace> wallFaces(const MeshPlan& plan) {
  const Grid& g = plan.grid;
  auto solid = [&](int i, int j) { return i < 0 || i >= g.nx || j < 0 || !plan.fluid[i + g.nx * j]; };
  std::vector<PlanFace> faces;
  auto add = [&](Vec2 grid_centre, double length) { faces.push_back({g.toScene(grid_centre), length}); };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (solid(i, j)) continue;
      const Vec2 c = g.centre(i, j);
      if (solid(i - 1, j)) add({c.x - 0.5 * g.dx, c.y}, g.dy);
      if (solid(i + 1, j)) add({c.x + 0.5 * g.dx, c.y}, g.dy);
      if (solid(i, j - 1)) add({c.x, c.y - 0.5 * g.dy}, g.dx);
      if (j + 1 < g.ny && solid(i, j + 1)) add({c.x, c.y + 0.5 * g.dy}, g.dx);
    }
  return faces;
}

// The wall faces a sensor covers, as cellSensorPressure counts them.
std::vector<PlanFace> sensorFaces(const PressureSensor& sensor, const std::vector<PlanFace>& walls) {
  std::vector<PlanFace> out;
  for (const PlanFace& f : walls)
    if (compare::coveredLength(sensor, f.centre, f.length) > 0.0) out.push_back(f);
  return out;
}

// Every sensor covers at least one wall face of the mesh: an empty face zone has no reading.
void checkSensorsOnMesh(const Scene& s, const MeshPlan& plan) {
  if (s.probes.pressure.empty()) return;
  const auto walls = wallFaces(plan);
  for (const PressureSensor& sensor : s.probes.pressure)
    if (sensorFaces(sensor, walls).empty())
      throw SceneError(fmt::format(
          "{}: key 'probes.pressure' (sensor '{}', from ({}, {}) to ({}, {})): expected a face that covers at least "
          "one wall face of the interFoam mesh (cells of {} x {} m over x in [{}, {}], y in [{}, {}])",
          s.file.string(), sensor.name, sensor.from.x, sensor.from.y, sensor.to.x, sensor.to.y, plan.grid.dx,
          plan.grid.dy, plan.grid.x0, plan.grid.x1(), plan.grid.y0, plan.grid.y1()));
}

// MULES limiter iterations for an interface Courant number: the larger max_alpha_co, the more iterations it takes
// to keep alpha.water within [0, 1] at the dam break's wall impact (docs/results.md).
int limiterIterations(double max_alpha_co) {
  return std::max(10, 4 * static_cast<int>(std::ceil(max_alpha_co - 1e-9)));
}

// The alpha.water block of fvSolution for the scene's solver (foam.solver).
std::string alphaControls(const FoamNumerics& f) {
  if (f.solver == "interIsoFoam") return templates::kAlphaIso;
  return templates::fill(templates::kAlphaMules, {{"LIMITER_ITER", std::to_string(limiterIterations(f.max_alpha_co))}});
}

std::string point3(double x, double y, double z) { return fmt::format("({} {} {})", num(x), num(y), num(z)); }

// system/topoSetDict.sensors: each sensor's wall faces (as cellSensorPressure counts them) as a face zone, for its
// surfaceFieldValue. A box of half a cell around each face centre picks the face: the nearest other face centres
// lie half a cell away. The subset keeps faces of the walls patch only.
void writeSensorZones(const Scene& s, const MeshPlan& plan, const fs::path& dir) {
  if (s.probes.pressure.empty()) return;
  const Grid& g = plan.grid;
  const auto walls = wallFaces(plan);
  std::string actions;
  for (const PressureSensor& sensor : s.probes.pressure) {
    const auto faces = sensorFaces(sensor, walls);
    std::string boxes;
    for (const PlanFace& f : faces)
      boxes +=
          fmt::format("            {} {}\n", point3(f.centre.x - 0.25 * g.dx, f.centre.y - 0.25 * g.dy, 0.25 * g.depth),
                      point3(f.centre.x + 0.25 * g.dx, f.centre.y + 0.25 * g.dy, 0.75 * g.depth));
    actions += fmt::format(R"(    // Sensor {0}: from ({1} {2}) to ({3} {4}), {5} wall faces.
    {{
        name    {6};
        type    faceSet;
        action  new;
        source  boxToFace;
        boxes
        (
{7}        );
    }}
    {{
        name    {6};
        type    faceSet;
        action  subset;
        source  patchToFace;
        patch   {8};
    }}
    {{
        name    {6};
        type    faceZoneSet;
        action  new;
        source  setToFaceZone;
        faceSet {6};
    }}
)",
                           sensor.name, num(sensor.from.x), num(sensor.from.y), num(sensor.to.x), num(sensor.to.y),
                           faces.size(), sensorZone(sensor), boxes, kWallPatch);
  }
  writeDict(dir, "system", "topoSetDict.sensors", "dictionary",
            "// The wall faces of each pressure sensor (probes.pressure) as a face zone for the surfaceFieldValue\n"
            "// cross-check of pressure.csv.\nactions\n(\n" +
                actions + ");\n");
}

// The bounding box of the walls' points in the frame of `frame` (the scene's own for a grid not turned).
Box wallsBox(const Scene& s, const Grid& frame) {
  Box b{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  for (const Wall& w : s.walls)
    for (const Vec2& p : w.points) {
      const Vec2 q = frame.toGrid(p);
      b.min = {std::min(b.min.x, q.x), std::min(b.min.y, q.y)};
      b.max = {std::max(b.max.x, q.x), std::max(b.max.y, q.y)};
    }
  return b;
}

// The grid of a scene without foam.grid_along: the walls' bounding box clipped to the domain, cells adjusted to fit
// it exactly.
Grid sceneAxesGrid(const Scene& s) {
  const std::string file = s.file.string();
  const Box walls = wallsBox(s, Grid{});
  const Vec2 lo{std::max(walls.min.x, s.domain.min.x), std::max(walls.min.y, s.domain.min.y)};
  const Vec2 hi{std::min(walls.max.x, s.domain.max.x), std::min(walls.max.y, s.domain.max.y)};
  if (!(hi.x > lo.x) || !(hi.y > lo.y))
    throw SceneError(fmt::format("{}: key 'walls': expected walls that enclose an area inside the domain", file));
  Grid g;
  g.x0 = lo.x;
  g.y0 = lo.y;
  g.nx = std::max(1, static_cast<int>(std::lround((hi.x - lo.x) / s.foam.cell)));
  g.ny = std::max(1, static_cast<int>(std::lround((hi.y - lo.y) / s.foam.cell)));
  g.dx = (hi.x - lo.x) / g.nx;
  g.dy = (hi.y - lo.y) / g.ny;
  return g;
}

// The grid turned along foam.grid_along: its frame has the first point as origin and the segment as x axis, the
// block spans the walls' points in that frame out to whole cells of exactly foam.cell, so that grid lines run
// through the origin and along the segment.
Grid turnedGrid(const Scene& s) {
  const Vec2 a = s.foam.grid_along[0], b = s.foam.grid_along[1];
  Grid g;
  g.origin = a;
  g.angle = std::atan2(b.y - a.y, b.x - a.x);
  const double h = s.foam.cell;
  const Box walls = wallsBox(s, g);
  const Vec2 lo = walls.min, hi = walls.max;
  // Whole cells from the origin; a wall point within 1e-9 cells of a grid line lies on it.
  const double eps = 1e-9;
  const double i0 = std::floor(lo.x / h + eps), j0 = std::floor(lo.y / h + eps);
  g.x0 = i0 * h;
  g.y0 = j0 * h;
  g.nx = std::max(1, static_cast<int>(std::ceil(hi.x / h - eps) - i0));
  g.ny = std::max(1, static_cast<int>(std::ceil(hi.y / h - eps) - j0));
  g.dx = g.dy = h;
  return g;
}

}  // namespace

Vec2 Grid::toScene(Vec2 p) const {
  if (angle == 0.0) return {origin.x + p.x, origin.y + p.y};
  const double c = std::cos(angle), s = std::sin(angle);
  return {origin.x + c * p.x - s * p.y, origin.y + s * p.x + c * p.y};
}

Vec2 Grid::toGrid(Vec2 p) const {
  const Vec2 d{p.x - origin.x, p.y - origin.y};
  if (angle == 0.0) return d;
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * d.x + s * d.y, -s * d.x + c * d.y};
}

Box Grid::sceneBox() const {
  Box b{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  for (const Vec2 corner : {Vec2{x0, y0}, Vec2{x1(), y0}, Vec2{x1(), y1()}, Vec2{x0, y1()}}) {
    const Vec2 p = toScene(corner);
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  }
  return b;
}

int MeshPlan::fluidCells() const { return static_cast<int>(std::count(fluid.begin(), fluid.end(), true)); }

bool onFluidSide(const std::vector<Wall>& walls, double top, Vec2 p) {
  for (const Wall& w : walls) {
    const auto loop = closedLoop(w, top);
    const bool inside = winding(loop, p) != 0;
    const bool ccw = signedArea(loop) > 0;
    if (inside != ccw) return false;
  }
  return true;
}

MeshPlan planMesh(const Scene& s) {
  const std::string file = s.file.string();
  if (!(s.foam.cell > 0.0))
    throw SceneError(fmt::format("{}: key 'foam.cell': expected a cell size > 0 in m, got {}", file, s.foam.cell));
  MeshPlan plan;
  Grid& g = plan.grid;
  g = s.foam.grid_along.empty() ? sceneAxesGrid(s) : turnedGrid(s);
  if (g.nx < 4 || g.ny < 4)
    throw SceneError(fmt::format(
        "{}: key 'foam.cell': expected a cell size that gives at least 4 cells across the walls' box ({} x {} m), "
        "got {}",
        file, g.x1() - g.x0, g.y1() - g.y0, s.foam.cell));
  if (static_cast<double>(g.nx) * g.ny > 5e6)
    throw SceneError(fmt::format("{}: key 'foam.cell': {} gives {} x {} cells; expected at most 5 million", file,
                                 s.foam.cell, g.nx, g.ny));
  g.depth = std::min(g.dx, g.dy);

  // A turned block reaches beyond the domain at its corners: cells outside it are solid too.
  const bool turned = g.turned();
  const double top = g.sceneBox().max.y;
  plan.fluid.assign(static_cast<std::size_t>(g.cells()), false);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Vec2 c = g.toScene(g.centre(i, j));
      plan.fluid[i + g.nx * j] = onFluidSide(s.walls, top, c) && (!turned || s.domain.contains(c));
    }
  if (plan.fluidCells() == 0)
    throw SceneError(fmt::format("{}: key 'walls': no cell centre lies on the fluid side (left) of the walls", file));

  // Runs of solid cells per column, merged across neighbouring columns with the same runs.
  std::vector<CellRect> open;
  for (int i = 0; i <= g.nx; ++i) {
    std::vector<std::pair<int, int>> runs;
    if (i < g.nx)
      for (int j = 0; j < g.ny;) {
        if (plan.fluid[i + g.nx * j]) {
          ++j;
          continue;
        }
        int e = j;
        while (e + 1 < g.ny && !plan.fluid[i + g.nx * (e + 1)]) ++e;
        runs.emplace_back(j, e);
        j = e + 1;
      }
    std::vector<CellRect> next;
    for (auto [j0, j1] : runs) {
      auto it = std::find_if(open.begin(), open.end(), [&](const CellRect& r) { return r.j0 == j0 && r.j1 == j1; });
      if (it != open.end()) {
        it->i1 = i;
        next.push_back(*it);
        open.erase(it);
      } else {
        next.push_back({i, i, j0, j1});
      }
    }
    for (const auto& r : open) plan.solid.push_back(r);
    open = std::move(next);
  }
  std::sort(plan.solid.begin(), plan.solid.end(),
            [](const CellRect& a, const CellRect& b) { return std::tie(a.i0, a.j0) < std::tie(b.i0, b.j0); });
  checkSensorsOnMesh(s, plan);
  return plan;
}

double wallSlipValueFraction(const Scene& s, const Grid& g) {
  const double h = 0.5 * (g.dx + g.dy);  // dx and dy differ by the fit of the box only
  return h / (h + 2.0 * s.wall_slip_length);
}

namespace {

// The walls' partialSlip entries for the scene's slip length, (keyword, value) in the order they are written.
std::vector<std::pair<std::string, std::string>> wallSlipEntries(const Scene& s, const Grid& g) {
  return {{"type", "partialSlip"},
          {"valueFraction", "uniform " + num(wallSlipValueFraction(s, g))},
          {"value", "uniform (0 0 0)"}};
}

}  // namespace

std::string wallSlipDictionary(const Scene& s, const Grid& g) {
  std::string dictionary = "{";
  for (const auto& [keyword, value] : wallSlipEntries(s, g)) dictionary += fmt::format(" {} {};", keyword, value);
  return dictionary + " }";
}

namespace {

// The walls' velocity condition: noSlip, or partialSlip for a Navier slip length. Where subsetMesh follows, the
// walls start as noSlip and the runner sets partialSlip after it (wallSlipDictionary): subsetMesh extends a per-face
// valueFraction list onto the faces it exposes with uninitialised values, NaN among them, which foamDictionary
// cannot read back.
std::string wallVelocityEntry(const Scene& s, const Grid& g, bool subset_follows) {
  if (s.wall_slip_length <= 0.0) return "        type            noSlip;";
  if (subset_follows)
    return fmt::format(
        "        // Navier slip length {} m: partialSlip with valueFraction {}, set after subsetMesh\n"
        "        type            noSlip;",
        num(s.wall_slip_length), num(wallSlipValueFraction(s, g)));
  std::string entry = fmt::format("        // Navier slip length {} m", num(s.wall_slip_length));
  for (const auto& [keyword, value] : wallSlipEntries(s, g))
    entry += fmt::format("\n        {:<16}{};", keyword, value);
  return entry;
}

}  // namespace

MeshPlan writeCase(const Scene& s, const fs::path& dir, const CaseOptions& options) {
  const MeshPlan plan = planMesh(s);
  const Grid& g = plan.grid;
  using templates::fill;

  // 0/: uniform fields; setFields writes the initial water into alpha.water.
  writeDict(dir, "0", "U", "volVectorField",
            fill(templates::kU, {{"WALL_U", wallVelocityEntry(s, g, plan.needsSubset())}}));
  writeDict(dir, "0", "p_rgh", "volScalarField", templates::kPRgh);
  writeDict(dir, "0", "alpha.water", "volScalarField", templates::kAlpha);

  writeDict(dir, "constant", "g", "uniformDimensionedVectorField",
            fill(templates::kG, {{"GX", num(s.gravity.x)}, {"GY", num(s.gravity.y)}}));
  writeDict(dir, "constant", "transportProperties", "dictionary",
            fill(templates::kTransportProperties, {{"RHO_WATER", num(s.water.density)},
                                                   {"NU_WATER", num(s.water.viscosity)},
                                                   {"RHO_AIR", num(s.foam.air_density)},
                                                   {"NU_AIR", num(s.foam.air_viscosity)},
                                                   {"SIGMA", num(s.foam.surface_tension)}}));
  writeDict(dir, "constant", "turbulenceProperties", "dictionary", templates::kTurbulenceProperties);

  writeDict(dir, "system", "blockMeshDict", "dictionary",
            fill(templates::kBlockMeshDict, {{"X0", num(g.x0)},
                                             {"X1", num(g.x1())},
                                             {"Y0", num(g.y0)},
                                             {"Y1", num(g.y1())},
                                             {"Z1", num(g.depth)},
                                             {"NX", std::to_string(g.nx)},
                                             {"NY", std::to_string(g.ny)}}));

  const double z_lo = -g.depth, z_hi = 2 * g.depth;  // boxes span the one cell layer with margin
  if (plan.needsSubset()) {
    std::string boxes;
    for (const CellRect& r : plan.solid)
      boxes += fmt::format("            {} {}\n", point3(g.x0 + r.i0 * g.dx, g.y0 + r.j0 * g.dy, z_lo),
                           point3(g.x0 + (r.i1 + 1) * g.dx, g.y0 + (r.j1 + 1) * g.dy, z_hi));
    writeDict(
        dir, "system", "topoSetDict.solid", "dictionary",
        fmt::format(
            R"(// The cells whose centre lies on the solid side of the walls ({} cells in {} boxes of whole cells),
// and their complement, the fluid, which subsetMesh keeps: a staircase of orthogonal cells.
actions
(
    {{
        name    solid;
        type    cellSet;
        action  new;
        source  boxToCell;
        boxes
        (
{}        );
    }}
    {{
        name    {};
        type    cellSet;
        action  new;
        source  cellToCell;
        set     solid;
    }}
    {{
        name    {};
        type    cellSet;
        action  invert;
    }}
);
)",
            g.cells() - plan.fluidCells(), plan.solid.size(), boxes, kFluidSet, kFluidSet));
  }
  if (s.probes.reservoir) {
    const Box& r = *s.probes.reservoir;
    writeDict(dir, "system", "topoSetDict.zones", "dictionary",
              fmt::format(R"(// The reservoir (probes.reservoir) as a cell zone for the volFieldValue cross-check.
actions
(
    {{
        name    {0};
        type    cellSet;
        action  new;
        source  boxToCell;
        box     {1} {2};
    }}
    {{
        name    {0};
        type    cellZoneSet;
        action  new;
        source  setToCellZone;
        set     {0};
    }}
);
)",
                          kReservoirZone, point3(r.min.x, r.min.y, z_lo), point3(r.max.x, r.max.y, z_hi)));
  }
  writeSensorZones(s, plan, dir);

  // The initial water: the column and the pools, by cell centre. Only fluid cells exist after subsetMesh, so a
  // pool box reaching below the mesh fills everything on the fluid side up to its level.
  std::string regions;
  auto region = [&](const std::string& what, Vec2 a, Vec2 b) {
    regions += fmt::format(R"(    // {}
    boxToCell
    {{
        box {} {};
        fieldValues
        (
            volScalarFieldValue alpha.water 1
        );
    }}
)",
                           what, point3(a.x, a.y, z_lo), point3(b.x, b.y, z_hi));
  };
  if (s.column)
    region("column", {s.column->x, s.column->y}, {s.column->x + s.column->width, s.column->y + s.column->height});
  const double below = g.sceneBox().min.y - g.dy;
  for (const Pool& p : s.pools) region("pool " + p.name, {p.x_min, below}, {p.x_max, p.level});
  writeDict(dir, "system", "setFieldsDict", "dictionary",
            fmt::format(R"(defaultFieldValues
(
    volScalarFieldValue alpha.water 0
);

regions
(
{});
)",
                        regions));

  // The first step: well inside the Courant limit for the fastest gravity wave on the mesh.
  const double g_mag = std::hypot(s.gravity.x, s.gravity.y);
  const double wave = std::sqrt(std::max(g_mag, 1e-12) * (g.y1() - g.y0));
  const double dt0 = std::min(s.foam.max_delta_t, 0.1 * s.foam.max_co * std::min(g.dx, g.dy) / wave);
  writeDict(dir, "system", "controlDict", "dictionary",
            fill(templates::kControlDict, {{"APPLICATION", s.foam.solver},
                                           {"END", num(s.time.end)},
                                           {"DT0", num(dt0)},
                                           {"WRITE", num(s.time.snapshot_interval)},
                                           {"MAX_CO", num(s.foam.max_co)},
                                           {"MAX_ALPHA_CO", num(s.foam.max_alpha_co)},
                                           {"MAX_DT", num(s.foam.max_delta_t)},
                                           {"FUNCTIONS", functionObjects(s, g.depth)}}));
  writeDict(dir, "system", "fvSchemes", "dictionary", templates::kFvSchemes);
  writeDict(dir, "system", "fvSolution", "dictionary",
            fill(templates::kFvSolution, {{"ALPHA", alphaControls(s.foam)}}));
  writeDict(dir, "system", "decomposeParDict", "dictionary",
            fill(templates::kDecomposeParDict, {{"N", std::to_string(std::max(1, options.processes))}}));
  return plan;
}

}  // namespace mpsv::foam
