#include "compare/junit.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mpsv::compare {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

std::string property(const std::string& name, const std::string& value) {
  return fmt::format("        <property name=\"{}\" value=\"{}\"/>\n", escaped(name), escaped(value));
}

std::string testcase(const std::string& scene_name, const Metric& m) {
  const std::string name = m.probe.empty() ? m.name : fmt::format("{} [{}]", m.name, m.probe);
  std::string xml = fmt::format("    <testcase classname=\"{}.{}\" name=\"{}\" time=\"0\">\n", escaped(scene_name),
                                escaped(m.code), escaped(name));
  xml += "      <properties>\n";
  xml += property("value", fmt::format("{:.6g}", m.value));
  xml += property("tolerance", m.tolerance ? fmt::format("{:.6g}", *m.tolerance) : "none");
  if (m.uncertainty) {
    xml += property("numerical_uncertainty", fmt::format("{:.6g}", *m.uncertainty));
    xml += property("within_numerical_uncertainty", *m.withinUncertainty() ? "within" : "outside");
  }
  xml += property("definition", m.description);
  xml += "      </properties>\n";
  if (!m.pass())
    xml += fmt::format("      <failure message=\"{}\" type=\"tolerance\"/>\n",
                       escaped(fmt::format("{} = {:.6g} exceeds the tolerance {:.6g}: {}", m.name, m.value,
                                           *m.tolerance, m.description)));
  xml += "    </testcase>\n";
  return xml;
}

std::string driftTestcase(const std::string& scene_name, const DriftEntry& e) {
  const Quantity& q = e.baseline;
  const std::string name = q.probe.empty() ? q.name : fmt::format("{} [{}]", q.name, q.probe);
  std::string xml = fmt::format("    <testcase classname=\"{}.drift.{}\" name=\"{}\" time=\"0\">\n",
                                escaped(scene_name), escaped(q.code), escaped(name));
  xml += "      <properties>\n";
  xml += property("baseline", e.added ? "none" : fmt::format("{:.6g}", q.value));
  xml += property("now", e.missing ? "none" : fmt::format("{:.6g}", e.now));
  if (!e.added) xml += property("allowed_change", fmt::format("{:.3g}", e.allowed));
  xml += "      </properties>\n";
  if (!e.pass()) {
    const std::string message =
        e.missing ? fmt::format("{}: in the baseline ({:.6g}), not in this run", q.name, q.value)
                  : fmt::format("{}: baseline {:.6g}, now {:.6g}, change {:+.3g} beyond the allowed {:.3g}", q.name,
                                q.value, e.now, e.now - q.value, e.allowed);
    xml += fmt::format("      <failure message=\"{}\" type=\"drift\"/>\n", escaped(message));
  }
  xml += "    </testcase>\n";
  return xml;
}

std::string suite(const std::string& name, std::size_t tests, long failures, const std::string& cases) {
  return fmt::format(
      "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\">\n{}"
      "  </testsuite>\n",
      escaped(name), tests, failures, cases);
}

std::string document(std::size_t tests, long failures, const std::string& suites) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"mpsverify\" tests=\"{}\" failures=\"{}\" errors=\"0\">\n{}</testsuites>\n",
      tests, failures, suites);
}

}  // namespace

std::string junitXml(const std::string& scene_name, const Comparison& comparison, const DriftReport* drift) {
  const long failures =
      std::count_if(comparison.metrics.begin(), comparison.metrics.end(), [](const Metric& m) { return !m.pass(); });
  std::string cases;
  for (const Metric& m : comparison.metrics) cases += testcase(scene_name, m);
  std::string suites = suite(scene_name, comparison.metrics.size(), failures, cases);
  std::size_t tests = comparison.metrics.size();
  long all_failures = failures;
  if (drift) {
    std::string drift_cases;
    for (const DriftEntry& e : drift->entries) drift_cases += driftTestcase(scene_name, e);
    suites += suite(scene_name + " drift", drift->entries.size(), drift->failures(), drift_cases);
    tests += drift->entries.size();
    all_failures += drift->failures();
  }
  return document(tests, all_failures, suites);
}

std::string junitRunFailure(const std::string& scene_name, const std::string& code, const std::string& message) {
  const std::string cases = fmt::format(
      "    <testcase classname=\"{}.{}\" name=\"run\" time=\"0\">\n"
      "      <failure message=\"{}\" type=\"run\"/>\n    </testcase>\n",
      escaped(scene_name), escaped(code), escaped(message));
  return document(1, 1, suite(scene_name, 1, 1, cases));
}

}  // namespace mpsv::compare
