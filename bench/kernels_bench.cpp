// Microbenchmarks of the MPS kernels on the dam-break column at three resolutions chosen for about 1e3, 1e4
// and 1e5 particles (fluid + wall + dummy): neighbour search, number density, gradient and Laplacian, PPE
// assembly, PPE solve (incomplete Cholesky + CG) and a whole step with its per-stage times as counters (s_*: the
// stages of run.json's stage_seconds, p_*: their parts, such as the PPE's assembly, preconditioner and CG) and the
// peak memory per particle; the step also at L/40 (5 172 particles) and about 1e6 particles.
// Run: build/bench/mpsv_bench [--benchmark_filter=...]; OMP_DYNAMIC=false OMP_NUM_THREADS=1 or 2 for the thread
// speed-up; bench/step_scaling.sh fits the scaling exponent and the speed-up from BM_Step.
// MPSV_BENCH_SET="key=value;key=value" overrides scene keys of the column (e.g. mps.preconditioner.scheme=amg).
// BM_PpeSolve's second argument picks the preconditioner: 0 the incomplete Cholesky, 1 the AMG, whose options
// MPSV_AMG_OPTIONS="strength=0.05;sweeps=1;weight=1.333;coarsest=100;cycle=1" overrides (to compare variants).
// BM_PpeProduct: the PPE matrix times a vector and nothing else: what the machine gives the solve's main kernel.
// BM_TeamWait: a wait of the whole team, on OpenMP's barrier (argument 0) and on the solve's own (1, mps/team.hpp),
// in a team of OMP_NUM_THREADS; the counter us_per_wait is the time of one wait.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "mps/amg.hpp"
#include "mps/ic0.hpp"
#include "mps/neighbours.hpp"
#include "mps/operators.hpp"
#include "mps/ppe.hpp"
#include "mps/simulation.hpp"
#include "mps/team.hpp"

using namespace mpsv;

namespace {

// The non-empty items of "a;b;c" (an environment variable's value; none when it is unset).
std::vector<std::string> semicolonItems(const char* value) {
  std::vector<std::string> items;
  const std::string all = value ? value : "";
  for (std::size_t from = 0; from < all.size();) {
    const std::size_t to = std::min(all.find(';', from), all.size());
    if (to > from) items.push_back(all.substr(from, to - from));
    from = to + 1;
  }
  return items;
}

// The dam break with l0 = L / n, advanced 20 steps from rest so that the state is not the perfect lattice.
mps::Simulation& damBreak(int n) {
  static std::map<int, std::unique_ptr<mps::Simulation>> cache;
  auto& sim = cache[n];
  if (!sim) {
    const auto file = std::filesystem::path(MPSV_SOURCE_DIR) / "scenes" / "dam_break.toml";
    std::vector<Override> overrides{parseOverride("mps.l0=" + std::to_string(0.146 / n))};
    for (const auto& item : semicolonItems(std::getenv("MPSV_BENCH_SET"))) overrides.push_back(parseOverride(item));
    const Scene scene = loadScene(file, overrides);
    sim = std::make_unique<mps::Simulation>(scene);
    for (int k = 0; k < 20; ++k) sim->step(1.0);
  }
  return *sim;
}

// AmgOptions from MPSV_AMG_OPTIONS (see the file comment); the defaults where unset.
mps::AmgOptions amgOptions() {
  mps::AmgOptions o;
  for (const auto& item : semicolonItems(std::getenv("MPSV_AMG_OPTIONS"))) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = item.substr(0, eq);
    const double v = std::stod(item.substr(eq + 1));
    if (key == "strength")
      o.strength = v;
    else if (key == "sweeps")
      o.smoothing_sweeps = static_cast<int>(v);
    else if (key == "weight")
      o.smoother_weight = v;
    else if (key == "coarsest")
      o.coarsest_unknowns = static_cast<int>(v);
    else if (key == "cycle")
      o.cycle_index = static_cast<int>(v);
    else
      throw std::invalid_argument("MPSV_AMG_OPTIONS: unknown key " + key);
  }
  return o;
}

// L/n giving about 1e3, 1e4 and 1e5 particles (2 n^2 fluid plus about 50 n wall and dummy particles).
void resolutions(benchmark::internal::Benchmark* b) {
  for (int n : {13, 59, 212}) b->Arg(n);
}

// BM_Step adds the L/40 dam break itself (5 172 particles) and about 1e6 particles.
void stepResolutions(benchmark::internal::Benchmark* b) {
  for (int n : {13, 40, 59, 212, 700}) b->Arg(n);
}

// The process's peak resident memory (VmHWM of /proc/self/status), in bytes; 0 where it cannot be read.
double peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0.0;
      status >> kib;
      return kib * 1024.0;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0.0;
}

void countParticles(benchmark::State& state, const mps::Simulation& sim) {
  state.counters["particles"] = static_cast<double>(sim.particles().size());
  state.counters["fluid"] = static_cast<double>(sim.particles().fluidCount());
}

