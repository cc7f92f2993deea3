# bench_input: NatNet frames of 10 rigid bodies decoded per second (target >= 1,000,000; anchor:
# memcpy of the same bytes), datagram -> cursor update latency over real loopback UDP, unicast and
# to a multicast group (target <= 1,000 us), and a head pose -> both eyes' off-axis frusta
# (head_to_frustum_us); last, streaming_cpu_share: a hand streamed at 240 Hz into a real editor
# window (target < 0.25 of a core; needs X: run under xvfb-run). ctest runs only the --smoke
# variant (label bench).
add_executable(bench_input ${CMAKE_CURRENT_LIST_DIR}/bench_input.cpp)
target_link_libraries(bench_input PRIVATE input stringsculpt_app)
target_include_directories(bench_input PRIVATE ${PROJECT_SOURCE_DIR}/app)
stringsculpt_warnings(bench_input)
stringsculpt_sanitizer_runtime(bench_input)
add_test(NAME bench_input_smoke COMMAND bench_input --smoke)
set_tests_properties(bench_input_smoke PROPERTIES LABELS bench TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")
