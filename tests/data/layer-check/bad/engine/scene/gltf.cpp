#include "scene/gltf.hpp"

#include "scene/loader.hpp"
