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

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9f", s);
  return text;
}

struct Counts {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  void Add(const CheckResult& c) {
    ++tests;
    if (c.passed) return;
    if (c.skipped) ++skipped;
    else if (c.error) ++errors;
    else ++failures;
  }
};

std::string CountAttributes(const Counts& n) {
  return "tests=\"" + std::to_string(n.tests) + "\" failures=\"" + std::to_string(n.failures) +
         "\" errors=\"" + std::to_string(n.errors) + "\" skipped=\"" + std::to_string(n.skipped) +
         "\"";
}

// A testsuite's <property>: "ignored_states.other_session" = "20".
struct Property {
  std::string name;
  int64_t value;
};

void AddIgnored(const std::string& prefix, const std::vector<IgnoredCount>& counts,
                std::vector<Property>* properties) {
  for (const auto& c : counts) properties->push_back({prefix + c.kind, c.count});
}

void Suite(std::ostream& out, const std::string& name, const std::vector<const CheckResult*>& cases,
           double time_s, const std::string& system_err, const std::vector<Property>& properties) {
  Counts n;
  for (const auto* c : cases) n.Add(*c);
  out << "  <testsuite name=\"" << XmlEscape(name) << "\" " << CountAttributes(n) << " time=\""
      << Seconds(time_s) << "\">\n";
  if (!properties.empty()) {
    out << "    <properties>\n";
    for (const auto& p : properties)
      out << "      <property name=\"" << XmlEscape(p.name) << "\" value=\"" << p.value << "\"/>\n";
    out << "    </properties>\n";
  }
  for (const auto* c : cases) {
    out << "    <testcase classname=\"" << XmlEscape(name) << "\" name=\"" << XmlEscape(c->name)
        << "\" time=\"" << Seconds(c->time_s) << "\">\n";
    const std::string message = XmlEscape(c->message);
    if (c->passed) {
      out << "      <system-out>" << message << "</system-out>\n";
    } else if (c->skipped) {
      out << "      <skipped message=\"" << message << "\"/>\n";
    } else if (c->error) {
      out << "      <error message=\"" << message << "\">" << message << "</error>\n";
    } else {
      out << "      <failure message=\"" << message << "\">" << message << "</failure>\n";
    }
    out << "    </testcase>\n";
  }
  if (!system_err.empty()) out << "    <system-err>" << XmlEscape(system_err) << "</system-err>\n";
  out << "  </testsuite>\n";
}

}  // namespace

void WriteJUnit(const ScenarioReport& report, std::ostream& out) {
  Counts n;
  for (const auto* list : {&report.checks, &report.comparisons})
    for (const auto& c : *list) n.Add(c);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"" << XmlEscape(report.scenario) << "\" " << CountAttributes(n) << ">\n";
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
    std::vector<Property> properties;  // what the runner ignored, by kind
    for (const auto& r : report.runs)
      if (r.name == name) {
        time_s = r.wall_time_s;
        if (r.aborted) err = "run aborted: " + r.abort_reason;
        AddIgnored("ignored_states.", r.ignored_states, &properties);
        AddIgnored("ignored_statuses.", r.ignored_statuses, &properties);
      }
    Suite(out, report.scenario + "." + name, cases, time_s, err, properties);
  }
  if (!report.comparisons.empty()) {
    std::vector<const CheckResult*> cases;
    for (const auto& c : report.comparisons) cases.push_back(&c);
    Suite(out, report.scenario + ".comparisons", cases, 0.0, "", {});
  }
  out << "</testsuites>\n";
  if (!out) throw std::runtime_error("writing the JUnit XML failed (disk full or closed stream?)");
}

}  // namespace wbc::scenario
