// The loops of a pressure solve that runs inside one OpenMP parallel region: CG and its preconditioner's cycle are
// dozens of short loops per iteration, and at a few thousand unknowns starting and joining a team for each costs
// about as much as the loop (docs/results.md). Every thread of the team calls these in the same order with the same
// arguments (or a single thread calls them outside any parallel region, where they run serially); forEach and once
// end with a wait of the team, sum waits once before it adds its parts. Each element is computed the same way
// whichever thread takes it, so results do not depend on the team.
#pragma once

#include <omp.h>

#include <atomic>
#include <vector>

namespace mpsv::mps::team {

// Below this many matrix entries a loop takes a few microseconds, about what sharing it costs: one thread runs it.
constexpr long kEntriesWorthSharing = 32768;
inline bool worthSharing(long entries) { return entries >= kEntriesWorthSharing; }

// The team's barrier. libgomp's makes a futex call at every barrier, even with nobody asleep and in a team of one
// (about 1 us here, 1.3 us for two threads; docs/results.md); this one spins, as libgomp's waiters do, and calls
// the kernel only for a thread that has gone to sleep. A team of one does not wait at all.
class Barrier {
 public:
  // Called by every thread of the team, `team_size` of them.
  void wait(int team_size) {
    if (team_size <= 1) return;
    const unsigned generation = generation_.load(std::memory_order_acquire);  // before arriving: see below
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == team_size - 1) {
      arrived_.store(0, std::memory_order_relaxed);  // published by the release of the next generation
      generation_.store(generation + 1, std::memory_order_seq_cst);
      if (sleepers_.load(std::memory_order_seq_cst) > 0) generation_.notify_all();
      return;
    }
    // The generation cannot move on before this thread has arrived, so the one read above is this barrier's.
    static const int processors = omp_get_num_procs();  // a system call each time: asked once
    const long spins = team_size > processors ? kSpinsOversubscribed : kSpins;
    for (long k = 0; k < spins; ++k) {
      if (generation_.load(std::memory_order_acquire) != generation) return;
      pause();
    }
    // Counted as asleep before the last look, so that the releaser, which looks at the count after moving the
    // generation on, either sees it or has already been seen (both in one order, seq_cst).
    sleepers_.fetch_add(1, std::memory_order_seq_cst);
    while (generation_.load(std::memory_order_seq_cst) == generation)
      generation_.wait(generation, std::memory_order_acquire);
    sleepers_.fetch_sub(1, std::memory_order_relaxed);
  }

 private:
  // libgomp's own defaults (GOMP_SPINCOUNT unset): 300 000 rounds, 100 when the threads outnumber the processors.
  static constexpr long kSpins = 300000, kSpinsOversubscribed = 100;
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
  alignas(64) std::atomic<int> sleepers_{0};
};

namespace detail {
inline thread_local Barrier* current_barrier = nullptr;
}

// Makes `barrier` the calling thread's team barrier while it lives: every thread of a parallel region that calls
// the functions below makes one at the region's start, all on the same barrier.
class Member {
 public:
  explicit Member(Barrier& barrier) : previous_(detail::current_barrier) { detail::current_barrier = &barrier; }
  ~Member() { detail::current_barrier = previous_; }
  Member(const Member&) = delete;
  Member& operator=(const Member&) = delete;

 private:
  Barrier* previous_;
};

// Waits for the whole team: on its Member's barrier, or on OpenMP's in a region that made none.
inline void wait() {
  const int size = omp_get_num_threads();
  if (Barrier* barrier = detail::current_barrier) {
    barrier->wait(size);
  } else if (size > 1) {
#pragma omp barrier
  }
}

// body(i) for i in [0, n), split statically over the team.
template <class Body>
void forEach(long n, Body&& body) {
#pragma omp for schedule(static) nowait
  for (long i = 0; i < n; ++i) body(i);
  wait();
}

// body() once, by one thread of the team (resizing shared vectors, a small direct solve).
template <class Body>
void once(Body&& body) {
  if (omp_get_thread_num() == 0) body();
  wait();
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
#pragma omp for schedule(static) nowait
  for (long c = 0; c < chunks; ++c) partial[c] = chunk_sum(c);
  wait();
  double s = 0.0;
  for (long c = 0; c < chunks; ++c) s += partial[c];
  return s;
}

}  // namespace mpsv::mps::team
