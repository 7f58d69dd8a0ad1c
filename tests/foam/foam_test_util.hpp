// What the interFoam tests (tests/foam) and studies (tests/long) share: running `mpsverify foam`,
// reading series.csv and the Martin & Moyce front table, arrival times at the Z marks (through compare/).
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "compare/front_arrival.hpp"
#include "compare/series.hpp"

namespace mpsv::foamtest {
namespace fs = std::filesystem;

inline bool onPath(const std::string& exe) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  for (std::string dir; std::getline(ss, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / exe).c_str(), X_OK) == 0) return true;
  return false;
}

// OpenFOAM is genuinely absent: no interFoam on PATH and no installation directory.
inline bool openFoamAbsent() {
  const char* env = std::getenv("WM_PROJECT_DIR");
  const bool dir =
      (env && fs::exists(fs::path(env) / "etc/controlDict")) || fs::exists("/usr/share/openfoam/etc/controlDict");
  return !(dir && onPath("interFoam") && onPath("blockMesh") && onPath("setFields"));
}

#define MPSV_REQUIRE_OPENFOAM()                                                                                \
  if (::mpsv::foamtest::openFoamAbsent()) GTEST_SKIP() << "OpenFOAM (interFoam, blockMesh, setFields) is not " \
                                                          "installed"

inline fs::path outputDir(const std::string& name) { return fs::path(MPSV_TEST_OUTPUT) / "foam" / name; }
inline fs::path sceneFile(const std::string& name) { return fs::path(MPSV_SOURCE_DIR) / "scenes" / name; }

// A file's whole text; empty where it cannot be read.
inline std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CommandResult {
  int status = -1;
  std::string output;
};

// Runs a shell command line, stdout and stderr captured.
inline CommandResult shell(const std::string& command, const fs::path& capture) {
  fs::create_directories(capture.parent_path());
  const int raw = std::system((command + " > '" + capture.string() + "' 2>&1").c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.output = slurp(capture);
  return r;
}

// `mpsverify foam SCENE --out DIR --force ARGS`; the captured output goes next to DIR.
inline CommandResult runFoam(const fs::path& scene, const fs::path& dir, const std::string& args) {
  const std::string cmd =
      fmt::format("'{}' foam '{}' --out '{}' --force --quiet {}", MPSV_BINARY, scene.string(), dir.string(), args);
  return shell(cmd, fs::path(dir.string() + ".out"));
}

// series.csv as columns by name (the comparator's reader).
inline std::map<std::string, std::vector<double>> readCsv(const fs::path& file) {
  return ::mpsv::compare::readCsv(file).columns;
}

inline nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

using ArrivalErrors = ::mpsv::compare::ArrivalErrors;

// Arrival-time errors of a dam-break series against Martin & Moyce (the comparator's metric).
inline ArrivalErrors frontErrors(const fs::path& series, const fs::path& reference, double length, double g) {
  return ::mpsv::compare::frontArrivalErrors(::mpsv::compare::readCsv(series), ::mpsv::compare::readCsv(reference),
                                             length, g);
}

}  // namespace mpsv::foamtest
