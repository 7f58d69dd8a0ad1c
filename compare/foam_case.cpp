#include "compare/foam_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

namespace mpsv::compare::foam {
namespace fs = std::filesystem;

namespace {
double latest(const std::vector<TimeDir>& t) { return t.empty() ? -INFINITY : t.back().time; }
}  // namespace

CaseReader::CaseReader(const fs::path& case_dir) {
  std::vector<fs::path> processors;
  static const std::regex name(R"(processor[0-9]+)");
  if (fs::is_directory(case_dir))
    for (const auto& e : fs::directory_iterator(case_dir))
      if (e.is_directory() && std::regex_match(e.path().filename().string(), name)) processors.push_back(e.path());
  std::sort(processors.begin(), processors.end(), [](const fs::path& a, const fs::path& b) {
    return std::stoi(a.filename().string().substr(9)) < std::stoi(b.filename().string().substr(9));
  });
  const auto serial_times = listTimes(case_dir, "alpha.water");
  if (!processors.empty() && latest(listTimes(processors.front(), "alpha.water")) > latest(serial_times)) {
    decomposed_ = true;
    for (const auto& p : processors) parts_.push_back({p, {}, {}, 0});
  } else {
    parts_.push_back({case_dir, {}, {}, 0});
  }
  int offset = 0;
  double depth = 0.0;
  // Processor-boundary faces, keyed by their rounded centre: the two sides of one face meet here.
  std::map<std::tuple<long, long, long>, int> boundary;
  for (auto& part : parts_) {
    part.mesh = readPolyMesh(part.dir / "constant" / "polyMesh");
    part.times = listTimes(part.dir, "alpha.water");
    part.offset = offset;
    depth = part.mesh.depth();
    if (!(depth > 0))
      throw FoamReadError(fmt::format("{}: the mesh has no thickness in z", (part.dir / "constant/polyMesh").string()));
    for (int c = 0; c < part.mesh.cells; ++c) {
      geometry_.centre.push_back({part.mesh.cell_centres[c].x, part.mesh.cell_centres[c].y});
      geometry_.area.push_back(part.mesh.cell_volumes[c] / depth);  // per unit width of a one-cell-thick mesh
    }
    for (std::size_t f = 0; f < part.mesh.internalFaces(); ++f)
      geometry_.links.emplace_back(offset + part.mesh.owner[f], offset + part.mesh.neighbour[f]);
    const double tol = 1e-6 * std::sqrt(part.mesh.cell_volumes.empty() ? 1.0 : part.mesh.cell_volumes[0] / depth);
    for (const Patch& patch : part.mesh.patches) {
      if (patch.type != "processor") continue;
      for (int f = patch.start; f < patch.start + patch.size; ++f) {
        const Vec3 c = part.mesh.face_centres[f];
        const auto key = std::tuple{std::lround(c.x / tol), std::lround(c.y / tol), std::lround(c.z / tol)};
        const int cell = offset + part.mesh.owner[f];
        auto [it, inserted] = boundary.emplace(key, cell);
        if (!inserted) {
          geometry_.links.emplace_back(it->second, cell);
          boundary.erase(it);
        }
      }
    }
    offset += part.mesh.cells;
  }
  if (!boundary.empty())
    throw FoamReadError(fmt::format("{}: {} processor-boundary faces have no partner in another processor",
                                    case_dir.string(), boundary.size()));
  // Times present in every part.
  for (const TimeDir& t : parts_.front().times)
    if (std::all_of(parts_.begin(), parts_.end(), [&](const Part& p) { return timeDir(p, t.time) != nullptr; }))
      times_.push_back(t.time);
}

const TimeDir* CaseReader::timeDir(const Part& part, double time) const {
  for (const TimeDir& t : part.times)
    if (std::abs(t.time - time) <= 1e-9 * std::max(1.0, std::abs(time))) return &t;
  return nullptr;
}

std::vector<double> CaseReader::alpha(double time) const {
  std::vector<double> out;
  out.reserve(geometry_.centre.size());
  for (const Part& part : parts_) {
    const TimeDir* t = timeDir(part, time);
    if (!t) throw FoamReadError(fmt::format("{}: no alpha.water at t = {}", part.dir.string(), time));
    const auto a = readScalarField(t->path / "alpha.water", part.mesh.cells);
    out.insert(out.end(), a.begin(), a.end());
  }
  return out;
}

std::vector<double> CaseReader::scalar(double time, const std::string& field) const {
  std::vector<double> out;
  for (const Part& part : parts_) {
    const TimeDir* t = timeDir(part, time);
    if (!t || !fs::exists(t->path / field)) return {};
    const auto v = readScalarField(t->path / field, part.mesh.cells);
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

std::vector<double> CaseReader::speed(double time, const std::string& field) const {
  std::vector<double> out;
  for (const Part& part : parts_) {
    const TimeDir* t = timeDir(part, time);
    if (!t || !fs::exists(t->path / field)) return {};
    for (const Vec3& u : readVectorField(t->path / field, part.mesh.cells))
      out.push_back(std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z));
  }
  return out;
}

CaseReader::BoundaryFaces CaseReader::boundaryFaces(const PatchFilter& select) const {
  BoundaryFaces out;
  for (const Part& part : parts_) {
    const double depth = part.mesh.depth();
    for (const Patch& patch : part.mesh.patches) {
      if (!select(patch)) continue;
      for (int f = patch.start; f < patch.start + patch.size; ++f) {
        const Vec3 c = part.mesh.face_centres[f], a = part.mesh.face_areas[f];
        out.centre.push_back({c.x, c.y});
        out.length.push_back(std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z) / depth);
      }
    }
  }
  return out;
}

std::vector<double> CaseReader::boundaryScalar(double time, const std::string& field, const PatchFilter& select) const {
  std::vector<double> out;
  for (const Part& part : parts_) {
    const TimeDir* t = timeDir(part, time);
    if (!t || !fs::exists(t->path / field)) return {};
    for (const Patch& patch : part.mesh.patches) {
      if (!select(patch)) continue;
      const auto v = readPatchScalarField(t->path / field, patch.name, patch.size);
      out.insert(out.end(), v.begin(), v.end());
    }
  }
  return out;
}

}  // namespace mpsv::compare::foam
