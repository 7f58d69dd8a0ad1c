// The ASCII OpenFOAM reader on hand-written files (every list form) and measureCells on synthetic grids.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "compare/definitions.hpp"
#include "compare/foam_reader.hpp"
#include "foam_cases/case_writer.hpp"
#include "scene/scene.hpp"
#include "tests/foam/foam_test_util.hpp"

namespace {
using namespace mpsv;
namespace rd = mpsv::compare::foam;
namespace fs = std::filesystem;

const char* kHeader = R"(/* a comment */
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "constant/polyMesh";
    object      %s;
}
// * * * //
)";

void write(const fs::path& f, const std::string& cls, const std::string& body) {
  fs::create_directories(f.parent_path());
  char head[1024];
  std::snprintf(head, sizeof head, kHeader, cls.c_str(), f.filename().c_str());
  std::ofstream(f) << head << body;
}

// Two unit-depth cells side by side: [0,1]x[0,1] and [1,3]x[0,1], z in [0, 0.5].
fs::path twoCellMesh() {
  const fs::path dir = foamtest::outputDir("reader/constant/polyMesh");
  write(dir / "points", "vectorField",
        "12\n(\n(0 0 0) (1 0 0) (3 0 0) (0 1 0) (1 1 0) (3 1 0)\n"
        "(0 0 0.5) (1 0 0.5) (3 0 0.5) (0 1 0.5) (1 1 0.5) (3 1 0.5)\n)\n");
  // Internal face first, then the boundary faces; normals out of the owner.
  write(dir / "faces", "faceList",
        "11\n(\n4(1 4 10 7)\n"
        "4(0 6 9 3)\n4(2 5 11 8)\n"        // left, right
        "4(0 1 7 6) 4(1 2 8 7)\n"          // bottom
        "4(3 9 10 4) 4(4 10 11 5)\n"       // top
        "4(0 3 4 1) 4(1 4 5 2)\n"          // back (z = 0)
        "4(6 7 10 9) 4(7 8 11 10)\n)\n");  // front (z = 0.5)
  write(dir / "owner", "labelList", "11(0 0 1 0 1 0 1 0 1 0 1)\n");
  write(dir / "neighbour", "labelList", "1\n(\n1\n)\n");
  write(
      dir / "boundary", "polyBoundaryMesh",
      "2\n(\n    walls\n    {\n        type wall;\n        inGroups 1(wall);\n        nFaces 6;\n        startFace 1;\n"
      "    }\n    frontAndBack\n    {\n        type empty;\n        nFaces 4;\n        startFace 7;\n    }\n)\n");
  return dir;
}

TEST(FoamReader, MeshGeometryAsOpenFoamComputesIt) {
  const auto m = rd::readPolyMesh(twoCellMesh());
  ASSERT_EQ(m.cells, 2);
  EXPECT_EQ(m.internalFaces(), 1u);
  ASSERT_EQ(m.patches.size(), 2u);
  EXPECT_EQ(m.patches[0].name, "walls");
  EXPECT_EQ(m.patches[0].type, "wall");
  EXPECT_EQ(m.patches[1].start, 7);
  EXPECT_NEAR(m.depth(), 0.5, 1e-15);
  EXPECT_NEAR(m.cell_volumes[0], 0.5, 1e-12);
  EXPECT_NEAR(m.cell_volumes[1], 1.0, 1e-12);
  EXPECT_NEAR(m.cell_centres[0].x, 0.5, 1e-12);
  EXPECT_NEAR(m.cell_centres[1].x, 2.0, 1e-12);
  EXPECT_NEAR(m.cell_centres[1].y, 0.5, 1e-12);
  EXPECT_NEAR(m.cell_centres[1].z, 0.25, 1e-12);
  // The internal face's area vector points from owner 0 to neighbour 1.
  EXPECT_NEAR(m.face_areas[0].x, 0.5, 1e-12);
}

