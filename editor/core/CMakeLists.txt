# The editor's document model: the scene JSON being edited (text + value), JSON Patch edits with
# undo/redo, format-keeping atomic saves, scripts and the command layer. No GL: it links only the
# core layer, so all of it is unit-tested (tests/editor/core/).
file(GLOB editor_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(eclat_editor_core STATIC ${editor_core_sources})
# Headers are included as "editor/core/x.hpp" (the engine's are "core/x.hpp").
target_include_directories(eclat_editor_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(eclat_editor_core PUBLIC eclat_core)
eclat_warnings(eclat_editor_core)
