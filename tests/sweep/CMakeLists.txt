# Tests of the sweep library (label "sweep"): frames, curves, meshes and mass properties, and
# bad input.
foreach(t frames curves mesh badinput meshpart)
  stringsculpt_add_test(tst_sweep_${t} sweep SOURCES tst_${t}.cpp SweepTestUtil.h LIBS sweep)
endforeach()
