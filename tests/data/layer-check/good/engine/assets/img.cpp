// Includes beside the file resolve there first, as the compiler does.
#include "img.hpp"
