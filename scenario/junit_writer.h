#pragma once
// JUnit XML of a scenario report, as CI systems read it: <testsuites> with
// one <testsuite> per run ("SCENARIO.RUN") holding one <testcase> per check,
// and a testsuite "SCENARIO.comparisons" for the cross-run checks, each with
// its time. A failed check has <failure message="measured vs expected">, a
// check of an aborted run <error> (the reason also in <system-err>), a check
// of a run not selected (--runs) <skipped>.

#include <ostream>
#include <string>

#include "scenario/scenario_report.h"

namespace wbc::scenario {

// Escapes & < > " ' for XML text and attributes.
std::string XmlEscape(const std::string& text);

// Writes the report. Throws std::runtime_error when the stream fails.
void WriteJUnit(const ScenarioReport& report, std::ostream& out);

}  // namespace wbc::scenario
