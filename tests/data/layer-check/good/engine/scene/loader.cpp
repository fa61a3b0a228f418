#include "scene/loader.hpp"
#include "scene/gltf.hpp"
