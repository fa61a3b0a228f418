#include "platform/ctx.hpp"
#include "core/a.hpp"
#  include "assets/img.hpp"
