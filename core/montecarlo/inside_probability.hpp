#pragma once
// P(||N(0, S)|| <= d) for a 2x2 covariance S, the exactly known mean of the control variate
// (docs/model.md, Control variate): in whitened polar coordinates, with l1, l2 the eigenvalues of S,
//   (1 / 2 pi) int_0^{2 pi} (1 - exp(-d^2 / (2 (l1 cos^2 psi + l2 sin^2 psi)))) dpsi,
// smooth however flat the ellipse is. The trapezoid rule is spectrally accurate for this periodic
// integrand; the nodes double from 64 until two results agree to 1e-10.
#include <Eigen/Core>

namespace waymark::montecarlo {

double inside_probability(const Eigen::Matrix2d& S, double d);
// The same from the eigenvalues l1, l2 >= 0 of S.
double inside_probability(double l1, double l2, double d);

}  // namespace waymark::montecarlo
