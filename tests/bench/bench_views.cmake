# bench_views: orbit frame time and hoop-move-to-frame time of a real viewport on the large
# example, against plain VTK lines in the same run (needs X: run under xvfb-run).
add_executable(bench_views ${CMAKE_CURRENT_LIST_DIR}/bench_views.cpp)
target_link_libraries(bench_views PRIVATE views ${VTK_LIBRARIES})
target_compile_definitions(bench_views PRIVATE STRINGSCULPT_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS bench_views MODULES ${VTK_LIBRARIES})
stringsculpt_warnings(bench_views)
stringsculpt_sanitizer_runtime(bench_views)
add_test(NAME bench_views_smoke COMMAND bench_views --smoke)
set_tests_properties(bench_views_smoke PROPERTIES LABELS bench TIMEOUT 180
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")
