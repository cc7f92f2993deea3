# sweep: the SweepSurface library — hoops as profiles swept along main curves (mesh, surface
# evaluation, mass properties, collision capsules). Eigen only: no Qt, no VTK.
add_library(sweep STATIC
  src/Curves.cpp
  src/Shapes.cpp
  src/Profiles.cpp
  src/RotationMinimizingFrames.cpp
  src/SweepMesh.cpp
  src/MassProperties.cpp
  src/HoopSolid.cpp
  src/MeshSolid.cpp
)
target_include_directories(sweep PUBLIC include)
target_link_libraries(sweep PUBLIC Eigen3::Eigen)
set_target_properties(sweep PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
stringsculpt_warnings(sweep)
