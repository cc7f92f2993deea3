stringsculpt_add_test(tst_app_cli app SOURCES tst_cli.cpp LIBS Qt6::Gui)
add_dependencies(tst_app_cli stringsculpt-cli)
stringsculpt_add_test(tst_app_mainwindow app SOURCES tst_mainwindow.cpp LIBS stringsculpt_app)
add_dependencies(tst_app_mainwindow stringsculpt)
