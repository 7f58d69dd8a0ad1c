// The cell definition of a wall pressure sensor (compare::cellSensorPressure) on analytic face data, and the
// reader of a patch's values of a volScalarField (compare::foam::readPatchScalarField) on hand-written files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "compare/foam_reader.hpp"
#include "compare/pressure_sensors.hpp"
#include "tests/fresh_test_dir.hpp"

namespace {
using namespace mpsv;
namespace fs = std::filesystem;

constexpr double kH = 0.01;  // face length

// p(y) = 1000 - 9810 y: linear along the wall.
double linear(double y) { return 1000.0 - 9810.0 * y; }

// The left wall x = 0 from y = 0 to 0.1 in faces of kH, with the linear pressure.
compare::WallFaces leftWall() {
  compare::WallFaces w;
  for (int j = 0; j < 10; ++j) {
    const double y = (j + 0.5) * kH;
    w.centre.push_back({0.0, y});
    w.length.push_back(kH);
    w.pressure.push_back(linear(y));
  }
  return w;
}

PressureSensor sensor(Vec2 from, Vec2 to) { return PressureSensor{"P", from, to, {}, true}; }

TEST(CellSensor, WholeFacesOfALinearPressureReadItsMidpointValue) {
  // Faces [0.03, 0.04] and [0.04, 0.05]: their mean is the pressure at 0.04, in either direction.
  EXPECT_NEAR(compare::cellSensorPressure(sensor({0, 0.03}, {0, 0.05}), leftWall()), linear(0.04), 1e-9);
  EXPECT_NEAR(compare::cellSensorPressure(sensor({0, 0.05}, {0, 0.03}), leftWall()), linear(0.04), 1e-9);
}

TEST(CellSensor, PartlyCoveredFacesAreWeightedByTheirOverlap) {
  // [0.032, 0.047]: 0.008 of the face centred at 0.035 and 0.007 of the one at 0.045.
  const double expected = (0.008 * linear(0.035) + 0.007 * linear(0.045)) / 0.015;
  EXPECT_NEAR(compare::cellSensorPressure(sensor({0, 0.032}, {0, 0.047}), leftWall()), expected, 1e-9);
  const auto s = sensor({0, 0.032}, {0, 0.047});
  EXPECT_NEAR(compare::coveredLength(s, {0, 0.035}, kH), 0.008, 1e-12);
  EXPECT_NEAR(compare::coveredLength(s, {0, 0.045}, kH), 0.007, 1e-12);
  EXPECT_EQ(compare::coveredLength(s, {0, 0.025}, kH), 0.0);  // ends where the sensor starts
  // Inside one face: that face's value.
  EXPECT_NEAR(compare::cellSensorPressure(sensor({0, 0.062}, {0, 0.068}), leftWall()), linear(0.065), 1e-9);
}

TEST(CellSensor, AFaceOfTheAdjoiningWallDoesNotCount) {
  // The bed y = 0 meets the left wall at the corner; its faces lie half a face off the wall's line.
  auto faces = leftWall();
  for (int i = 0; i < 10; ++i) {
    faces.centre.push_back({(i + 0.5) * kH, 0.0});
    faces.length.push_back(kH);
    faces.pressure.push_back(1e6);
  }
  const auto corner = sensor({0, 0.0}, {0, 0.02});
  EXPECT_NEAR(compare::cellSensorPressure(corner, faces), linear(0.01), 1e-9);
  EXPECT_EQ(compare::coveredLength(corner, {0.5 * kH, 0.0}, kH), 0.0);
  // And the other way round: a sensor on the bed does not count the wall's faces.
  EXPECT_NEAR(compare::cellSensorPressure(sensor({0, 0}, {0.03, 0}), faces), 1e6, 1e-6);
}

TEST(CellSensor, DrySensorReadsZero) {
  // Faces in air at the reference pressure read 0; a face that covers no boundary face reads 0 too.
  compare::WallFaces air = leftWall();
  for (double& p : air.pressure) p = 0.0;
  EXPECT_EQ(compare::cellSensorPressure(sensor({0, 0.02}, {0, 0.08}), air), 0.0);
  EXPECT_EQ(compare::cellSensorPressure(sensor({0.2, 0.02}, {0.2, 0.08}), leftWall()), 0.0);  // the other wall
  EXPECT_EQ(compare::cellSensorPressure(sensor({0, 0.2}, {0, 0.3}), leftWall()), 0.0);        // above the faces
}

// A volScalarField p with an internal field, then `boundary` as its boundaryField body.
fs::path writeField(const fs::path& f, const std::string& boundary) {
  std::ofstream(f) << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class volScalarField;\n"
                      "    object p;\n}\n// * * * //\ndimensions [1 -1 -2 0 0 0 0];\n\n"
                      "internalField nonuniform List<scalar> 4(1 2 3 4);\n\nboundaryField\n{\n"
                   << boundary << "}\n";
  return f;
}

const char* kBoundary = R"(    walls
    {
        type            calculated;
        value           nonuniform List<scalar>
3
(
100.5
-2e-3
7
)
;
    }
    atmosphere
    {
        type            calculated;
        value           uniform -1.5;
    }
    "bed"
    {
        type            calculated;
        value           nonuniform List<scalar> 2(4 5);
    }
    side
    {
        type            calculated;
        value           nonuniform List<scalar> 3{0.25};
    }
    none
    {
        type            calculated;
        value           nonuniform List<scalar> 0();
    }
    slip
    {
        type            zeroGradient;
    }
    frontAndBack
    {
        type            empty;
    }
)";

