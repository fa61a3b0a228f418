#include "render/frame/object_block.hpp"

#include <glm/gtc/matrix_inverse.hpp>

namespace eclat {

MapSwitches frame_map_switches(const MapToggles& scene, const MapToggles& frame) {
    return {true, scene.occlusion && frame.occlusion, scene.normal && frame.normal, scene.height && frame.height, true};
}

ObjectDraw pack_object_block(const Material& material, const glm::mat4& model_view, const MapSwitches& switches,
                             std::optional<Displacement> displacement, bool instanced) {
    ObjectDraw draw;
    ObjectBlock& object = draw.block;
    object.model_view = model_view;
    object.normal_matrix = glm::mat4(glm::inverseTranspose(glm::mat3(object.model_view)));
    object.base_color_factor = material.base_color;
    object.phong = {material.phong.ka, material.phong.kd, material.phong.ks, material.phong.shininess};
    object.map_params = {material.occlusion_strength, material.normal_scale, material.height_scale, material.height_offset};
    for (int k = 0; k < kMapCount; ++k) {
        const TextureSlot& slot = material.maps[k];
        const bool on = material.uses(static_cast<MapKind>(k)) && switches[static_cast<std::size_t>(k)];
        draw.bound[static_cast<std::size_t>(k)] = on;
        object.maps[k].state = glm::ivec4(on ? 1 : 0, slot.uv_set, 0, 0);
        object.maps[k].uv_transform[0] = glm::vec4(slot.uv_transform[0], 0.0f);
        object.maps[k].uv_transform[1] = glm::vec4(slot.uv_transform[1], 0.0f);
    }
    Displacement mode = displacement.value_or(material.displacement);
    if (!draw.bound[static_cast<std::size_t>(MapKind::height)]) mode = Displacement::off;
    draw.displacement = mode;
    object.mode = glm::ivec4(static_cast<int>(mode), static_cast<int>(material.alpha_mode), instanced ? 1 : 0, 0);
    object.emissive = glm::vec4(material.emissive, material.alpha_cutoff);
    object.specular = glm::vec4(material.specular_tint, 0.0f, 0.0f, 0.0f);
    return draw;
}

}  // namespace eclat
