#include "render/filmic_texture.hpp"

#include <vector>

#include "core/error.hpp"

namespace eclat {

GlTexture make_filmic_texture(const FilmicTables& tables) {
    const int n = tables.cube_size;
    const std::size_t slice = static_cast<std::size_t>(n) * n;
    if (n < 2 || tables.cube.size() != slice * n * 3 || tables.curve.size() < 2 || tables.curve.size() > slice ||
        tables.look.size() >= slice - 1 || tables.look.size() == 1 || !(tables.look_max >= 1.0f))
        throw Error("Filmic's tables have an unexpected shape (cube " + std::to_string(n) + ", curve " +
                    std::to_string(tables.curve.size()) + ", look " + std::to_string(tables.look.size()) + ")");
    std::vector<float> texels(slice * (n + 2) * 3, 0.0f);
    std::copy(tables.cube.begin(), tables.cube.end(), texels.begin());
    for (std::size_t i = 0; i < tables.curve.size(); ++i) texels[(slice * n + i) * 3] = tables.curve[i];
    for (std::size_t i = 0; i < tables.look.size(); ++i) texels[(slice * (n + 1) + i) * 3] = tables.look[i];
    texels[(slice * (n + 2) - 1) * 3] = tables.look.empty() ? 0.0f : 1.0f;
    texels[(slice * (n + 2) - 2) * 3] = tables.look_max;
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_3D, 1, &name);
    GlTexture texture(name);
    glTextureStorage3D(name, 1, GL_RGB32F, n, n, n + 2);
    glTextureSubImage3D(name, 0, 0, 0, 0, n, n, n + 2, GL_RGB, GL_FLOAT, texels.data());
    // Read with texelFetch only; nearest filtering keeps the texture complete with one level.
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

}  // namespace eclat
