# Only in the sanitizer builds (scripts/test --sanitize / --tsan), label "sanitizers": each test
# commits one fault and passes only if ASan, UBSan, LeakSanitizer or ThreadSanitizer reports it
# with the options and suppressions scripts/test sets, so the clean run of the rest means something.
add_executable(sanitizer_canary sanitizer_canary.cpp)
target_link_libraries(sanitizer_canary PRIVATE Qt6::Gui)

stringsculpt_warnings(sanitizer_canary)
stringsculpt_sanitizer_runtime(sanitizer_canary)
if(STRINGSCULPT_TSAN) # scripts/test --tsan: ThreadSanitizer must report the canary's data race
  set(canary_cases "data-race|ThreadSanitizer: data race")
else()
  set(canary_cases "leak|LeakSanitizer: detected memory leaks"
                   "heap-overflow|AddressSanitizer: heap-buffer-overflow"
                   "signed-overflow|runtime error: signed integer overflow")
endif()
foreach(case IN LISTS canary_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 mode)
  list(GET parts 1 report)
  add_test(NAME tst_sanitizers_catch_${mode} COMMAND sanitizer_canary --expect ${mode} "${report}")
  set_tests_properties(tst_sanitizers_catch_${mode} PROPERTIES LABELS sanitizers TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()
