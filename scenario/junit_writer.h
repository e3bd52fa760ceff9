#pragma once
// JUnit XML of a scenario report, as CI systems read it: <testsuites> with
// one <testsuite> per run ("SCENARIO.RUN") holding one <testcase> per check,
// and a testsuite "SCENARIO.comparisons" for the cross-run checks. A failed
// check has <failure message="measured vs expected">; an aborted run also
// carries the reason in <system-err>.

#include <ostream>
#include <string>

#include "scenario/scenario_report.h"

namespace wbc::scenario {

// Escapes & < > " ' for XML text and attributes.
std::string XmlEscape(const std::string& text);

// Writes the report. Throws std::runtime_error when the stream fails.
void WriteJUnit(const ScenarioReport& report, std::ostream& out);

}  // namespace wbc::scenario
