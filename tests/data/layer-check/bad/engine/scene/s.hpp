#pragma once
#include "assets/img.hpp"
#include "graph/p.hpp"
