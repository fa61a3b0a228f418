#pragma once
// The editor's panels, one file each, drawn every frame at the rectangles of layout.hpp. They
// read the document, the world and the renderer, and change the document only through
// Editor::edit / Editor::command (the command layer: undoable, the same path as --script).
#include "editor.hpp"

namespace eclat::editor {

void draw_panels(Editor& editor, const InputState& input);

void draw_hierarchy_panel(Editor& editor);
void draw_inspector_panel(Editor& editor);
void draw_viewport_panel(Editor& editor, const InputState& input);
void draw_pass_graph_panel(Editor& editor);
void draw_error_panel(Editor& editor);
void draw_asset_panel(Editor& editor);

// A fixed panel window at `rect` (no move, no resize: the layout is the editor's).
bool begin_panel(const char* title, const PanelRect& rect, int extra_flags = 0);

}  // namespace eclat::editor
