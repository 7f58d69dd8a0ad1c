#include "compare/series.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mpsv::compare {

const std::vector<double>& Table::at(const std::string& name) const {
  auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error(fmt::format("{}: no column '{}'", file.string(), name));
  return it->second;
}

Table readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", file.string()));
  Table table;
  table.file = file;
  std::vector<std::string> names;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (names.empty()) {
      names = cells;
      for (const auto& n : names) table.columns[n];
      continue;
    }
    if (cells.size() != names.size())
      throw std::runtime_error(
          fmt::format("{}:{}: {} values, the header has {}", file.string(), number, cells.size(), names.size()));
    for (std::size_t k = 0; k < names.size(); ++k) {
      // strtod, not stod: a subnormal value (OpenFOAM writes them for traces of water) is a number, and stod
      // throws on its underflow.
      const char* text = cells[k].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text, &end);
      const bool overflow = errno == ERANGE && std::isinf(v);
      if (end == text || overflow)
        throw std::runtime_error(
            fmt::format("{}:{}: column '{}': '{}' is not a number", file.string(), number, names[k], cells[k]));
      table.columns[names[k]].push_back(v);
    }
  }
  if (names.empty()) throw std::runtime_error(fmt::format("{}: no header line", file.string()));
  return table;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (at <= t.front()) return v.front();
  if (at >= t.back()) return v.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  if (t[k] == t[k - 1]) return v[k];
  const double f = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + f * (v[k] - v[k - 1]);
}

}  // namespace mpsv::compare
