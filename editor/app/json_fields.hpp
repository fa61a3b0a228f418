#pragma once
// Numeric drag fields, checkboxes and text fields for the leaves of a JSON value of the
// document, each change one JSON Patch operation through the editor's command layer (a drag is
// one undo step). The inspector uses it for entities (transform, light, overrides) and cameras.
#include <string>

#include "editor.hpp"

namespace eclat::editor {

// `value` is a copy of the document's value at `pointer` (an edit changes the document while the
// fields are drawn). Keys in `skip` (at the top level) are not shown.
void edit_json_fields(Editor& editor, const DocJson& value, const std::string& pointer,
                      const std::vector<std::string>& skip = {});

// A field of one number / numeric vector at `pointer`, whether or not the document has it yet:
// `present` false writes it with "add" (its parent object must exist). True when it changed.
bool edit_number(Editor& editor, const char* label, const std::string& pointer, double& value, bool present, double speed,
                 double min = 0, double max = 0);
bool edit_vector(Editor& editor, const char* label, const std::string& pointer, std::vector<double>& value, bool present,
                 double speed);

// Floats from colour pickers and the like, rounded so that the file gets 0.25, not 0.25000000372.
double tidy(double value);

}  // namespace eclat::editor
