#pragma once
#include "assets/img.hpp"
