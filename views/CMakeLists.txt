# views: VTK rendering of the sculpture in Qt 6 widgets (own adapter: VTK renders offscreen and the
# widget shows the frame, since Debian's VTK Qt module is built for Qt 5) and offscreen rendering for the command line.
# VTK types stay inside this folder: public headers only forward-declare them.
add_library(views STATIC
  include/views/CameraPreset.h
  include/views/DocumentScene.h
  include/views/HoopMeshCache.h
  include/views/PickResult.h
  include/views/Selection.h
  include/views/SceneView.h
  include/views/ViewLayout.h
  include/views/ViewportWidget.h
  include/views/OffscreenRenderer.h
  include/views/SurfaceFormat.h
  src/SceneDecorations.h
  src/SceneDecorations.cpp
  src/DocumentScene.cpp
  src/Representation.h
  src/Representation.cpp
  src/Finish.h
  src/Finish.cpp
  src/HoopRepresentation.cpp
  src/StringingRepresentation.cpp
  src/StringLineMapper.h
  src/StringLineMapper.cpp
  src/ShadowRepresentation.cpp
  src/SectorRepresentation.cpp
  src/HookRepresentation.cpp
  src/GizmoRepresentation.cpp
  src/SelectionRepresentation.cpp
  src/HoopMeshCache.cpp
  src/Selection.cpp
  src/SceneView.cpp
  src/ViewLayout.cpp
  src/ViewportWidget.cpp
  src/ViewRenderer.cpp
  src/OffscreenRenderer.cpp
  include/views/RenderQuality.h
  src/RenderPipeline.h
  src/RenderQuality.cpp
  src/SurfaceFormat.cpp
)
target_include_directories(views PUBLIC include PRIVATE src)
# views uses only the model: no view code includes physics/ or input/ (the app wires them).
target_link_libraries(views
  PUBLIC model Qt6::Widgets Qt6::OpenGL
  PRIVATE ${VTK_LIBRARIES})
stringsculpt_warnings(views)
vtk_module_autoinit(TARGETS views MODULES ${VTK_LIBRARIES})
