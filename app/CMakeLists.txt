# app: the application library (main window, actions, command line) and two thin executables.
# Tests link the library, so they exercise the real code.
add_library(stringsculpt_app STATIC
  include/app/MainWindow.h
  include/app/EditorSession.h
  src/EditorSession.cpp
  include/app/GuiMain.h
  include/app/CliMain.h
  include/app/Version.h
  src/MainWindow.cpp
  src/DocumentFiles.h
  src/DocumentFiles.cpp
  src/BuildSheetWriter.h
  src/BuildSheetWriter.cpp
  src/DrillingTemplate.h
  src/DrillingTemplate.cpp
  src/BuildSheetDialog.h
  src/BuildSheetDialog.cpp
  src/PreferencesDialog.h
  src/PreferencesDialog.cpp
  src/Docks.h
  src/Docks.cpp
  src/ExportImageDialog.h
  src/MeshImport.h
  src/MeshImport.cpp
  src/ImportMeshDialog.h
  src/ImportMeshDialog.cpp
  cli/ImportCli.h
  cli/CliArguments.h
  cli/CliArguments.cpp
  cli/ImportCli.cpp
  src/ExportImageDialog.cpp
  docks/OutlinerDock.h
  docks/OutlinerDock.cpp
  docks/PropertiesDock.h
  docks/PropertiesDock.cpp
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
  cli/CliMain.cpp
  cli/RenderCommand.h
  cli/RenderCommand.cpp
  cli/ModelCli.h
  cli/ModelCli.cpp
  cli/CheckCli.h
  cli/CheckCli.cpp
  cli/SuggestCli.h
  cli/SuggestCli.cpp
  cli/TensegrityCli.h
  cli/TensegrityCli.cpp
  cli/BuildSheetCli.h
  cli/BuildSheetCli.cpp
  cli/InputCli.h
  cli/InputCli.cpp
  cli/InterchangeCli.h
  cli/InterchangeCli.cpp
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
target_include_directories(stringsculpt_app PUBLIC include PRIVATE cli src actions .)
target_compile_definitions(stringsculpt_app PUBLIC STRINGSCULPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(stringsculpt_app PUBLIC views physics input interchange Qt6::Widgets Qt6::Charts)
stringsculpt_warnings(stringsculpt_app)

add_executable(stringsculpt main.cpp)
target_link_libraries(stringsculpt PRIVATE stringsculpt_app)
stringsculpt_warnings(stringsculpt)
stringsculpt_sanitizer_runtime(stringsculpt)

add_executable(stringsculpt-cli cli_main.cpp)
target_link_libraries(stringsculpt-cli PRIVATE stringsculpt_app)
stringsculpt_warnings(stringsculpt-cli)
stringsculpt_sanitizer_runtime(stringsculpt-cli)
