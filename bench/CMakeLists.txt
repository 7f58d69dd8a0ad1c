# Google Benchmark microbenchmarks (bench/*_bench.cpp); not tests: timings do not belong in CTest.
file(GLOB MPSV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(MPSV_BENCH_SOURCES)
  add_executable(mpsv_bench ${MPSV_BENCH_SOURCES})
  target_link_libraries(mpsv_bench PRIVATE mpsv_mps benchmark::benchmark_main)
  target_compile_definitions(mpsv_bench PRIVATE MPSV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# Energy audit of a run (bench/energy_audit.cpp): where a scheme creates energy.
add_executable(mpsv_energy_audit energy_audit.cpp)
target_link_libraries(mpsv_energy_audit PRIVATE mpsv_mps)
