// "./" before a project path: still core/high.
#include <./core/high/above.hpp>
