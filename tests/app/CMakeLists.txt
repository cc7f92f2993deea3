stringsculpt_add_test(tst_app_cli app SOURCES tst_cli.cpp LIBS Qt6::Gui)
add_dependencies(tst_app_cli stringsculpt-cli)
# The generated help against the option tables, the README's synopsis and the one error wording.
stringsculpt_add_test(tst_app_cli_help app SOURCES tst_cli_help.cpp LIBS stringsculpt_cli_views)
add_dependencies(tst_app_cli_help stringsculpt-cli)
stringsculpt_add_test(tst_app_mainwindow "app;gui" SOURCES tst_mainwindow.cpp LIBS stringsculpt_app)
add_dependencies(tst_app_mainwindow stringsculpt)
stringsculpt_add_test(tst_app_tools "app;gui" SOURCES tst_tools.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_tools PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_physics_dock "app;gui" SOURCES tst_physics_dock.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_physics_dock PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_recovery "app;gui" SOURCES tst_recovery.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_recovery PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_buildsheet_cli app SOURCES tst_buildsheet_cli.cpp LIBS model)
add_dependencies(tst_app_buildsheet_cli stringsculpt-cli)
stringsculpt_add_test(tst_app_buildsheet_dialog "app;gui" SOURCES tst_buildsheet_dialog.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_buildsheet_dialog PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_export_dialog "app;gui" SOURCES tst_export_dialog.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_export_dialog PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_import "app;gui" SOURCES tst_import.cpp LIBS stringsculpt_app)
add_dependencies(tst_app_import stringsculpt-cli)
stringsculpt_add_test(tst_app_device_faults "app;gui" SOURCES tst_device_faults.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_device_faults PRIVATE ${PROJECT_SOURCE_DIR}/app)
if(STRINGSCULPT_SANITIZE) # its responsiveness floor is wider there (ASan+UBSan code is 2–3× slower)
  target_compile_definitions(tst_app_device_faults PRIVATE STRINGSCULPT_SANITIZED_BUILD=1)
endif()
stringsculpt_add_test(tst_app_failed_save "app;gui" SOURCES tst_failed_save.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_failed_save PRIVATE ${PROJECT_SOURCE_DIR}/app)
set_tests_properties(tst_app_device_faults PROPERTIES RUN_SERIAL TRUE) # timing: event-loop latency
stringsculpt_add_test(tst_app_tensegrity_cli app SOURCES tst_tensegrity_cli.cpp LIBS model)
add_dependencies(tst_app_tensegrity_cli stringsculpt-cli)
stringsculpt_add_test(tst_app_tensegrity_gui "app;gui" SOURCES tst_tensegrity_gui.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_tensegrity_gui PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_verdict_panel "app;gui" SOURCES tst_verdict_panel.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_verdict_panel PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_rotation_gizmo "app;gui" SOURCES tst_rotation_gizmo.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_rotation_gizmo PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_working_plane "app;gui" SOURCES tst_working_plane.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_working_plane PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_editor_ux "app;gui" SOURCES tst_editor_ux.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_editor_ux PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_head_tracking "app;gui" SOURCES tst_head_tracking.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_head_tracking PRIVATE ${PROJECT_SOURCE_DIR}/app)
# Patterns an artist makes (#21): drawing, formulas and the library in the Pattern panel.
stringsculpt_add_test(tst_app_pattern_panel "app;gui" SOURCES tst_pattern_panel.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_pattern_panel PRIVATE ${PROJECT_SOURCE_DIR}/app)
# H4 (#23, the teacher's part): the verdict of the open document, classroom mode, recording and
# replay; and the window on a 1024×768 screen (the test starts itself again under its own
# xvfb-run of that size, also when ctest runs under another xvfb-run).
stringsculpt_add_test(tst_app_classroom "app;gui" SOURCES tst_classroom.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_classroom PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_add_test(tst_app_small_screen "app;gui" SOURCES tst_small_screen.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_small_screen PRIVATE ${PROJECT_SOURCE_DIR}/app)
# DXF drilling templates (issue #18, H3): buildsheet --dxf and the dialog's checkbox, each DXF read
# back with dxflib's reader.
target_link_libraries(tst_app_buildsheet_cli PRIVATE stringsculpt_dxflib)
target_link_libraries(tst_app_buildsheet_dialog PRIVATE stringsculpt_dxflib)
# Issue 23, the tracked hand (H5): strokes from a key, the toggle, a dwell, a pinch and a
# scripted NatNet button; bodies assigned by Motive name; calibration for Motive; markers.
stringsculpt_add_test(tst_app_tracked_hand "app;gui" TIMEOUT 120 SOURCES tst_tracked_hand.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_tracked_hand PRIVATE ${PROJECT_SOURCE_DIR}/app)
# Issue #21: stringsculpt-cli pattern (formula, pairs, built-in, library; --list; errors).
stringsculpt_add_test(tst_app_pattern_cli app SOURCES tst_pattern_cli.cpp LIBS model)
add_dependencies(tst_app_pattern_cli stringsculpt-cli)
# Check while editing (issue #19, part X): a drag on large.sculpt with the live check on — the
# event-loop gaps, the UI thread's time in the live-check handlers (<= 5 ms), stale results dropped.
stringsculpt_add_test(tst_app_live_check "app;gui" TIMEOUT 300 SOURCES tst_live_check.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_live_check PRIVATE ${PROJECT_SOURCE_DIR}/app)
set_tests_properties(tst_app_live_check PROPERTIES RUN_SERIAL TRUE) # timing: event-loop gaps
# Issue #22, materials (V1): the Properties panel's Finish field (no main window: label app).
stringsculpt_add_test(tst_app_finish_panel app SOURCES tst_finish_panel.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_finish_panel PRIVATE ${PROJECT_SOURCE_DIR}/app)
# Issue #22, render quality (V2): render --quality, --turntable N --video (read back with
# libavformat).
stringsculpt_add_test(tst_app_render_cli app SOURCES tst_render_cli.cpp LIBS Qt6::Gui PkgConfig::FFMPEG)
add_dependencies(tst_app_render_cli stringsculpt-cli)
stringsculpt_add_test(tst_app_render_quality_gui "app;gui" SOURCES tst_render_quality_gui.cpp LIBS stringsculpt_app)
target_include_directories(tst_app_render_quality_gui PRIVATE ${PROJECT_SOURCE_DIR}/app)
