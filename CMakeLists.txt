cmake_minimum_required(VERSION 3.25)
project(mpsverify VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# Floating-point arithmetic as written, never fused into multiply-adds: the code paths chosen by the processor
# (the neighbour search's AVX-512 test) then give the same bits as the portable ones.
add_compile_options(-ffp-contract=off)
option(MPSV_WERROR "Treat compiler warnings as errors (CI's build)" OFF)
if(MPSV_WERROR)
  add_compile_options(-Werror)
endif()
# The asan preset: AddressSanitizer and UndefinedBehaviorSanitizer, any finding stops the program.
option(MPSV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MPSV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the project's own files live at run time (scenes, reference data, report scripts).
set(MPSV_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

add_subdirectory(util)
add_subdirectory(scene)
add_subdirectory(compare)
add_subdirectory(mps)
add_subdirectory(foam_cases)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
