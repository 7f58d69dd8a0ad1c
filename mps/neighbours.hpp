// O(N) neighbour search on a uniform cell grid (cell size = cutoff), parallel with OpenMP.
// The list is full (every pair appears from both sides) and stores the pair geometry, so that the operators
// never recompute distances.
#pragma once

#include <vector>

#include "mps/particles.hpp"

namespace mpsv::mps {

// Chunk of the dynamic schedule of loops over every particle: their cost follows the neighbour count, which is
// zero at dummy particles and about half at walls, and the walls come first, so a static split would hand one of two
// threads most of the cheap particles. Each particle's result is written to its own slot, so the schedule
// changes nothing in the result.
constexpr int kParticleChunk = 256;

struct Neighbour {
  int j;
  double dx, dy;  // x_j - x_i
  double r;
};

// Each row starts with its near part, the pairs that were closer than the build's near cutoff: the operators of the
// shorter radius (number density, gradient, source, collision; about half the pairs at re = 2.1 and 3.1 l0) read
// only that part. Within each part the pairs keep the search's order.
struct NeighbourList {
  std::vector<int> start;     // neighbours of i: [start[i], start[i+1])
  std::vector<int> near_end;  // its near part: [start[i], near_end[i])
  std::vector<Neighbour> pairs;
  double cutoff = 0.0;
  // Every pair now closer than this lies in the near part of its row, which holds the pairs closer than
  // near_radius + skin at the build (a list is used until some particle has moved half its skin, so no pair has
  // closed by more than the skin since).
  double near_radius = 0.0;

  const Neighbour* begin(std::size_t i) const { return pairs.data() + start[i]; }
  const Neighbour* end(std::size_t i) const { return pairs.data() + start[i + 1]; }
  // The end of the part of row i that holds every pair closer than `radius`.
  const Neighbour* end(std::size_t i, double radius) const {
    return radius <= near_radius ? pairs.data() + near_end[i] : end(i);
  }
  std::size_t count(std::size_t i) const { return static_cast<std::size_t>(start[i + 1] - start[i]); }
};

// Neighbours within `cutoff` of every particle, those within near_radius + skin first in each row (none when
// near_radius is 0); `skin` is what the caller's rebuild rule allows the pairs to close by. Dummy particles get no
// list of their own (they appear only as neighbours of others): nothing is computed at a dummy particle.
void buildNeighbours(const Particles& particles, double cutoff, NeighbourList& out, double near_radius = 0.0,
                     double skin = 0.0);

// Same pairs, geometry recomputed from the current positions (after a small displacement such as a collision).
void refreshGeometry(const Particles& particles, NeighbourList& list);

// refreshGeometry where only the particles `moved` have moved since the geometry was last right: the pairs of
// those particles, found from their own rows (the list is symmetric), the same values the full refresh gives.
void refreshGeometryOf(const Particles& particles, NeighbourList& list, const std::vector<int>& moved);

// Reference implementation for tests: all pairs, O(N^2).
void buildNeighboursBruteForce(const Particles& particles, double cutoff, NeighbourList& out);

}  // namespace mpsv::mps
