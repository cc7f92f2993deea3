# bench_interchange (issue #19): export of the stress sculpture (1,000 hoops, 100,000 strings, made
# by stress_sculpt --generate) to glb, STL and OBJ; the headline glb_vs_stl is glb's time against
# STL's in the same run. ctest runs only the --smoke variant (label bench).
add_executable(bench_interchange ${CMAKE_CURRENT_LIST_DIR}/bench_interchange.cpp)
target_link_libraries(bench_interchange PRIVATE interchange model)
stringsculpt_warnings(bench_interchange)
stringsculpt_sanitizer_runtime(bench_interchange)
add_dependencies(bench_interchange stress_sculpt) # the generator of the sculpture
add_test(NAME bench_interchange_smoke COMMAND bench_interchange --smoke)
set_tests_properties(bench_interchange_smoke PROPERTIES LABELS bench TIMEOUT 120)
