#pragma once
// Random "cheap" edits of a scene document (tests/editor/world/ and tests/editor/app/): the JSON
// Patch operations the editor applies to the world in place (scene/scene_patch.hpp) — entity
// transforms and lights, material values, the camera and the ambient light — on whatever a
// scene file holds. Values stay valid (no load error) and are rounded to three decimals.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace eclat::edit_test {

using Doc = nlohmann::ordered_json;

class CheapEdits {
public:
    CheapEdits(const Doc& original, std::uint32_t seed) : original_(original), rng_(seed) { collect(original); }

    std::size_t below(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
    double uniform(double lo, double hi) {
        return std::round(std::uniform_real_distribution<double>(lo, hi)(rng_) * 1000) / 1000;
    }

    // One operation on `current` (the document now). Without `structural`, only add/replace of
    // members whose parent objects every state of the document has (so an operation generated
    // from the original stays valid after any undo/redo); with it, also removes and moves.
    Doc edit(const Doc& current, bool structural) {
        const Target& t = targets_[below(targets_.size())];
        const Doc::json_pointer at(t.pointer);
        const bool present = current.contains(at);
        if (structural && present && t.removable && below(5) == 0) return Doc{{"op", "remove"}, {"path", t.pointer}};
        if (structural && present && !t.move_to.empty() && below(5) == 0) {
            const std::string& to = t.move_to[below(t.move_to.size())];
            return Doc{{"op", below(2) ? "move" : "copy"}, {"from", t.pointer}, {"path", to}};
        }
        // A member the original has is never removed by undo or redo of these: replace it.
        const bool original_has = original_.contains(at);
        return Doc{{"op", original_has && present ? "replace" : "add"}, {"path", t.pointer}, {"value", value(t.kind)}};
    }

    std::size_t target_count() const { return targets_.size(); }

private:
    enum class Kind {
        position,
        euler,
        quaternion,
        scale,
        unit,
        colour,
        rgba,
        intensity,
        boolean,
        direction,
        shininess,
        camera_position,
        fov,
        strength
    };
    struct Target {
        std::string pointer;
        Kind kind;
        bool removable = false;               // optional key: the loader takes its default when absent
        std::vector<std::string> move_to;     // same-kind members elsewhere (a move or copy target)
    };

    static Doc vec(std::initializer_list<double> v) { return Doc(v); }

    Doc value(Kind k) {
        switch (k) {
            case Kind::position: return vec({uniform(-2, 2), uniform(-0.5, 2), uniform(-2, 2)});
            case Kind::euler: return vec({uniform(-90, 90), uniform(-180, 180), uniform(-90, 90)});
            case Kind::quaternion: {
                double x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1), w = uniform(0.2, 1);
                return vec({x, y, z, w});  // normalised by the loader
            }
            case Kind::scale:
                if (below(2)) return uniform(0.3, 1.5);
                return vec({uniform(0.3, 1.5), uniform(0.3, 1.5), uniform(0.3, 1.5)});
            case Kind::unit: return uniform(0, 1);
            case Kind::colour: return vec({uniform(0, 1), uniform(0, 1), uniform(0, 1)});
            case Kind::rgba: return vec({uniform(0, 1), uniform(0, 1), uniform(0, 1), 1.0});
            case Kind::intensity: return uniform(0, 1.5);
            case Kind::boolean: return below(2) == 0;
            case Kind::direction: return vec({uniform(-1, 1), uniform(-1, -0.2), uniform(-1, 1)});
            case Kind::shininess: return uniform(1, 128);
            case Kind::camera_position: {
                const double a = uniform(0, 6.283), d = uniform(3.5, 7);
                return vec({camera_target_[0] + d * std::sin(a), camera_target_[1] + uniform(0.5, 3),
                            camera_target_[2] + d * std::cos(a)});
            }
            case Kind::fov: return uniform(25, 70);
            case Kind::strength: return uniform(0, 1);
        }
        return nullptr;
    }

    void entity(const Doc& e, const std::string& p) {
        if (e.contains("transform") && e["transform"].is_object()) {
            const std::string t = p + "/transform";
            targets_.push_back({t + "/translation", Kind::position, true, {}});
            if (e["transform"].contains("rotation")) targets_.push_back({t + "/rotation", Kind::quaternion, true, {}});
            else targets_.push_back({t + "/rotationEuler", Kind::euler, true, {}});
            targets_.push_back({t + "/scale", Kind::scale, true, {}});
        }
        if (e.contains("light") && e["light"].is_object()) {
            const std::string l = p + "/light";
            targets_.push_back({l + "/color", Kind::colour, true, {}});
            targets_.push_back({l + "/intensity", Kind::intensity, true, {}});
            targets_.push_back({l + "/castShadows", Kind::boolean, true, {}});
            if (e["light"].value("type", "") != "point") targets_.push_back({l + "/direction", Kind::direction, true, {}});
        }
        if (e.contains("children") && e["children"].is_array())
            for (std::size_t i = 0; i < e["children"].size(); ++i) entity(e["children"][i], p + "/children/" + std::to_string(i));
    }

    void collect(const Doc& doc) {
        if (doc.contains("entities"))
            for (std::size_t i = 0; i < doc["entities"].size(); ++i) entity(doc["entities"][i], "/entities/" + std::to_string(i));
        std::vector<std::string> phongs;
        if (doc.contains("materials"))
            for (auto it = doc["materials"].begin(); it != doc["materials"].end(); ++it)
                if (it.value().contains("phong")) phongs.push_back("/materials/" + it.key() + "/phong");
        if (doc.contains("materials")) {
            for (auto it = doc["materials"].begin(); it != doc["materials"].end(); ++it) {
                const std::string m = "/materials/" + it.key();
                if (it.value().contains("phong")) {
                    for (const char* key : {"ka", "kd", "ks", "shininess"}) {
                        std::vector<std::string> others;
                        for (const std::string& other : phongs)
                            if (other != m + "/phong") others.push_back(other + "/" + key);
                        targets_.push_back(
                            {m + "/phong/" + key, std::string(key) == "shininess" ? Kind::shininess : Kind::unit, true, others});
                    }
                }
                targets_.push_back({m + "/baseColor", Kind::rgba, true, {}});
                targets_.push_back({m + "/emissive", Kind::colour, true, {}});
                targets_.push_back({m + "/occlusionStrength", Kind::strength, true, {}});
                targets_.push_back({m + "/normalScale", Kind::strength, true, {}});
            }
        }
        if (doc.contains("camera")) {
            const Doc& c = doc["camera"];
            if (c.contains("target")) camera_target_ = {c["target"][0], c["target"][1], c["target"][2]};
            targets_.push_back({"/camera/position", Kind::camera_position, false, {}});
            targets_.push_back({"/camera/fovY", Kind::fov, true, {}});
        }
        if (doc.contains("ambient")) {
            targets_.push_back({"/ambient/color", Kind::colour, true, {}});
            targets_.push_back({"/ambient/intensity", Kind::intensity, true, {}});
        }
    }

    Doc original_;
    std::mt19937 rng_;
    std::vector<Target> targets_;
    std::vector<double> camera_target_{0, 0, 0};
};

}  // namespace eclat::edit_test