TEST(FoamPatchField, ReadsEveryValueForm) {
  const auto f = writeField(mpsv::testing::freshTestDir() / "p", kBoundary);
  namespace rd = compare::foam;
  EXPECT_EQ(rd::readPatchScalarField(f, "walls", 3), (std::vector<double>{100.5, -2e-3, 7}));
  EXPECT_EQ(rd::readPatchScalarField(f, "atmosphere", 2), (std::vector<double>{-1.5, -1.5}));
  EXPECT_EQ(rd::readPatchScalarField(f, "bed", 2), (std::vector<double>{4, 5}));  // a quoted name
  EXPECT_EQ(rd::readPatchScalarField(f, "side", 3), (std::vector<double>{0.25, 0.25, 0.25}));
  EXPECT_TRUE(rd::readPatchScalarField(f, "none", 0).empty());
  EXPECT_TRUE(rd::readPatchScalarField(f, "frontAndBack", 0).empty());  // no faces, no value needed
}

// The message of the FoamReadError that `read` throws.
template <class F>
std::string errorOf(F read) {
  try {
    read();
  } catch (const compare::foam::FoamReadError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FoamPatchField, BadInputNamesTheFileAndThePatch) {
  const auto dir = mpsv::testing::freshTestDir();
  const auto f = writeField(dir / "p", kBoundary);
  namespace rd = compare::foam;
  const std::string missing = errorOf([&] { rd::readPatchScalarField(f, "inlet", 1); });
  EXPECT_NE(missing.find(f.string()), std::string::npos) << missing;
  EXPECT_NE(missing.find("no patch 'inlet'"), std::string::npos) << missing;
  const std::string count = errorOf([&] { rd::readPatchScalarField(f, "walls", 4); });
  EXPECT_NE(count.find("patch 'walls' has 3 values, the mesh has 4 faces"), std::string::npos) << count;
  const std::string no_value = errorOf([&] { rd::readPatchScalarField(f, "slip", 2); });
  EXPECT_NE(no_value.find("patch 'slip' has no value entry"), std::string::npos) << no_value;
  const auto broken =
      writeField(dir / "p.broken", "    walls\n    {\n        value nonuniform List<vector> 1((0 0 0));\n    }\n");
  const std::string type = errorOf([&] { rd::readPatchScalarField(broken, "walls", 1); });
  EXPECT_NE(type.find(broken.string()), std::string::npos) << type;
  EXPECT_NE(type.find("List<scalar> after nonuniform"), std::string::npos) << type;
  EXPECT_NE(type.find("patch 'walls'"), std::string::npos) << type;
  const auto no_boundary = fs::path(f.string() + ".internal");
  std::ofstream(no_boundary) << "internalField uniform 0;\n";
  const std::string absent = errorOf([&] { rd::readPatchScalarField(no_boundary, "walls", 1); });
  EXPECT_NE(absent.find("a boundaryField entry"), std::string::npos) << absent;
}

}  // namespace
