#pragma once
// Blender 3's Filmic view as tables a shader repeats (oiio_module::FilmicTables: a log2-shaped
// 65³ cube, then a 4096-entry curve), baked through OpenColorIO with Blender's own config inside
// the dlopen()ed OpenImageIO module, once per process, the first time filmic is asked for.
#include <filesystem>
#include <string>
#include <vector>

#include "assets/oiio_module.hpp"

namespace eclat {

using FilmicTables = oiio_module::FilmicTables;

// Where the config is looked for, first existing wins: $OCIO alone when set, else Debian's
// blender-data paths.
std::vector<std::filesystem::path> filmic_config_candidates();

// The config in use; throws Error naming every path tried when none exists.
std::filesystem::path find_filmic_config();

// `look` is the config's look name ("High Contrast"; "" = None; graph/tone_mapping.hpp's
// filmic_look_name gives it, "None" is taken as "").
// Baked once per look (thread-safe) and kept; throws Error naming the config (or the paths
// tried) and why when the config is missing, unreadable, has no Blender-3-style Filmic view or
// not the look.
const FilmicTables& filmic_tables(const std::string& look = {});

// The whole view with `look` through OCIO's processor, built as Blender builds it, in place
// (linear RGB → sRGB-encoded display RGB): the reference tests compare the tables with.
void apply_filmic_reference(std::vector<float>& rgb, const std::string& look = {});

}  // namespace eclat
