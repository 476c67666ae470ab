// The one rule for "a value is explained within its precision", and the tolerances around it.
#pragma once

#include <cmath>

namespace cocotte {

// A normalised error counts as explained up to 1 + kExplainTolerance, not 1: a Chebyshev fit
// puts its worst points exactly on the edge of the precision, and evaluating the fitted form
// in double precision lands them a few ulps either side of 1. Far below any precision a user
// gives, so a point the learner called explained is explained wherever it is checked again.
inline constexpr double kExplainTolerance = 1e-9;

// An LP optimum (the least max normalised error over a subset of the points) refuses a family
// only above 1 + kRejectMargin: well above GLPK's feasibility tolerance (1e-7), so a refusal is
// never an artefact of solver rounding.
inline constexpr double kRejectMargin = 1e-6;

// Two families' max normalised errors this close count as equal when choosing between them,
// so that solver rounding never decides which family a set gets.
inline constexpr double kErrorTieTolerance = 1e-9;

// A point whose normalised error is this close to the fit's worst is one of the points that
// bind the fit (GLPK's feasibility tolerance: the LP cannot tell them apart).
inline constexpr double kBindingTolerance = 1e-7;

// |prediction - value| in units of the value's precision: 1 is the edge of "explained".
inline double normalised_error(double prediction, double value, double precision) {
    return std::abs(prediction - value) / precision;
}

inline bool explains(double error) {
    return error <= 1.0 + kExplainTolerance;
}

}  // namespace cocotte
