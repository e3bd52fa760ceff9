# viewer/: the parts without OpenGL, then the programs under Xvfb.
wbc_add_test(viewer_test SOURCES viewer_test.cc LIBS wbc_viewer wbc::lcm LABELS viewer)

# wbc-filmstrip, wbc-viewer and wbc-scenario --snapshots as processes, under
# xvfb-run (Mesa's software renderer), and without a display.
wbc_add_test(viewer_process_test SOURCES viewer_process_test.cc LIBS wbc_viewer wbc::lcm
  LABELS "viewer;process")
target_compile_definitions(viewer_process_test PRIVATE
  WBC_FILMSTRIP_EXE="$<TARGET_FILE:wbc-filmstrip>"
  WBC_VIEWER_EXE="$<TARGET_FILE:wbc-viewer>"
  WBC_SCENARIO_EXE="$<TARGET_FILE:wbc-scenario>")
add_dependencies(viewer_process_test wbc-filmstrip wbc-viewer wbc-scenario wbc-sim wbcd)