void BM_NeighbourSearch(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  mps::NeighbourList nl;
  for (auto _ : state) {
    mps::Simulation::buildNeighbourList(sim.particles(), sim.kernel(), nl);
    benchmark::DoNotOptimize(nl.near.data());
  }
  countParticles(state, sim);
  state.counters["pairs"] = static_cast<double>(nl.pairCount());
}

// The pairs' geometry from the positions, the list kept: what a step does when no particle has moved half the skin.
void BM_NeighbourRefresh(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  mps::NeighbourList nl;
  mps::Simulation::buildNeighbourList(sim.particles(), sim.kernel(), nl);
  for (auto _ : state) {
    mps::refreshGeometry(sim.particles(), nl);
    benchmark::DoNotOptimize(nl.near.data());
  }
  countParticles(state, sim);
  state.counters["pairs"] = static_cast<double>(nl.pairCount());
}

void BM_NumberDensity(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  mps::NeighbourList nl;
  mps::Simulation::buildNeighbourList(sim.particles(), sim.kernel(), nl);
  std::vector<double> n;
  for (auto _ : state) {
    mps::numberDensity(sim.particles(), nl, sim.kernel().re_n, n);
    benchmark::DoNotOptimize(n.data());
  }
  countParticles(state, sim);
}

// A smooth field (hydrostatic-like) for the operators: their cost does not depend on the values.
std::vector<double> smoothField(const mps::Particles& p) {
  std::vector<double> phi(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 1000.0 * 9.81 * (0.3 - p.y[i]) + 10.0 * p.x[i] * p.x[i];
  return phi;
}

void BM_Gradient(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  const auto& p = sim.particles();
  const auto& k = sim.kernel();
  mps::NeighbourList nl;
  mps::Simulation::buildNeighbourList(p, k, nl);
  const auto phi = smoothField(p);
  std::vector<mps::Grad> g(p.size());
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = p.firstFluid(); i < p.size(); ++i)
      g[i] = mps::gradientAt(i, p, nl, phi, k.re_n, k.n0, mps::Partners::PressureCarrying, true);
    benchmark::DoNotOptimize(g.data());
  }
  countParticles(state, sim);
}

void BM_Laplacian(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  const auto& p = sim.particles();
  const auto& k = sim.kernel();
  mps::NeighbourList nl;
  mps::Simulation::buildNeighbourList(p, k, nl);
  // The viscosity's operator: both components of a vector field in one pass.
  const auto phi = smoothField(p);
  std::vector<mps::Grad> lap(p.size());
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = p.firstFluid(); i < p.size(); ++i)
      lap[i] = mps::vectorLaplacianAt(i, nl, phi, phi, k.re_lap, k.n0_lap, k.lambda);
    benchmark::DoNotOptimize(lap.data());
  }
  countParticles(state, sim);
}

// The PPE of the current state with the standard PND source; cold start (p = 0) every time, so that each
// iteration solves the same system. A run warm-starts from the last pressure and needs fewer CG iterations.
struct PpeFixture {
  mps::Particles p;
  mps::NeighbourList nl;
  std::vector<double> b;
  double dt = 1e-4;
  explicit PpeFixture(const mps::Simulation& sim) : p(sim.particles()) {
    const auto& k = sim.kernel();
    mps::Simulation::buildNeighbourList(p, k, nl);
    mps::numberDensity(p, nl, k.re_n, p.n);
    for (std::size_t i = 0; i < p.size(); ++i) p.surface[i] = p.kind[i] != mps::Kind::Dummy && p.n[i] < 0.97 * k.n0;
    b.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) b[i] = 0.2 * 1000.0 * (p.n[i] - k.n0) / (k.n0 * dt * dt);
  }
  mps::PpeResult solve(const mps::Simulation& sim, mps::PressurePoisson& ppe,
                       mps::Preconditioner* preconditioner = nullptr) {
    std::fill(p.p.begin(), p.p.end(), 0.0);
    mps::PpeSettings settings;
    settings.preconditioner = preconditioner;
    return ppe.solve(p, nl, sim.kernel(), dt, b, settings);
  }
};

// Manual time: only the part named, as the solver itself times it.
void BM_PpeAssembly(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  PpeFixture f(sim);
  mps::PressurePoisson ppe;
  mps::PpeResult r;
  for (auto _ : state) {
    r = f.solve(sim, ppe);
    state.SetIterationTime(r.assemble_seconds);
  }
  countParticles(state, sim);
  state.counters["unknowns"] = r.unknowns;
}

void BM_PpeSolve(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  PpeFixture f(sim);
  mps::PressurePoisson ppe;
  mps::PpeResult r;
  std::unique_ptr<mps::Preconditioner> m;
  if (state.range(1) == 0)
    m = std::make_unique<mps::ZeroFillIncompleteCholesky>(2);
  else
    m = std::make_unique<mps::SmoothedAggregationAmg>(amgOptions());
  double ic = 0.0, cg = 0.0;
  for (auto _ : state) {
    r = f.solve(sim, ppe, m.get());
    state.SetIterationTime(r.preconditioner_seconds + r.cg_seconds);
    ic += r.preconditioner_seconds;
    cg += r.cg_seconds;
  }
  countParticles(state, sim);
  state.counters["unknowns"] = r.unknowns;
  state.counters["iterations"] = r.iterations;
  state.counters["setup_share"] = ic / (ic + cg);
  if (const auto* amg = dynamic_cast<const mps::SmoothedAggregationAmg*>(m.get())) {
    state.counters["levels"] = amg->levels();
    state.counters["operator_complexity"] = amg->operatorComplexity();
  }
}

