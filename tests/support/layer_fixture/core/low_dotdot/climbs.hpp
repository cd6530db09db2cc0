// ".." inside a project include: core/low_dotdot/../high is core/high, above this layer.
#include <core/low_dotdot/../high/above.hpp>
