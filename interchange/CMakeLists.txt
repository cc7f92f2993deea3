# interchange: mesh files in and out — export of a whole document (OBJ/MTL, STL, PLY, glTF 2 binary,
# 3DS, X3D) and the mesh reader with its closedness check, both through Assimp. Depends on model
# publicly and on Assimp privately: Assimp types never appear in include/interchange/.
find_package(assimp 5.2 REQUIRED)

add_library(interchange STATIC
  include/interchange/ExportFormats.h
  include/interchange/ExportMeshes.h
  include/interchange/Export.h
  include/interchange/MeshCheck.h
  include/interchange/MeshReader.h
  src/ExportFormats.cpp
  src/ExportMeshes.cpp
  src/Export.cpp
  src/MeshCheck.cpp
  src/MeshReader.cpp
)
target_include_directories(interchange PUBLIC include PRIVATE src)
target_link_libraries(interchange PUBLIC model PRIVATE assimp::assimp)
stringsculpt_warnings(interchange)
