#pragma once
#include "graph/r.hpp"
