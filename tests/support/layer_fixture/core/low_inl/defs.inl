// An inline definition file is read too.
#include <core/high/above.hpp>
