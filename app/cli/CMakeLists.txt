# The command line, stringsculpt-cli, as two libraries (docs/ARCHITECTURE.md, "The command line"):
# - stringsculpt_cli: the command framework (Command.h: option tables, generated help, ExitCode,
#   loadOrReport), the dispatcher, and every command that needs no window and no VTK. It links
#   neither Qt Widgets nor Qt Charts nor VTK, not even through a dependency (checked below).
# - stringsculpt_cli_views: render and buildsheet (views/ for VTK offscreen rendering; the build
#   sheet writer), and the executable's full command table. The editor links it too, for the build
#   sheet writer its dialog shares.
add_library(stringsculpt_cli STATIC
  Command.h
  Command.cpp
  Dispatcher.h
  Dispatcher.cpp
  ModelCli.h
  ModelCli.cpp
  CheckCli.h
  CheckCli.cpp
  SuggestCli.h
  SuggestCli.cpp
  TensegrityCli.h
  TensegrityCli.cpp
  InterchangeCli.h
  InterchangeCli.cpp
  ImportCli.h
  ImportCli.cpp
  ../src/MeshImport.h
  ../src/MeshImport.cpp
  InputCli.h
  InputCli.cpp
  PatternCli.h
  PatternCli.cpp
  ViewsCommandSpecs.h
  ViewsCommandSpecs.cpp
)
target_include_directories(stringsculpt_cli PUBLIC . PRIVATE ../include ../src)
target_compile_definitions(stringsculpt_cli PRIVATE STRINGSCULPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(stringsculpt_cli PUBLIC model physics input interchange Qt6::Core Qt6::Gui)
stringsculpt_warnings(stringsculpt_cli)

add_library(stringsculpt_cli_views STATIC
  AllCommands.h
  CliMain.cpp
  ../include/app/CliMain.h
  RenderCommand.h
  RenderCommand.cpp
  BuildSheetCli.h
  BuildSheetCli.cpp
  ../src/BuildSheetWriter.h
  ../src/BuildSheetWriter.cpp
  ../src/DrillingTemplate.h
  ../src/DrillingTemplate.cpp
)
target_include_directories(stringsculpt_cli_views PUBLIC . PRIVATE ../include ../src)
target_link_libraries(stringsculpt_cli_views PUBLIC stringsculpt_cli views physics)
stringsculpt_warnings(stringsculpt_cli_views)
# DXF drilling templates (issue #18, app/src/DxfTemplate.cpp) through dxflib (Debian
# libdxflib-dev), PRIVATE: its types stay in DxfTemplate.cpp. GLOBAL, for the tests that read the
# DXF back with dxflib's reader.
find_path(DXFLIB_INCLUDE_DIR dl_dxf.h PATH_SUFFIXES dxflib REQUIRED)
find_library(DXFLIB_LIBRARY NAMES dxflib REQUIRED)
add_library(stringsculpt_dxflib INTERFACE IMPORTED GLOBAL)
target_include_directories(stringsculpt_dxflib SYSTEM INTERFACE ${DXFLIB_INCLUDE_DIR})
target_link_libraries(stringsculpt_dxflib INTERFACE ${DXFLIB_LIBRARY})
target_sources(stringsculpt_cli_views PRIVATE ../src/DxfTemplate.h ../src/DxfTemplate.cpp)
target_link_libraries(stringsculpt_cli_views PRIVATE stringsculpt_dxflib)
# Turntable videos (issue #22, app/src/VideoWriter.cpp) through FFmpeg's libraries (Debian
# libavcodec-dev, libavformat-dev, libswscale-dev, libavutil-dev), PRIVATE: no FFmpeg header leaves
# VideoWriter.cpp. GLOBAL, for the tests that read the video back with libavformat.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale libavutil)
target_sources(stringsculpt_cli_views PRIVATE ../src/VideoWriter.h ../src/VideoWriter.cpp)
target_link_libraries(stringsculpt_cli_views PRIVATE PkgConfig::FFMPEG)

# The headless library's whole link closure, walked here at configure time: a dependency that
# brings Qt Widgets, Qt Charts or VTK fails the configure step with the path that brings it.
function(stringsculpt_cli_forbid_gui root)
  set(seen "")
  set(queue "${root}")
  string(MAKE_C_IDENTIFIER "${root}" rootkey)
  set(via_${rootkey} "${root}")
  while(queue)
    list(POP_FRONT queue target)
    if(target IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${target})
    string(MAKE_C_IDENTIFIER "${target}" key)
    if(target MATCHES "^(Qt6?::(Widgets|Charts|OpenGLWidgets)|VTK::.*|vtk.*)$")
      message(FATAL_ERROR "${root} must not link ${target} (via ${via_${key}})")
    endif()
    if(NOT TARGET ${target})
      continue()
    endif()
    set(deps "")
    get_target_property(type ${target} TYPE)
    get_target_property(imported ${target} IMPORTED)
    if(NOT imported AND NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(deps ${target} LINK_LIBRARIES)
    endif()
    get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
    foreach(dep IN LISTS deps interface)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(dep AND NOT dep MATCHES "NOTFOUND$" AND NOT dep MATCHES "^\\$<")
        string(MAKE_C_IDENTIFIER "${dep}" depkey)
        if(NOT DEFINED via_${depkey})
          set(via_${depkey} "${via_${key}} -> ${dep}")
        endif()
        list(APPEND queue "${dep}")
      endif()
    endforeach()
  endwhile()
endfunction()
stringsculpt_cli_forbid_gui(stringsculpt_cli)
