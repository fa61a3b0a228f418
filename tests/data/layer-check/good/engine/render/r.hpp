#pragma once
#include "render/frame/f.hpp"
#include "assets/img.hpp"
#include <glm/vec3.hpp>
#include "tiny_gltf.h"
