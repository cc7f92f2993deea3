stringsculpt_add_test(tst_views_viewport views SOURCES tst_viewport.cpp LIBS views ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS tst_views_viewport MODULES ${VTK_LIBRARIES})
stringsculpt_add_test(tst_views_document_scene views SOURCES tst_document_scene.cpp LIBS views)
stringsculpt_add_test(tst_views_mesh_part views SOURCES tst_mesh_part_view.cpp LIBS views ${VTK_LIBRARIES}) # reads the cached vtkPolyData
vtk_module_autoinit(TARGETS tst_views_mesh_part MODULES ${VTK_LIBRARIES})
stringsculpt_add_test(tst_views_orbit views SOURCES tst_orbit.cpp LIBS views)
stringsculpt_add_test(tst_views_representations views SOURCES tst_representations.cpp LIBS views)
# Issue #22, materials (V1): a finish changes the rendered colour of a lit hoop as it says.
stringsculpt_add_test(tst_views_finish_render views SOURCES tst_finish_render.cpp LIBS views ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS tst_views_finish_render MODULES ${VTK_LIBRARIES})
# S (string drawing): strings at their true diameter / as coverage, in real renders.
stringsculpt_add_test(tst_views_string_drawing views SOURCES tst_string_drawing.cpp LIBS views)
# Issue #22, render quality (V2): coverage at string edges, the shadow map, views switching.
stringsculpt_add_test(tst_views_render_quality views SOURCES tst_render_quality.cpp LIBS views)
