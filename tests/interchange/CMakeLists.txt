# interchange: export read back by VTK (not Assimp; STEP by OpenCASCADE's reader), the mesh reader,
# the CLI commands.
stringsculpt_add_test(tst_interchange_export interchange SOURCES tst_export.cpp
  LIBS interchange VTK::IOGeometry VTK::IOPLY VTK::IOImport VTK::RenderingOpenGL2 VTK::CommonDataModel)
stringsculpt_add_test(tst_interchange_reader interchange SOURCES tst_reader.cpp LIBS interchange)
# The project's own COLLADA and X3D readers (issue #20: in place of Assimp's importers).
stringsculpt_add_test(tst_interchange_collada interchange SOURCES tst_collada.cpp LIBS interchange)
stringsculpt_add_test(tst_interchange_x3d interchange SOURCES tst_x3d.cpp LIBS interchange)
foreach(t tst_interchange_collada tst_interchange_x3d) # they test the parsers too (src/*Reader.h)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/interchange/src)
endforeach()
stringsculpt_add_test(tst_interchange_cli interchange SOURCES tst_interchange_cli.cpp LIBS Qt6::Core)
add_dependencies(tst_interchange_cli stringsculpt-cli)
vtk_module_autoinit(TARGETS tst_interchange_export MODULES VTK::RenderingOpenGL2 VTK::IOGeometry VTK::IOPLY VTK::IOImport)
# 3MF (issue #18, H3): the export read back with lib3mf's reader; also runs `stringsculpt-cli export`.
stringsculpt_add_test(tst_interchange_threemf interchange SOURCES tst_threemf.cpp
  LIBS interchange stringsculpt_lib3mf)
add_dependencies(tst_interchange_threemf stringsculpt-cli)
# STEP (issue #18, H2): the export read back and the import's test shapes written with OpenCASCADE
# (linked privately here, as in interchange); also runs `stringsculpt-cli export --format step`.
stringsculpt_add_test(tst_interchange_step interchange SOURCES tst_step.cpp
  LIBS interchange stringsculpt_occt)
add_dependencies(tst_interchange_step stringsculpt-cli)
target_include_directories(tst_interchange_step PRIVATE ${PROJECT_SOURCE_DIR}/tests/sweep)
# glb through tinygltf (issue #19, part X): the export read back with Assimp's importer and with
# tinygltf's loader (both linked privately here; TinyGLTF::TinyGLTF is GLOBAL, see interchange/).
find_package(assimp 5.2 REQUIRED)
stringsculpt_add_test(tst_interchange_glb interchange SOURCES tst_glb.cpp
  LIBS interchange assimp::assimp TinyGLTF::TinyGLTF)
