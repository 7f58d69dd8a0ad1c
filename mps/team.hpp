// The loops of a pressure solve that runs inside one OpenMP parallel region: CG and its preconditioner's cycle are
// dozens of short loops per iteration, and at a few thousand unknowns starting and joining a team for each costs
// about as much as the loop (docs/results.md). Every thread of the team calls these in the same order with the same
// arguments (or a single thread calls them outside any parallel region, where they run serially); forEach and once
// end with a barrier, sum waits at one before it adds its parts. Each element is computed the same way whichever
// thread takes it, so results do not depend on the team.
#pragma once

#include <vector>

namespace mpsv::mps::team {

// Below this many matrix entries a loop takes a few microseconds, about what sharing it costs: one thread runs it.
constexpr long kEntriesWorthSharing = 32768;
inline bool worthSharing(long entries) { return entries >= kEntriesWorthSharing; }

// body(i) for i in [0, n), split statically over the team.
template <class Body>
void forEach(long n, Body&& body) {
#pragma omp for schedule(static)
  for (long i = 0; i < n; ++i) body(i);
}

// body() once, by one thread of the team (resizing shared vectors, a small direct solve).
template <class Body>
void once(Body&& body) {
#pragma omp single
  body();
}

// Where a piece of a solve runs: shared by the team (the functions above), or by one thread alone (plain loops, no
// OpenMP construct), as inside team::once, where a worksharing construct may not be nested.
enum class Run { Shared, Alone };

template <class Body>
void forEach(Run run, long n, Body&& body) {
  if (run == Run::Shared) {
    forEach(n, body);
  } else {
    for (long i = 0; i < n; ++i) body(i);
  }
}

template <class Body>
void once(Run run, Body&& body) {
  if (run == Run::Shared)
    once(body);
  else
    body();
}

// The work space of sum(): two buffers of parts, taken in turn. A thread reads a sum's parts after the barrier that
// ends their loop; by the time any thread writes that buffer again, two sums later, every thread has reached the
// barrier of the sum in between, and so has read them. No further barrier is needed to keep them.
struct SumParts {
  explicit SumParts(long chunks) : buffer{std::vector<double>(chunks), std::vector<double>(chunks)} {}
  std::vector<double> buffer[2];
};

// The sum of chunk_sum(c) over the chunks c in [0, chunks), added in chunk order, so that every thread returns the
// same value whatever the team. `turn` is the calling thread's own (0 before its first sum): every thread makes the
// same sums in the same order, so all take the same buffer.
template <class ChunkSum>
double sum(long chunks, SumParts& parts, int& turn, ChunkSum&& chunk_sum) {
  std::vector<double>& partial = parts.buffer[turn];
  turn ^= 1;
#pragma omp for schedule(static)
  for (long c = 0; c < chunks; ++c) partial[c] = chunk_sum(c);
  double s = 0.0;
  for (long c = 0; c < chunks; ++c) s += partial[c];
  return s;
}

}  // namespace mpsv::mps::team
