#pragma once
#include "graph/q.hpp"
