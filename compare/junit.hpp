// A comparison as JUnit XML, the test-result format CI servers (Jenkins, GitLab, GitHub) display: one testsuite
// per scene, one testcase per metric and code. A metric over its tolerance is a failure whose message gives the
// value, the tolerance and the definition. A metric without a tolerance is informative: a passed testcase whose
// properties hold its value, so that a CI server's trend of a quantity shows it (a skipped testcase would mark it
// as not run, and hide that it was computed).
#pragma once

#include <string>

#include "compare/baseline.hpp"
#include "compare/metrics.hpp"

namespace mpsv::compare {

// With a drift report, a second testsuite ("<scene> drift") holds one testcase per quantity of the baseline.
std::string junitXml(const std::string& scene_name, const Comparison& comparison, const DriftReport* drift = nullptr);

// A run that failed before anything could be compared: one suite with one failed testcase for that code.
std::string junitRunFailure(const std::string& scene_name, const std::string& code, const std::string& message);

}  // namespace mpsv::compare
