#pragma once
#include "scene/s.hpp"
#include "core/a.hpp"
