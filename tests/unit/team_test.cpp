// The loops that CG and its preconditioner share in one OpenMP team (mps/team.hpp).
#include "mps/team.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

namespace {

using mpsv::mps::team::Barrier;
using mpsv::mps::team::Member;
using mpsv::mps::team::SumParts;

// Sum k of the chunks c in [0, chunks) of k + c, exactly representable, added in chunk order.
double expectedSum(long k, long chunks) { return static_cast<double>(chunks * k + chunks * (chunks - 1) / 2); }

// Sums one after another with nothing between them, so that a thread that is quick through one writes the next
// one's parts while another may still be reading: with a single buffer and no barrier after the reading, some
// thread of a team larger than the machine's cores reads a part of the next sum within these rounds. On the
// team's own barrier (use_barrier) or on OpenMP's.
void expectManySumsInARowRight(bool use_barrier) {
  constexpr long kChunks = 64;
  constexpr long kSums = 20000;
  SumParts parts(kChunks);
  Barrier barrier;
  std::atomic<long> wrong{0};
  omp_set_dynamic(0);
#pragma omp parallel num_threads(4)
  {
    std::optional<Member> member;
    if (use_barrier) member.emplace(barrier);
    int turn = 0;
    for (long k = 0; k < kSums; ++k) {
      const double s = mpsv::mps::team::sum(kChunks, parts, turn, [&](long c) { return static_cast<double>(k + c); });
      if (s != expectedSum(k, kChunks)) wrong.fetch_add(1, std::memory_order_relaxed);
    }
  }
  EXPECT_EQ(wrong.load(), 0) << "sums read parts of another sum";
}

}  // namespace

TEST(TeamSum, ManySumsInARowEachGiveEveryThreadTheirOwnTotal) { expectManySumsInARowRight(false); }

TEST(TeamSum, ManySumsInARowOnTheTeamsOwnBarrier) { expectManySumsInARowRight(true); }

TEST(TeamSum, OutsideATeamASumIsThePlainSerialSum) {
  SumParts parts(5);
  int turn = 0;
  for (long k = 0; k < 3; ++k)
    EXPECT_EQ(mpsv::mps::team::sum(5, parts, turn, [&](long c) { return static_cast<double>(k + c); }),
              expectedSum(k, 5));
}

TEST(TeamBarrier, NoThreadLeavesBeforeTheWholeTeamHasArrived) {
  // Four threads on fewer cores: the waiters spin briefly and then sleep, so both ways out of a wait are taken.
  constexpr int kTeam = 4;
  constexpr long kRounds = 20000;
  Barrier barrier;
  std::atomic<long> arrivals{0}, early{0};
  omp_set_dynamic(0);
#pragma omp parallel num_threads(kTeam)
  {
    for (long k = 0; k < kRounds; ++k) {
      arrivals.fetch_add(1, std::memory_order_relaxed);
      barrier.wait(kTeam);
      if (arrivals.load(std::memory_order_relaxed) < kTeam * (k + 1)) early.fetch_add(1, std::memory_order_relaxed);
    }
  }
  EXPECT_EQ(early.load(), 0) << "threads left a wait before all had arrived";
  EXPECT_EQ(arrivals.load(), kTeam * kRounds);
}

TEST(TeamBarrier, AThreadThatHasGoneToSleepIsWokenByTheLastArrival) {
  // The last thread arrives long after the other has stopped spinning (a few milliseconds at most). The team runs
  // on a thread of its own, so that a sleeper never woken fails the test here instead of hanging it.
  struct State {
    Barrier barrier;
    std::atomic<int> passed{0};
    std::promise<void> done;
  };
  auto state = std::make_shared<State>();
  std::future<void> done = state->done.get_future();
  std::thread([state] {
    omp_set_dynamic(0);
    for (int round = 0; round < 3; ++round) {
#pragma omp parallel num_threads(2)
      {
        if (omp_get_thread_num() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        state->barrier.wait(2);
        state->passed.fetch_add(1);
      }
    }
    state->done.set_value();
  }).detach();
  ASSERT_EQ(done.wait_for(std::chrono::seconds(20)), std::future_status::ready) << "a sleeping thread was not woken";
  EXPECT_EQ(state->passed.load(), 6);
}

TEST(TeamLoops, OnTheTeamsBarrierEveryElementIsDoneOnceAndOnceRunsOnce) {
  constexpr long kElements = 10007;
  std::vector<int> done(kElements, 0);
  std::atomic<int> once_runs{0};
  std::atomic<long> unfinished{0};
  Barrier barrier;
  omp_set_dynamic(0);
#pragma omp parallel num_threads(3)
  {
    const Member member(barrier);
    for (int round = 0; round < 50; ++round) {
      mpsv::mps::team::forEach(kElements, [&](long i) { ++done[i]; });
      // After forEach has returned, every element of this round is done, whichever thread did it.
      long behind = 0;
      for (long i = 0; i < kElements; ++i) behind += done[i] < round + 1;
      unfinished.fetch_add(behind);
      // once ends in a wait too: no thread starts the next round while another still reads this one.
      mpsv::mps::team::once([&] { once_runs.fetch_add(1); });
    }
  }
  EXPECT_EQ(unfinished.load(), 0);
  EXPECT_EQ(once_runs.load(), 50);
  for (long i = 0; i < kElements; ++i) ASSERT_EQ(done[i], 50) << "element " << i;
}
