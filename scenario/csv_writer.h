#pragma once
// A run's ticks as CSV, one row per Sample, for gnuplot and spreadsheets.
//
// Columns, in this order (J every joint, T every tracked task, F every foot
// frame, C every constraint of the stack file):
//   t_s, utime, seq, base_x, base_y, base_z;
//   per T: T_x_ref, T_y_ref, T_z_ref (the runner's reference, m, task base
//     frame), T_x, T_y, T_z (measured), T_x_err, T_y_err, T_z_err
//     (ref - measured, m), T_pos_err (|ref - measured|, m), T_qw_ref,
//     T_qx_ref, T_qy_ref, T_qz_ref, T_qw, T_qx, T_qy, T_qz (orientations,
//     w x y z), T_rot_err (the rotation error's angle, rad);
//   per F: F_slip (m);
//   self_contacts (penetrating robot-robot pairs), self_distance (the least
//     signed distance between them, m);
//   q_J, qd_J, tau_J of every joint (measured);
//   from the status: status_ok (1 when every level is SOLVED, else 0),
//     relaxed, mode, trajectory_rate; tau_pred_J (predicted, N m), tau_lo_J,
//     tau_hi_J (the bounds in force, N m), row_J (TORQUE_ROW_*: 0 OFF,
//     1 FREE, 2 LOWER, 3 UPPER, 4 STATIC, 5 RELAXED), fault_J
//     (TORQUE_FAULT_* bits) of every joint; binding_C (constraint_binding);
//     level<k>_status for k < num_levels.
// Status columns are empty when no status answered the tick. The
// reference columns are "nan" before the runner's first reference of the
// task, as is any number that is not finite. 9 significant digits.

#include <ostream>
#include <string>
#include <vector>

#include "scenario/run_record.h"

namespace wbc::scenario {

// The column names WriteCsv writes for these names and num_levels levels.
std::vector<std::string> CsvColumns(const std::vector<std::string>& joint_names,
                                    const std::vector<std::string>& task_names,
                                    const std::vector<std::string>& foot_frames,
                                    const std::vector<std::string>& constraint_names,
                                    int num_levels);

// Number of levels the CSV of `record` has: the largest level count of its
// samples' statuses.
int CsvNumLevels(const RunRecord& record);

// Writes the header and one row per sample. Precondition: every sample's
// arrays have the sizes of record's name lists (status arrays: when it has
// a status). Throws std::runtime_error when the stream fails.
void WriteCsv(const RunRecord& record, std::ostream& out);

}  // namespace wbc::scenario
