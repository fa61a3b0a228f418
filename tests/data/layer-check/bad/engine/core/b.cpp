#include "core/a.hpp"

// A core file reaching up into the scene.
#include "scene/s.hpp"
