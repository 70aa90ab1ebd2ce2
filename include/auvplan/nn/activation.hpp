#pragma once
// Element-wise activation functions of the MLP layers.

#include <cstdint>
#include <optional>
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

/// The byte that stands for `act` in every binary format (network blobs, policy and
/// checkpoint headers): 0 relu, 1 tanh, 2 linear.
std::uint8_t activation_code(Activation act) noexcept;

/// The activation a stored byte stands for, none for an unknown code.
std::optional<Activation> activation_from_code(std::uint8_t code) noexcept;

}  // namespace auvplan::nn
