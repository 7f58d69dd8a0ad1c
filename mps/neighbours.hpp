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

struct NeighbourList {
  std::vector<int> start;  // neighbours of i: [start[i], start[i+1])
  std::vector<Neighbour> pairs;
  double cutoff = 0.0;

  const Neighbour* begin(std::size_t i) const { return pairs.data() + start[i]; }
  const Neighbour* end(std::size_t i) const { return pairs.data() + start[i + 1]; }
  std::size_t count(std::size_t i) const { return static_cast<std::size_t>(start[i + 1] - start[i]); }
};

// Neighbours within `cutoff` of every particle. Dummy particles get no list of their own (they appear only as
// neighbours of others): nothing is computed at a dummy particle.
void buildNeighbours(const Particles& particles, double cutoff, NeighbourList& out);

// Same pairs, geometry recomputed from the current positions (after a small displacement such as a collision).
void refreshGeometry(const Particles& particles, NeighbourList& list);

// refreshGeometry where only the particles `moved` have moved since the geometry was last right: the pairs of
// those particles, found from their own rows (the list is symmetric), the same values the full refresh gives.
void refreshGeometryOf(const Particles& particles, NeighbourList& list, const std::vector<int>& moved);

// Reference implementation for tests: all pairs, O(N^2).
void buildNeighboursBruteForce(const Particles& particles, double cutoff, NeighbourList& out);

}  // namespace mpsv::mps
