// Run-up convergence at H = 0.10 m (label long; CI excludes it; about an hour): both extrapolated overflows within
// 5 % (tests/foam/runup_convergence.hpp), MPS at 5, 2.5 and 1.25 mm, the cell code at 10, 7 and 5 mm. The 1.25 mm
// rung completes with the scene's surface criterion by the neighbours' arrangement (docs/results.md, 12.12). At
// H = 0.05 m with a Navier slip length of 2.5 mm at every wall, two runs per MPS rung (about 40 minutes), the
// extrapolations agree; the codes answer the slip length in opposite directions on the cells' staircase, and
// 2.5 mm is where they cross (docs/results.md, 12.14); on a cell grid along the slope they answer it alike and agree
// within 3.4 % (12.15). With no slip they do not agree (tests/open).
#include "tests/foam/runup_convergence.hpp"

namespace {
using namespace mpsv::foamtest;

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH010) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.10, "0.005,0.0025,0.00125", 1);
}

TEST(RunupConvergence, WithASlipLengthTheExtrapolatedOverflowsAgreeWithinFivePercentAtH005) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.05, "0.005,0.0025,0.00125", 2,
                                  "--set physics.wall_slip_length=0.0025 --set mps.viscosity.wall_velocity=mirrored",
                                  "_slip2.5mm");
}

// The same ladders with the cell grid along the slope (foam.grid_along), where the slope is exact and a slipping
// wall no longer brakes the cells' flow (docs/results.md, 12.15).
TEST(RunupConvergence, OnAGridAlongTheSlopeWithASlipLengthTheExtrapolatedOverflowsAgreeWithinFivePercentAtH005) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.05, "0.005,0.0025,0.00125", 2,
                                  "--set physics.wall_slip_length=0.0025 --set mps.viscosity.wall_velocity=mirrored "
                                  "--set 'foam.grid_along=[[0.8, 0.0], [1.1, 0.03]]'",
                                  "_slip2.5mm_grid_along");
}

}  // namespace
