# interchange: export read back by VTK (not Assimp), the mesh reader, the CLI commands.
stringsculpt_add_test(tst_interchange_export interchange SOURCES tst_export.cpp
  LIBS interchange VTK::IOGeometry VTK::IOPLY VTK::IOImport VTK::RenderingOpenGL2 VTK::CommonDataModel)
stringsculpt_add_test(tst_interchange_reader interchange SOURCES tst_reader.cpp LIBS interchange)
stringsculpt_add_test(tst_interchange_cli interchange SOURCES tst_interchange_cli.cpp LIBS Qt6::Core)
add_dependencies(tst_interchange_cli stringsculpt-cli)
vtk_module_autoinit(TARGETS tst_interchange_export MODULES VTK::RenderingOpenGL2 VTK::IOGeometry VTK::IOPLY VTK::IOImport)
