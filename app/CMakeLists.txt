# app: the application library (main window, actions) and two thin executables.
# Tests link the library, so they exercise the real code.
# The command line lives in its own libraries (app/cli/CMakeLists.txt): stringsculpt_cli (headless:
# no Widgets, no VTK) and stringsculpt_cli_views (render, buildsheet; the build sheet writer and the
# mesh import the editor's dialogs share).
add_subdirectory(cli)
add_library(stringsculpt_app STATIC
  include/app/MainWindow.h
  include/app/EditorSession.h
  src/EditorSession.cpp
  src/DeviceServices.h
  src/DeviceServices.cpp
  src/HeadTrackedView.h
  src/HeadTrackedView.cpp
  src/Edits.h
  src/Edits.cpp
  src/StartPanel.h
  src/StartPanel.cpp
  src/ClassroomMode.h
  src/ClassroomMode.cpp
  src/ReplayBar.h
  src/ReplayBar.cpp
  actions/FileActions.h
  actions/FileActions.cpp
  actions/EditActions.h
  actions/EditActions.cpp
  actions/ViewActions.h
  actions/ViewActions.cpp
  actions/HelpActions.h
  actions/HelpActions.cpp
  docks/WheelGuard.h
  docks/WheelGuard.cpp
  include/app/GuiMain.h
  include/app/Version.h
  src/MainWindow.cpp
  src/DocumentFiles.h
  src/DocumentFiles.cpp
  src/BuildSheetDialog.h
  src/BuildSheetDialog.cpp
  src/PreferencesDialog.h
  src/PreferencesDialog.cpp
  src/Docks.h
  src/Docks.cpp
  src/ExportImageDialog.h
  src/ImportMeshDialog.h
  src/ImportMeshDialog.cpp
  src/ExportImageDialog.cpp
  docks/OutlinerDock.h
  docks/OutlinerDock.cpp
  docks/PropertiesDock.h
  docks/PropertiesDock.cpp
  docks/PatternDiagram.h
  docks/PatternDiagram.cpp
  docks/PatternEditorDock.h
  docks/PatternEditorDock.cpp
  docks/DevicesDock.h
  docks/DevicesDock.cpp
  docks/PhysicsDock.h
  docks/PhysicsDock.cpp
  docks/SelfStressPlot.h
  docks/SelfStressPlot.cpp
  docks/ShapeLibraryDock.h
  docks/ShapeLibraryDock.cpp
  tools/Tool.h
  tools/ToolSupport.h
  tools/ToolSupport.cpp
  tools/ToolManager.h
  tools/ToolManager.cpp
  tools/SelectorTool.h
  tools/SelectorTool.cpp
  tools/PaintTool.h
  tools/PaintTool.cpp
  tools/TongsTool.h
  tools/TongsTool.cpp
  tools/RotationTool.h
  tools/RotationTool.cpp
  tools/EraserTool.h
  tools/EraserTool.cpp
  tools/HookTool.h
  tools/HookTool.cpp
  tools/CursorToolDriver.h
  tools/CursorToolDriver.cpp
  src/GuiMain.cpp
  src/ExportDialog.h
  src/TensegrityDialog.h
  src/TensegrityDialog.cpp
  actions/PhysicsActions.h
  actions/PhysicsActions.cpp
  actions/TemplateActions.h
  actions/TemplateActions.cpp
  src/ExportDialog.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc
)
target_include_directories(stringsculpt_app PUBLIC include PRIVATE src actions .)
target_compile_definitions(stringsculpt_app PUBLIC STRINGSCULPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(stringsculpt_app PUBLIC stringsculpt_cli_views views physics input interchange
  Qt6::Widgets Qt6::Charts)
stringsculpt_warnings(stringsculpt_app)

add_executable(stringsculpt main.cpp)
target_link_libraries(stringsculpt PRIVATE stringsculpt_app)
stringsculpt_warnings(stringsculpt)
stringsculpt_sanitizer_runtime(stringsculpt)

add_executable(stringsculpt-cli cli_main.cpp)
target_include_directories(stringsculpt-cli PRIVATE include) # app/CliMain.h
target_link_libraries(stringsculpt-cli PRIVATE stringsculpt_cli_views)
stringsculpt_warnings(stringsculpt-cli)
stringsculpt_sanitizer_runtime(stringsculpt-cli)
