# Stress (label "stress"): stress_sculpt loads, renders, edits, saves and analyses a generated
# sculpture and prints timings and peak memory. The default suite runs it on a tenth of the size
# (100 hoops, 10,000 strings) so it cannot rot; ./scripts/stress runs the full 1,000 hoops /
# 100,000 strings, which takes minutes on the 2-core machines (docs/RELIABILITY.md).
add_executable(stress_sculpt stress_sculpt.cpp)
target_link_libraries(stress_sculpt PRIVATE views physics interchange model)
stringsculpt_warnings(stress_sculpt)
stringsculpt_sanitizer_runtime(stress_sculpt)
add_test(NAME tst_stress_small COMMAND stress_sculpt --hoops 100 --strings 10000)
set(stress_timeout 300)
if(STRINGSCULPT_SANITIZE)
  set(stress_timeout 1200)
endif()
set_tests_properties(tst_stress_small PROPERTIES LABELS "stress" TIMEOUT ${stress_timeout}
  ENVIRONMENT "QT_QPA_PLATFORM=xcb"
  PASS_REGULAR_EXPRESSION "stress_ok=1" FAIL_REGULAR_EXPRESSION "stress_ok=0")
