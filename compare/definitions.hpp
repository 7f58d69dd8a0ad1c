// The one place where front position, residual column height and overflow volume are defined
// (docs/architecture.md: "the comparator owns them"). Both codes' series are computed through these functions.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scene/scene.hpp"

namespace mpsv::compare {

// Fluid particles at one time: positions, the sand volume fraction each particle holds (1 a particle of solid
// sand, 0 water, c in between a mixture particle that carries sand as a grain fraction) and the spacing l0.
// Each particle stands for the area l0^2 (per unit width).
struct ParticleSample {
  std::vector<Vec2> position;
  std::vector<double> sand_share;
  double spacing = 0.0;
};

struct SampleMeasures {
  double front_x = 0.0;               // m: largest x at which the main body touches the bed
  double height_left = 0.0;           // m: residual column height at the scene's height_x wall (0 if none)
  double overflow_volume = 0.0;       // m2: fluid area inside the reservoir region
  double overflow_sand_volume = 0.0;  // m2: the sand part of it (sum of area x sand_share)
  double fluid_volume = 0.0;          // m2: all fluid
  double sand_volume = 0.0;           // m2: all the sand in the fluid (sum of area x sand_share)
  double main_body_fraction = 0.0;    // share of the fluid volume in the main body (outside the reservoir)
};

// Distance from p to the polyline (and the parameter of the closest point along x, for the bed).
double distanceToPolyline(Vec2 p, const std::vector<Vec2>& line);

// The main body is looked for outside the scene's reservoir region (none: everywhere), so that on a run-up the tip
// stays on the bed while water is on it before the reservoir, however much has overflowed. The bed polyline runs
// with increasing x, so the furthest point along the bed is the largest x.
// Particles: the main body is the largest cluster of particles linked closer than 2 l0 (detached droplets
// excluded). A particle touches the bed when its centre lies within l0 of the bed polyline; the fluid's edge
// lies half a spacing beyond the last particle centre, so front_x = max x of touching main-body particles
// + l0/2. height_left = max y + l0/2 of main-body particles whose centre lies within l0 of the height wall.
SampleMeasures measureParticles(const ParticleSample& sample, const Probes& probes);

// The measured columns of a particle run's series.csv row (contract::kMeasuredColumns, no trailing comma), as
// every particle run writes them: the MPS solver and `mpsverify measure`.
std::string particleSeriesColumns(double t, const SampleMeasures& m);

// Cells of a 2D finite-volume mesh at one time (interFoam): centres, areas per unit width, alpha.water, the
// internal faces as pairs of cells (for connectivity) and the cell size h.
struct CellSample {
  std::vector<Vec2> centre;
  std::vector<double> area;                // m2 per unit width
  std::vector<double> alpha;               // alpha.water, 0..1
  std::vector<std::pair<int, int>> links;  // cells that share a face
  double cell_size = 0.0;
};

// Cells: the fluid is where alpha.water >= 0.5; the main body is the largest face-connected set of such cells
// by water volume (detached droplets excluded), outside the reservoir. The bed cells are the first cell row along the
// bed: cells whose centre lies within h of the bed polyline, keeping per column (centres closer than h/2 in x) the one
// nearest the bed. Walking the bed cells in x, front_x is the largest x where alpha.water falls through 0.5
// from a main-body cell to the next bed cell, interpolated linearly between their centres (the cell's far
// edge when the main body fills the last bed cell). height_left likewise, vertically, in the cells within h of the
// line x = height_x (per row, centres closer than h/2 in y, the one nearest it), minus the bed height there.
// Volumes are sums of alpha * area; the overflow over cells whose centre lies in the reservoir region. No sand in
// interFoam: overflow_sand_volume = 0.
SampleMeasures measureCells(const CellSample& sample, const Probes& probes);

}  // namespace mpsv::compare
