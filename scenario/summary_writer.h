#pragma once
// Human and machine summaries of a scenario report: the text summary
// (summary.txt, also printed), a compact table of the runs side by side, and
// summary.json (per run: peak |tau| per summary joint, peak task z error,
// lowest base height, foot slip, ticks, solver failures; and every check).

#include <ostream>

#include "scenario/scenario_report.h"

namespace wbc::scenario {

// Checks line by line (PASS / FAIL with the message), then the table.
void WriteSummaryText(const ScenarioReport& report, std::ostream& out);

// One row per quantity, one column per run.
void WriteSummaryTable(const ScenarioReport& report, std::ostream& out);

// JSON; NaN is written as null.
void WriteSummaryJson(const ScenarioReport& report, std::ostream& out);

}  // namespace wbc::scenario
