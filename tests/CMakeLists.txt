# Tests mirror the source folders; each folder's tests carry a ctest label of the folder's name.
# stringsculpt_add_test(NAME LABEL SOURCES... LIBS ...)
function(stringsculpt_add_test name label)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # CliProcess.h
  stringsculpt_warnings(${name})
  stringsculpt_sanitizer_runtime(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(STRINGSCULPT_SANITIZE OR STRINGSCULPT_TSAN) # sanitized binaries run several times slower
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")
  endif()
  # Tests that open a main window (label gui) share one X display and fight over the active
  # window and the keyboard focus: they never run at the same time (other tests run beside them).
  if("gui" IN_LIST label)
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK x_display_focus)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${label}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;STRINGSCULPT_SOURCE_DIR=${PROJECT_SOURCE_DIR};STRINGSCULPT_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
endfunction()

foreach(dir sweep model interchange physics input views app bench stress)
  add_subdirectory(${dir})
endforeach()
if(STRINGSCULPT_SANITIZE OR STRINGSCULPT_TSAN)
  add_subdirectory(sanitizers) # the canaries: faults the sanitizer run must catch
endif()
