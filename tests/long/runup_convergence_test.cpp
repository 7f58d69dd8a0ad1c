// Run-up convergence at H = 0.10 m (label long; CI excludes it; about an hour): both extrapolated overflows within
// 5 % (tests/foam/runup_convergence.hpp), MPS at 5, 2.5 and 1.25 mm, the cell code at 10, 7 and 5 mm. The 1.25 mm
// rung completes with the scene's surface criterion by the neighbours' arrangement (docs/results.md, 12.12).
#include "tests/foam/runup_convergence.hpp"

namespace {
using namespace mpsv::foamtest;

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH010) {
  MPSV_REQUIRE_OPENFOAM();
  expectRunupConvergedAndAgreeing(0.10, "0.005,0.0025,0.00125", 1);
}

}  // namespace
