# One GoogleTest executable per folder; the folder name is its CTest label.
#   unit  - operators, models, parser, readers (seconds)
#   scene - coarse MPS simulations with physical assertions (minutes)
#   foam  - coarse interFoam cases (needs OpenFOAM; minutes)
#   long  - fine resolutions and studies; not run by CI
#   hard  - the hard-case stability suite (fine, violent, long runs; tens of minutes); not run by CI,
#           its fast subset is in scene/hard_subset_test.cpp
#   open  - physical requirements the solver does not meet yet (docs/results.md); not run by CI,
#           kept so that the failure stays measured and visible
#   cluster - a sweep run by the built-in runner, GNU parallel and a single-node Slurm the test starts (needs
#           parallel, slurm-wlm, munge and root; what is missing is skipped; a minute)
include(GoogleTest)
foreach(group unit scene foam long open hard cluster)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  set(target mpsv_${group}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE mpsv_scene mpsv_mps mpsv_compare mpsv_foam GTest::gtest_main
                                          nlohmann_json::nlohmann_json fmt::fmt)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE MPSV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               MPSV_BINARY="$<TARGET_FILE:mpsverify>"
                                               MPSV_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
  add_dependencies(${target} mpsverify)
  gtest_discover_tests(${target} PROPERTIES LABELS ${group} DISCOVERY_TIMEOUT 60)
endforeach()
