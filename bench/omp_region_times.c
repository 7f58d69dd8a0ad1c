// The wall time of every OpenMP parallel region of a program, by region, loaded with LD_PRELOAD: it wraps libgomp's
// GOMP_parallel, where gcc enters a `parallel` region and a `parallel for` with a static schedule (a combined
// `parallel for` with another schedule, or `parallel sections`, enters elsewhere and counts as outside), and at exit
// writes to standard error one line per outermost region: its total seconds, its calls and its outlined function's
// offset in its binary (addr2line names it), then the time spent outside all regions, where one thread works and the
// others wait. Only the process it was loaded into reports: its children do not inherit it.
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
static int regions;
static double started, inside;
int omp_get_level(void);  // libgomp's, loaded by the program

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void report(void) {
  const double total = now() - started;
  fprintf(stderr, "REGIONS total %.6f inside %.6f outside %.6f\n", total, inside, total - inside);
  for (int k = 0; k < regions; ++k) {
    Dl_info info;
    const long offset = dladdr(region_fn[k], &info) ? (long)((char*)region_fn[k] - (char*)info.dli_fbase) : 0;
    fprintf(stderr, "REGION %.6f %ld 0x%lx %s\n", region_seconds[k], region_calls[k], offset,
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
    ++region_calls[k];
  }
}
