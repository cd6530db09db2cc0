// A relative path is resolved to its folder: the layer check must reject this.
#include "../high/above.hpp"
