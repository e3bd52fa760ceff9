#pragma once
// gnuplot figures of a scenario (e.g. the paper's Fig. 3 and Fig. 4): for
// each PlotConfig a script DIR/<name>.gp reading the runs' CSV files
// (DIR/<run>.csv) that draws DIR/<name>.png. The scripts use paths relative
// to DIR, so `cd DIR && gnuplot <name>.gp` redraws a figure
// (scripts/plot-squat does that). Columns are drawn with lines, steps or
// points (PlotColumn::style); a panel's binding joints J get, per run, the
// points (t, tau_lo_J) where row_J is LOWER and (t, tau_hi_J) where it is
// UPPER (gnuplot's NaN elsewhere: not drawn).

#include <ostream>
#include <string>
#include <vector>

#include "scenario/scenario_config.h"

namespace wbc::scenario {

// Writes the gnuplot script of `plot`. `columns` are the CSV columns (all
// runs share them up to the level columns; see CsvColumns). Throws
// std::runtime_error naming a column that is not in `columns`.
void WriteGnuplotScript(const PlotConfig& plot, const std::vector<std::string>& columns,
                        std::ostream& out);

// Writes DIR/<plot>.gp for each plot and runs gnuplot on it in DIR.
// Returns one line per figure that could not be drawn (gnuplot missing or
// failing); empty when all were drawn.
std::vector<std::string> DrawPlots(const ScenarioConfig& config,
                                   const std::vector<std::string>& columns,
                                   const std::string& out_dir);

}  // namespace wbc::scenario
