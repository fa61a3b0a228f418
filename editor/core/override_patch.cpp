#include "editor/core/override_patch.hpp"

#include "core/error.hpp"
#include "core/json.hpp"

namespace eclat::editor {

namespace {

std::string pointer_below(const std::string& base, const std::vector<std::string>& keys, std::size_t count) {
    std::string pointer = base;
    for (std::size_t i = 0; i < count; ++i) pointer += "/" + pointer_token(keys[i]);
    return pointer;
}

const DocJson* object_at(const DocJson& root, const std::string& base) {
    try {
        const DocJson::json_pointer p(base);
        if (!root.contains(p)) return nullptr;
        const DocJson& v = root.at(p);
        return v.is_object() ? &v : nullptr;
    } catch (const std::exception&) {
        return nullptr;
    }
}

std::string unescape_step(const std::string& step) {
    std::string out;
    for (std::size_t i = 0; i < step.size(); ++i) {
        if (step[i] == '~' && i + 1 < step.size() && (step[i + 1] == '0' || step[i + 1] == '1')) {
            out += step[i + 1] == '1' ? '/' : '~';
            ++i;
        } else {
            out += step[i];
        }
    }
    return out;
}

}  // namespace

std::vector<std::string> node_override_keys(const std::string& node_path) { return {"overrides", "nodes", node_path}; }
std::vector<std::string> material_override_keys(const std::string& material) { return {"overrides", "materials", material}; }

const DocJson* value_at(const DocJson& root, const std::string& base, const std::vector<std::string>& keys) {
    const DocJson* at = object_at(root, base);
    for (const std::string& key : keys) {
        if (!at || !at->is_object()) return nullptr;
        auto it = at->find(key);
        if (it == at->end()) return nullptr;
        at = &*it;
    }
    return at;
}

DocJson set_value_patch(const DocJson& root, const std::string& base, const std::vector<std::string>& keys, DocJson value) {
    const DocJson* at = object_at(root, base);
    if (!at) throw Error(base + ": no object in the document to write " + pointer_below(base, keys, keys.size()) + " into");
    if (keys.empty()) throw Error(base + ": no member to write");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        auto it = at->find(keys[i]);
        const bool last = i + 1 == keys.size();
        const bool descend = it != at->end() && (last || it->is_object());
        if (descend && !last) {
            at = &*it;
            continue;
        }
        // keys[i] is missing (or in the way): one operation writes it with the rest nested inside.
        DocJson nested = std::move(value);
        for (std::size_t k = keys.size() - 1; k > i; --k) nested = DocJson{{keys[k], std::move(nested)}};
        const char* op = it == at->end() ? "add" : "replace";
        return DocJson::array({DocJson{{"op", op}, {"path", pointer_below(base, keys, i + 1)}, {"value", std::move(nested)}}});
    }
    return DocJson::array();  // not reached: the loop returns at the last key
}

DocJson remove_value_patch(const DocJson& root, const std::string& base, const std::vector<std::string>& keys) {
    if (keys.empty() || !value_at(root, base, keys)) return DocJson::array();
    std::size_t k = keys.size() - 1;
    // Climb while the parent would be left empty (it holds only the member being removed).
    while (k > 0) {
        const DocJson* parent = value_at(root, base, std::vector<std::string>(keys.begin(), keys.begin() + static_cast<long>(k)));
        if (!parent || !parent->is_object() || parent->size() != 1) break;
        --k;
    }
    return DocJson::array({DocJson{{"op", "remove"}, {"path", pointer_below(base, keys, k + 1)}}});
}

EntityAddress split_entity_address(const std::string& address) {
    const std::size_t slash = address.find('/');
    if (slash == std::string::npos) return {unescape_step(address), ""};
    return {unescape_step(address.substr(0, slash)), address.substr(slash + 1)};
}

}  // namespace eclat::editor
