// The fast version of the hard case "impact on the right wall and sloshing after it" (tests/hard): the dam break at
// L/20 to t = 3 s with the hard-case checks (tests/hard/hard_case.hpp).
// OPEN (measured 2026-12-14 session 3 with "hs_ecs", one thread, loaded machine): this L/20 run now completes
// (5169 steps, 112 s wall, max KE/PE0 0.559, max speed 8.33 m/s, nothing lost), but only just: the same scene
// stepped without landing on the output times (an energy audit with its own loop) stops at t = 1.023 s
// (20.5 m/s at the left wall). Energy is created, not dissipated, where the returning wave plunges (t = 0.74 to
// 0.88 s: +17.6 J/m against an initial 61 J/m, in single steps of up to +3.4 J/m). It is neither the collision
// model (no collision in those steps) nor the time step (by t = 1 s: 17.0, 9.6, 19.8 J/m at Courant 0.2, 0.1,
// 0.05): two or three near-surface
// particles at p = 5e4 to 1e5 Pa, next to surface particles (p = 0), are thrown apart at 4 to 8 m/s in one step by
// the minimum-pressure gradient, whose reference p^ = 0 turns the whole local pressure into repulsion. The
// own-pressure gradient (corrected_ds_wet) creates 0.77 J/m here but diverges at L/40 (its dynamic stabilisation
// grows as 1/dt^2 when the step shrinks at the impact). The L/40 case (tests/hard) stops at t = 0.838 s. With the
// scene's "hs_ecs_lattice" (the same source, its constant normalised on the lattice) this run completes with max
// speed 5.4 m/s, KE/PE0 0.546 (105 s wall), and the L/40 case runs its 10.3 s (2 particles lost over a wall top).
#include "../hard/hard_case.hpp"

using namespace mpsv;

TEST(SloshingOpen, DamBreakL20ImpactAndSloshing) {
  const hard::HardCase c{"open_dam_break_L20_slosh_3s", "dam_break.toml", {"mps.l0=0.0073", "time.end=3.0"}};
  const auto r = hard::runHardCase(c);
  hard::record(c, r);
  hard::expectStable(c, r);
}
