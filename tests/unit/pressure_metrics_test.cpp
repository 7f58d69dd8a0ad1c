// The wall pressure metrics (compare/pressure_metrics.hpp) on analytic signals: the Gaussian filter's exactness and
// attenuation, the impact time, the plateau mean, the RMS differences and the noise; then the metrics from
// synthetic run directories, and `mpsverify compare` end to end on them (metrics.json, pressure.csv, the report).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compare/metrics.hpp"
#include "compare/pressure_metrics.hpp"
#include "scene/scene.hpp"
#include "tests/fresh_test_dir.hpp"

namespace {

namespace fs = std::filesystem;
using mpsv::compare::firstCrossing;
using mpsv::compare::gaussianFilter;
using mpsv::compare::rmsDifference;
using mpsv::compare::windowMean;

constexpr double kPi = 3.14159265358979323846;
constexpr double kSigma = 0.05;

std::vector<double> evenTimes(double t0, double t1, double dt) {
  std::vector<double> t;
  for (int k = 0; t0 + k * dt <= t1 + 1e-12; ++k) t.push_back(t0 + k * dt);
  return t;
}

// An even grid with every sample moved by up to +-40 % of the spacing (a fixed seed): uneven at random.
std::vector<double> jitteredTimes(double t0, double t1, double dt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shift(-0.4 * dt, 0.4 * dt);
  std::vector<double> t = evenTimes(t0, t1, dt);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) t[k] += shift(rng);
  return t;
}

// A spacing that varies smoothly from dt / 2 to 3 dt / 2 and back every 2 units of T: uneven like digitised data,
// dense in some stretches and sparse in others.
std::vector<double> gradedTimes(double t0, double t1, double dt) {
  std::vector<double> t{t0};
  while (t.back() < t1) t.push_back(t.back() + dt * (1.0 + 0.5 * std::sin(kPi * (t.back() - t0))));
  return t;
}

std::vector<double> sample(const std::vector<double>& t, const std::function<double(double)>& f) {
  std::vector<double> v;
  for (double x : t) v.push_back(f(x));
  return v;
}

// Samples more than 4 sigma from both ends of the record: where the kernel's window is whole and holds no end
// sample (whose share of time is half).
bool interior(const std::vector<double>& t, std::size_t k) {
  return t[k] > t.front() + 4.01 * kSigma && t[k] < t.back() - 4.01 * kSigma;
}

TEST(PressureFilter, KeepsAConstantEverywhereOnEvenAndUnevenSamples) {
  for (const auto& t : {evenTimes(0.0, 3.0, 0.01), jitteredTimes(0.0, 3.0, 0.01), gradedTimes(0.0, 3.0, 0.01)}) {
    const auto f = gaussianFilter(t, std::vector<double>(t.size(), 0.42), kSigma);
    for (double v : f) EXPECT_NEAR(v, 0.42, 1e-14);
  }
}

// A line is kept where the window is whole; at the ends the one-sided window pulls it toward the interior by
// sigma sqrt(2/pi) times the slope (the mean of a half Gaussian).
TEST(PressureFilter, KeepsALineAwayFromTheEndsAndPullsItInAtTheEnds) {
  const auto line = [](double x) { return 0.3 + 2.0 * x; };
  const auto t = evenTimes(0.0, 3.0, 0.002);
  const auto f = gaussianFilter(t, sample(t, line), kSigma);
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (interior(t, k)) {
      EXPECT_NEAR(f[k], line(t[k]), 1e-12) << "T = " << t[k];
    }
  }
  const double pull = 2.0 * kSigma * std::sqrt(2.0 / kPi);
  EXPECT_NEAR(f.front(), line(t.front()) + pull, 0.01 * pull);
  EXPECT_NEAR(f.back(), line(t.back()) - pull, 0.01 * pull);
  // Uneven samples keep a line too, up to the quadrature of the time shares.
  for (const auto& u : {jitteredTimes(0.0, 3.0, 0.005), gradedTimes(0.0, 3.0, 0.005)}) {
    const auto g = gaussianFilter(u, sample(u, line), kSigma);
    for (std::size_t k = 0; k < u.size(); ++k) {
      if (interior(u, k)) {
        EXPECT_NEAR(g[k], line(u[k]), 1e-4) << "T = " << u[k];
      }
    }
  }
}

