#pragma once
// Parsers for the entries of a pipeline file (one resource, program or pass) and the JSON
// helpers they share with the file-level reader. Internal to engine/graph; passes are
// parsed in pass_graph_pass.cpp, everything else in pass_graph_items.cpp.
#include <initializer_list>
#include <string>
#include <vector>

#include "core/json.hpp"
#include "graph/pass_graph.hpp"

namespace eclat::graph_detail {

// Declares an object's whole schema up front, so a misspelt key is reported as such rather than
// as the "missing required key" it causes.
void expect_keys(JsonObject& obj, std::initializer_list<const char*> keys);
// A value that must be an object whose keys are names (resources, programs).
const Json& object_value(JsonObject& obj, const std::string& key);
// An optional array of non-empty names; appends one location per entry to `where`.
std::vector<std::string> name_list(JsonObject& obj, const std::string& key, std::vector<SourceLocation>& where);

// Letters, digits and '_', not starting with a digit (define names, sampler names).
bool is_identifier(const std::string& name);

ResourceDesc parse_resource(const JsonDocument& doc, const std::string& name, const Json& value, const std::string& pointer);
ProgramDesc parse_program(const JsonDocument& doc, const std::string& name, const Json& value, const std::string& pointer);
PassDesc parse_pass(const JsonDocument& doc, const Json& value, const std::string& pointer);

}  // namespace eclat::graph_detail
