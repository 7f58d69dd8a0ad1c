// mpsverify history FILE... --out DIR [--force]
// The trend of every quantity across baselines or report directories given in order (oldest first), so that a
// project sees a quantity creep across commits: DIR/history.csv, DIR/history.md and one figure per metric
// (reports/render_history.py).
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "app/command.hpp"
#include "app/common.hpp"
#include "compare/baseline.hpp"

namespace mpsv::app {
namespace {
namespace fs = std::filesystem;

struct HistoryOptions {
  std::vector<std::string> files;
  std::string out;
  bool force = false;
};

// One point of the history: a baseline file, or a report directory (or its metrics.json).
compare::Baseline readPoint(const fs::path& path) {
  if (fs::is_directory(path)) return compare::baselineFromReport(path, path.filename().string());
  if (path.filename() == "metrics.json") return compare::baselineFromReport(path.parent_path(), path.string());
  return compare::Baseline::read(path);
}

int runHistory(const HistoryOptions& o) {
  std::vector<compare::Baseline> points;
  for (const auto& f : o.files) points.push_back(readPoint(f));
  for (std::size_t k = 1; k < points.size(); ++k)
    if (points[k].scene != points[0].scene)
      throw std::runtime_error(fmt::format("{}: a point of scene '{}'; {} is of '{}' (one scene per history)",
                                           o.files[k], points[k].scene, o.files[0], points[0].scene));
  // Rows in the order of first appearance; a quantity a point lacks is empty there.
  std::vector<std::string> keys;
  std::map<std::string, compare::Quantity> first;
  std::map<std::string, std::vector<double>> values;
  for (std::size_t k = 0; k < points.size(); ++k)
    for (const auto& q : points[k].quantities) {
      if (!values.count(q.key())) {
        keys.push_back(q.key());
        first[q.key()] = q;
        values[q.key()].assign(points.size(), NAN);
      }
      values[q.key()][k] = q.value;
    }
  claimOutputDirectory(o.out, o.force);
  const fs::path out = o.out;
  std::ofstream csv(out / "history.csv"), md(out / "history.md");
  csv << "name,code,probe";
  std::string header = "| quantity | code |", rule = "|---|---|";
  for (std::size_t k = 0; k < points.size(); ++k) {
    csv << "," << fmt::format("\"{} ({})\"", o.files[k], points[k].revision);
    header += fmt::format(" {} |", k + 1);
    rule += "---|";
  }
  csv << "\n";
  md << "# History of " << points[0].scene << "\n\n"
     << header << fmt::format(" change 1 to {} |\n", points.size()) << rule << "---|\n";
  for (const auto& key : keys) {
    const auto& q = first[key];
    const auto& v = values[key];
    csv << fmt::format("\"{}\",\"{}\",\"{}\"", q.name, q.code, q.probe);
    md << "| " << q.name << (q.probe.empty() ? "" : " [" + q.probe + "]") << " | " << q.code << " |";
    for (double x : v) {
      csv << "," << (std::isfinite(x) ? fmt::format("{:.10g}", x) : "");
      md << " " << (std::isfinite(x) ? fmt::format("{:.4g}", x) : "-") << " |";
    }
    const double change = v.back() - v.front();
    md << " " << (std::isfinite(change) ? fmt::format("{:+.3g}", change) : "-") << " |\n";
    csv << "\n";
  }
  md << "\nPoints, oldest first:\n\n";
  for (std::size_t k = 0; k < points.size(); ++k)
    md << k + 1 << ". `" << o.files[k] << "` (" << points[k].revision << ")\n";
  csv.close();
  md.close();
  const auto script = sourceDir() / "reports" / "render_history.py";
  const std::string cmd = fmt::format("/usr/bin/python3 {} {} > {} 2>&1", shellQuote(script.string()),
                                      shellQuote(out.string()), shellQuote((out / "render.log").string()));
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error(fmt::format("drawing the history failed; see {}", (out / "render.log").string()));
  fmt::print("history of {} over {} points, {} quantities: {}\n", points[0].scene, points.size(), keys.size(),
             (out / "history.md").string());
  return 0;
}

const RegisterCommand registration{
    "history", "the trend of every metric across baselines or reports, oldest first (table and figures)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<HistoryOptions>();
      sub.add_option("files", o->files, "baseline files or report directories, oldest first")
          ->required()
          ->check(CLI::ExistingPath);
      sub.add_option("--out", o->out, "output directory (history.csv, history.md, history_*.png)")->required();
      sub.add_flag("--force", o->force, "overwrite an existing output directory");
      return [o] { return runHistory(*o); };
    }};

}  // namespace
}  // namespace mpsv::app
