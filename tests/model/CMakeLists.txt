# Tests of the model library (label "model"): patterns, the .sculpt format and its validation,
# every command (do/undo/redo), the eraser rule, signals and the derived-geometry cache, the
# outliner item model, the CLI functions and the example files. make_examples regenerates
# resources/examples/ (not a test: run build/bin/make_examples SOURCE_DIR by hand).
stringsculpt_add_test(tst_model_patterns model SOURCES tst_patterns.cpp LIBS model)
stringsculpt_add_test(tst_model_sculpt_file model SOURCES tst_sculpt_file.cpp TestDocuments.h LIBS model)
stringsculpt_add_test(tst_model_commands model SOURCES tst_commands.cpp TestDocuments.h LIBS model)
stringsculpt_add_test(tst_model_document model SOURCES tst_document.cpp TestDocuments.h LIBS model)
add_executable(make_examples make_examples.cpp)
target_link_libraries(make_examples PRIVATE model physics) # physics: the tensegrity template
target_include_directories(make_examples PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # Builders.h
stringsculpt_warnings(make_examples)
stringsculpt_sanitizer_runtime(make_examples)
stringsculpt_add_test(tst_model_examples model SOURCES tst_examples.cpp LIBS model)
# The CLI's info/validate commands come from the headless CLI library (app/cli).
stringsculpt_add_test(tst_model_cli model SOURCES tst_cli.cpp LIBS model stringsculpt_cli)
stringsculpt_add_test(tst_model_hook_kind model SOURCES tst_hook_kind.cpp TestDocuments.h LIBS model)
stringsculpt_add_test(tst_model_buildsheet model SOURCES tst_buildsheet.cpp TestDocuments.h LIBS model)
stringsculpt_add_test(tst_model_mesh_part model SOURCES tst_mesh_part.cpp TestDocuments.h LIBS model)
stringsculpt_add_test(tst_model_gestures model SOURCES tst_gestures.cpp LIBS model)
# Issue #21, patterns an artist designs: the formula language, drawn pairs, both in the .sculpt
# file, and the pattern library.
stringsculpt_add_test(tst_model_pattern_formula model SOURCES tst_pattern_formula.cpp TestDocuments.h LIBS model)
# Issue #22, materials (V1): the finish library, "finish" in the .sculpt file, the finish commands.
stringsculpt_add_test(tst_model_finishes model SOURCES tst_finishes.cpp TestDocuments.h LIBS model)
