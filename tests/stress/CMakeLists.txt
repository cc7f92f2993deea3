# Stress (label "stress"): stress_sculpt loads, renders, edits, saves and analyses a generated
# sculpture and prints timings and peak memory. The default suite runs it on a tenth of the size
# (100 hoops, 10,000 strings) so it cannot rot; ./scripts/stress runs the full 1,000 hoops /
# 100,000 strings, which takes minutes on the 2-core machines (docs/RELIABILITY.md).
add_executable(stress_sculpt stress_sculpt.cpp)
target_link_libraries(stress_sculpt PRIVATE views physics interchange model)
target_include_directories(stress_sculpt PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # Builders.h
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

# Crash consistency (docs/RELIABILITY.md): crash_saver saves and autosaves a large document in a
# loop through app::DocumentFiles; tst_stress_crash_consistency kills it with SIGKILL at random
# moments (20 times; 200 with STRINGSCULPT_STRESS=1) and checks the files on disk after each kill.
add_executable(crash_saver crash_saver.cpp CrashSaverNames.h)
target_link_libraries(crash_saver PRIVATE stringsculpt_app model)
target_include_directories(crash_saver PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/tests/support)
stringsculpt_warnings(crash_saver)
stringsculpt_sanitizer_runtime(crash_saver)
stringsculpt_add_test(tst_stress_crash_consistency stress SOURCES tst_crash_consistency.cpp
  CrashSaverNames.h LIBS stringsculpt_app model TIMEOUT 1200)
target_include_directories(tst_stress_crash_consistency PRIVATE ${PROJECT_SOURCE_DIR}/app)
add_dependencies(tst_stress_crash_consistency crash_saver)

# Soak (docs/RELIABILITY.md, issue #20): random editing, undo/redo, checks and simulations on a real
# window, in rounds that replay the same steps from the same document; after the warm-up, resident
# memory may grow by at most 5 % and descriptors and threads must come back. 2 minutes in the
# default suite (label gui: it opens a MainWindow and takes the X display lock); ./scripts/soak
# MINUTES runs it longer. Sanitized builds check descriptors and threads only (ASan's quarantine
# and ThreadSanitizer's shadow memory grow by design).
stringsculpt_add_test(tst_stress_soak "stress;gui" SOURCES tst_soak.cpp LIBS stringsculpt_app model
  TIMEOUT 600)
target_include_directories(tst_stress_soak PRIVATE ${PROJECT_SOURCE_DIR}/app)
if(STRINGSCULPT_SANITIZE OR STRINGSCULPT_TSAN)
  target_compile_definitions(tst_stress_soak PRIVATE STRINGSCULPT_SANITIZED_BUILD=1)
endif()
