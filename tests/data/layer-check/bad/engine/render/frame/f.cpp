#include "render/frame/f.hpp"
#include "render/r.hpp"
