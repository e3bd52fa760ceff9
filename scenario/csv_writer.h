#pragma once
// A run's ticks as CSV, one row per Sample, for gnuplot and spreadsheets.
//
// Columns, in this order: t_s, utime, seq, base_x, base_y, base_z;
// per tracked task T: T_z_ref, T_z, T_z_err (= T_z_ref - T_z, m);
// per foot frame F: F_slip (m); q_J, qd_J, tau_J for every joint J;
// status_ok (1 when every level is SOLVED, 0 otherwise, empty when the
// status is missing), relaxed, mode, level<k>_status for k < num_levels.
// NaN is written as "nan"; numbers with 9 significant digits.

#include <ostream>
#include <string>
#include <vector>

#include "scenario/run_record.h"

namespace wbc::scenario {

// The column names WriteCsv writes for these names and num_levels levels.
std::vector<std::string> CsvColumns(const std::vector<std::string>& joint_names,
                                    const std::vector<std::string>& task_names,
                                    const std::vector<std::string>& foot_frames,
                                    int num_levels);

// Number of levels the CSV of `record` has: the largest level count of its
// samples' statuses.
int CsvNumLevels(const RunRecord& record);

// Writes the header and one row per sample. Precondition: every sample's
// arrays have the sizes of record's name lists. Throws std::runtime_error
// when the stream fails.
void WriteCsv(const RunRecord& record, std::ostream& out);

}  // namespace wbc::scenario
