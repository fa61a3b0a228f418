// Phases 1 and 2: names, then bindings. They look at disabled passes too, so a pass that is
// switched off today is still valid when someone switches it on. Phase 6 (check_light_passes)
// looks at the passes that run.
#include <algorithm>

#include "core/suggest.hpp"
#include "graph/graph_phases.hpp"
#include "graph/graph_text.hpp"
#include "graph/pass_types.hpp"
#include "graph/view_mode.hpp"

namespace eclat::graph_detail {

namespace {

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) { throw Error(where, message); }

std::vector<std::string> declared_names(const PassGraph& desc, bool with_output) {
    std::vector<std::string> names;
    for (const auto& r : desc.resources) names.push_back(r.name);
    if (with_output) names.emplace_back(kOutputResource);
    return names;
}

// Code-built descriptions may leave locations out; errors then just lack a place.
const SourceLocation& location(const std::vector<SourceLocation>& where, std::size_t k) {
    static const SourceLocation nowhere;
    return k < where.size() ? where[k] : nowhere;
}

// One bound resource of a pass, for the checks that treat all slots alike. It points into the
// PassDesc and builds its texts only for messages: compile() walks every slot twice.
struct Slot {
    enum class Kind { read, color, depth };
    const std::string* name;
    Kind kind;
    std::size_t index;  // within read or color
    const SourceLocation* where;

    const std::string& resource() const { return *name; }
    bool is_write() const { return kind != Kind::read; }
    // "read[1]", "color[0]", "depth"
    std::string label() const {
        if (kind == Kind::depth) return "depth";
        return (kind == Kind::read ? "read[" : "color[") + std::to_string(index) + "]";
    }
    FormatClass accepted(const PassType& type) const {
        return kind == Kind::read ? type.read_formats : kind == Kind::color ? type.color_formats : type.depth_formats;
    }
    // What the slot accepts: "reads of a 'blit' pass take color formats".
    std::string rule(const PassDesc& pass, const PassType& type) const {
        const char* slot = kind == Kind::read ? "reads" : kind == Kind::color ? "color slots" : "the depth slot";
        return std::string(slot) + " of a '" + pass.type + "' pass " + (kind == Kind::depth ? "takes " : "take ") +
               std::string(format_class_name(accepted(type)));
    }
};

std::vector<Slot> slots_of(const PassDesc& pass) {
    std::vector<Slot> slots;
    slots.reserve(pass.read.size() + pass.color.size() + 1);
    for (std::size_t k = 0; k < pass.read.size(); ++k)
        slots.push_back({&pass.read[k], Slot::Kind::read, k, &location(pass.where.read, k)});
    for (std::size_t k = 0; k < pass.color.size(); ++k)
        slots.push_back({&pass.color[k], Slot::Kind::color, k, &location(pass.where.color, k)});
    if (!pass.depth.empty()) slots.push_back({&pass.depth, Slot::Kind::depth, 0, &pass.where.depth});
    return slots;
}

Format format_of(const PassGraph& desc, int resource) {
    return resource == output_index(desc) ? kOutputFormat : desc.resources[resource].format;
}

void check_program(const PassGraph& desc, const PassDesc& pass, const PassType& type) {
    if (type.needs_program && pass.program.empty())
        fail(pass.where.pass, "pass " + quoted(pass.name) + " (type '" + pass.type + "') needs a 'program'");
    if (!type.needs_program && !pass.program.empty()) fail(pass.where.program, "a '" + pass.type + "' pass takes no 'program'");
    if (!pass.program.empty() && !desc.find_program(pass.program)) {
        std::vector<std::string> names;
        for (const auto& p : desc.programs) names.push_back(p.name);
        fail(pass.where.program,
             "pass " + quoted(pass.name) + " uses unknown program " + quoted(pass.program) + did_you_mean(pass.program, names));
    }
}

void check_slot_names(const PassGraph& desc, const PassDesc& pass) {
    for (const Slot& slot : slots_of(pass)) {
        if (!slot.is_write() && slot.resource() == kOutputResource)
            fail(*slot.where, "pass " + quoted(pass.name) + " reads '$output', the final image, which passes can only write");
        if (resource_index(desc, slot.resource()) >= 0) continue;
        std::string verb = slot.is_write() ? "writes" : "reads";
        fail(*slot.where, "pass " + quoted(pass.name) + " " + verb + " unknown resource " + quoted(slot.resource()) +
                              did_you_mean(slot.resource(), declared_names(desc, slot.is_write())));
    }
}

// "exactly 1", "at most 8", "1 to 8": how many of something a pass type takes.
std::string count_rule(int min, int max) {
    if (min == max) return "exactly " + std::to_string(min);
    if (min == 0) return "at most " + std::to_string(max);
    return std::to_string(min) + " to " + std::to_string(max);
}

std::string plural(std::size_t n, const std::string& noun) { return noun + (n == 1 ? "" : "s"); }

void check_slot_counts(const PassDesc& pass, const PassType& type) {
    std::string kind = "a '" + pass.type + "' pass";
    const std::size_t reads = pass.read.size(), colors = pass.color.size();
    if (!pass.read.empty() && type.max_reads == 0) fail(location(pass.where.read, 0), kind + " takes no 'read'");
    if (reads > static_cast<std::size_t>(type.max_reads) || reads < static_cast<std::size_t>(type.min_reads))
        fail(reads > 0 ? location(pass.where.read, std::min<std::size_t>(reads - 1, type.max_reads)) : pass.where.pass,
             kind + " reads " + count_rule(type.min_reads, type.max_reads) + " " +
                 plural(static_cast<std::size_t>(type.max_reads), "resource") + ", found " + std::to_string(reads));
    if (colors > static_cast<std::size_t>(type.max_color) || colors < static_cast<std::size_t>(type.min_color))
        fail(colors > static_cast<std::size_t>(type.max_color) ? location(pass.where.color, type.max_color) : pass.where.pass,
             kind + " takes " + count_rule(type.min_color, type.max_color) + " " +
                 plural(static_cast<std::size_t>(type.max_color), "color attachment") + ", found " + std::to_string(colors));
    if (!pass.depth.empty() && !type.has_depth_slot) fail(pass.where.depth, kind + " has no depth slot");
    if (pass.color.empty() && pass.depth.empty())
        fail(pass.where.pass, "pass " + quoted(pass.name) + " writes nothing: give it 'color' or 'depth'");
    if (pass.clear_color && pass.color.empty())
        fail(pass.where.clear_color, "pass " + quoted(pass.name) + " clears color but has no color attachment");
    if (pass.clear_depth && pass.depth.empty())
        fail(pass.where.clear_depth, "pass " + quoted(pass.name) + " clears depth but has no depth attachment");
}

// Sampling a texture while rendering into it is undefined in GL, and reading one twice is a
// typo; both are refused rather than guessed at. Writing one resource through two slots is the
// only way to get two unordered writers of one version (writes in different passes are ordered
// by declaration: each makes a new version), so it is refused too.
void check_slot_overlap(const PassDesc& pass, const std::vector<Slot>& slots) {
    for (std::size_t j = 0; j < slots.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            if (slots[i].resource() != slots[j].resource()) continue;
            const Slot& read = slots[i].is_write() ? slots[j] : slots[i];
            const Slot& write = slots[i].is_write() ? slots[i] : slots[j];
            if (slots[i].is_write() != slots[j].is_write())
                fail(*read.where, "pass " + quoted(pass.name) + " reads " + quoted(read.resource()) + " while writing it (" +
                                      write.label() + "); render into another resource instead");
            if (slots[i].is_write())
                fail(*slots[j].where, "unordered writers: pass " + quoted(pass.name) + " writes " + quoted(slots[j].resource()) +
                                          " through " + slots[i].label() + " and " + slots[j].label() +
                                          ", two writes of one version with no order between them");
            fail(*slots[j].where, "pass " + quoted(pass.name) + " binds " + quoted(slots[j].resource()) + " twice (" +
                                      slots[i].label() + " and " + slots[j].label() + ")");
        }
    }
}

