#pragma once
#include "core/a.hpp"
#include "graph/p.hpp"
