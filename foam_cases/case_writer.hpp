// The OpenFOAM interFoam case generator: writes a complete case from a scene.
//
// The mesh is a uniform Cartesian block over the walls' bounding box (clipped to the scene's domain, up to the
// top of the walls). Where the walls are not axis-aligned, the cells whose centre lies on the solid side of the
// walls are removed (topoSet + subsetMesh), which leaves a staircase of orthogonal cells: this OpenFOAM build
// diverges on non-orthogonal cells (foam_cases/README.md). With foam.grid_along the block is laid out in a frame
// turned so that one wall segment lies on a grid line, and turned back after the cut (transformPoints): that
// segment is then exact and the other walls are staircases.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace mpsv::foam {

// The uniform grid the mesh is cut from. Cell (i, j) has index i + nx * j, blockMesh's numbering. Its coordinates
// are those of the grid's own frame; a point p of that frame lies at origin + R(angle) p in the scene (the identity
// unless foam.grid_along turns the grid).
struct Grid {
  double x0 = 0.0, y0 = 0.0;  // lower-left corner [m], grid frame
  int nx = 0, ny = 0;
  double dx = 0.0, dy = 0.0;  // cell size [m]; the scene's foam.cell, adjusted to fit the box exactly when not turned
  double depth = 0.0;         // thickness of the one-cell-thick 2D mesh [m]
  Vec2 origin{0.0, 0.0};      // the grid frame's origin in the scene [m]
  double angle = 0.0;         // its x axis against the scene's, counter-clockwise [rad]
  double x1() const { return x0 + nx * dx; }
  double y1() const { return y0 + ny * dy; }
  Vec2 centre(int i, int j) const { return {x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dy}; }
  int cells() const { return nx * ny; }
  bool turned() const { return angle != 0.0 || origin.x != 0.0 || origin.y != 0.0; }
  double angleDegrees() const { return angle * 180.0 / 3.14159265358979323846; }
  Vec2 toScene(Vec2 p) const;
  Vec2 toGrid(Vec2 p) const;
  // The scene-frame bounding box of the block.
  Box sceneBox() const;
};

// A rectangle of grid cells, inclusive index ranges.
struct CellRect {
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
};

struct MeshPlan {
  Grid grid;
  std::vector<bool> fluid;      // per grid cell: its centre lies on the fluid side of every wall
  std::vector<CellRect> solid;  // the removed cells as rectangles (the topoSet boxes)
  int fluidCells() const;
  bool needsSubset() const { return !solid.empty(); }
};

// True when p lies on the fluid side of every wall. Each wall polyline is closed over the open top (up from
// its last point to the top of the mesh, across, and down to its first point); the fluid lies on the left
// of the direction of travel, i.e. inside a counter-clockwise loop and outside a clockwise one.
bool onFluidSide(const std::vector<Wall>& walls, double top, Vec2 p);

// The mesh for a scene. Throws SceneError when the scene cannot be meshed or a pressure sensor covers no wall face
// of the mesh (naming file, key, expectation).
MeshPlan planMesh(const Scene& scene);

// The walls' partialSlip valueFraction f = h / (h + 2b) for the scene's Navier slip length b (1 at b = 0, no slip).
// The face value (1 - f) u_c of the cell at h/2 then equals b times the one-sided gradient (u_c - u_w) / (h/2).
double wallSlipValueFraction(const Scene& scene, const Grid& grid);
// The walls' partialSlip boundary dictionary for that valueFraction, as foamDictionary -set takes it.
std::string wallSlipDictionary(const Scene& scene, const Grid& grid);

struct CaseOptions {
  int processes = 1;  // decomposeParDict's numberOfSubdomains
};

// Writes the case into `dir` (which must exist): 0/, constant/, system/ with blockMeshDict, topoSetDicts (staircase,
// reservoir zone, pressure sensor zones), setFieldsDict, controlDict (with the cross-check function objects),
// fvSchemes, fvSolution, decomposeParDict.
MeshPlan writeCase(const Scene& scene, const std::filesystem::path& dir, const CaseOptions& options = {});

// Names the generator gives things, shared with the runner and the series extraction.
inline constexpr const char* kWallPatch = "walls";
inline constexpr const char* kTopPatch = "atmosphere";
inline constexpr const char* kEmptyPatch = "frontAndBack";
inline constexpr const char* kReservoirZone = "reservoir";
inline constexpr const char* kFluidSet = "fluid";
// The face flux of alpha.water that the solver advanced alpha with, as the field it registers: interFoam's MULES
// flux alphaPhi0.water (m3/s), interIsoFoam's isoAdvector volume crossing each face in the step, dVf_ (m3).
struct AlphaFlux {
  const char* field;
  bool volume_per_step;  // dVf_: summed as it is, not multiplied by the step
};
inline AlphaFlux alphaFluxOf(const std::string& solver) {
  return solver == "interIsoFoam" ? AlphaFlux{"dVf_", true} : AlphaFlux{"alphaPhi0.water", false};
}
// The wall pressure sensors: each sensor's face zone (system/topoSetDict.sensors) and the surfaceFieldValue of
// the area mean of p on it; the same of p on the atmosphere patch, the gauge reference.
inline std::string sensorZone(const PressureSensor& s) { return "sensor_" + s.name; }
inline std::string sensorObject(const PressureSensor& s) { return "pressure_" + s.name; }
inline constexpr const char* kAtmospherePressure = "atmospherePressure";

}  // namespace mpsv::foam