TEST(FoamReader, EveryAsciiListForm) {
  const fs::path dir = foamtest::outputDir("reader/forms");
  auto field = [&](const std::string& name, const std::string& internal) {
    write(dir / name, "volScalarField",
          "dimensions [0 0 0 0 0 0 0];\n\ninternalField   " + internal +
              ";\n\nboundaryField\n{\n    walls { type zeroGradient; }\n}\n");
    return rd::readScalarField(dir / name, 3);
  };
  EXPECT_EQ(field("uniform", "uniform 0.25"), (std::vector<double>{0.25, 0.25, 0.25}));
  EXPECT_EQ(field("long", "nonuniform List<scalar> \n3\n(\n1\n0.5\n-2e-3\n)\n"), (std::vector<double>{1, 0.5, -2e-3}));
  EXPECT_EQ(field("short", "nonuniform List<scalar> 3(1 0 1)"), (std::vector<double>{1, 0, 1}));
  EXPECT_EQ(field("braces", "nonuniform List<scalar> 3{0.75}"), (std::vector<double>{0.75, 0.75, 0.75}));
  EXPECT_THROW(field("count", "nonuniform List<scalar> 2(1 0)"), rd::FoamReadError);  // 2 values, 3 cells

  write(dir / "U", "volVectorField",
        "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> 3((1 0 0) (0 2 0)\n(0 0 -3));\n"
        "boundaryField { }\n");
  const auto u = rd::readVectorField(dir / "U", 3);
  EXPECT_EQ(u[1].y, 2.0);
  EXPECT_EQ(u[2].z, -3.0);
  write(dir / "U0", "volVectorField", "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 1);\n");
  EXPECT_EQ(rd::readVectorField(dir / "U0", 3)[2].z, 1.0);
}

TEST(FoamReader, RefusesBinaryWithAMessage) {
  const fs::path f = foamtest::outputDir("reader/binary/alpha.water");
  fs::create_directories(f.parent_path());
  std::ofstream(f)
      << "FoamFile\n{\n format binary;\n class volScalarField;\n object alpha.water;\n}\ninternalField uniform 0;\n";
  try {
    rd::readScalarField(f, 1);
    FAIL();
  } catch (const rd::FoamReadError& e) {
    EXPECT_NE(std::string(e.what()).find("writeFormat ascii"), std::string::npos) << e.what();
  }
}

TEST(FoamReader, ListsTimeDirectoriesInOrder) {
  const fs::path c = foamtest::outputDir("reader/case");
  fs::remove_all(c);
  for (const char* t : {"0", "0.1", "0.025", "1e-05", "constant"}) {
    fs::create_directories(c / t);
    std::ofstream(c / t / "alpha.water") << "";
  }
  fs::create_directories(c / "0.5");  // no alpha.water: not a series time
  const auto times = rd::listTimes(c, "alpha.water");
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0].time, 0.0);
  EXPECT_EQ(times[1].time, 1e-5);
  EXPECT_EQ(times[3].time, 0.1);
}

// A uniform grid of n x m cells of size h from (0, 0), alpha from a function of the cell index.
compare::CellSample grid(int n, int m, double h, const std::function<double(int, int)>& alpha) {
  compare::CellSample s;
  s.cell_size = h;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      s.centre.push_back({(i + 0.5) * h, (j + 0.5) * h});
      s.area.push_back(h * h);
      s.alpha.push_back(alpha(i, j));
      if (i + 1 < n) s.links.emplace_back(i + n * j, i + 1 + n * j);
      if (j + 1 < m) s.links.emplace_back(i + n * j, i + n * (j + 1));
    }
  return s;
}

TEST(CellMeasures, FrontInterpolatedWhereAlphaCrossesHalf) {
  // Water fills columns 0..4 up to row 2, column 5 holds 0.8 in the bed row, column 6 0.2: the crossing lies
  // between the centres of columns 5 and 6 at w = (0.8 - 0.5) / (0.8 - 0.2) = 0.5.
  const double h = 0.1;
  auto s = grid(20, 10, h, [](int i, int j) {
    if (j > 2) return 0.0;
    if (i <= 4) return 1.0;
    if (j == 0 && i == 5) return 0.8;
    if (j == 0 && i == 6) return 0.2;
    return 0.0;
  });
  Probes p;
  p.bed = {{0, 0}, {2, 0}};
  p.height_x = 0.0;
  p.reservoir = Box{{1.5, 0}, {2, 1}};
  const auto m = compare::measureCells(s, p);
  EXPECT_NEAR(m.front_x, 0.55 + 0.5 * 0.1, 1e-12);
  EXPECT_NEAR(m.height_left, 0.3, 1e-12);  // rows 0..2 full, row 3 empty: halfway between their centres
  EXPECT_NEAR(m.fluid_volume, (15 + 0.8 + 0.2) * h * h, 1e-12);
  EXPECT_NEAR(m.overflow_volume, 0.0, 1e-15);
  EXPECT_NEAR(m.main_body_fraction, 15.8 / 16.0, 1e-12);  // the 0.2 cell is not wet
}

TEST(CellMeasures, DetachedDropletsDoNotCount) {
  // The main body in columns 0..3; a separate wet blob on the bed at columns 10..11 and one in the reservoir.
  const double h = 0.1;
  auto s = grid(20, 10, h, [](int i, int j) {
    if (i <= 3 && j <= 4) return 1.0;
    if ((i == 10 || i == 11) && j == 0) return 1.0;
    if (i == 18 && j == 0) return 0.6;
    return 0.0;
  });
  Probes p;
  p.bed = {{0, 0}, {2, 0}};
  p.reservoir = Box{{1.75, 0}, {2, 1}};
  const auto m = compare::measureCells(s, p);
  // Column 3 is wet, column 4 dry: the crossing at the centre-to-centre fraction (1 - 0.5) / (1 - 0) = 0.5.
  EXPECT_NEAR(m.front_x, 0.35 + 0.05, 1e-12);
  EXPECT_NEAR(m.overflow_volume, 0.6 * h * h, 1e-12);
  EXPECT_NEAR(m.height_left, 0.0, 1e-15);  // no height_x probe
}

