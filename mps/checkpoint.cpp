#include "mps/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <type_traits>

namespace mpsv::mps {
namespace {

// Format: magic, a byte-order probe, the format version, then the fields in the order below. Native layout:
// a checkpoint resumes on the machine (and build) that wrote it, which is what an interrupted run needs.
constexpr char kMagic[8] = {'M', 'P', 'S', 'V', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kByteOrderProbe = 0x01020304;
constexpr std::uint32_t kVersion = 5;

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* bytes = reinterpret_cast<const char*>(&v);
    data_.insert(data_.end(), bytes, bytes + sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    const auto* bytes = reinterpret_cast<const char*>(v.data());
    data_.insert(data_.end(), bytes, bytes + v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    data_.insert(data_.end(), s.begin(), s.end());
  }
  const std::vector<char>& data() const { return data_; }

 private:
  std::vector<char> data_;
};

class Reader {
 public:
  Reader(std::vector<char> data, std::string file) : data_(std::move(data)), file_(std::move(file)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T>
  void get(std::vector<T>& v) {
    const auto count = get<std::uint64_t>();
    if (count > (data_.size() - at_) / sizeof(T)) fail("a list runs past the end of the file");
    v.resize(count);
    std::memcpy(v.data(), take(count * sizeof(T)), count * sizeof(T));
  }
  std::string text() {
    const auto count = get<std::uint64_t>();
    if (count > data_.size() - at_) fail("a string runs past the end of the file");
    const char* p = take(count);
    return std::string(p, p + count);
  }
  bool atEnd() const { return at_ == data_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError(fmt::format("{}: not a valid checkpoint: {} (at byte {})", file_, why, at_));
  }

 private:
  const char* take(std::size_t bytes) {
    if (bytes > data_.size() - at_) fail("truncated");
    const char* p = data_.data() + at_;
    at_ += bytes;
    return p;
  }
  std::vector<char> data_;
  std::string file_;
  std::size_t at_ = 0;
};

void putParticles(Writer& w, const Particles& p) {
  w.put(p.x), w.put(p.y), w.put(p.vx), w.put(p.vy), w.put(p.p), w.put(p.n), w.put(p.rho);
  w.put(p.kind), w.put(p.material), w.put(p.surface), w.put(p.id);
  w.put<std::uint64_t>(p.first_fluid);
}

void getParticles(Reader& r, Particles& p) {
  r.get(p.x), r.get(p.y), r.get(p.vx), r.get(p.vy), r.get(p.p), r.get(p.n), r.get(p.rho);
  r.get(p.kind), r.get(p.material), r.get(p.surface), r.get(p.id);
  p.first_fluid = r.get<std::uint64_t>();
  const std::size_t n = p.x.size();
  for (std::size_t size : {p.y.size(), p.vx.size(), p.vy.size(), p.p.size(), p.n.size(), p.rho.size(), p.kind.size(),
                           p.material.size(), p.surface.size(), p.id.size()})
    if (size != n) r.fail("the particle arrays differ in length");
  if (p.first_fluid > n) r.fail("the first fluid particle lies beyond the particles");
}

void putTotals(Writer& w, const Totals& t) {
  w.put(t.steps), w.put(t.lost_water), w.put(t.lost_sand), w.put(t.wall_crossings), w.put(t.ppe_iterations);
  w.put(t.max_ppe_iterations), w.put(t.ppe_failures), w.put(t.ppe_preconditioner_builds);
}

void getTotals(Reader& r, Totals& t) {
  t.steps = r.get<long>(), t.lost_water = r.get<long>(), t.lost_sand = r.get<long>();
  t.wall_crossings = r.get<long>(), t.ppe_iterations = r.get<long>();
  t.max_ppe_iterations = r.get<int>(), t.ppe_failures = r.get<long>();
  t.ppe_preconditioner_builds = r.get<long>();
}

// FNV-1a, 64 bit.
class Hash {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h_ = (h_ ^ p[i]) * 1099511628211ULL;
  }
  template <class T>
  void add(const std::vector<T>& v) {
    add(v.data(), v.size() * sizeof(T));
  }
  void add(const std::string& s) { add(s.data(), s.size()); }
  void add(double v) { add(&v, sizeof v); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const Checkpoint& c) {
  Writer w;
  for (char m : kMagic) w.put(m);
  w.put(kByteOrderProbe);
  w.put(kVersion);
  w.put(c.fingerprint);

  const SimulationState& s = c.state;
  putParticles(w, s.particles);
  w.put(s.time);
  putTotals(w, s.totals);
  w.put(s.times.neighbours), w.put(s.times.number_density), w.put(s.times.effects), w.put(s.times.checks);
  w.put(s.neighbour_builds);
  w.put(s.x_built), w.put(s.y_built);
  w.put(s.neighbours.cutoff);
  w.put(s.neighbours.near_radius);
  // The partners of both parts; the geometry is recomputed before every use.
  for (const auto* part : {&s.neighbours.near, &s.neighbours.far}) {
    std::vector<int> partners(part->size());
    for (std::size_t k = 0; k < partners.size(); ++k) partners[k] = (*part)[k].j;
    w.put(partners);
  }
  w.put(s.neighbours.near_start);
  w.put(s.neighbours.far_start);

  const RunProgress& r = c.progress;
  w.put(r.next_row);
  w.put(r.accumulator);
  w.put(r.snapshot_index);
  w.put(r.series_bytes);
  w.put(r.pressure_bytes);
  w.put<std::uint64_t>(r.snapshots.size());
  for (const auto& [t, name] : r.snapshots) w.put(t), w.put(name);
  w.put(r.wall_seconds);
  w.put(r.resumes);

  auto temporary = file;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(w.data().data(), static_cast<std::streamsize>(w.data().size()));
    out.flush();
    if (!out) throw CheckpointError(fmt::format("{}: cannot write the checkpoint", temporary.string()));
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec)
    throw CheckpointError(fmt::format("{}: cannot move the checkpoint into place: {}", file.string(), ec.message()));
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: no checkpoint to resume from", file.string()));
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r(std::move(bytes), file.string());
  for (char m : kMagic)
    if (r.get<char>() != m) r.fail("wrong magic");
  if (r.get<std::uint32_t>() != kByteOrderProbe) r.fail("written on a machine of another byte order");
  if (const auto v = r.get<std::uint32_t>(); v != kVersion)
    r.fail(fmt::format("format version {}, expected {}", v, kVersion));
  Checkpoint c;
  c.fingerprint = r.get<std::uint64_t>();

  SimulationState& s = c.state;
  getParticles(r, s.particles);
  s.time = r.get<double>();
  getTotals(r, s.totals);
  s.times.neighbours = r.get<double>(), s.times.number_density = r.get<double>();
  r.get(s.times.effects);
  s.times.checks = r.get<double>();
  s.neighbour_builds = r.get<long>();
  r.get(s.x_built), r.get(s.y_built);
  s.neighbours.cutoff = r.get<double>();
  s.neighbours.near_radius = r.get<double>();
  for (auto* part : {&s.neighbours.near, &s.neighbours.far}) {
    std::vector<int> partners;
    r.get(partners);
    part->resize(partners.size());
    for (std::size_t k = 0; k < partners.size(); ++k) (*part)[k] = {partners[k], 0.0, 0.0, 0.0};
  }
  r.get(s.neighbours.near_start);
  r.get(s.neighbours.far_start);

  RunProgress& p = c.progress;
  p.next_row = r.get<long>();
  p.accumulator = r.get<SeriesAccumulator>();
  p.snapshot_index = r.get<int>();
  p.series_bytes = r.get<std::uint64_t>();
  p.pressure_bytes = r.get<std::uint64_t>();
  const auto snapshots = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < snapshots; ++k) {
    const double t = r.get<double>();
    p.snapshots.emplace_back(t, r.text());
  }
  p.wall_seconds = r.get<double>();
  p.resumes = r.get<int>();
  if (!r.atEnd()) r.fail("trailing bytes");
  return c;
}

std::uint64_t runFingerprint(const Simulation& sim) {
  const Scene& scene = sim.scene();
  Hash h;
  h.add(sim.settings().dump());
  for (double v : {scene.time.end, scene.time.output_interval, scene.time.snapshot_interval, scene.domain.min.x,
                   scene.domain.min.y, scene.domain.max.x, scene.domain.max.y, scene.gravity.x, scene.gravity.y})
    h.add(v);
  for (const Vec2& q : scene.probes.bed) h.add(q.x), h.add(q.y);
  if (scene.probes.height_x) h.add(*scene.probes.height_x);
  if (const auto& box = scene.probes.reservoir)
    h.add(box->min.x), h.add(box->min.y), h.add(box->max.x), h.add(box->max.y);
  for (const PressureSensor& sensor : scene.probes.pressure)
    h.add(sensor.name), h.add(sensor.from.x), h.add(sensor.from.y), h.add(sensor.to.x), h.add(sensor.to.y);
  h.add(scene.probes.pressure_band);
  const Particles& p = sim.particles();
  h.add(p.x), h.add(p.y), h.add(p.vx), h.add(p.vy), h.add(p.rho), h.add(p.kind), h.add(p.material);
  return h.value();
}

}  // namespace mpsv::mps