void check_slot_formats(const PassGraph& desc, const PassDesc& pass, const PassType& type, const std::vector<Slot>& slots) {
    int first_attachment = -1;
    for (const Slot& slot : slots) {
        int resource = resource_index(desc, slot.resource());
        Format format = format_of(desc, resource);
        if (!accepts(slot.accepted(type), format))
            fail(*slot.where, "format mismatch: pass " + quoted(pass.name) + " binds " + quoted(slot.resource()) + " (" +
                                  std::string(format_name(format)) + ") as " + slot.label() + ", but " + slot.rule(pass, type));
        if (!slot.is_write()) continue;
        if (first_attachment < 0) {
            first_attachment = resource;
        } else if (size_class(desc, resource) != size_class(desc, first_attachment)) {
            fail(*slot.where, "pass " + quoted(pass.name) + " attaches " + quoted(slot.resource()) + " (" +
                                  size_class(desc, resource) + ") with " + quoted(resource_name(desc, first_attachment)) + " (" +
                                  size_class(desc, first_attachment) + "); attachments of a pass must be the same size");
        }
    }
}

// "views" lists view modes (--view) by name; a typo would make the pass never run.
void check_pass_views(const PassDesc& pass) {
    for (std::size_t i = 0; i < pass.only_in_views.size(); ++i)
        if (!parse_view_mode(pass.only_in_views[i]))
            fail(location(pass.where.views, i), "pass " + quoted(pass.name) + ": unknown view " + quoted(pass.only_in_views[i]) +
                                                    did_you_mean(pass.only_in_views[i], view_mode_names()));
}