// The Gaussian's transfer function: a sine of frequency f comes out scaled by exp(-(2 pi f sigma)^2 / 2), here
// exp(-1/2) = 0.61 and exp(-2) = 0.14; within 1 % of that amplitude at every interior sample, on even, random
// and graded samples about sigma / 10 apart.
TEST(PressureFilter, AttenuatesASineByTheGaussiansTransferFunction) {
  const double dt = kSigma / 10;
  for (const double omega_sigma : {1.0, 2.0}) {
    const double omega = omega_sigma / kSigma, gain = std::exp(-0.5 * omega_sigma * omega_sigma);
    for (const auto& t : {evenTimes(0.0, 4.0, dt), jitteredTimes(0.0, 4.0, dt), gradedTimes(0.0, 4.0, dt)}) {
      const auto f = gaussianFilter(t, sample(t, [&](double x) { return std::sin(omega * x); }), kSigma);
      double worst = 0.0;
      for (std::size_t k = 0; k < t.size(); ++k)
        if (interior(t, k)) worst = std::max(worst, std::abs(f[k] - gain * std::sin(omega * t[k])));
      EXPECT_LT(worst, 0.01 * gain) << "omega sigma = " << omega_sigma << ", " << t.size() << " samples";
    }
  }
}

TEST(PressureImpact, TheFirstCrossingOfARampIsInterpolatedBetweenSamples) {
  // P = 0 until T = 2, then rising by 0.5 per unit T: P reaches 0.1 at T = 2.2, between the samples 2.19 and 2.22.
  const auto t = evenTimes(0.0, 4.0, 0.03);
  const auto ramp = [](double x) { return x < 2.0 ? 0.0 : 0.5 * (x - 2.0); };
  const auto T = firstCrossing(t, sample(t, ramp), 0.1);
  ASSERT_TRUE(T.has_value());
  EXPECT_NEAR(*T, 2.2, 1e-12);
  // Filtered, the ramp is kept 4 sigma past its foot: a level reached there is reached at the same T.
  const auto Tf = firstCrossing(t, gaussianFilter(t, sample(t, ramp), kSigma), 0.2);
  ASSERT_TRUE(Tf.has_value());
  EXPECT_NEAR(*Tf, 2.4, 1e-9);
  EXPECT_FALSE(firstCrossing(t, std::vector<double>(t.size(), 0.05), 0.1).has_value());
  EXPECT_EQ(*firstCrossing(t, std::vector<double>(t.size(), 0.3), 0.1), 0.0);
}

TEST(PressurePlateau, TheMeanIsATimeMeanOverTheWindow) {
  // Uneven samples that straddle the window's ends: a line's time mean is its value at the window's middle,
  // however the points are spaced.
  const auto t = jitteredTimes(2.0, 7.0, 0.07);
  EXPECT_NEAR(windowMean(t, sample(t, [](double x) { return 0.1 * x; }), 3.0, 5.5), 0.425, 1e-12);
  EXPECT_NEAR(windowMean(t, std::vector<double>(t.size(), 0.55), 3.0, 5.5), 0.55, 1e-14);
  // Dense points in one half do not outweigh the other half: a step 0 -> 1 at the middle means 1/2.
  std::vector<double> T = evenTimes(3.0, 4.25, 0.001), sparse = evenTimes(4.25, 5.5, 0.25);
  T.insert(T.end(), sparse.begin() + 1, sparse.end());
  std::vector<double> v;
  for (double x : T) v.push_back(x <= 4.25 ? 0.0 : 1.0);
  EXPECT_NEAR(windowMean(T, v, 3.0, 5.5), 0.5 - 0.5 * 0.25 / 2.5, 1e-12);  // less the ramp over one gap
  EXPECT_TRUE(std::isnan(windowMean(T, v, 6.0, 7.0)));
}

TEST(PressureRms, AKnownOffsetOnOtherTimesGivesItsValue) {
  // b is a line on uneven times, so interpolating it onto a's times is exact; a = b + 0.03. The spacings are
  // binary fractions, so that the ends of the records and of the window fall exactly on samples.
  const auto tb = jitteredTimes(1.0, 6.0, 0.125);
  const auto ta = evenTimes(0.0, 8.0, 1.0 / 64);
  const auto line = [](double x) { return 0.2 - 0.05 * x; };
  const auto d =
      rmsDifference(ta, sample(ta, [&](double x) { return line(x) + 0.03; }), tb, sample(tb, line), 2.0, 7.0);
  EXPECT_NEAR(d.rms, 0.03, 1e-12);
  EXPECT_EQ(d.samples, 4 * 64 + 1);  // T = 2 ... 6: the window cut to b's record
}

