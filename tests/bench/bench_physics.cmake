# bench_physics: static solve time (50 hoops / 5,000 cables) and simulated seconds per wall second
# (20 hoops / 1,000 cables at 1 kHz substeps). ctest runs only the --smoke variant (label bench).
add_executable(bench_physics ${CMAKE_CURRENT_LIST_DIR}/bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE physics)
stringsculpt_warnings(bench_physics)
stringsculpt_sanitizer_runtime(bench_physics)
add_test(NAME bench_physics_smoke COMMAND bench_physics --smoke)
set_tests_properties(bench_physics_smoke PROPERTIES LABELS bench TIMEOUT 120)
