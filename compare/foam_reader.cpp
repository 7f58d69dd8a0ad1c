// OpenFOAM ASCII reader (see foam_reader.hpp).
#include "compare/foam_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

namespace mpsv::compare::foam {
namespace fs = std::filesystem;
namespace {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FoamReadError(fmt::format("{}: cannot read the file", file.string()));
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Tokens of OpenFOAM's dictionary syntax: words, numbers, quoted strings and the punctuation ( ) { } [ ] ;
class Lexer {
 public:
  // `text` must outlive the lexer; copies of a lexer are cheap (used to look ahead).
  Lexer(std::string_view text, fs::path file) : text_(text), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& expected) const {
    const auto line =
        1 + std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(pos_, text_.size())), '\n');
    throw FoamReadError(fmt::format("{}:{}: expected {}", file_.string(), line, expected));
  }

  void skipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const auto end = text_.find("*/", pos_ + 2);
        pos_ = end == std::string::npos ? text_.size() : end + 2;
      } else {
        break;
      }
    }
  }

  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }

  char peek() {
    skipSpace();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }

  static bool isPunct(char c) {
    return c == '(' || c == ')' || c == '{' || c == '}' || c == '[' || c == ']' || c == ';';
  }

  // The next token as text (punctuation is one character, a quoted string keeps its quotes).
  std::string token() {
    skipSpace();
    if (pos_ >= text_.size()) fail("more input");
    const char c = text_[pos_];
    if (isPunct(c)) return std::string(1, text_[pos_++]);
    if (c == '"') {
      const auto end = text_.find('"', pos_ + 1);
      if (end == std::string::npos) fail("a closing quote");
      std::string s(text_.substr(pos_, end + 1 - pos_));
      pos_ = end + 1;
      return s;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char d = text_[pos_];
      if (d == ' ' || d == '\t' || d == '\n' || d == '\r' || isPunct(d)) break;
      // `List<scalar>` and `List<vector>` are one word; a word may not swallow a comment either.
      if (d == '/' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*')) break;
      ++pos_;
    }
    return std::string(text_.substr(start, pos_ - start));
  }

  void expect(char c) {
    skipSpace();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(fmt::format("'{}'", c));
    ++pos_;
  }

  double number() {
    skipSpace();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr == first) fail("a number");
    pos_ += static_cast<std::size_t>(ptr - first);
    return v;
  }

  long integer() {
    skipSpace();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    long v = 0;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr == first) fail("an integer");
    pos_ += static_cast<std::size_t>(ptr - first);
    return v;
  }

  // Skips one dictionary entry's value: up to ';' at depth 0, or one balanced { } block.
  void skipValue() {
    if (peek() == '{') {
      skipBalanced('{', '}');
      return;
    }
    int depth = 0;
    while (true) {
      const std::string t = token();
      if (t == "(" || t == "[" || t == "{")
        ++depth;
      else if (t == ")" || t == "]" || t == "}")
        --depth;
      else if (t == ";" && depth == 0)
        return;
      if (depth < 0) fail("balanced brackets");
    }
  }

  void skipBalanced(char open, char close) {
    expect(open);
    int depth = 1;
    while (depth > 0) {
      const std::string t = token();
      if (t.size() == 1 && t[0] == open)
        ++depth;
      else if (t.size() == 1 && t[0] == close)
        --depth;
    }
  }

  const fs::path& file() const { return file_; }

 private:
  std::string_view text_;
  fs::path file_;
  std::size_t pos_ = 0;
};

