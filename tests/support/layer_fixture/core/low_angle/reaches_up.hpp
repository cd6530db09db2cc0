// Angle brackets name a project header too: the layer check must reject this.
#include <core/high/above.hpp>
