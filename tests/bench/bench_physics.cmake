# bench_physics: static solve time (50 hoops / 5,000 cables), the NNLS factors on 400 hoops in one
# piece, the 1,000-hoop one-piece stress group, the large example (static analysis against one
# sparse Cholesky factorisation of its stiffness, simulation in simulated seconds per CPU second)
# and the 20-hoop simulation. ctest runs only the --smoke variant (label bench).
add_executable(bench_physics ${CMAKE_CURRENT_LIST_DIR}/bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE physics)
# physics/src: the static kernels (the stiffness matrix for the Cholesky anchor); tests/support:
# Builders.h for the stress sculpture.
target_include_directories(bench_physics PRIVATE ${PROJECT_SOURCE_DIR}/physics/src
  ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench_physics PRIVATE STRINGSCULPT_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
stringsculpt_warnings(bench_physics)
stringsculpt_sanitizer_runtime(bench_physics)
add_test(NAME bench_physics_smoke COMMAND bench_physics --smoke)
set_tests_properties(bench_physics_smoke PROPERTIES LABELS bench TIMEOUT 120)
