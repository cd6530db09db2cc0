// Includes beside the file and in its own layer pass.
#include <vector>
#include "sibling.hpp"
