// O(N) neighbour search on a uniform cell grid (cells of half the cutoff), parallel with OpenMP.
// The list is full (every pair appears from both sides) and stores the pair geometry, so that the operators
// never recompute distances.
#pragma once

#include <vector>

#include "mps/particles.hpp"

namespace mpsv::mps {

// The rows of the list are shared among the threads in chunks of this many (NeighbourList::rowsOfThisThread).
constexpr int kParticleChunk = 256;

struct Neighbour {
  int j;
  double dx, dy;  // x_j - x_i
  double r;
};

// The pairs of a row in a radius: its near part, then, for a radius beyond the near one, its far part; a range
// over two contiguous runs.
class PairSpan {
 public:
  class iterator {
   public:
    iterator(const Neighbour* at, const Neighbour* near_last, const Neighbour* far_first)
        : at_(at), near_last_(near_last), far_first_(far_first) {}
    const Neighbour& operator*() const { return *at_; }
    const Neighbour* operator->() const { return at_; }
    iterator& operator++() {
      if (++at_ == near_last_) at_ = far_first_;
      return *this;
    }
    bool operator!=(const iterator& o) const { return at_ != o.at_; }
    bool operator==(const iterator& o) const { return at_ == o.at_; }

   private:
    const Neighbour* at_;
    const Neighbour* near_last_;
    const Neighbour* far_first_;
  };
  // [near_first, near_last) then [far_first, far_last); a near-only span has far_first = far_last = near_last.
  PairSpan(const Neighbour* near_first, const Neighbour* near_last, const Neighbour* far_first,
           const Neighbour* far_last)
      : near_first_(near_first), near_last_(near_last), far_first_(far_first), far_last_(far_last) {}
  iterator begin() const { return {near_first_ != near_last_ ? near_first_ : far_first_, near_last_, far_first_}; }
  iterator end() const { return {far_last_, near_last_, far_first_}; }
  std::size_t size() const { return static_cast<std::size_t>((near_last_ - near_first_) + (far_last_ - far_first_)); }

 private:
  const Neighbour *near_first_, *near_last_, *far_first_, *far_last_;
};

// The rows [first, last), as a range of indices: for (long i : rows).
struct RowRange {
  long first, last;
  struct iterator {
    long i;
    long operator*() const { return i; }
    iterator& operator++() {
      ++i;
      return *this;
    }
    bool operator!=(const iterator& o) const { return i != o.i; }
  };
  iterator begin() const { return {first}; }
  iterator end() const { return {last}; }
};

// Each row is held in two parts, each part of all rows in one array: the near part, the pairs that were closer than
// near_radius + skin at the build, and the far part, the rest. The operators of the shorter radius (number density,
// gradient, source, collision) stream through the near array alone, which holds about half the pairs at re = 2.1
// and 3.1 l0; a near part interleaved with the far one in a single array halves what is read but defeats the
// memory prefetch once the list outgrows the cache (docs/results.md). Within each part the pairs keep the search's
// order.
struct NeighbourList {
  std::vector<int> near_start, far_start;  // row i: near[near_start[i] ..), far[far_start[i] ..), n + 1 offsets each
  std::vector<Neighbour> near, far;
  double cutoff = 0.0;
  // Every pair now closer than this lies in the near part of its row (a list is used until some particle has moved
  // half its skin, so no pair has closed by more than the skin since the build).
  double near_radius = 0.0;

  std::size_t rows() const { return near_start.empty() ? 0 : near_start.size() - 1; }
  // The part of row i that holds every pair closer than `radius`.
  PairSpan within(std::size_t i, double radius) const {
    const Neighbour* near_first = near.data() + near_start[i];
    const Neighbour* near_last = near.data() + near_start[i + 1];
    if (radius <= near_radius) return {near_first, near_last, near_last, near_last};
    return {near_first, near_last, far.data() + far_start[i], far.data() + far_start[i + 1]};
  }
  PairSpan row(std::size_t i) const {  // every pair of row i
    return {near.data() + near_start[i], near.data() + near_start[i + 1], far.data() + far_start[i],
            far.data() + far_start[i + 1]};
  }
  std::size_t count(std::size_t i) const {
    return static_cast<std::size_t>(near_start[i + 1] - near_start[i] + far_start[i + 1] - far_start[i]);
  }
  std::size_t pairCount() const { return near.size() + far.size(); }
  // The search's work space, kept so that a rebuild reuses its capacity instead of growing it again: the sorted
  // positions of the pairs found by each chunk of rows.
  std::vector<std::vector<int>> found_near, found_far;

  // The rows in [begin, end) that the calling thread of a parallel region takes: a contiguous share of equal
  // estimated work, split at chunks of kParticleChunk rows, the same in every pass over the same range. The search,
  // the refresh and the passes over the pairs all share the rows this way, so that each core reads the rows it
  // wrote from its own cache (with a dynamic schedule half the rows move between the cores' caches from pass to
  // pass; docs/results.md). A range of all rows and one of the fluid rows alone are each split at equal work, so their
  // shares differ by a chunk or two. Rows are split evenly where no estimate was made (partitionRows) or where `end`
  // lies beyond the list's rows.
  RowRange rowsOfThisThread(long begin, long end) const;
  // The estimate of each row's work: a fluid row 1, a wall row 0.5 (the fluid on one side only), a dummy none (no
  // row); computed by the search, and by the refresh where the list came from elsewhere (a checkpoint).
  void partitionRows(const Particles& particles);
  bool rowsPartitioned() const { return work_before.size() == rows() + 1; }
  std::vector<long> work_before;  // the estimated work of the rows before row i, in half rows (rows + 1 sums)
};

// How the search tests its candidates: Best takes AVX-512 where the processor has it, else the scalar loop; both
// give the same list bit for bit (tests/unit/neighbours_test.cpp).
enum class NeighbourSearch { Best, Scalar, Avx512 };
bool neighbourSearchHasAvx512();

// Neighbours within `cutoff` of every particle, those within near_radius + skin in the near part of each row (none
// when near_radius is 0); `skin` is what the caller's rebuild rule allows the pairs to close by. Dummy particles get no
// list of their own (they appear only as neighbours of others): nothing is computed at a dummy particle.
void buildNeighbours(const Particles& particles, double cutoff, NeighbourList& out, double near_radius = 0.0,
                     double skin = 0.0, NeighbourSearch search = NeighbourSearch::Best);

// Same pairs, geometry recomputed from the current positions (after a small displacement such as a collision).
void refreshGeometry(const Particles& particles, NeighbourList& list);

// refreshGeometry where only the particles `moved` have moved since the geometry was last right: the pairs of
// those particles, found from their own rows (the list is symmetric), the same values the full refresh gives.
void refreshGeometryOf(const Particles& particles, NeighbourList& list, const std::vector<int>& moved);

// Reference implementation for tests: all pairs, O(N^2).
void buildNeighboursBruteForce(const Particles& particles, double cutoff, NeighbourList& out);

}  // namespace mpsv::mps
