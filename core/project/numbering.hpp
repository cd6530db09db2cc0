#pragma once
// Marker numbers: the number painted beside each marker on the plan, the row of the installation list
// and the NAV350 reflector id. A number is kept in the project, so it survives edits around it; new
// markers take the smallest free numbers in the order an installer walks (along the routes), and only
// renumber_landmarks (asked for by the user) closes the gaps that deletions leave.
#include <vector>

#include "core/project/project.hpp"

namespace waymark::project {

// The installer's walk: landmarks by the route they are nearest to (its index), then by the arc length of
// their foot point along the drawn polyline; ties by id. Returns landmark indices.
std::vector<int> walk_order(const Project& p);

// Gives every landmark with number 0 the smallest number not in use, in walk order. Numbers already
// given stay. Returns how many were numbered.
int number_landmarks(Project& p);

// Numbers all landmarks 1..n in walk order. Returns how many changed their number.
int renumber_landmarks(Project& p);

// The same on a landmark list that is not in a project yet (a placement's result) and its project's routes.
int number_landmarks(std::vector<Landmark>& landmarks, const std::vector<model::TrajectorySpec>& routes);

}  // namespace waymark::project
