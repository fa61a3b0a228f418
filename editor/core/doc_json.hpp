#pragma once
// The editor's JSON value type: ordered, so a document's keys keep the file's order and a
// re-serialised value reads as the person who wrote it laid it out.
#include <nlohmann/json.hpp>

namespace eclat::editor {

using DocJson = nlohmann::ordered_json;

}  // namespace eclat::editor
