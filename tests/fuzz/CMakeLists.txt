# libFuzzer targets (configure with -DSTRINGSCULPT_FUZZ=ON and clang; scripts/fuzz does it all).
# Each target is one LLVMFuzzerTestOneInput over one decoder of untrusted bytes; its seed corpus is
# tests/fuzz/corpus/<target>/ (small real samples). A finding becomes a regression test in the
# normal suite (tests/model, tests/input), see docs/RELIABILITY.md.
# EXTRA: built, but not in the list scripts/fuzz runs by default (TARGETS=... runs it).
function(stringsculpt_add_fuzzer name)
  cmake_parse_arguments(F "EXTRA" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_definitions(${name} PRIVATE ${F_DEFINES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  stringsculpt_warnings(${name})
  if(NOT F_EXTRA)
    set_property(GLOBAL APPEND PROPERTY STRINGSCULPT_FUZZERS ${name})
  endif()
endfunction()

stringsculpt_add_fuzzer(fuzz_sculpt_file SOURCES fuzz_sculpt_file.cpp LIBS model)
stringsculpt_add_fuzzer(fuzz_natnet SOURCES fuzz_natnet.cpp LIBS input)
stringsculpt_add_fuzzer(fuzz_wiimote SOURCES fuzz_wiimote.cpp LIBS input)

# The mesh importer (interchange, Assimp): the first byte of an input picks the format hint.
stringsculpt_add_fuzzer(fuzz_mesh SOURCES fuzz_mesh.cpp LIBS interchange)
# Issue #20: the project's own OBJ parser (interchange/src/ObjReader.cpp); byte 0 bit 0: open allowed.
stringsculpt_add_fuzzer(fuzz_obj SOURCES fuzz_obj.cpp LIBS interchange)
# Issue #20: the project's own PLY parser (interchange/src/PlyReader.cpp), in place of Assimp's.
stringsculpt_add_fuzzer(fuzz_ply SOURCES fuzz_ply.cpp LIBS interchange)
# Issue #20: the project's own STL parser (interchange/src/StlReader.cpp), in place of Assimp's.
stringsculpt_add_fuzzer(fuzz_stl SOURCES fuzz_stl.cpp LIBS interchange)
# Issue #20: the glTF reader (interchange/src/GltfReader.cpp over tinygltf), in place of Assimp's.
stringsculpt_add_fuzzer(fuzz_gltf SOURCES fuzz_gltf.cpp LIBS interchange)

# Issue #21: the pattern formula language (parse + evaluate); bytes 0-1 are the hole counts.
stringsculpt_add_fuzzer(fuzz_pattern_formula SOURCES fuzz_pattern_formula.cpp LIBS model)

# Issue #20 (Reliability II): the command-line parser of every headless subcommand (app/cli), and
# (fuzz_cli_run, extra: a few hundred inputs a second, the solvers' time) the same command lines
# run in a scratch folder; and the STEP/IGES reader (OpenCASCADE) through interchange::readMesh.
stringsculpt_add_fuzzer(fuzz_cli SOURCES fuzz_cli.cpp LIBS stringsculpt_cli)
stringsculpt_add_fuzzer(fuzz_cli_run EXTRA SOURCES fuzz_cli.cpp LIBS stringsculpt_cli
                        DEFINES STRINGSCULPT_FUZZ_CLI_RUN)
stringsculpt_add_fuzzer(fuzz_step SOURCES fuzz_step.cpp LIBS interchange)

# The list scripts/fuzz runs.
get_property(fuzzers GLOBAL PROPERTY STRINGSCULPT_FUZZERS)
list(JOIN fuzzers "\n" fuzzer_lines)
file(WRITE ${CMAKE_BINARY_DIR}/fuzzers.txt "${fuzzer_lines}\n")

# Writes the seed corpora (not a fuzzer; run by hand, see make_corpus.cpp).
add_executable(make_corpus make_corpus.cpp)
target_link_libraries(make_corpus PRIVATE model input)
stringsculpt_warnings(make_corpus)
