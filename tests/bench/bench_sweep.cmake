# bench_sweep: the sweep hot path vs vtkTubeFilter and memcpy (see bench_sweep.cpp).
add_executable(bench_sweep ${CMAKE_CURRENT_LIST_DIR}/bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE sweep VTK::FiltersCore VTK::CommonCore VTK::CommonDataModel)
set_target_properties(bench_sweep PROPERTIES AUTOMOC OFF)
stringsculpt_warnings(bench_sweep)
stringsculpt_sanitizer_runtime(bench_sweep)
add_test(NAME bench_sweep_smoke COMMAND bench_sweep --smoke)
set_tests_properties(bench_sweep_smoke PROPERTIES LABELS bench TIMEOUT 120)