TEST(CellMeasures, TheOverflowedWaterDoesNotTakeTheMainBodysPlace) {
  // A thin layer on the bed (columns 0..7, one row) and more water in the reservoir (columns 16..19, three rows):
  // the main body is the layer outside the reservoir, so the tip stays on the bed.
  const double h = 0.1;
  auto s = grid(20, 10, h, [](int i, int j) {
    if (i <= 7 && j == 0) return 1.0;
    if (i >= 16 && j <= 2) return 1.0;
    return 0.0;
  });
  Probes p;
  p.bed = {{0, 0}, {1.5, 0}};
  p.reservoir = Box{{1.55, 0}, {2, 1}};
  const auto m = compare::measureCells(s, p);
  EXPECT_NEAR(m.front_x, 0.75 + 0.05, 1e-12);  // column 7 wet, column 8 dry: halfway between their centres
  EXPECT_NEAR(m.overflow_volume, 12 * h * h, 1e-12);
  EXPECT_NEAR(m.main_body_fraction, 8.0 / 20.0, 1e-12);
}

TEST(CellMeasures, FrontOnAStaircaseSlope) {
  // A 1/2 staircase: the bed cells step up one row every two columns; water covers the first 6 columns
  // to two rows above the bed. The first row of cells along the bed must be followed up the steps.
  const double h = 0.1;
  auto bed_row = [](int i) { return i / 2; };
  compare::CellSample s;
  s.cell_size = h;
  const int n = 12, m = 10;
  std::vector<int> index(n * m, -1);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      if (j < bed_row(i)) continue;  // removed (solid)
      index[i + n * j] = static_cast<int>(s.alpha.size());
      s.centre.push_back({(i + 0.5) * h, (j + 0.5) * h});
      s.area.push_back(h * h);
      s.alpha.push_back(i < 6 && j < bed_row(i) + 2 ? 1.0 : 0.0);
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int c = index[i + n * j];
      if (c < 0) continue;
      if (i + 1 < n && index[i + 1 + n * j] >= 0) s.links.emplace_back(c, index[i + 1 + n * j]);
      if (j + 1 < m && index[i + n * (j + 1)] >= 0) s.links.emplace_back(c, index[i + n * (j + 1)]);
    }
  Probes p;
  p.bed = {{0, 0}, {1.2, 0.6}};  // slope 1/2 through the step corners
  const auto meas = compare::measureCells(s, p);
  EXPECT_NEAR(meas.front_x, 0.55 + 0.05, 1e-12);
}

// On the run-up's grid turned along the slope (foam.grid_along) the column next to the left wall is a staircase too:
// the residual height is read from the cells nearest the wall at each height, not from one grid column.
TEST(CellMeasures, HeightAtTheWallOnATurnedGrid) {
  const Scene scene = loadScene(fs::path(MPSV_SOURCE_DIR) / "scenes/runup.toml",
                                {{"foam.cell", "0.0125"}, {"foam.grid_along", "[[0.8, 0.0], [1.1, 0.03]]"}});
  const auto plan = foam::planMesh(scene);
  const auto& g = plan.grid;
  compare::CellSample s;
  s.cell_size = g.dx;
  std::vector<int> index(g.cells(), -1);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (!plan.fluid[i + g.nx * j]) continue;
      const Vec2 p = g.toScene(g.centre(i, j));
      index[i + g.nx * j] = static_cast<int>(s.alpha.size());
      s.centre.push_back(p);
      s.area.push_back(g.dx * g.dy);
      s.alpha.push_back(p.x < 0.4 && p.y < 0.05 ? 1.0 : 0.0);  // the column at H = 0.05 m
    }
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int k = index[i + g.nx * j];
      if (k < 0) continue;
      if (i + 1 < g.nx && index[i + 1 + g.nx * j] >= 0) s.links.emplace_back(k, index[i + 1 + g.nx * j]);
      if (j + 1 < g.ny && index[i + g.nx * (j + 1)] >= 0) s.links.emplace_back(k, index[i + g.nx * (j + 1)]);
    }
  const auto meas = compare::measureCells(s, scene.probes);
  EXPECT_NEAR(meas.height_left, 0.05, 0.5 * g.dx);
}

}  // namespace
