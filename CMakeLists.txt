# StringSculpt — a desktop editor for string sculptures (Qt 6 + VTK + Eigen + Bullet).
# One library per folder, dependencies one way: sweep <- model <- {physics, input} <- views <- app,
# and model <- interchange <- app (mesh files through Assimp).
cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK exports VTK::mpi, which needs MPI::MPI_C (see docs/ARCHITECTURE.md).
project(StringSculpt VERSION 0.1.0 DESCRIPTION "String sculpture editor" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRINGSCULPT_WERROR "Treat warnings in project code as errors" ON)
option(STRINGSCULPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# ThreadSanitizer (scripts/test --tsan, build-tsan): the suites that run threads, and the canary.
option(STRINGSCULPT_TSAN "Build with ThreadSanitizer" OFF)
# libFuzzer targets (tests/fuzz, see docs/RELIABILITY.md): clang only; builds sweep, model, input,
# interchange, physics and the headless CLI library with -fsanitize=fuzzer-no-link,address,undefined
# and nothing that needs VTK. scripts/fuzz uses it.
option(STRINGSCULPT_FUZZ "Build only the libFuzzer targets in tests/fuzz (clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(STRINGSCULPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # A no-op dlclose for every executable of this build, so LeakSanitizer sees unloaded plugins'
  # memory as what it is (tests/sanitizers/keep_loaded.cpp says why).
  add_library(stringsculpt_keep_loaded OBJECT tests/sanitizers/keep_loaded.cpp)
endif()

if(STRINGSCULPT_TSAN)
  if(STRINGSCULPT_SANITIZE)
    message(FATAL_ERROR "STRINGSCULPT_TSAN and STRINGSCULPT_SANITIZE exclude each other (two build dirs)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# stringsculpt_sanitizer_runtime(TARGET): every executable calls it; a no-op outside the sanitizer build.
function(stringsculpt_sanitizer_runtime target)
  if(STRINGSCULPT_SANITIZE)
    target_link_libraries(${target} PRIVATE stringsculpt_keep_loaded)
    target_link_options(${target} PRIVATE -Wl,--export-dynamic-symbol=dlclose)
  endif()
endfunction()

if(STRINGSCULPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRINGSCULPT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # Undefined behaviour aborts (a finding), it is not only reported.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL Network Charts Test)
if(NOT STRINGSCULPT_FUZZ)
find_package(MPI COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonColor CommonTransforms
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle InteractionWidgets IOImage
  IOGeometry IOPLY IOImport) # the last three: tests/interchange reads exported files back with VTK
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet) # physics (the fuzz build's fuzz_cli too)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)

# Warnings for project code only (VTK and Qt headers are system headers).
function(stringsculpt_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(STRINGSCULPT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

enable_testing()

if(STRINGSCULPT_FUZZ)
  # The fuzz build: the libraries the fuzz targets exercise, and the targets.
  add_subdirectory(sweep)
  add_subdirectory(model)
  add_subdirectory(interchange)
  add_subdirectory(input)
  add_subdirectory(physics)
  # fuzz_cli: only the headless CLI library is built (stringsculpt_cli_views needs views/VTK).
  add_subdirectory(app/cli EXCLUDE_FROM_ALL)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(sweep)
add_subdirectory(model)
add_subdirectory(interchange)
add_subdirectory(physics)
add_subdirectory(input)
add_subdirectory(views)
add_subdirectory(app)
add_subdirectory(tests)
