# input: device-independent 3D cursors. Tracked devices (OptiTrack over NatNet/UDP, WiiMote and
# 3Dconnexion SpaceMouse over HID) and the mouse feed one CursorHub; simulators, record/replay.
# hidapi stays PRIVATE: its types never appear in the public headers (HidTransport hides them);
# so does libspnav (spacenavd's client library, Debian libspnav-dev: a static library that needs
# X11), optional: without it the SpaceMouse is read over hidraw only.
add_library(input STATIC
  include/input/CursorState.h
  include/input/CursorCalibration.h
  include/input/CursorSource.h
  include/input/CursorHub.h
  include/input/CursorRecording.h
  include/input/MarkerPose.h
  include/input/NatNetTypes.h
  include/input/NatNetCodec.h
  include/input/NatNetClient.h
  include/input/NatNetCursorSource.h
  include/input/NatNetSimScript.h
  include/input/NatNetSimulator.h
  include/input/HidTransport.h
  include/input/WiiMoteProtocol.h
  include/input/WiiMoteDevice.h
  include/input/SpaceMouse.h
  include/input/SpaceNav.h
  include/input/HeadTracking.h
  include/input/Gestures.h
  src/ByteIo.h
  src/CursorCalibration.cpp
  src/CursorSource.cpp
  src/CursorHub.cpp
  src/CursorRecording.cpp
  src/MarkerPose.cpp
  src/Gestures.cpp
  src/NatNetDecoder.cpp
  src/NatNetEncoder.cpp
  src/NatNetClient.cpp
  src/NatNetCursorSource.cpp
  src/NatNetSimScript.cpp
  src/NatNetSimulator.cpp
  src/HidapiTransport.cpp
  src/ScriptedHidTransport.cpp
  src/WiiMoteProtocol.cpp
  src/WiiMoteDevice.cpp
  src/SpaceMouse.cpp
  src/SpaceNav.cpp
  src/HeadTracking.cpp
)
target_include_directories(input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(input PUBLIC Qt6::Core Qt6::Network Eigen3::Eigen
                            PRIVATE PkgConfig::HIDAPI)
stringsculpt_warnings(input)
pkg_check_modules(SPNAV IMPORTED_TARGET spnav)
find_package(X11)
if(SPNAV_FOUND AND X11_FOUND)
  target_compile_definitions(input PRIVATE STRINGSCULPT_HAVE_SPNAV)
  target_link_libraries(input PRIVATE PkgConfig::SPNAV X11::X11 m)
else()
  message(STATUS "libspnav not found: the SpaceMouse is read over hidraw only (apt install libspnav-dev)")
endif()
