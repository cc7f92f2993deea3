# model: the sculpture document (temporary interface target until the model sources land).
add_library(model INTERFACE)
target_link_libraries(model INTERFACE sweep Qt6::Core Qt6::Gui)
