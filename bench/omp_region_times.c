// The wall time of every OpenMP parallel region of a program, by region, loaded with LD_PRELOAD: it wraps libgomp's
// GOMP_parallel, where gcc enters a `parallel` region and a `parallel for` with a static schedule (a combined
// `parallel for` with another schedule, or `parallel sections`, enters elsewhere and counts as outside), and at exit
// writes to standard error one line per outermost region: its total seconds, its calls, its median call (robust to
// the first calls, which start the team and grow the program's buffers) and its outlined function's offset in its
// binary (addr2line names it), then the time spent outside all regions, where one thread works and the others wait.
// Only the process it was loaded into reports: its children do not inherit it.
// bench/region_times.sh runs a command on 1 and 2 threads and tabulates each region's speed-up.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { kMaxRegions = 1024 };
static void* region_fn[kMaxRegions];
static double region_seconds[kMaxRegions];
static long region_calls[kMaxRegions];
static double* region_durations[kMaxRegions];  // every call's seconds while memory lasts, grown by doubling
static long region_stored[kMaxRegions], region_capacity[kMaxRegions];
static int regions;
static double started, inside;
int omp_get_level(void);  // libgomp's, loaded by the program

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int ascending(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double median(int k) {
  if (region_stored[k] == 0) return 0.0;
  qsort(region_durations[k], (size_t)region_stored[k], sizeof(double), ascending);
  return region_durations[k][region_stored[k] / 2];
}

static void record(int k, double seconds) {
  if (region_stored[k] == region_capacity[k]) {
    const long grown = region_capacity[k] ? 2 * region_capacity[k] : 64;
    double* more = realloc(region_durations[k], (size_t)grown * sizeof(double));
    if (!more) return;  // out of memory: this call counts in the total, not in the median
    region_durations[k] = more;
    region_capacity[k] = grown;
  }
  region_durations[k][region_stored[k]++] = seconds;
}

static void report(void) {
  const double total = now() - started;
  fprintf(stderr, "REGIONS total %.6f inside %.6f outside %.6f\n", total, inside, total - inside);
  for (int k = 0; k < regions; ++k) {
    Dl_info info;
    const long offset = dladdr(region_fn[k], &info) ? (long)((char*)region_fn[k] - (char*)info.dli_fbase) : 0;
    fprintf(stderr, "REGION %.6f %ld %.9f 0x%lx %s\n", region_seconds[k], region_calls[k], median(k), offset,
            dladdr(region_fn[k], &info) && info.dli_fname ? info.dli_fname : "?");
  }
}

__attribute__((constructor)) static void start(void) {
  started = now();
  unsetenv("LD_PRELOAD");
  atexit(report);
}

void GOMP_parallel(void (*fn)(void*), void* data, unsigned threads, unsigned flags) {
  static void (*real)(void (*)(void*), void*, unsigned, unsigned);
  if (!real) real = (void (*)(void (*)(void*), void*, unsigned, unsigned))dlsym(RTLD_NEXT, "GOMP_parallel");
  if (omp_get_level() > 0) {  // a region inside a region, maybe started by another thread: timed by the outer one
    real(fn, data, threads, flags);
    return;
  }
  const double t0 = now();
  real(fn, data, threads, flags);
  const double dt = now() - t0;
  inside += dt;
  int k = 0;
  while (k < regions && region_fn[k] != (void*)fn) ++k;
  if (k == regions && regions < kMaxRegions) region_fn[regions++] = (void*)fn;
  if (k < kMaxRegions) {
    region_seconds[k] += dt;
    record(k, dt);
    ++region_calls[k];
  }
}
