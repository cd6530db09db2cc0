// A C header is read too.
#include "core/high/above.hpp"
