# app: the application library (main window, actions, command line) and two thin executables.
# Tests link the library, so they exercise the real code.
add_library(stringsculpt_app STATIC
  include/app/MainWindow.h
  include/app/GuiMain.h
  include/app/CliMain.h
  include/app/Version.h
  src/MainWindow.cpp
  src/GuiMain.cpp
  cli/CliMain.cpp
  cli/RenderCommand.h
  cli/RenderCommand.cpp
  ${PROJECT_SOURCE_DIR}/resources/resources.qrc
)
target_include_directories(stringsculpt_app PUBLIC include PRIVATE cli src)
target_compile_definitions(stringsculpt_app PUBLIC STRINGSCULPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(stringsculpt_app PUBLIC views Qt6::Widgets)
stringsculpt_warnings(stringsculpt_app)

add_executable(stringsculpt main.cpp)
target_link_libraries(stringsculpt PRIVATE stringsculpt_app)
stringsculpt_warnings(stringsculpt)

add_executable(stringsculpt-cli cli_main.cpp)
target_link_libraries(stringsculpt-cli PRIVATE stringsculpt_app)
stringsculpt_warnings(stringsculpt-cli)
