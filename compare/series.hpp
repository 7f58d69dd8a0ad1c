// series.csv (docs/architecture.md, output contract) read back as named columns, and the reference tables.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mpsv::compare {

struct Table {
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& at(const std::string& name) const;  // throws naming the file and column
  bool has(const std::string& name) const { return columns.count(name) > 0; }
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  std::filesystem::path file;
};

// A CSV file with one header line (lines starting with '#' are comments). Throws std::runtime_error with the
// file and line on malformed input.
Table readCsv(const std::filesystem::path& file);

// v(at) by linear interpolation of the samples (t increasing; a repeated time takes the later sample), held
// constant beyond the ends.
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at);

}  // namespace mpsv::compare
