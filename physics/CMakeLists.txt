# physics: stability of the sculpture (Bullet simulation, static equilibrium with Eigen).
# No sources yet — issue 6 brings them. Bullet types will stay inside this folder.
add_library(physics INTERFACE)
target_link_libraries(physics INTERFACE model)
