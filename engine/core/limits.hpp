#pragma once
// Resource limits on untrusted input: one table (name, default, what it bounds, where it is
// checked), each limit checked before the memory it bounds is allocated, with an error that
// names the limit, its value and how to raise it. docs/limits.md holds the same table
// (limits_markdown(), checked by unit.Limits.DocsHoldTheTable).
#include <cstdint>
#include <string>
#include <vector>

namespace eclat {

enum class Limit {
    file_bytes,
    json_depth,
    image_edge,
    image_bytes,
    images,
    accessor_elements,
    vertices,
    indices,
    instances,
    joints,
    morph_targets,
    passes,
    resources,
    render_edge,
    tessellation_level,
};

struct LimitRow {
    Limit limit;
    const char* name;  // the key in a --limits file
    std::uint64_t default_value;
    const char* unit;     // what the number counts
    const char* bounds;   // what it bounds
    const char* checked;  // where it is checked
};

// Every limit, in Limit order.
const std::vector<LimitRow>& limit_table();
const LimitRow& limit_row(Limit limit);

// The value in force (the default unless --limits or set_limit changed it).
std::uint64_t limit(Limit limit);
void set_limit(Limit limit, std::uint64_t value);
void reset_limits();
// The most a limit may be raised to (UINT64_MAX for most): tessellation_level stops at 64, the
// GL_MAX_TESS_GEN_LEVEL every GL 4.x driver supports. load_limits refuses more, with the pointer.
std::uint64_t limit_ceiling(Limit limit);

// "the limit image_edge = 16384 (--limits FILE raises it; docs/limits.md)": the tail of every
// error about a limit, so each names the limit, its value and how to raise it.
std::string limit_text(Limit limit);
// "N <unit>, more than " + limit_text(): for the common "count above limit" message.
std::string over_limit(Limit limit, std::uint64_t actual);

// The table as docs/limits.md shows it (a Markdown table).
std::string limits_markdown();

}  // namespace eclat
