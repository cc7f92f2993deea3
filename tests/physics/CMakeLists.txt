# Tests of physics/: known answers for the static analysis, the Bullet simulation and the verdict.
stringsculpt_add_test(tst_physics_nnls physics SOURCES tst_nnls.cpp LIBS physics)
stringsculpt_add_test(tst_physics_static physics SOURCES tst_static.cpp LIBS physics)
stringsculpt_add_test(tst_physics_simulation physics SOURCES tst_simulation.cpp LIBS physics)
stringsculpt_add_test(tst_physics_verdict physics SOURCES tst_verdict.cpp LIBS physics)
