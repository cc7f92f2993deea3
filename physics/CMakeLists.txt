# physics: stability of the sculpture — instant static equilibrium (Eigen: NNLS, rank, elastic
# Newton solve, tangent stiffness) and a Bullet rigid-body simulation with implicit tension-only
# cables. Works on its own problem description (physics/Scene.h); Bullet stays private (pimpl).
add_library(physics STATIC
  src/Scene.cpp
  src/SceneBuilders.cpp
  src/Nnls.cpp
  src/EquilibriumMatrix.cpp
  src/Rank.cpp
  src/GroundSupport.cpp
  src/ElasticEquilibrium.cpp
  src/StaticAnalysis.cpp
  src/CableSolver.cpp
  src/Simulation.cpp
  src/Verdict.cpp
  src/FormFinding.cpp
  src/SelfStressSweep.cpp
  src/TensegrityTemplate.cpp
  src/DocumentPhysics.cpp
  src/Diagnosis.cpp
  src/SuggestHooks.cpp
  src/PhysicsRunner.cpp
  include/physics/DocumentPhysics.h
  include/physics/Diagnosis.h
  include/physics/SuggestHooks.h
  include/physics/PhysicsRunner.h
)
target_include_directories(physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# SuiteSparseQR (Debian's libsuitesparse-dev, 5.12: no CMake config or pkg-config file): the sparse
# rank-revealing QR of the equilibrium matrix (docs/PHYSICS.md, "Rank").
find_path(SUITESPARSE_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse REQUIRED)
find_library(SPQR_LIBRARY spqr REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(physics SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(physics PUBLIC model Eigen3::Eigen
  PRIVATE PkgConfig::BULLET ${SPQR_LIBRARY} ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
# Bullet's headers warn under -Wall -Wextra: treat them as system headers.
target_include_directories(physics SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
stringsculpt_warnings(physics)
