#include "scenario/junit_writer.h"

#include <cstdio>
#include <stdexcept>

namespace wbc::scenario {

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not valid XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += ' ';
        else out += c;
    }
  }
  return out;
}

namespace {

void Suite(std::ostream& out, const std::string& name, const std::vector<const CheckResult*>& cases,
           double time_s, const std::string& system_err) {
  int failures = 0;
  for (const auto* c : cases) failures += c->passed ? 0 : 1;
  char time[32];
  std::snprintf(time, sizeof(time), "%.3f", time_s);
  out << "  <testsuite name=\"" << XmlEscape(name) << "\" tests=\"" << cases.size()
      << "\" failures=\"" << failures << "\" errors=\"0\" time=\"" << time << "\">\n";
  for (const auto* c : cases) {
    out << "    <testcase classname=\"" << XmlEscape(name) << "\" name=\"" << XmlEscape(c->name)
        << "\" time=\"0\"";
    if (c->passed) {
      out << ">\n      <system-out>" << XmlEscape(c->message) << "</system-out>\n";
    } else {
      out << ">\n      <failure message=\"" << XmlEscape(c->message) << "\">"
          << XmlEscape(c->message) << "</failure>\n";
    }
    out << "    </testcase>\n";
  }
  if (!system_err.empty()) out << "    <system-err>" << XmlEscape(system_err) << "</system-err>\n";
  out << "  </testsuite>\n";
}

}  // namespace

void WriteJUnit(const ScenarioReport& report, std::ostream& out) {
  int tests = 0, failures = 0;
  for (const auto* list : {&report.checks, &report.comparisons})
    for (const auto& c : *list) {
      ++tests;
      failures += c.passed ? 0 : 1;
    }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"" << XmlEscape(report.scenario) << "\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"0\">\n";
  // Runs in report order, then runs that have checks but no record.
  std::vector<std::string> names;
  for (const auto& r : report.runs) names.push_back(r.name);
  for (const auto& c : report.checks)
    if (IndexOf(names, c.run) < 0) names.push_back(c.run);
  for (const auto& name : names) {
    std::vector<const CheckResult*> cases;
    for (const auto& c : report.checks)
      if (c.run == name) cases.push_back(&c);
    double time_s = 0.0;
    std::string err;
    for (const auto& r : report.runs)
      if (r.name == name) {
        time_s = r.wall_time_s;
        if (r.aborted) err = "run aborted: " + r.abort_reason;
      }
    Suite(out, report.scenario + "." + name, cases, time_s, err);
  }
  if (!report.comparisons.empty()) {
    std::vector<const CheckResult*> cases;
    for (const auto& c : report.comparisons) cases.push_back(&c);
    Suite(out, report.scenario + ".comparisons", cases, 0.0, "");
  }
  out << "</testsuites>\n";
  if (!out) throw std::runtime_error("writing the JUnit XML failed (disk full or closed stream?)");
}

}  // namespace wbc::scenario
