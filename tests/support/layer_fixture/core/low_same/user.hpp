// Includes beside the file and in its own layer pass.
#include "sibling.hpp"
#include <vector>
