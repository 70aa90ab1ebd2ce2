#include "auvplan/nn/activation.hpp"

#include <array>
#include <cstddef>
#include <string_view>

namespace auvplan::nn {

namespace {

// The one table behind both names and binary codes: a stored code is the index.
struct ActivationEntry {
  Activation act;
  std::string_view name;
};
constexpr std::array<ActivationEntry, 3> kActivations = {{
    {Activation::relu, "relu"},
    {Activation::tanh, "tanh"},
    {Activation::linear, "linear"},
}};

}  // namespace

std::string to_string(Activation act) {
  for (const ActivationEntry& e : kActivations)
    if (e.act == act) return std::string(e.name);
  return "unknown";
}

bool parse_activation(const std::string& text, Activation& out) {
  for (const ActivationEntry& e : kActivations) {
    if (text == e.name) {
      out = e.act;
      return true;
    }
  }
  return false;
}

std::uint8_t activation_code(Activation act) noexcept {
  for (std::size_t i = 0; i < kActivations.size(); ++i)
    if (kActivations[i].act == act) return static_cast<std::uint8_t>(i);
  return 255;
}

std::optional<Activation> activation_from_code(std::uint8_t code) noexcept {
  if (code >= kActivations.size()) return std::nullopt;
  return kActivations[code].act;
}

}  // namespace auvplan::nn
