// JUnit XML of a comparison (compare/junit.hpp): counts, failures with value and tolerance, escaping.
#include <gtest/gtest.h>

#include "compare/junit.hpp"

using namespace mpsv::compare;

namespace {

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

}  // namespace

TEST(Junit, OneTestcasePerMetricAndAFailureForEachOverItsTolerance) {
  Comparison c;
  c.metrics.push_back({"front_rms_relative", "mps vs interFoam", 0.02, 0.015, "RMS relative difference"});
  c.metrics.push_back({"volume_balance", "mps", 0.001, 0.01, "max |V - V0| / V0"});
  c.metrics.push_back({"alpha_overshoot", "interFoam", 1e-4, std::nullopt, "informative"});
  const std::string xml = junitXml("dam_break", c);
  EXPECT_EQ(occurrences(xml, "<testcase "), 3);
  EXPECT_EQ(occurrences(xml, "<failure "), 1);
  EXPECT_NE(xml.find("<testsuite name=\"dam_break\" tests=\"3\" failures=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("front_rms_relative = 0.02 exceeds the tolerance 0.015"), std::string::npos);
  EXPECT_NE(xml.find("classname=\"dam_break.mps vs interFoam\""), std::string::npos);
  EXPECT_NE(xml.find("<property name=\"tolerance\" value=\"none\"/>"), std::string::npos);
}

TEST(Junit, ProbesNameTheTestcaseAndTextIsEscaped) {
  Comparison c;
  Metric m{"pressure_rms", "mps", 0.3, 0.1, "RMS of P_code - P_exp, T in [2, 7] & <filtered>"};
  m.probe = "P1";
  c.metrics.push_back(m);
  const std::string xml = junitXml("impact \"A\"", c);
  EXPECT_NE(xml.find("name=\"pressure_rms [P1]\""), std::string::npos);
  EXPECT_NE(xml.find("&amp; &lt;filtered&gt;"), std::string::npos);
  EXPECT_NE(xml.find("impact &quot;A&quot;"), std::string::npos);
  EXPECT_EQ(xml.find("<filtered>"), std::string::npos);
}

TEST(Junit, AnEmptyComparisonIsAValidEmptySuite) {
  const std::string xml = junitXml("s", Comparison{});
  EXPECT_NE(xml.find("tests=\"0\" failures=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("</testsuites>"), std::string::npos);
}