TEST(PressureNoise, ASineOnAConstantHasNoiseOfAmplitudeOverRootTwo) {
  // The filter removes a sine of omega sigma = 5 (gain e^-12.5), so raw - filtered is the sine itself.
  const double amplitude = 0.04, omega = 5.0 / kSigma;
  for (const auto& t : {evenTimes(0.0, 8.0, 0.005), jitteredTimes(0.0, 8.0, 0.005)}) {
    const auto raw = sample(t, [&](double x) { return 0.5 + amplitude * std::sin(omega * x); });
    const auto noise = rmsDifference(t, raw, t, gaussianFilter(t, raw, kSigma), 2.0, 7.0);
    EXPECT_NEAR(noise.rms, amplitude / std::sqrt(2.0), 0.02 * amplitude / std::sqrt(2.0));
  }
}

// --- from run directories ---

// The test scene: a 2 m box whose right wall carries sensor P1 (face y = -0.9 to -0.8 m) with the experiment's
// table `reference`, and P2 without one; H = 0.6 m, rho = 1000, g = 9.81.
std::string sceneText(const fs::path& reference) {
  return fmt::format(R"([scene]
name = "pressure_test"
effects = ["gravity", "viscosity", "collision", "surface_pnd", "pressure", "lost_particles"]
[physics]
gravity = [0.0, -9.81]
[materials.water]
density = 1000.0
viscosity = 1.0e-6
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[[walls]]
name = "tank"
points = [[-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0], [1.0, 1.0]]
[[pools]]
name = "water"
x_min = -0.9
x_max = -0.5
level = -0.5
[mps]
l0 = 0.01
[foam]
cell = 0.01
[time]
end = 2.0
output = 0.01
[probes]
bed = [[-1.0, -1.0], [1.0, -1.0]]
[[probes.pressure]]
name = "P1"
from = [1.0, -0.9]
to = [1.0, -0.8]
reference = "{}"
[[probes.pressure]]
name = "P2"
from = [1.0, -0.5]
to = [1.0, -0.4]
[comparison.pressure]
height = 0.6
filter_width = {}
[tolerances]
pressure_impact_time = 0.05
pressure_plateau_relative = 0.1
pressure_rms = 0.05
pressure_noise = 0.05
pressure_rms_between = 0.05
)",
                     reference.string(), kSigma);
}

const double kTimeScale = std::sqrt(9.81 / 0.6), kPressureScale = 1000.0 * 9.81 * 0.6;

// A smooth impact: 0 until T = 2.4, then rising to a plateau of 0.5 (P reaches 0.1 at T = 2.4 + 0.1 ln(5/4)).
double impact(double T) { return T < 2.4 ? 0.0 : 0.5 * (1.0 - std::exp(-(T - 2.4) / 0.1)); }


// A run directory: series.csv, run.json, and pressure.csv with P1 = impact(T) + offset and P2 = offset + 0.05,
// written in Pa at the output times dt [s].
fs::path writeRun(const fs::path& dir, const std::string& code, double dt, double offset, bool with_pressure = true) {
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << nlohmann::json{{"code", code}, {"status", "completed"}, {"elements", 1}}.dump();
  std::ofstream series(dir / "series.csv");
  series << "t,front_x,overflow_volume,overflow_sand_volume,height_left,fluid_volume\n";
  std::ofstream pressure;
  if (with_pressure) {
    pressure.open(dir / "pressure.csv");
    pressure << "t,P1,P2\n";
  }
  for (double t : evenTimes(0.0, 2.0, dt)) {
    series << fmt::format("{},{},0,0,0.1,0.16\n", t, 0.5 + 0.2 * t);
    const double T = t * kTimeScale;
    if (with_pressure)
      pressure << fmt::format("{},{},{}\n", t, (impact(T) + offset) * kPressureScale, (offset + 0.05) * kPressureScale);
  }
  std::ofstream(dir / "particles.pvd") << "<VTKFile><Collection></Collection></VTKFile>\n";  // no snapshots
  return dir;
}

// The experiment's table: impact(T) on uneven points (about sigma / 5 apart) from T = 1.5 to 7.5, '#' lines first.
fs::path writeExperiment(const fs::path& dir) {
  std::ofstream out(dir / "experiment_P1.csv");
  out << "# synthetic experiment: the impact signal on uneven points\nT,P\n";
  for (double T : jitteredTimes(1.5, 7.5, 0.01)) out << fmt::format("{:.9g},{:.9g}\n", T, impact(T));
  return dir / "experiment_P1.csv";
}

