#pragma once
#include "render/frame/f.hpp"
#include "platform/ctx.hpp"
#include "assets/img.hpp"
