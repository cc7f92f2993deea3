# physics: stability of the sculpture — instant static equilibrium (Eigen: NNLS, rank, elastic
# Newton solve, tangent stiffness) and a Bullet rigid-body simulation with implicit tension-only
# cables. Works on its own problem description (physics/Scene.h); Bullet stays private (pimpl).
add_library(physics STATIC
  src/Scene.cpp
  src/SceneBuilders.cpp
  src/Nnls.cpp
  src/EquilibriumMatrix.cpp
  src/ElasticEquilibrium.cpp
  src/StaticAnalysis.cpp
  src/CableSolver.cpp
  src/Simulation.cpp
  src/Verdict.cpp
  src/DocumentPhysics.cpp
  src/PhysicsRunner.cpp
  include/physics/DocumentPhysics.h
  include/physics/PhysicsRunner.h
)
target_include_directories(physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(physics PUBLIC model Eigen3::Eigen PRIVATE PkgConfig::BULLET)
# Bullet's headers warn under -Wall -Wextra: treat them as system headers.
target_include_directories(physics SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
stringsculpt_warnings(physics)
