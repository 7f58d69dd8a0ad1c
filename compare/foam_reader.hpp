// A small reader for OpenFOAM's ASCII files: polyMesh (points, faces, owner, neighbour, boundary, cellZones),
// the internal field of volScalarField / volVectorField files and one patch's values of a volScalarField.
//
// Written for the cases that foam_cases/ generates (writeFormat ascii). The list parser takes every form
// OpenFOAM writes in ASCII: `N ( ... )`, the short `N(...)` and the uniform `N{v}`; binary files are refused
// with a message that says so. Decomposed cases (processor*/) are read on top of these functions, which take
// explicit directories (foam_case.hpp).
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpsv::compare::foam {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// A file that is not what the reader expects. The message names the file and what was expected.
class FoamReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Patch {
  std::string name;
  std::string type;
  int start = 0;
  int size = 0;
};

struct PolyMesh {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;  // point labels, OpenFOAM's orientation (normal out of the owner)
  std::vector<int> owner;               // one per face
  std::vector<int> neighbour;           // one per internal face
  std::vector<Patch> patches;
  std::map<std::string, std::vector<int>> cell_zones;
  int cells = 0;

  // Geometry computed as OpenFOAM does (triangle decomposition of faces, pyramid decomposition of cells).
  std::vector<Vec3> face_centres;
  std::vector<Vec3> face_areas;  // area vectors
  std::vector<Vec3> cell_centres;
  std::vector<double> cell_volumes;

  std::size_t internalFaces() const { return neighbour.size(); }
  double depth() const;  // extent in z: the thickness of a one-cell-thick 2D mesh
};

// Reads <dir>/points, faces, owner, neighbour, boundary (and cellZones when present) and computes the
// geometry. `dir` is a polyMesh directory, e.g. case/constant/polyMesh or case/processor0/constant/polyMesh.
PolyMesh readPolyMesh(const std::filesystem::path& dir);

// The internal field of a volScalarField / volVectorField file, expanded to `cells` values.
std::vector<double> readScalarField(const std::filesystem::path& file, int cells);
std::vector<Vec3> readVectorField(const std::filesystem::path& file, int cells);

// The values of one patch of a volScalarField file: the `value` entry of boundaryField/<patch>, `uniform X` or
// `nonuniform List<scalar>` in every list form, expanded to `faces` values. A patch without faces may have no value.
// Throws FoamReadError naming the file and the patch when the patch, its value or the right count is missing.
std::vector<double> readPatchScalarField(const std::filesystem::path& file, const std::string& patch, int faces);

// The FoamFile header entries (class, format, object, ...).
std::map<std::string, std::string> readHeader(const std::filesystem::path& file);

// Time directories of a case that hold `field`, in increasing time. `0` is included.
struct TimeDir {
  double time = 0.0;
  std::filesystem::path path;
};
std::vector<TimeDir> listTimes(const std::filesystem::path& case_dir, const std::string& field);

}  // namespace mpsv::compare::foam
