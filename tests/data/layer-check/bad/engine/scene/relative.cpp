#include "scene/s.hpp"
#include "../platform/ctx.hpp"
