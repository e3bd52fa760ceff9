# scenario/: wbc-scenario, the scripted acceptance-test runner (processes,
# LCM recording, checks, JUnit / CSV / summary / gnuplot output).
add_library(wbc_scenario STATIC
  run_record.cc
  scenario_config.cc
  stack_names.cc
  csv_writer.cc
  check_evaluator.cc
  scenario_report.cc
  junit_writer.cc
  summary_writer.cc
  plot_writer.cc
  scenario_player.cc
  settle_speeds.cc
  source_filter.cc
  state_kinematics.cc
  child_process.cc
  filmstrip_command.cc
  scenario_runner.cc
)
# wbc_state_gate: the states judged as wbcd judges them (source_filter.h);
# wbc_faults: what is ignored, counted and said rate-limited.
# wbc_message_auth: --key (signed states, statuses, references, acks).
target_link_libraries(wbc_scenario PUBLIC wbc_model wbc_lcmtypes wbc_stack_file wbc_state_gate
                      wbc_faults wbc_message_auth yaml-cpp Eigen3::Eigen)

# A scenario's `plan:` (planned_targets.h): apart, so that the programs that
# read scenario files for names (wbc-ctl, wbc-viewer) do not link the planner.
add_library(wbc_planned_targets STATIC planned_targets.cc)
target_link_libraries(wbc_planned_targets PUBLIC wbc_scenario wbc_planner)

add_executable(wbc-scenario wbc_scenario_main.cc)
# `wbc-scenario squat` runs <data>/scenarios/squat.yaml (model/data_path.h).
target_link_libraries(wbc-scenario PRIVATE wbc_scenario wbc_planned_targets wbc_data_path)
