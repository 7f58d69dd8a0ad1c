// The case generator without OpenFOAM: the mesh plan from the scene (cell counts, the staircase under the
// slope) and the dictionaries it writes.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "foam_cases/case_writer.hpp"
#include "foam_cases/templates.hpp"
#include "scene/scene.hpp"
#include "tests/foam/foam_test_util.hpp"

namespace {
using namespace mpsv;
using foamtest::slurp;
namespace fs = std::filesystem;

Scene scene(const std::string& name, std::vector<Override> o = {}) { return loadScene(foamtest::sceneFile(name), o); }

TEST(FoamGenerator, DamBreakBlockFromTheTankWalls) {
  // 40 cells per L = 0.146 m; the tank is 4L x 4L: 160 x 160, no staircase (the walls are the block faces).
  const auto plan = foam::planMesh(scene("dam_break.toml"));
  EXPECT_EQ(plan.grid.nx, 160);
  EXPECT_EQ(plan.grid.ny, 160);
  EXPECT_NEAR(plan.grid.dx, 0.00365, 1e-12);
  EXPECT_NEAR(plan.grid.x1(), 0.584, 1e-12);
  EXPECT_NEAR(plan.grid.y1(), 0.584, 1e-12);  // up to the top of the walls, not the domain's 1.168
  EXPECT_EQ(plan.fluidCells(), 160 * 160);
  EXPECT_FALSE(plan.needsSubset());

  const auto coarse = foam::planMesh(scene("dam_break.toml", {{"foam.cell", "0.0146"}}));
  EXPECT_EQ(coarse.grid.nx, 40);
  EXPECT_EQ(coarse.grid.ny, 40);
}

TEST(FoamGenerator, RunupStaircaseAt10mm) {
  const auto plan = foam::planMesh(scene("runup.toml", {{"foam.cell", "0.01"}}));
  const auto& g = plan.grid;
  ASSERT_EQ(g.nx, 150);  // x in [0, 1.5]
  ASSERT_EQ(g.ny, 60);   // y in [-0.2, 0.4]
  // Removed, by hand: under the floor 80 columns x 20 rows; slope columns centred at 0.805..1.095 lose the
  // cells whose centre lies below 0.1 (x - 0.8): 5 columns x 20, 10 x 21, 10 x 22, 5 x 23 (steps at x = 0.85,
  // 0.95, 1.05); the pit x > 1.1 keeps every cell.
  const int removed = 80 * 20 + 5 * 20 + 10 * 21 + 10 * 22 + 5 * 23;
  EXPECT_EQ(g.cells() - plan.fluidCells(), removed);
  EXPECT_TRUE(plan.needsSubset());
  // Merged into one box under the floor and toe, and one per step.
  EXPECT_EQ(plan.solid.size(), 4u);
}

TEST(FoamGenerator, RunupStaircaseFollowsTheSlopeAt5mm) {
  const auto plan = foam::planMesh(scene("runup.toml"));
  const auto& g = plan.grid;
  ASSERT_EQ(g.nx, 300);
  ASSERT_EQ(g.ny, 120);
  // Column by column: the removed cells are exactly those below the bed, and the staircase never departs
  // from the slope by more than one cell.
  for (int i = 0; i < g.nx; ++i) {
    const double x = g.centre(i, 0).x;
    const double bed = x < 0.8 ? 0.0 : (x < 1.1 ? 0.1 * (x - 0.8) : -0.2);
    int solid = 0;
    for (int j = 0; j < g.ny; ++j) {
      const bool fluid = plan.fluid[i + g.nx * j];
      EXPECT_EQ(fluid, g.centre(i, j).y > bed) << "column " << i << " row " << j;
      solid += fluid ? 0 : 1;
    }
    const double step_top = g.y0 + solid * g.dy;
    EXPECT_LT(std::abs(step_top - bed), g.dy) << "column " << i;
  }
  // The boxes cover exactly the removed cells.
  std::vector<bool> covered(g.cells(), false);
  for (const auto& r : plan.solid)
    for (int i = r.i0; i <= r.i1; ++i)
      for (int j = r.j0; j <= r.j1; ++j) {
        EXPECT_FALSE(covered[i + g.nx * j]);
        covered[i + g.nx * j] = true;
      }
  for (int c = 0; c < g.cells(); ++c) EXPECT_EQ(covered[c], !plan.fluid[c]);
}

TEST(FoamGenerator, FluidSideOfTheRunupWall) {
  const auto s = scene("runup.toml");
  const double top = 0.4;
  EXPECT_TRUE(foam::onFluidSide(s.walls, top, {0.2, 0.05}));    // in the column
  EXPECT_TRUE(foam::onFluidSide(s.walls, top, {1.0, 0.025}));   // above the slope
  EXPECT_FALSE(foam::onFluidSide(s.walls, top, {1.0, 0.015}));  // below the slope
  EXPECT_FALSE(foam::onFluidSide(s.walls, top, {0.5, -0.1}));   // under the floor
  EXPECT_TRUE(foam::onFluidSide(s.walls, top, {1.3, -0.1}));    // in the pit
  // A wall drawn the other way round puts the fluid outside.
  auto reversed = s.walls;
  std::reverse(reversed[0].points.begin(), reversed[0].points.end());
  EXPECT_FALSE(foam::onFluidSide(reversed, top, {0.2, 0.05}));
}

TEST(FoamGenerator, WritesACompleteCase) {
  const auto s = scene("runup.toml", {{"foam.cell", "0.01"}, {"time.end", "2.5"}, {"foam.solver", "interFoam"}});
  const fs::path dir = foamtest::outputDir("generator_case");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto plan = foam::writeCase(s, dir, {2});
  for (const char* f : {"0/U", "0/p_rgh", "0/alpha.water", "constant/g", "constant/transportProperties",
                        "constant/turbulenceProperties", "system/blockMeshDict", "system/topoSetDict.solid",
                        "system/topoSetDict.zones", "system/setFieldsDict", "system/controlDict", "system/fvSchemes",
                        "system/fvSolution", "system/decomposeParDict"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string block = slurp(dir / "system/blockMeshDict");
  EXPECT_NE(block.find("(150 60 1)"), std::string::npos);
  EXPECT_NE(block.find("(0 -0.2 0)"), std::string::npos);
  EXPECT_NE(block.find("(1.5 0.4 0)"), std::string::npos);
  const std::string control = slurp(dir / "system/controlDict");
  EXPECT_NE(control.find("endTime         2.5;"), std::string::npos);
  EXPECT_NE(control.find("writeInterval   0.1;"), std::string::npos);   // time.snapshot
  EXPECT_NE(control.find("writeInterval   0.02;"), std::string::npos);  // time.output, the series fields
  EXPECT_NE(control.find("maxCo           0.5;"), std::string::npos);
  EXPECT_NE(control.find("maxDeltaT       0.001;"), std::string::npos);
  EXPECT_NE(control.find("writeFormat     ascii;"), std::string::npos);
  EXPECT_NE(control.find("fieldExtents"), std::string::npos);
  EXPECT_NE(control.find("reservoirVolume"), std::string::npos);
  // The every-step checks of the hard-case stability suite: alpha bounds, the water volume and the outflow over
  // the open top.
  EXPECT_NE(control.find("alphaBounds"), std::string::npos);
  EXPECT_NE(control.find("fields          (alphaPhi0.water);"), std::string::npos) << control;
  EXPECT_NE(control.find("name            atmosphere;"), std::string::npos);
  EXPECT_NE(slurp(dir / "system/fvSolution").find("nLimiterIter    10;"), std::string::npos);
  const std::string fields = slurp(dir / "system/setFieldsDict");
  EXPECT_NE(fields.find("box (0 0 -0.01) (0.4 0.1 0.02);"), std::string::npos) << fields;
  const std::string zones = slurp(dir / "system/topoSetDict.zones");
  EXPECT_NE(zones.find("box     (1.1 -0.2 -0.01) (1.5 0.8 0.02);"), std::string::npos) << zones;
  EXPECT_NE(slurp(dir / "system/decomposeParDict").find("numberOfSubdomains 2;"), std::string::npos);
  EXPECT_NE(slurp(dir / "constant/g").find("(0 -9.81 0)"), std::string::npos);
  EXPECT_EQ(plan.fluidCells(), 150 * 60 - 2245);
}

// interIsoFoam advances alpha with isoAdvector: its alpha controls, and the outflow of the balance is summed over
// isoAdvector's own flux field.
TEST(FoamGenerator, InterIsoFoamCaseCountsIsoAdvectorsFlux) {
  const auto s = scene("runup.toml", {{"foam.cell", "0.02"}, {"foam.solver", "interIsoFoam"}});
  const fs::path dir = foamtest::outputDir("generator_iso_case");
  fs::remove_all(dir);
  fs::create_directories(dir);
  foam::writeCase(s, dir);
  const std::string control = slurp(dir / "system/controlDict");
  EXPECT_NE(control.find("application     interIsoFoam;"), std::string::npos) << control;
  EXPECT_NE(control.find("fields          (dVf_);"), std::string::npos) << control;
  EXPECT_EQ(control.find("alphaPhi0.water"), std::string::npos) << control;
  const std::string solution = slurp(dir / "system/fvSolution");
  EXPECT_NE(solution.find("isoFaceTol"), std::string::npos) << solution;
  EXPECT_EQ(solution.find("nLimiterIter"), std::string::npos) << solution;
}

// A Navier slip length b becomes partialSlip with valueFraction h / (h + 2b): the face value (1 - f) u_c of the cell
// at h/2 equals b times the one-sided gradient (u_c - u_w) / (h/2). No slip length: noSlip. Where subsetMesh cuts a
// staircase the walls stay noSlip through it and the runner sets the same partialSlip dictionary after it.
TEST(FoamGenerator, WallSlipLengthBecomesPartialSlip) {
  const fs::path dir = foamtest::outputDir("generator_slip");
  fs::remove_all(dir);
  fs::create_directories(dir);
  foam::writeCase(scene("dam_break.toml", {{"foam.cell", "0.01"}}), dir);
  std::string u = slurp(dir / "0/U");
  EXPECT_NE(u.find("type            noSlip;"), std::string::npos) << u;
  EXPECT_EQ(u.find("partialSlip"), std::string::npos) << u;

  const Scene tank = scene("dam_break.toml", {{"foam.cell", "0.01"}, {"physics.wall_slip_length", "0.0025"}});
  const auto tank_plan = foam::writeCase(tank, dir);
  ASSERT_FALSE(tank_plan.needsSubset());
  u = slurp(dir / "0/U");
  EXPECT_NE(u.find("type            partialSlip;"), std::string::npos) << u;
  const double f = foam::wallSlipValueFraction(tank, tank_plan.grid);
  EXPECT_NEAR(f, 0.01 / (0.01 + 0.005), 0.002);  // the cells fit the box: h within 2 % of foam.cell
  EXPECT_NE(u.find(fmt::format("valueFraction   uniform {:.12g};", f)), std::string::npos) << u;
  EXPECT_EQ(u.find("noSlip"), std::string::npos) << u;

  const Scene runup = scene("runup.toml", {{"foam.cell", "0.01"}, {"physics.wall_slip_length", "0.0025"}});
  const auto runup_plan = foam::writeCase(runup, dir);
  ASSERT_TRUE(runup_plan.needsSubset());
  u = slurp(dir / "0/U");
  EXPECT_NE(u.find("type            noSlip;"), std::string::npos) << u;
  EXPECT_NE(u.find("partialSlip with valueFraction 0.666666"), std::string::npos) << u;  // 0.01 / (0.01 + 0.005)
  EXPECT_EQ(foam::wallSlipDictionary(runup, runup_plan.grid),
            "{ type partialSlip; valueFraction uniform 0.666666666667; value uniform (0 0 0); }");
}

// foam.grid_along turns the grid so that the slope is a grid line: the bed cells above it have their faces on it,
// the cells are exactly foam.cell, and the floor before the toe becomes the staircase instead.
TEST(FoamGenerator, GridAlongTheSlopeMakesTheSlopeAGridLine) {
  const auto plan =
      foam::planMesh(scene("runup.toml", {{"foam.cell", "0.01"}, {"foam.grid_along", "[[0.8, 0.0], [1.1, 0.03]]"}}));
  const auto& g = plan.grid;
  ASSERT_TRUE(g.turned());
  EXPECT_NEAR(g.angle, std::atan(0.1), 1e-15);
  EXPECT_EQ(g.dx, 0.01);
  EXPECT_EQ(g.dy, 0.01);
  for (const Vec2 p : {Vec2{0.0, 0.4}, Vec2{1.1, -0.2}, Vec2{1.5, 0.4}}) {
    const Vec2 q = g.toScene(g.toGrid(p));
    EXPECT_NEAR(q.x, p.x, 1e-14);
    EXPECT_NEAR(q.y, p.y, 1e-14);
  }
  const Vec2 crest = g.toGrid({1.1, 0.03});
  EXPECT_NEAR(crest.y, 0.0, 1e-15);  // the crest on the grid line through the toe
  // Along the slope (0 < x' < 0.3015 in the grid frame) the row above y' = 0 is fluid and the row below solid.
  const double y_line = -g.y0 / g.dy;
  ASSERT_NEAR(y_line, std::round(y_line), 1e-9);
  const int j_above = static_cast<int>(std::round(y_line));
  int slope_cells = 0;
  for (int i = 0; i < g.nx; ++i) {
    const double x = g.centre(i, j_above).x;
    if (x < 0.5 * g.dx || x > crest.x - 0.5 * g.dx) continue;
    ++slope_cells;
    EXPECT_TRUE(plan.fluid[i + g.nx * j_above]) << "column " << i;
    EXPECT_FALSE(plan.fluid[i + g.nx * (j_above - 1)]) << "column " << i;
  }
  EXPECT_EQ(slope_cells, 30);
  // Every cell is fluid exactly when its centre is on the fluid side in the scene and inside the domain.
  const auto& s = scene("runup.toml");
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Vec2 c = g.toScene(g.centre(i, j));
      const bool expected = foam::onFluidSide(s.walls, g.sceneBox().max.y, c) && s.domain.contains(c);
      ASSERT_EQ(plan.fluid[i + g.nx * j], expected) << i << ", " << j;
    }
  // The grid covers the walls: the block reaches below the pit floor and beyond both side walls.
  const Box b = g.sceneBox();
  EXPECT_LE(b.min.y, -0.2);
  EXPECT_LE(b.min.x, 0.0);
  EXPECT_GE(b.max.x, 1.5);
}

TEST(FoamGenerator, GridAlongNeedsTwoDistinctPoints) {
  for (const char* value : {"[[0.8, 0.0], [1.1, 0.03], [1.5, 0.03]]", "[[0.8, 0.0], [0.8, 0.0]]"}) {
    try {
      scene("runup.toml", {{"foam.grid_along", value}});
      FAIL() << "expected a SceneError for " << value;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("foam.grid_along"), std::string::npos) << e.what();
    }
  }
}

TEST(FoamGenerator, PoolsBecomeSetFieldsBoxes) {
  const auto s = scene("still_water_slope.toml");
  const fs::path dir = foamtest::outputDir("generator_pools");
  fs::remove_all(dir);
  fs::create_directories(dir);
  foam::writeCase(s, dir);
  const std::string fields = slurp(dir / "system/setFieldsDict");
  // Down to below the mesh: every fluid cell under the level.
  EXPECT_NE(fields.find("box (0 -0.21 -0.01) (1.1 0.02 0.02);"), std::string::npos) << fields;
  EXPECT_NE(fields.find("box (1.1 -0.21 -0.01) (1.5 -0.1 0.02);"), std::string::npos) << fields;
}

TEST(FoamGenerator, BadCellSizeNamesTheKey) {
  try {
    foam::planMesh(scene("dam_break.toml", {{"foam.cell", "0.2"}}));
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("foam.cell"), std::string::npos) << e.what();
  }
}

TEST(FoamGenerator, TemplatePlaceholdersMustAllBeFilled) {
  EXPECT_EQ(foam::templates::fill("a @X@ b @Y@", {{"X", "1"}, {"Y", "2"}}), "a 1 b 2");
  EXPECT_THROW(foam::templates::fill("a @X@ b @Z@", {{"X", "1"}}), std::logic_error);
}

}  // namespace

// More MULES limiter iterations at a large interface Courant number, which keeps alpha.water within [0, 1].
TEST(FoamGenerator, LimiterIterationsGrowWithTheInterfaceCourantNumber) {
  const auto s = scene("dam_break.toml", {{"foam.cell", "0.0146"}, {"foam.max_co", "5"}, {"foam.max_alpha_co", "5"}});
  const fs::path dir = foamtest::outputDir("generator_limiter");
  fs::remove_all(dir);
  fs::create_directories(dir);
  foam::writeCase(s, dir);
  EXPECT_NE(slurp(dir / "system/fvSolution").find("nLimiterIter    20;"), std::string::npos);
}
