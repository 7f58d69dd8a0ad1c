// The cell-list search finds exactly the pairs of the brute-force search, with the same geometry; refreshing the
// pairs of the particles that moved equals refreshing all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <omp.h>

#include "mps/neighbours.hpp"

using namespace mpsv::mps;

namespace {
std::set<std::pair<int, int>> pairs(const NeighbourList& nl, std::size_t n) {
  std::set<std::pair<int, int>> out;
  for (std::size_t i = 0; i < n; ++i)
    for (const Neighbour& nb : nl.row(i)) out.insert({static_cast<int>(i), nb.j});
  return out;
}
}  // namespace

TEST(Neighbours, CellListEqualsBruteForceOnRandomPoints) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(-0.3, 0.5), uy(0.0, 0.2);
    Particles p;
    for (int k = 0; k < 300; ++k) p.add(k < 60 ? Kind::Dummy : Kind::Fluid, ux(rng), uy(rng), 1000.0, 0);
    // A few sitting exactly on cell boundaries and coincident points.
    p.add(Kind::Fluid, 0.0, 0.0, 1000.0, 0);
    p.add(Kind::Fluid, 0.031, 0.0, 1000.0, 0);
    p.add(Kind::Fluid, 0.031, 0.0, 1000.0, 0);
    const double cutoff = 0.031;
    NeighbourList fast, slow;
    buildNeighbours(p, cutoff, fast);
    buildNeighboursBruteForce(p, cutoff, slow);
    EXPECT_EQ(pairs(fast, p.size()), pairs(slow, p.size()));
    EXPECT_EQ(fast.pairCount(), slow.pairCount());
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const Neighbour& nb : fast.row(i)) {
        EXPECT_NEAR(nb.dx, p.x[nb.j] - p.x[i], 1e-15);
        EXPECT_NEAR(nb.r, std::hypot(nb.dx, nb.dy), 1e-15);
        EXPECT_LT(nb.r, cutoff);
      }
  }
}

TEST(Neighbours, RefreshFollowsTheParticles) {
  Particles p;
  p.add(Kind::Fluid, 0.0, 0.0, 1000.0, 0);
  p.add(Kind::Fluid, 0.01, 0.0, 1000.0, 0);
  NeighbourList nl;
  buildNeighbours(p, 0.05, nl);
  p.x[1] = 0.02;
  refreshGeometry(p, nl);
  EXPECT_DOUBLE_EQ(nl.row(0).begin()->r, 0.02);
  EXPECT_DOUBLE_EQ(nl.row(1).begin()->dx, -0.02);
}

TEST(Neighbours, RefreshOfTheMovedParticlesGivesTheFullRefreshBitForBit) {
  // 400 points with dummies among them; 7 move (one of them next to another moved one): the pairs of the moved
  // ones, updated from their own rows, equal a refresh of every pair.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 0.2), kick(-0.003, 0.003);
  Particles p;
  for (int k = 0; k < 400; ++k) p.add(k < 80 ? Kind::Dummy : Kind::Fluid, u(rng), u(rng), 1000.0, 0);
  NeighbourList partial;
  buildNeighbours(p, 0.03, partial, 0.02, 0.0);  // pairs in both parts
  const std::vector<int> moved = {100, 101, 150, 222, 300, 301, 399};
  for (const int m : moved) {
    p.x[m] += kick(rng);
    p.y[m] += kick(rng);
  }
  NeighbourList full = partial;
  refreshGeometry(p, full);
  refreshGeometryOf(p, partial, moved);
  for (const auto& [all, some] : {std::pair{&full.near, &partial.near}, std::pair{&full.far, &partial.far}}) {
    ASSERT_EQ(all->size(), some->size());
    for (std::size_t k = 0; k < all->size(); ++k) {
      EXPECT_EQ((*all)[k].dx, (*some)[k].dx) << k;
      EXPECT_EQ((*all)[k].dy, (*some)[k].dy) << k;
      EXPECT_EQ((*all)[k].r, (*some)[k].r) << k;
    }
  }
}

