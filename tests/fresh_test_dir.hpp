// An empty scratch directory of the running test's own. CTest runs two tests at a time, so two tests that wrote
// into one directory could remove or overwrite each other's files mid-test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mpsv::testing {

// MPSV_TEST_OUTPUT/<suite>/<test>[/<part>], emptied and created.
inline std::filesystem::path freshTestDir(const std::string& part = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::path(MPSV_TEST_OUTPUT) / info->test_suite_name() / info->name();
  if (!part.empty()) dir /= part;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mpsv::testing
