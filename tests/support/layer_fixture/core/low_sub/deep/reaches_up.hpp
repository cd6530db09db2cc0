// A file in a subfolder belongs to its layer: the layer check must reject this.
#include "core/high/above.hpp"
