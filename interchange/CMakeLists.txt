# interchange: mesh files in and out — export of a whole document (OBJ/MTL, STL, PLY, 3DS, X3D
# through Assimp; glTF 2 binary through tinygltf; STEP through OpenCASCADE; 3MF through lib3mf) and
# the mesh reader with its closedness check (the project's own parsers for OBJ, STL, PLY, OFF, 3DS,
# glTF over tinygltf, COLLADA and X3D; STEP/IGES through OpenCASCADE; Assimp only when asked for
# the formats off the list). Depends on model publicly, on the rest privately: their types never
# appear in include/interchange/.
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
  src/ExportTarget.h
  src/ExportTarget.cpp
  src/MeshCheck.cpp
  src/MeshReader.cpp
  src/IsolatedRead.h
  src/IsolatedRead.cpp
  src/ObjReader.h
  src/ObjReader.cpp
  src/PlyReader.h
  src/PlyReader.cpp
  src/StlReader.h
  src/StlReader.cpp
  src/OffReader.h
  src/OffReader.cpp
  src/ThreeDsReader.h
  src/ThreeDsReader.cpp
  src/ColladaReader.h
  src/ColladaReader.cpp
  src/X3dReader.h
  src/X3dReader.cpp
  src/GltfReader.h
  src/GltfReader.cpp
)
target_include_directories(interchange PUBLIC include PRIVATE src)
# tinygltf BEFORE Assimp, on purpose: Assimp links libdraco, which carries its own, different
# build of tinygltf with the same (weak, interposable) symbols. Whichever library comes first in
# a program's NEEDED list wins them, and libtinygltf's own code bound to Draco's copies freed what
# it had not allocated (glTF reads aborted: "free(): invalid pointer"). tst_interchange_reader's
# glTF tests fail if the order is turned round.
find_package(TinyGLTF REQUIRED CONFIG)
set_target_properties(TinyGLTF::TinyGLTF PROPERTIES IMPORTED_GLOBAL TRUE)
target_link_libraries(interchange PUBLIC model PRIVATE TinyGLTF::TinyGLTF assimp::assimp)
stringsculpt_warnings(interchange)

# STEP export and STEP/IGES import (issue #18, StepWriter.cpp, StepReader.cpp) through OpenCASCADE
# 7.6 (Debian libocct-*-dev), PRIVATE: OCCT headers are included only by those two files, its types
# never leave them. One GLOBAL imported target with just the toolkits used (full paths), so the
# static interchange passes it on and the interchange tests can read STEP back with OCCT too.
find_package(OpenCASCADE REQUIRED CONFIG) # 7.6 (its version file wants an exact match)
set(STRINGSCULPT_OCCT_TOOLKITS
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool TKOffset
  TKShHealing TKMesh TKXSBase TKSTEPBase TKSTEP TKIGES TKCDF TKLCAF TKCAF TKXCAF TKXDESTEP)
set(STRINGSCULPT_OCCT_LIBRARIES "")
foreach(toolkit IN LISTS STRINGSCULPT_OCCT_TOOLKITS)
  list(APPEND STRINGSCULPT_OCCT_LIBRARIES "${OpenCASCADE_LIBRARY_DIR}/lib${toolkit}.so")
endforeach()
add_library(stringsculpt_occt INTERFACE IMPORTED GLOBAL)
target_include_directories(stringsculpt_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(stringsculpt_occt INTERFACE ${STRINGSCULPT_OCCT_LIBRARIES})
target_sources(interchange PRIVATE src/StepWriter.h src/StepWriter.cpp src/StepReader.h
  src/StepReader.cpp)
target_link_libraries(interchange PRIVATE stringsculpt_occt)

# 3MF export (issue #18, ThreeMfWriter.cpp) through lib3mf 1.8 (Debian lib3mf-dev), PRIVATE: its
# types never leave ThreeMfWriter.cpp. Found by hand: its pkg-config file also asks for -lzip, and
# Debian's lib3mf-dev brings no libzip.so link (lib3MF.so links libzip itself).
find_path(LIB3MF_INCLUDE_DIR Model/COM/NMR_DLLInterfaces.h PATH_SUFFIXES lib3mf REQUIRED)
find_library(LIB3MF_LIBRARY NAMES 3MF lib3MF REQUIRED)
add_library(stringsculpt_lib3mf INTERFACE IMPORTED GLOBAL) # GLOBAL: static interchange passes it on
target_include_directories(stringsculpt_lib3mf SYSTEM INTERFACE ${LIB3MF_INCLUDE_DIR})
target_link_libraries(stringsculpt_lib3mf INTERFACE ${LIB3MF_LIBRARY})
target_sources(interchange PRIVATE src/ThreeMfWriter.h src/ThreeMfWriter.cpp)
target_link_libraries(interchange PRIVATE stringsculpt_lib3mf)

# glb export (issue #19, GlbWriter.cpp) and glTF import (issue #20, GltfReader.cpp: Assimp's glTF
# importer crashed under fuzz_mesh) through tinygltf 2.7 (Debian libtinygltf-dev, a shared
# library), PRIVATE: its types never leave those two files. GLOBAL so that the interchange tests can
# read the files back with it.
target_sources(interchange PRIVATE src/GlbWriter.h src/GlbWriter.cpp)