std::string unquote(std::string s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

// Reads the FoamFile { ... } block if it is next; refuses binary files.
std::map<std::string, std::string> header(Lexer& lx) {
  std::map<std::string, std::string> h;
  if (lx.atEnd()) return h;
  Lexer probe = lx;
  if (probe.token() != "FoamFile") return h;
  lx.token();
  lx.expect('{');
  while (lx.peek() != '}') {
    const std::string key = lx.token();
    std::string value;
    for (std::string t = lx.token(); t != ";"; t = lx.token()) {
      if (!value.empty()) value += ' ';
      value += unquote(t);
    }
    h[key] = value;
  }
  lx.expect('}');
  if (h.count("format") && h["format"] != "ascii")
    throw FoamReadError(fmt::format("{}: format {} is not supported; expected writeFormat ascii in controlDict",
                                    lx.file().string(), h["format"]));
  return h;
}

// One element of a list: a scalar, a label or a parenthesised tuple.
template <class T>
struct Element;
template <>
struct Element<double> {
  static double read(Lexer& lx) { return lx.number(); }
};
template <>
struct Element<int> {
  static int read(Lexer& lx) { return static_cast<int>(lx.integer()); }
};
template <>
struct Element<Vec3> {
  static Vec3 read(Lexer& lx) {
    lx.expect('(');
    Vec3 v{lx.number(), lx.number(), lx.number()};
    lx.expect(')');
    return v;
  }
};
template <>
struct Element<std::vector<int>> {
  static std::vector<int> read(Lexer& lx);
};

// A list in any ASCII form: `N ( e e ... )`, `N(e e)` or `N{e}` (N copies of e); `( ... )` without a size too.
template <class T>
std::vector<T> readList(Lexer& lx) {
  std::vector<T> out;
  if (lx.peek() == '(') {
    lx.expect('(');
    while (lx.peek() != ')') out.push_back(Element<T>::read(lx));
    lx.expect(')');
    return out;
  }
  const long n = lx.integer();
  if (n < 0) lx.fail("a list size >= 0");
  out.reserve(static_cast<std::size_t>(n));
  if (lx.peek() == '{') {
    lx.expect('{');
    const T v = Element<T>::read(lx);
    lx.expect('}');
    out.assign(static_cast<std::size_t>(n), v);
    return out;
  }
  lx.expect('(');
  for (long i = 0; i < n; ++i) out.push_back(Element<T>::read(lx));
  lx.expect(')');
  return out;
}

std::vector<int> Element<std::vector<int>>::read(Lexer& lx) { return readList<int>(lx); }

template <class T>
std::vector<T> readListFile(const fs::path& file) {
  const std::string text = slurp(file);
  Lexer lx(text, file);
  header(lx);
  return readList<T>(lx);
}

// Faces: faceList (`4(0 1 2 3)` per face) or faceCompactList (offsets list then labels list).
std::vector<std::vector<int>> readFaces(const fs::path& file) {
  const std::string text = slurp(file);
  Lexer lx(text, file);
  const auto h = header(lx);
  const auto cls = h.count("class") ? h.at("class") : std::string("faceList");
  if (cls == "faceCompactList") {
    const auto offsets = readList<int>(lx);
    const auto labels = readList<int>(lx);
    std::vector<std::vector<int>> faces;
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i)
      faces.emplace_back(labels.begin() + offsets[i], labels.begin() + offsets[i + 1]);
    return faces;
  }
  return readList<std::vector<int>>(lx);
}

std::vector<Patch> readBoundary(const fs::path& file) {
  const std::string text = slurp(file);
  Lexer lx(text, file);
  header(lx);
  std::vector<Patch> patches;
  const long n = lx.integer();
  lx.expect('(');
  for (long i = 0; i < n; ++i) {
    Patch p;
    p.name = lx.token();
    lx.expect('{');
    while (lx.peek() != '}') {
      const std::string key = lx.token();
      if (key == "type") {
        p.type = lx.token();
        lx.expect(';');
      } else if (key == "startFace") {
        p.start = static_cast<int>(lx.integer());
        lx.expect(';');
      } else if (key == "nFaces") {
        p.size = static_cast<int>(lx.integer());
        lx.expect(';');
      } else {
        lx.skipValue();
      }
    }
    lx.expect('}');
    patches.push_back(p);
  }
  lx.expect(')');
  return patches;
}

std::map<std::string, std::vector<int>> readZones(const fs::path& file) {
  std::map<std::string, std::vector<int>> zones;
  if (!fs::exists(file)) return zones;
  const std::string text = slurp(file);
  Lexer lx(text, file);
  header(lx);
  const long n = lx.integer();
  lx.expect('(');
  for (long i = 0; i < n; ++i) {
    const std::string name = lx.token();
    lx.expect('{');
    std::vector<int> labels;
    while (lx.peek() != '}') {
      const std::string key = lx.token();
      if (key == "cellLabels") {
        const std::string kind = lx.token();  // List<label>
        if (kind.rfind("List<", 0) != 0) lx.fail("List<label> after cellLabels");
        labels = readList<int>(lx);
        lx.expect(';');
      } else {
        lx.skipValue();
      }
    }
    lx.expect('}');
    zones[name] = std::move(labels);
  }
  return zones;
}

Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double mag(Vec3 a) { return std::sqrt(dot(a, a)); }

