# Tests of input/ (label "input"): NatNet decoding (byte-by-byte fixtures per protocol version,
# truncated and hostile packets), the loopback simulator -> client -> CursorHub path and the CLI
# functions, WiiMote and SpaceMouse over a scripted HID transport, cursors, calibration,
# record/replay.
stringsculpt_add_test(tst_input_natnet_decoder input SOURCES tst_natnet_decoder.cpp NatNetFixtures.h LIBS input)
stringsculpt_add_test(tst_input_cursor input SOURCES tst_cursor.cpp LIBS input)
stringsculpt_add_test(tst_input_wiimote input SOURCES tst_wiimote.cpp LIBS input)
stringsculpt_add_test(tst_input_spacemouse input SOURCES tst_spacemouse.cpp LIBS input)
# Head-tracked viewing: Kooima's off-axis projection against the analytic frustum.
stringsculpt_add_test(tst_input_headtracking input SOURCES tst_headtracking.cpp LIBS input)
# Stream modes (auto / multicast / unicast) and the CONNECT version over real loopback sockets.
stringsculpt_add_test(tst_input_multicast input TIMEOUT 120 SOURCES tst_multicast.cpp LIBS input)
# The CLI's natnet-sim/natnet-listen commands come from the headless CLI library (app/cli).
stringsculpt_add_test(tst_input_loopback input TIMEOUT 120
  SOURCES tst_loopback.cpp LIBS input stringsculpt_cli)
add_dependencies(tst_input_loopback stringsculpt-cli) # realBinaries runs it
# Interoperability: natnet-listen against a NatNet server written in Python from OptiTrack's
# published packet layout (not the project's encoder), for 2.5 to 4.2, unicast and multicast.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME tst_input_python_interop
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/natnet_interop.py
                   $<TARGET_FILE:stringsculpt-cli>)
else()
  # Not skipped silently: python3 is in scripts/common.sh's PACKAGES; without it the test fails.
  message(WARNING "python3 not found: tst_input_python_interop will fail (install python3)")
  add_test(NAME tst_input_python_interop COMMAND ${CMAKE_COMMAND} -E false)
endif()
set_tests_properties(tst_input_python_interop PROPERTIES LABELS input TIMEOUT 180)
# Issue 23 (tracked hand, H5): dwell and pinch gestures, held actions, three-point calibration,
# scripted buttons as NatNet devices, bodies assigned by Motive name over loopback.
stringsculpt_add_test(tst_input_gestures input TIMEOUT 60 SOURCES tst_gestures.cpp LIBS input)