TEST(Neighbours, TheNearPartHoldsThePairsWithinTheNearCutoff) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 0.2);
  Particles p;
  for (int k = 0; k < 500; ++k) p.add(k < 60 ? Kind::Dummy : Kind::Fluid, u(rng), u(rng), 1000.0, 0);
  const double cutoff = 0.031, near_radius = 0.019, skin = 0.002, near_cutoff = near_radius + skin;
  NeighbourList split, plain;
  buildNeighbours(p, cutoff, split, near_radius, skin);
  buildNeighbours(p, cutoff, plain);
  EXPECT_EQ(pairs(split, p.size()), pairs(plain, p.size()));
  EXPECT_EQ(split.near_radius, near_radius);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t near_count = 0;
    for (const Neighbour& nb : split.within(i, near_radius)) {
      EXPECT_LT(nb.r, near_cutoff) << i;
      ++near_count;
    }
    EXPECT_EQ(near_count, split.within(i, near_radius).size());
    std::size_t close = 0;
    for (const Neighbour& nb : split.row(i)) {
      close += nb.r < near_cutoff;
      EXPECT_NEAR(nb.r, std::hypot(p.x[nb.j] - p.x[i], p.y[nb.j] - p.y[i]), 1e-15);
    }
    EXPECT_EQ(close, near_count) << i;
    // Beyond the near radius a row is read whole.
    EXPECT_EQ(split.within(i, near_radius + 1e-9).size(), split.count(i));
    EXPECT_EQ(split.row(i).size(), plain.count(i));
  }
  EXPECT_GT(split.near.size(), split.pairCount() / 4);
  EXPECT_GT(split.far.size(), split.pairCount() / 4);
}

TEST(Neighbours, OrderWithinEachPartIsTheSearchOrder) {
  // The near part lists its pairs in the order of the plain search, and so does the far part.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  Particles p;
  for (int k = 0; k < 200; ++k) p.add(Kind::Fluid, u(rng), u(rng), 1000.0, 0);
  NeighbourList split, plain;
  buildNeighbours(p, 0.03, split, 0.02, 0.0);
  buildNeighbours(p, 0.03, plain);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<int> near, far, split_order;
    for (const Neighbour& nb : plain.row(i)) (nb.r < 0.02 ? near : far).push_back(nb.j);
    near.insert(near.end(), far.begin(), far.end());
    for (const Neighbour& nb : split.row(i)) split_order.push_back(nb.j);
    EXPECT_EQ(split_order, near) << i;
  }
}

TEST(Neighbours, VectorisedCandidateTestGivesTheScalarListBitForBit) {
  if (!neighbourSearchHasAvx512()) GTEST_SKIP() << "this processor has no AVX-512";
  // Runs of every length modulo 8, points on the cutoff and near cutoffs, coincident points, dummies among them.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 0.3);
  Particles p;
  for (int k = 0; k < 2000; ++k) p.add(k < 150 ? Kind::Dummy : Kind::Fluid, u(rng), u(rng), 1000.0, 0);
  p.add(Kind::Fluid, 0.1, 0.1, 1000.0, 0);
  p.add(Kind::Fluid, 0.131, 0.1, 1000.0, 0);  // exactly at the cutoff of the one before
  p.add(Kind::Fluid, 0.121, 0.1, 1000.0, 0);  // exactly at its near cutoff
  p.add(Kind::Fluid, 0.121, 0.1, 1000.0, 0);
  NeighbourList vectorised, scalar;
  buildNeighbours(p, 0.031, vectorised, 0.019, 0.002, NeighbourSearch::Avx512);
  buildNeighbours(p, 0.031, scalar, 0.019, 0.002, NeighbourSearch::Scalar);
  ASSERT_EQ(vectorised.near_start, scalar.near_start);
  ASSERT_EQ(vectorised.far_start, scalar.far_start);
  auto same = [](const std::vector<Neighbour>& a, const std::vector<Neighbour>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Neighbour& x, const Neighbour& y) {
      return x.j == y.j && x.dx == y.dx && x.dy == y.dy && x.r == y.r;
    });
  };
  EXPECT_TRUE(same(vectorised.near, scalar.near));
  EXPECT_TRUE(same(vectorised.far, scalar.far));
  EXPECT_GT(vectorised.pairCount(), 50000u);
}