// OpenFOAM's primitiveMeshFaceCentresAndAreas / primitiveMeshCellCentresAndVols.
void computeGeometry(PolyMesh& m) {
  const std::size_t nf = m.faces.size();
  m.face_centres.assign(nf, {});
  m.face_areas.assign(nf, {});
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& face = m.faces[f];
    const std::size_t np = face.size();
    if (np == 3) {
      const Vec3 a = m.points[face[0]], b = m.points[face[1]], c = m.points[face[2]];
      m.face_centres[f] = (1.0 / 3.0) * (a + b + c);
      m.face_areas[f] = 0.5 * cross(b - a, c - a);
      continue;
    }
    Vec3 avg{};
    for (int p : face) avg = avg + m.points[p];
    avg = (1.0 / static_cast<double>(np)) * avg;
    Vec3 sumN{}, sumAc{};
    double sumA = 0.0;
    for (std::size_t k = 0; k < np; ++k) {
      const Vec3 p = m.points[face[k]], q = m.points[face[(k + 1) % np]];
      const Vec3 c = p + q + avg;
      const Vec3 n = cross(q - p, avg - p);
      const double a = mag(n);
      sumN = sumN + n;
      sumA += a;
      sumAc = sumAc + a * c;
    }
    m.face_centres[f] = sumA > 0 ? (1.0 / (3.0 * sumA)) * sumAc : avg;
    m.face_areas[f] = 0.5 * sumN;
  }

  const auto nc = static_cast<std::size_t>(m.cells);
  std::vector<Vec3> est(nc, Vec3{});
  std::vector<int> count(nc, 0);
  auto visit = [&](auto&& fn) {
    for (std::size_t f = 0; f < nf; ++f) {
      fn(static_cast<std::size_t>(m.owner[f]), f, true);
      if (f < m.neighbour.size()) fn(static_cast<std::size_t>(m.neighbour[f]), f, false);
    }
  };
  visit([&](std::size_t c, std::size_t f, bool) {
    est[c] = est[c] + m.face_centres[f];
    ++count[c];
  });
  for (std::size_t c = 0; c < nc; ++c)
    if (count[c] > 0) est[c] = (1.0 / count[c]) * est[c];
  m.cell_centres.assign(nc, Vec3{});
  m.cell_volumes.assign(nc, 0.0);
  visit([&](std::size_t c, std::size_t f, bool own) {
    const double v =
        own ? dot(m.face_areas[f], m.face_centres[f] - est[c]) : dot(m.face_areas[f], est[c] - m.face_centres[f]);
    const Vec3 pc = 0.75 * m.face_centres[f] + 0.25 * est[c];
    m.cell_centres[c] = m.cell_centres[c] + v * pc;
    m.cell_volumes[c] += v;
  });
  for (std::size_t c = 0; c < nc; ++c) {
    const double v = m.cell_volumes[c];
    m.cell_centres[c] = std::abs(v) > 1e-300 ? (1.0 / v) * m.cell_centres[c] : est[c];
    m.cell_volumes[c] = v / 3.0;
  }
}

// Positions the lexer after `internalField` at the top level of a field file.
void seekInternalField(Lexer& lx) {
  header(lx);
  while (!lx.atEnd()) {
    const std::string key = lx.token();
    if (key == "internalField") return;
    lx.skipValue();
  }
  lx.fail("an internalField entry");
}

template <class T>
std::vector<T> readInternal(const fs::path& file, int cells, const char* list_type) {
  const std::string text = slurp(file);
  Lexer lx(text, file);
  seekInternalField(lx);
  const std::string kind = lx.token();
  std::vector<T> out;
  if (kind == "uniform") {
    out.assign(static_cast<std::size_t>(cells), Element<T>::read(lx));
  } else if (kind == "nonuniform") {
    const std::string type = lx.token();
    if (type != list_type) lx.fail(fmt::format("{} after nonuniform, got {}", list_type, type));
    out = readList<T>(lx);
  } else {
    lx.fail(fmt::format("uniform or nonuniform after internalField, got {}", kind));
  }
  lx.expect(';');
  if (static_cast<int>(out.size()) != cells)
    throw FoamReadError(
        fmt::format("{}: internalField has {} values, the mesh has {} cells", file.string(), out.size(), cells));
  return out;
}

// Positions the lexer inside the dictionary of `patch` in boundaryField (after its '{'); false when the patch is
// not there.
bool seekPatch(Lexer& lx, const std::string& patch) {
  header(lx);
  while (!lx.atEnd()) {
    const std::string key = lx.token();
    if (key != "boundaryField") {
      lx.skipValue();
      continue;
    }
    lx.expect('{');
    while (lx.peek() != '}') {
      if (unquote(lx.token()) == patch) {
        lx.expect('{');
        return true;
      }
      lx.skipValue();
    }
    return false;
  }
  lx.fail("a boundaryField entry");
}

