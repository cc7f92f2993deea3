# Tests of input/ (label "input"): NatNet decoding (byte-by-byte fixtures per protocol version,
# truncated and hostile packets), the loopback simulator -> client -> CursorHub path and the CLI
# functions, WiiMote and SpaceMouse over a scripted HID transport, cursors, calibration,
# record/replay.
stringsculpt_add_test(tst_input_natnet_decoder input SOURCES tst_natnet_decoder.cpp NatNetFixtures.h LIBS input)
stringsculpt_add_test(tst_input_cursor input SOURCES tst_cursor.cpp LIBS input)
stringsculpt_add_test(tst_input_wiimote input SOURCES tst_wiimote.cpp LIBS input)
stringsculpt_add_test(tst_input_spacemouse input SOURCES tst_spacemouse.cpp LIBS input)
# The CLI's natnet-sim/natnet-listen functions are compiled into the test from app/cli.
stringsculpt_add_test(tst_input_loopback input TIMEOUT 120
  SOURCES tst_loopback.cpp ${PROJECT_SOURCE_DIR}/app/cli/InputCli.cpp LIBS input)
target_include_directories(tst_input_loopback PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
add_dependencies(tst_input_loopback stringsculpt-cli) # realBinaries runs it
