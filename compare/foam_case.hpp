// An interFoam case read as one 2D cell sample, whether serial (constant/polyMesh and time directories) or
// decomposed (processor*/ directories, read without reconstructPar: the parts' cells are concatenated and the
// processor-boundary faces become links between them).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "compare/definitions.hpp"
#include "compare/foam_reader.hpp"

namespace mpsv::compare::foam {

class CaseReader {
 public:
  // Reads the mesh. A case is read as decomposed when it has processor0/ and its latest alpha.water time is
  // later than the serial case's (i.e. it was not reconstructed, or not to the end).
  explicit CaseReader(const std::filesystem::path& case_dir);

  bool decomposed() const { return parts_.size() > 1 || decomposed_; }
  int parts() const { return static_cast<int>(parts_.size()); }
  // Centres, areas per unit width and face links of all cells (alpha empty); cell_size is left to the caller.
  const CellSample& geometry() const { return geometry_; }
  // The times that hold alpha.water in every part, increasing.
  const std::vector<double>& times() const { return times_; }
  // alpha.water of all cells at one of times(), in the order of geometry().
  std::vector<double> alpha(double time) const;
  // Any scalar field of all cells (e.g. "p"), same order; empty when a part lacks the file at that time.
  std::vector<double> scalar(double time, const std::string& field) const;
  // Same for a vector field's magnitude (e.g. "U"); empty when a part lacks the file.
  std::vector<double> speed(double time, const std::string& field = "U") const;

  // The boundary faces of the patches that `select` takes (e.g. every patch of type wall), in every part, in the
  // parts' order: centres and lengths per unit width (|face area| / mesh depth).
  using PatchFilter = std::function<bool(const Patch&)>;
  struct BoundaryFaces {
    std::vector<Vec2> centre;
    std::vector<double> length;
  };
  BoundaryFaces boundaryFaces(const PatchFilter& select) const;
  // A scalar field's values on the same faces, in the same order, at one of times(); empty when a part lacks the
  // file at that time.
  std::vector<double> boundaryScalar(double time, const std::string& field, const PatchFilter& select) const;

 private:
  struct Part {
    std::filesystem::path dir;  // the case, or one processor directory
    PolyMesh mesh;
    std::vector<TimeDir> times;
    int offset = 0;  // index of its first cell in the concatenation
  };
  const TimeDir* timeDir(const Part& part, double time) const;
  std::vector<Part> parts_;
  bool decomposed_ = false;
  CellSample geometry_;
  std::vector<double> times_;
};

}  // namespace mpsv::compare::foam