// $output is the window's (or the headless target's) default framebuffer, not a texture: it has
// no depth buffer, and no framebuffer can hold it together with textures.
void check_output_attachment(const PassDesc& pass) {
    auto output = std::find(pass.color.begin(), pass.color.end(), kOutputResource);
    if (output == pass.color.end()) return;
    if (!pass.depth.empty() && !pass.direct_output)
        fail(pass.where.depth, "pass " + quoted(pass.name) +
                                   " writes $output, which has no depth buffer; draw into a resource and copy it to "
                                   "$output in a fullscreen pass");
    if (pass.color.size() > 1) {
        const std::string& other = pass.color[output == pass.color.begin() ? 1 : 0];
        fail(location(pass.where.color, static_cast<std::size_t>(output - pass.color.begin())),
             "pass " + quoted(pass.name) + " writes $output together with " + quoted(other) +
                 "; $output is the final image, not a texture, so it must be a pass's only attachment: draw into "
                 "resources and copy one to $output in a fullscreen pass");
    }
}

// A pass with "view": "light:N" renders a shadow map, which is its depth attachment.
void check_light_view(const PassDesc& pass) {
    if (pass.view.kind == ViewRef::Kind::light && pass.depth.empty())
        fail(pass.where.pass,
             "pass " + quoted(pass.name) + " renders from a light (a shadow map) but has no \"depth\" attachment to render into");
}

}  // namespace

int output_index(const PassGraph& desc) { return static_cast<int>(desc.resources.size()); }

int resource_index(const PassGraph& desc, std::string_view name) {
    if (name == kOutputResource) return output_index(desc);
    for (std::size_t i = 0; i < desc.resources.size(); ++i)
        if (desc.resources[i].name == name) return static_cast<int>(i);
    return -1;
}

const std::string& resource_name(const PassGraph& desc, int resource) {
    static const std::string output(kOutputResource);
    return resource == output_index(desc) ? output : desc.resources[resource].name;
}

bool is_imported(const PassGraph& desc, int resource) {
    return resource != output_index(desc) && desc.resources[resource].imported;
}

void check_names(const PassGraph& desc) {
    for (std::size_t i = 0; i < desc.passes.size(); ++i) {
        const PassDesc& pass = desc.passes[i];
        if (pass.name.empty()) fail(pass.where.pass, "a pass needs a non-empty 'name'");
        for (std::size_t j = 0; j < i; ++j)
            if (desc.passes[j].name == pass.name)
                fail(pass.where.name, "duplicate pass name " + quoted(pass.name) + " (first declared at " +
                                          short_location(desc.passes[j].where.name) + ")");
        const PassType* type = find_pass_type(pass.type);
        if (!type)
            fail(pass.where.type, "pass " + quoted(pass.name) + " has unknown type " + quoted(pass.type) +
                                      did_you_mean(pass.type, pass_type_names()));
        check_program(desc, pass, *type);
        check_slot_names(desc, pass);
        check_pass_views(pass);
    }
    for (std::size_t i = 0; i < desc.views.size(); ++i)
        if (!parse_view_mode(desc.views[i]))
            fail(location(desc.views_where, i),
                 "unknown view " + quoted(desc.views[i]) + did_you_mean(desc.views[i], view_mode_names()));
    check_relative_sizes(desc);
    if (!desc.linear_output.empty() && (desc.linear_output == kOutputResource || !desc.find_resource(desc.linear_output)))
        fail(desc.linear_output_where, "linearOutput names unknown resource " + quoted(desc.linear_output) +
                                           did_you_mean(desc.linear_output, declared_names(desc, false)));
}

void check_bindings(const PassGraph& desc) {
    for (const PassDesc& pass : desc.passes) {
        const PassType& type = *find_pass_type(pass.type);
        std::vector<Slot> slots = slots_of(pass);
        check_slot_counts(pass, type);
        check_slot_overlap(pass, slots);
        check_slot_formats(desc, pass, type, slots);
        check_output_attachment(pass);
        check_light_view(pass);
    }
    if (const ResourceDesc* linear = desc.find_resource(desc.linear_output); linear && is_depth(linear->format))
        fail(desc.linear_output_where, "linearOutput " + quoted(linear->name) + " has depth format " +
                                           std::string(format_name(linear->format)) + "; it must hold a color image");
}

void check_light_passes(const PassGraph& desc, const std::vector<int>& order) {
    const PassDesc* first = nullptr;
    for (int index : order) {
        const PassDesc& pass = desc.passes[static_cast<std::size_t>(index)];
        if (pass.view.kind != ViewRef::Kind::light) continue;
        if (first)
            fail(pass.where.pass, "pass " + quoted(pass.name) + ": a pipeline has one shadow-map pass for now, and " +
                                      quoted(first->name) + " already renders from a light");
        first = &pass;
    }
}

}  // namespace eclat::graph_detail
