#pragma once
// The kinds of pass a pipeline may declare, as one table: each entry says which slots the type
// has and which formats each slot accepts, so the compiler checks bindings without knowing the
// types, and adding a type (blit, debug, ...) is one PassKind, one row in pass_types.cpp and one
// executor under engine/render/passes/.
#include <string>
#include <string_view>
#include <vector>

#include "graph/formats.hpp"
#include "graph/pass_graph.hpp"

namespace eclat {

enum class FormatClass { color, depth, any };

// What the executor dispatches on: compile() resolves each pass's "type" name to its kind, so
// nothing after the compiler compares type names.
enum class PassKind { scene, fullscreen, blit, debug };

bool accepts(FormatClass accepted, Format format);
// "color formats", "depth formats", "any format" — for messages.
std::string_view format_class_name(FormatClass accepted);

struct PassType {
    std::string_view name;
    PassKind kind = PassKind::scene;
    bool needs_program = false;  // draws with a program from "programs"
    bool uses_view = false;      // renders the scene from a camera or a light ("view")
    bool draws_meshes = false;   // submits the scene's meshes, so "draw" and "filter" apply
    int min_color = 0;           // colour attachments required
    int max_color = 0;           // colour attachments allowed
    bool has_depth_slot = false;
    int min_reads = 0;           // sampled inputs required
    int max_reads = 0;           // sampled inputs allowed (0 = the type takes no "read")
    FormatClass color_formats = FormatClass::color;
    FormatClass depth_formats = FormatClass::depth;
    FormatClass read_formats = FormatClass::any;
    RasterState default_state;   // what "state" starts from for this type
    DrawMode default_draw = DrawMode::triangles;  // what "draw" defaults to (types that draw meshes)
};

const PassType* find_pass_type(std::string_view name);
std::vector<std::string> pass_type_names();
// "'scene' and 'debug'": the types that draw meshes, for messages about "draw" and "filter".
std::string mesh_pass_type_names();

}  // namespace eclat
