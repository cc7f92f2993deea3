# input: device-independent 3D cursors (OptiTrack/NatNet, WiiMote, SpaceMouse, mouse).
# No sources yet — issue 7 brings them.
add_library(input INTERFACE)
target_link_libraries(input INTERFACE model)