// What the machine gives the solve's main kernel: q = A p with the assembled PPE matrix of the column, rows split
// statically over the team, nothing else. Its speed-up from a second thread, beside BM_Step's at the same size and
// moment (bench/step_scaling.sh), tells a shortfall of the code from one of the machine. Counter: GB/s of the matrix
// streamed.
void BM_PpeProduct(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  PpeFixture f(sim);
  mps::PressurePoisson ppe;
  f.solve(sim, ppe);
  const mps::CsrView a = ppe.system();
  const Eigen::VectorXd p = Eigen::VectorXd::Ones(a.cols);
  Eigen::VectorXd q(a.rows);
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (long r = 0; r < a.rows; ++r) q[r] = a.rowTimes(r, p.data());
    benchmark::DoNotOptimize(q.data());
  }
  countParticles(state, sim);
  state.counters["unknowns"] = static_cast<double>(a.rows);
  state.counters["nonzeros"] = static_cast<double>(a.nonZeros());
  // Values and column indices once per product, 12 bytes a non-zero (the row offsets and the two vectors add about
  // 6 % at 29 entries a row).
  state.counters["matrix_GB_per_s"] =
      benchmark::Counter(12e-9 * static_cast<double>(a.nonZeros()), benchmark::Counter::kIsIterationInvariantRate);
}

// One whole step; counters: per-stage seconds per step (the same StageTimes that run.json reports).
void BM_Step(benchmark::State& state) {
  auto& sim = damBreak(static_cast<int>(state.range(0)));
  const mps::StageTimes before = sim.times();
  std::vector<nlohmann::json> parts_before;  // cumulative seconds of each effect's parts (PPE assembly, IC, CG)
  for (const auto& effect : sim.pipeline()) parts_before.push_back(effect->timings());
  const long steps_before = sim.totals().steps;
  const long iterations_before = sim.totals().ppe_iterations;
  for (auto _ : state) sim.step(1.0);
  const mps::StageTimes& after = sim.times();
  const double steps = static_cast<double>(sim.totals().steps - steps_before);
  countParticles(state, sim);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sim.particles().size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ppe_iterations"] = static_cast<double>(sim.totals().ppe_iterations - iterations_before) / steps;
  // One size per process (bench/step_scaling.sh): the peak is this size's, the scene and the binary included.
  state.counters["peak_bytes_per_particle"] = peakResidentBytes() / static_cast<double>(sim.particles().size());
  state.counters["s_neighbours"] = (after.neighbours - before.neighbours) / steps;
  state.counters["s_number_density"] = (after.number_density - before.number_density) / steps;
  state.counters["s_checks"] = (after.checks - before.checks) / steps;
  for (std::size_t e = 0; e < sim.pipeline().size(); ++e) {
    const auto& effect = *sim.pipeline()[e];
    state.counters["s_" + effect.name()] = (after.effects[e] - before.effects[e]) / steps;
    const nlohmann::json parts = effect.timings();  // held: items() of a temporary would dangle
    for (const auto& [part, seconds] : parts.items()) {
      if (!seconds.is_number()) continue;  // a part the effect did not use
      const auto& was = parts_before[e].contains(part) ? parts_before[e][part] : nlohmann::json(0.0);
      state.counters["p_" + effect.name() + "." + part] =
          (seconds.get<double>() - (was.is_number() ? was.get<double>() : 0.0)) / steps;
    }
  }
}

// Waits of the team: a parallel region of 10 000 waits per iteration, so that its fork and join (a few
// microseconds) add well under a thousandth of a microsecond to a wait.
void BM_TeamWait(benchmark::State& state) {
  constexpr int kBatch = 10000;
  const bool own = state.range(0) == 1;
  mps::team::Barrier barrier;
  for (auto _ : state) {
#pragma omp parallel
    for (int k = 0; k < kBatch; ++k) {
      if (own) {
        barrier.wait(omp_get_num_threads());
      } else {
#pragma omp barrier
      }
    }
  }
  state.counters["us_per_wait"] = benchmark::Counter(
      static_cast<double>(kBatch) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["threads"] = omp_get_max_threads();
}

}  // namespace

BENCHMARK(BM_TeamWait)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NeighbourSearch)->Apply(resolutions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourRefresh)->Apply(resolutions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NumberDensity)->Apply(resolutions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gradient)->Apply(resolutions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Laplacian)->Apply(resolutions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PpeAssembly)->Apply(resolutions)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK(BM_PpeSolve)->ArgsProduct({{13, 59, 212}, {0, 1}})->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK(BM_PpeProduct)->Apply(stepResolutions)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Step)->Apply(stepResolutions)->Unit(benchmark::kMillisecond)->Iterations(20);
