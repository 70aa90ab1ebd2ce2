#pragma once
// Named tolerances of the tests: a comparison states which kind of error it allows, and
// the same kind gets the same number everywhere. A tolerance that follows from one test's
// physics or statistics stays in that test as a named local constant with its reason.

namespace auvplan::test::tol {

// ---- double rounding (DBL_EPSILON = 2.2e-16), by how much arithmetic separates the sides

/// A few roundings on O(1) values: a closed form against the same operations in another
/// order, or split over two calls.
inline constexpr double kRoundoff = 1e-15;
/// Tens of operations on O(1) values: a 4x4 product, a chain of atan / hypot, one
/// Pendulum step against its reference printout.
inline constexpr double kShortChain = 1e-14;
/// Hundreds of operations: a GEMM, a naive forward pass, a golden trajectory of a few
/// integration steps printed to 17 digits.
inline constexpr double kLongChain = 1e-13;
/// A whole double computation on values up to ~100: a linear solve, a fit, a distance, a
/// sum over a grid or an episode.
inline constexpr double kDouble = 1e-12;
/// Two digits looser than kDouble: a long recurrence (a thousand RK4 steps), a refitted
/// model, a closed form through sin / sqrt near the edge of its range.
inline constexpr double kDoubleLoose = 1e-10;
/// Three digits looser than kDouble: values of order 1e2-1e3 (pixels, dB), iterative or
/// incremental updates against a refit, FCL's distances, many rotated integration steps.
inline constexpr double kAccumulated = 1e-9;

// ---- single precision (FLT_EPSILON = 1.2e-7)

/// A few float roundings on O(1) float values (a float literal, so compared as float).
inline constexpr float kFloat = 1e-6f;
/// The same on float values of order 10.
inline constexpr float kFloatOrder10 = 1e-5f;
/// Relative error of a float computation against another float path or a double
/// reference: about ten FLT_EPSILON.
inline constexpr double kFloatRelative = 1e-6;
/// Float against double after a long chain (a 256-wide layer and its backward pass, a
/// gradient step): about a hundred FLT_EPSILON.
inline constexpr double kFloatRelativeLong = 1e-5;

// ---- expected values written with a fixed number of decimals (a hand calculation or a
// reference printout): one unit in the last quoted place.

inline constexpr double kQuoted5Decimals = 1e-5;
inline constexpr double kQuoted6Decimals = 1e-6;
inline constexpr double kQuoted7Decimals = 1e-7;

// ---- central differences

/// Relative error of an analytic gradient against central differences of a double
/// function with h ~ 1e-6: truncation h^2 and rounding eps / h are both near 1e-10, and
/// the network gradients checked this way have terms cancelling to well below their norm.
inline constexpr double kFiniteDifference = 1e-6;

}  // namespace auvplan::test::tol