// The `value` entry of the patch dictionary the lexer is in; nullopt when the dictionary ends without one.
std::optional<std::vector<double>> patchValue(Lexer& lx, int faces) {
  while (lx.peek() != '}') {
    if (lx.token() != "value") {
      lx.skipValue();
      continue;
    }
    const std::string kind = lx.token();
    std::vector<double> out;
    if (kind == "uniform") {
      out.assign(static_cast<std::size_t>(faces), lx.number());
    } else if (kind == "nonuniform") {
      const std::string type = lx.token();
      if (type != "List<scalar>") lx.fail(fmt::format("List<scalar> after nonuniform, got {}", type));
      out = readList<double>(lx);
    } else {
      lx.fail(fmt::format("uniform or nonuniform after value, got {}", kind));
    }
    lx.expect(';');
    return out;
  }
  return std::nullopt;
}

std::optional<double> timeName(const std::string& name) {
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(name.data(), name.data() + name.size(), v);
  if (ec != std::errc() || ptr != name.data() + name.size()) return std::nullopt;
  return v;
}

}  // namespace

double PolyMesh::depth() const {
  if (points.empty()) return 0.0;
  auto [lo, hi] = std::minmax_element(points.begin(), points.end(), [](Vec3 a, Vec3 b) { return a.z < b.z; });
  return hi->z - lo->z;
}

PolyMesh readPolyMesh(const fs::path& dir) {
  PolyMesh m;
  m.points = readListFile<Vec3>(dir / "points");
  m.faces = readFaces(dir / "faces");
  m.owner = readListFile<int>(dir / "owner");
  m.neighbour = readListFile<int>(dir / "neighbour");
  m.patches = readBoundary(dir / "boundary");
  m.cell_zones = readZones(dir / "cellZones");
  if (m.owner.size() != m.faces.size())
    throw FoamReadError(
        fmt::format("{}: {} owners for {} faces", (dir / "owner").string(), m.owner.size(), m.faces.size()));
  if (m.neighbour.size() > m.faces.size())
    throw FoamReadError(fmt::format("{}: more neighbours than faces", (dir / "neighbour").string()));
  int top = -1;
  for (int c : m.owner) top = std::max(top, c);
  for (int c : m.neighbour) top = std::max(top, c);
  m.cells = top + 1;
  for (const auto& face : m.faces)
    for (int p : face)
      if (p < 0 || static_cast<std::size_t>(p) >= m.points.size())
        throw FoamReadError(fmt::format("{}: point label {} out of range", (dir / "faces").string(), p));
  computeGeometry(m);
  return m;
}

std::vector<double> readScalarField(const fs::path& file, int cells) {
  return readInternal<double>(file, cells, "List<scalar>");
}

std::vector<Vec3> readVectorField(const fs::path& file, int cells) {
  return readInternal<Vec3>(file, cells, "List<vector>");
}

std::vector<double> readPatchScalarField(const fs::path& file, const std::string& patch, int faces) {
  const std::string text = slurp(file);
  Lexer lx(text, file);
  bool found = false;
  std::optional<std::vector<double>> values;
  try {
    found = seekPatch(lx, patch);
    if (found) values = patchValue(lx, faces);
  } catch (const FoamReadError& e) {
    throw FoamReadError(fmt::format("{} (reading patch '{}')", e.what(), patch));
  }
  if (!found) throw FoamReadError(fmt::format("{}: no patch '{}' in boundaryField", file.string(), patch));
  if (!values) {
    if (faces == 0) return {};
    throw FoamReadError(fmt::format(
        "{}: patch '{}' has no value entry; expected 'value uniform X;' or 'value nonuniform List<scalar> N(...);'",
        file.string(), patch));
  }
  if (static_cast<int>(values->size()) != faces)
    throw FoamReadError(fmt::format("{}: patch '{}' has {} values, the mesh has {} faces in it", file.string(), patch,
                                    values->size(), faces));
  return *values;
}

std::map<std::string, std::string> readHeader(const fs::path& file) {
  const std::string text = slurp(file);
  Lexer lx(text, file);
  return header(lx);
}

std::vector<TimeDir> listTimes(const fs::path& case_dir, const std::string& field) {
  std::vector<TimeDir> out;
  if (!fs::is_directory(case_dir)) throw FoamReadError(fmt::format("{}: not a case directory", case_dir.string()));
  for (const auto& e : fs::directory_iterator(case_dir)) {
    if (!e.is_directory()) continue;
    const auto t = timeName(e.path().filename().string());
    if (t && fs::exists(e.path() / field)) out.push_back({*t, e.path()});
  }
  std::sort(out.begin(), out.end(), [](const TimeDir& a, const TimeDir& b) { return a.time < b.time; });
  return out;
}

}  // namespace mpsv::compare::foam