struct Runs {
  mpsv::Scene scene;
  mpsv::compare::RunData mps, foam;
};
// MPS reproduces the experiment; interFoam reads 0.02 higher, on other output times.
Runs syntheticRuns(const fs::path& dir, bool foam_pressure = true) {
  Runs r{mpsv::parseScene(sceneText(writeExperiment(dir)), dir / "scene.toml"), {}, {}};
  r.mps.code = "mps";
  r.mps.dir = writeRun(dir / "mps", "mps", 0.002, 0.0);
  r.foam.code = "interFoam";
  r.foam.dir = writeRun(dir / "foam", "interFoam", 0.0025, 0.02, foam_pressure);
  return r;
}

const mpsv::compare::Metric& find(const std::vector<mpsv::compare::Metric>& metrics, const std::string& name,
                                  const std::string& code, const std::string& probe) {
  for (const auto& m : metrics)
    if (m.name == name && m.code == code && m.probe == probe) return m;
  throw std::runtime_error("no metric " + name + " " + code + " " + probe);
}

TEST(PressureMetrics, FromRunDirectoriesAgainstTheExperimentAndBetweenTheCodes) {
  const Runs r = syntheticRuns(mpsv::testing::freshTestDir());
  const auto metrics = mpsv::compare::pressureMetrics(r.scene, r.mps, r.foam);
  // The experiment's metrics only for P1, which has a table; noise and peak per code for both; between per sensor.
  EXPECT_EQ(metrics.size(), 2u * 5u + 1u + 2u * 2u + 1u);
  for (const auto& m : metrics) EXPECT_FALSE(m.probe.empty()) << m.name;
  EXPECT_LT(find(metrics, "pressure_impact_time", "mps", "P1").value, 2e-3);
  EXPECT_LT(find(metrics, "pressure_rms", "mps", "P1").value, 2e-3);
  EXPECT_LT(find(metrics, "pressure_plateau_relative", "mps", "P1").value, 2e-3);
  // The offset moves interFoam's plateau by 0.02 / 0.5, and its RMS against the experiment and MPS by 0.02.
  EXPECT_NEAR(find(metrics, "pressure_plateau_relative", "interFoam", "P1").value, 0.04, 2e-3);
  EXPECT_NEAR(find(metrics, "pressure_rms", "interFoam", "P1").value, 0.02, 2e-3);
  EXPECT_NEAR(find(metrics, "pressure_rms_between", "mps vs interFoam", "P1").value, 0.02, 1e-3);
  EXPECT_NEAR(find(metrics, "pressure_rms_between", "mps vs interFoam", "P2").value, 0.02, 1e-12);
  // interFoam's filtered P reaches 0.1 where the filtered signal without the offset is at 0.08.
  const auto T = evenTimes(0.0, 8.0, 0.001);
  const auto f = gaussianFilter(T, sample(T, impact), kSigma);
  EXPECT_NEAR(find(metrics, "pressure_impact_time", "interFoam", "P1").value,
              *firstCrossing(T, f, 0.1) - *firstCrossing(T, f, 0.08), 1e-3);
  EXPECT_NEAR(find(metrics, "pressure_peak", "mps", "P1").value, 0.5, 1e-3);
  // The noise is raw - filtered, so a constant offset leaves it alone, and a constant has none; the impact's
  // foot (a kink the filter rounds) is what P1's noise measures here.
  EXPECT_NEAR(find(metrics, "pressure_noise", "interFoam", "P1").value,
              find(metrics, "pressure_noise", "mps", "P1").value, 1e-3);
  EXPECT_NEAR(find(metrics, "pressure_noise", "interFoam", "P2").value, 0.0, 1e-12);
  // P2 stays below the impact level in both codes.
  EXPECT_NE(
      find(metrics, "pressure_rms_between", "mps vs interFoam", "P2").description.find("first impact never vs never"),
      std::string::npos);
}

