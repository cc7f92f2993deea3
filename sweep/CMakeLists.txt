# sweep: the SweepSurface library (curves, rotation-minimizing frames, profiles, hoop solids).
# Eigen only — no Qt, no VTK.
add_library(sweep STATIC
  src/HoopSolid.cpp
)
target_include_directories(sweep PUBLIC include)
target_link_libraries(sweep PUBLIC Eigen3::Eigen)
set_target_properties(sweep PROPERTIES AUTOMOC OFF)
stringsculpt_warnings(sweep)
