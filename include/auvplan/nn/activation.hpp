#pragma once
// Element-wise activation functions of the MLP layers.

#include <string>

namespace auvplan::nn {

/// Activation applied after a layer's affine map z = W x + b.
///  - relu:   a = max(z, 0),  da/dz = [a > 0]  (0 at the kink, as in PyTorch)
///  - tanh:   a = tanh(z),    da/dz = 1 - a^2
///  - linear: a = z,          da/dz = 1
/// Each derivative is written in terms of the output a, so backward needs only the
/// post-activations that forward caches.
enum class Activation { relu, tanh, linear };

/// "relu", "tanh" or "linear".
std::string to_string(Activation act);

/// Parses "relu", "tanh" or "linear" (exact, lower case); returns false and leaves `out`
/// untouched on anything else.
bool parse_activation(const std::string& text, Activation& out);

}  // namespace auvplan::nn