TEST(PressureMetrics, EachSensorsScalarsAreThoseTheMetricsReport) {
  // The scalars a convergence study takes per sensor: interFoam's plateau is MPS's plus its offset, its
  // peak the metric's, its first impact earlier than MPS's; P2 never reaches the impact level.
  const Runs r = syntheticRuns(mpsv::testing::freshTestDir());
  const auto metrics = mpsv::compare::pressureMetrics(r.scene, r.mps, r.foam);
  const auto mps = mpsv::compare::runSensorScalars(r.scene, r.mps);
  const auto foam = mpsv::compare::runSensorScalars(r.scene, r.foam);
  ASSERT_EQ(foam.size(), 2u);
  EXPECT_EQ(foam[0].first, "P1");
  EXPECT_EQ(foam[1].first, "P2");
  EXPECT_NEAR(foam[0].second.plateau - mps[0].second.plateau, 0.02, 1e-6);  // other output times: 2e-8 apart
  EXPECT_NEAR(foam[0].second.peak, find(metrics, "pressure_peak", "interFoam", "P1").value, 1e-12);
  ASSERT_TRUE(foam[0].second.impact && mps[0].second.impact);
  EXPECT_NEAR(*mps[0].second.impact - *foam[0].second.impact,
              find(metrics, "pressure_impact_time", "interFoam", "P1").value, 2e-3);
  EXPECT_FALSE(foam[1].second.impact);
}

TEST(PressureMetrics, ARunWithoutPressureCsvIsAnErrorNamingTheDirectoryAndFile) {
  const auto dir = mpsv::testing::freshTestDir();
  const Runs r = syntheticRuns(dir, false);
  try {
    mpsv::compare::pressureMetrics(r.scene, r.mps, r.foam);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "foam").string()), std::string::npos) << what;
    EXPECT_NE(what.find("pressure.csv"), std::string::npos) << what;
  }
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PressureMetrics, CompareWritesTheMetricsTheSignalsAndTheReport) {
  const auto dir = mpsv::testing::freshTestDir();
  syntheticRuns(dir);
  std::ofstream(dir / "scene.toml") << sceneText(dir / "experiment_P1.csv");
  const auto out = dir / "report";
  const std::string cmd = fmt::format("'{}' compare --scene '{}' --mps '{}' --foam '{}' --out '{}' > '{}' 2>&1",
                                      MPSV_BINARY, (dir / "scene.toml").string(), (dir / "mps").string(),
                                      (dir / "foam").string(), out.string(), (dir / "compare.log").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(dir / "compare.log");

  const auto metrics = nlohmann::json::parse(readText(out / "metrics.json"));
  int with_probe = 0;
  for (const auto& m : metrics["metrics"]) {
    ASSERT_TRUE(m.contains("probe")) << m.dump();
    if (m["probe"] != "") ++with_probe;
  }
  EXPECT_EQ(with_probe, 16);

  // pressure.csv, long form: every sample of both codes for both sensors, and the experiment's points for P1.
  std::ifstream csv(out / "pressure.csv");
  std::map<std::string, int> rows;
  bool header = false;
  for (std::string line; std::getline(csv, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      EXPECT_EQ(line, "sensor,source,T,P,P_filtered");
      header = true;
      continue;
    }
    ++rows[line.substr(0, line.find(',', line.find(',') + 1))];
  }
  EXPECT_EQ(rows["P1,mps"], 1001);
  EXPECT_EQ(rows["P2,interFoam"], 801);
  EXPECT_EQ(rows["P1,experiment"], 601);
  EXPECT_EQ(rows.count("P2,experiment"), 0u);

  const std::string md = readText(out / "report.md");
  EXPECT_NE(md.find("wall x = 1 m, y = -0.9 to -0.8 m"), std::string::npos);
  EXPECT_NE(md.find("sigma = 0.05"), std::string::npos);
  EXPECT_NE(md.find("| probe |"), std::string::npos);
  EXPECT_NE(md.find("pressure_P1.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "pressure_P1.png"));
  EXPECT_TRUE(fs::exists(out / "pressure_P2.png"));
  const std::string html = readText(out / "report.html");
  EXPECT_NE(html.find("Wall pressure sensors"), std::string::npos);
  EXPECT_NE(html.find("<th>probe</th>"), std::string::npos);
}

TEST(PressureMetrics, CompareStopsBeforeWritingWhenARunLacksPressureCsv) {
  const auto dir = mpsv::testing::freshTestDir();
  syntheticRuns(dir, false);
  std::ofstream(dir / "scene.toml") << sceneText(dir / "experiment_P1.csv");
  const auto out = dir / "report";
  const std::string cmd = fmt::format("'{}' compare --scene '{}' --mps '{}' --foam '{}' --out '{}' > '{}' 2>&1",
                                      MPSV_BINARY, (dir / "scene.toml").string(), (dir / "mps").string(),
                                      (dir / "foam").string(), out.string(), (dir / "compare.log").string());
  EXPECT_NE(std::system(cmd.c_str()), 0);
  const std::string log = readText(dir / "compare.log");
  EXPECT_NE(log.find((dir / "foam").string() + ": no pressure.csv"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
