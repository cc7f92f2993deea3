stringsculpt_add_test(tst_views_viewport views SOURCES tst_viewport.cpp LIBS views ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS tst_views_viewport MODULES ${VTK_LIBRARIES})
stringsculpt_add_test(tst_views_document_scene views SOURCES tst_document_scene.cpp LIBS views)
stringsculpt_add_test(tst_views_mesh_part views SOURCES tst_mesh_part_view.cpp LIBS views ${VTK_LIBRARIES}) # reads the cached vtkPolyData
vtk_module_autoinit(TARGETS tst_views_mesh_part MODULES ${VTK_LIBRARIES})
stringsculpt_add_test(tst_views_orbit views SOURCES tst_orbit.cpp LIBS views)
stringsculpt_add_test(tst_views_representations views SOURCES tst_representations.cpp LIBS views)
