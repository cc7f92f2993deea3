# model: the sculpture document — data, undoable commands, stringing patterns, the .sculpt file
# format, the outliner item model and derived-geometry cache. Qt Core + Gui (QUndoStack, QColor) and
# sweep only: no Qt Widgets, no VTK.
add_library(model STATIC
  include/model/Ids.h
  include/model/Types.h
  include/model/Patterns.h
  include/model/PatternFormula.h
  include/model/PatternLibrary.h
  include/model/Document.h
  include/model/DocumentItemModel.h
  include/model/Validation.h
  include/model/SculptFile.h
  include/model/SculptSummary.h
  include/model/BuildSheet.h
  include/model/UndoMacro.h
  include/model/commands/ValueCommand.h
  include/model/Gesture.h
  include/model/Euler.h
  include/model/Finishes.h
  include/model/commands/HoopCommands.h
  include/model/commands/ImportMeshPartCommand.h
  include/model/commands/RemoveHoopCommand.h
  include/model/commands/SectorCommands.h
  include/model/commands/StringingCommands.h
  include/model/commands/HookCommands.h
  include/model/commands/SceneCommands.h
  include/model/commands/FinishCommands.h
  src/DerivedCache.h
  src/JsonObjectReader.h
  src/SculptFileNames.h
  src/Types.cpp
  src/Patterns.cpp
  src/PatternFormula.cpp
  src/PatternLibrary.cpp
  src/PatternJson.h
  src/PatternJson.cpp
  src/Document.cpp
  src/DocumentGeometry.cpp
  src/DocumentItemModel.cpp
  src/Validation.cpp
  src/JsonObjectReader.cpp
  src/SculptFileReader.cpp
  src/SculptFileWriter.cpp
  src/SculptSummary.cpp
  src/BuildSheet.cpp
  src/Finishes.cpp
  src/commands/HoopCommands.cpp
  src/commands/ImportMeshPartCommand.cpp
  src/commands/RemoveHoopCommand.cpp
  src/commands/SectorCommands.cpp
  src/commands/StringingCommands.cpp
  src/commands/HookCommands.cpp
  src/commands/FinishCommands.cpp
)
target_include_directories(model PUBLIC include PRIVATE src)
target_link_libraries(model PUBLIC sweep Qt6::Core Qt6::Gui)
stringsculpt_warnings(model)
