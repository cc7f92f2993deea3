# bench_model: load / save / move-one-hoop timings of the model on resources/examples/large.sculpt.
add_executable(bench_model ${CMAKE_CURRENT_LIST_DIR}/bench_model.cpp)
target_link_libraries(bench_model PRIVATE model)
target_compile_definitions(bench_model PRIVATE STRINGSCULPT_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
stringsculpt_warnings(bench_model)
stringsculpt_sanitizer_runtime(bench_model)
add_test(NAME bench_model_smoke COMMAND bench_model --smoke)
set_tests_properties(bench_model_smoke PROPERTIES LABELS bench TIMEOUT 120)
