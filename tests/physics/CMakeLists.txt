# Tests of physics/: known answers for the static analysis, the Bullet simulation and the verdict.
stringsculpt_add_test(tst_physics_nnls physics SOURCES tst_nnls.cpp LIBS physics)
stringsculpt_add_test(tst_physics_static physics SOURCES tst_static.cpp LIBS physics)
stringsculpt_add_test(tst_physics_simulation physics SOURCES tst_simulation.cpp LIBS physics)
stringsculpt_add_test(tst_physics_verdict physics SOURCES tst_verdict.cpp LIBS physics)
# The document adapter, the background runner, the `check` CLI command and the physics examples.
stringsculpt_add_test(tst_physics_document physics SOURCES tst_document_physics.cpp LIBS physics)
stringsculpt_add_test(tst_physics_runner physics SOURCES tst_runner.cpp LIBS physics)
stringsculpt_add_test(tst_physics_examples physics SOURCES tst_physics_examples.cpp LIBS physics)
stringsculpt_add_test(tst_physics_check_cli physics
  SOURCES tst_check_cli.cpp LIBS physics stringsculpt_cli)
stringsculpt_add_test(tst_physics_pin_hooks physics SOURCES tst_pin_hooks.cpp LIBS physics)
stringsculpt_add_test(tst_physics_mesh_parts physics SOURCES tst_mesh_parts.cpp LIBS physics)
stringsculpt_add_test(tst_physics_tensegrity physics SOURCES tst_tensegrity.cpp LIBS physics)
# The diagnosis (causes, suggestions) and "make it hang" (SuggestHooks), with the check and suggest
# commands from the headless CLI library.
stringsculpt_add_test(tst_physics_diagnosis physics
  SOURCES tst_diagnosis.cpp LIBS physics stringsculpt_cli)
# Part P (issue #19, physics speed): tst_physics_static checks the rank methods' narrowed matrix
# against the whole SVD through the static kernels (physics/src/StaticKernels.h).
target_include_directories(tst_physics_static PRIVATE ${PROJECT_SOURCE_DIR}/physics/src)
