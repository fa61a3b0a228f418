#pragma once
#include "scene/s.hpp"