// The threads' shares of a range of rows tile it in thread order, split at chunk bounds, with equal estimated work to
// within a chunk's, and come out the same in every pass: the search, the refresh and the operators then agree on
// which thread takes which row.
TEST(Neighbours, TheThreadsSharesOfTheRowsTileTheRangeWithEqualWork) {
  Particles p;
  const int walls = 700, fluid = 2300;  // walls (half a fluid row's work) first, as a scene orders them
  for (int k = 0; k < walls + fluid; ++k)
    p.add(k < walls / 2 ? Kind::Dummy : (k < walls ? Kind::Wall : Kind::Fluid), 0.01 * (k % 50), 0.01 * (k / 50),
          1000.0, 0);
  NeighbourList nl, unpartitioned;
  buildNeighbours(p, 0.025, nl);
  ASSERT_TRUE(nl.rowsPartitioned());
  unpartitioned.near_start.assign(p.size() + 1, 0);
  auto work = [&](long i) { return p.kind[i] == Kind::Dummy ? 0.0 : (p.kind[i] == Kind::Fluid ? 1.0 : 0.5); };
  const long n = static_cast<long>(p.size());
  const int dynamic_before = omp_get_dynamic();
  omp_set_dynamic(0);
  for (const int team : {1, 2, 3, 4, 16}) {
    for (const auto& [begin, end] : {std::pair{0L, n}, std::pair{long{walls}, n}, std::pair{2900L, 2990L},
                                     std::pair{10L, 20L}, std::pair{5L, 5L}}) {
      for (const NeighbourList* list : {&nl, &unpartitioned}) {
        std::vector<RowRange> shares(team), again(team);
        int threads = 0;
#pragma omp parallel num_threads(team)
        {
#pragma omp single
          threads = omp_get_num_threads();
          shares[omp_get_thread_num()] = list->rowsOfThisThread(begin, end);
          again[omp_get_thread_num()] = list->rowsOfThisThread(begin, end);
        }
        ASSERT_EQ(threads, team);
        long at = begin;
        double total = 0.0;
        for (long i = begin; i < end; ++i) total += work(i);
        for (int t = 0; t < team; ++t) {
          SCOPED_TRACE(testing::Message() << "team " << team << ", thread " << t << ", rows [" << begin << ", " << end
                                          << ")" << (list == &nl ? "" : ", unpartitioned"));
          EXPECT_EQ(shares[t].first, at);
          EXPECT_LE(shares[t].first, shares[t].last);
          EXPECT_EQ(shares[t].first, again[t].first);
          EXPECT_EQ(shares[t].last, again[t].last);
          if (list == &nl) {
            if (shares[t].last != begin && shares[t].last != end) {
              EXPECT_EQ(shares[t].last % kParticleChunk, 0);
            }
            double share = 0.0;
            for (const long i : shares[t]) share += work(i);
            EXPECT_LE(std::abs(share - total / team), kParticleChunk);
          }
          at = shares[t].last;
        }
        EXPECT_EQ(at, end);
      }
    }
  }
  // Beyond the list's rows (particles added since the build) the rows are split evenly.
  std::vector<RowRange> shares(2);
#pragma omp parallel num_threads(2)
  shares[omp_get_thread_num()] = nl.rowsOfThisThread(0, n + 10);
  if (shares[1].last == n + 10) {  // a team of two was given
    EXPECT_EQ(shares[0].last, (n + 10) / 2);
    EXPECT_EQ(shares[1].first, (n + 10) / 2);
  }
  omp_set_dynamic(dynamic_before);
}

// The search gives the same list whatever the team, also where a share of the rows is empty or the last chunk is
// partial (fewer rows than a chunk, more threads than chunks).
TEST(Neighbours, TheListIsTheSameForEveryTeam) {
  const int threads_before = omp_get_max_threads();
  const int dynamic_before = omp_get_dynamic();
  omp_set_dynamic(0);
  for (const int count : {2, 100, 300, 1000}) {
    std::mt19937 rng(static_cast<unsigned>(count));
    std::uniform_real_distribution<double> ux(0.0, 0.3), uy(0.0, 0.2);
    Particles p;
    for (int k = 0; k < count; ++k) p.add(k < count / 5 ? Kind::Wall : Kind::Fluid, ux(rng), uy(rng), 1000.0, 0);
    NeighbourList alone;
    omp_set_num_threads(1);
    buildNeighbours(p, 0.03, alone, 0.015, 0.0);
    for (const int team : {2, 3, 8, 16}) {
      SCOPED_TRACE(testing::Message() << count << " particles, team " << team);
      omp_set_num_threads(team);
      NeighbourList shared;
      buildNeighbours(p, 0.03, shared, 0.015, 0.0);
      ASSERT_EQ(shared.near_start, alone.near_start);
      ASSERT_EQ(shared.far_start, alone.far_start);
      for (auto [a, b] : {std::pair{&alone.near, &shared.near}, std::pair{&alone.far, &shared.far}}) {
        ASSERT_EQ(a->size(), b->size());
        for (std::size_t k = 0; k < a->size(); ++k) {
          EXPECT_EQ((*a)[k].j, (*b)[k].j);
          EXPECT_EQ((*a)[k].r, (*b)[k].r);
        }
      }
    }
  }
  omp_set_num_threads(threads_before);
  omp_set_dynamic(dynamic_before);
}
