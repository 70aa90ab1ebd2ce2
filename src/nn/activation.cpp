#include "auvplan/nn/activation.hpp"

#include "auvplan/core/enum_table.hpp"

namespace auvplan::nn {

namespace {
// A stored code is the index: never reorder, only append.
constexpr EnumTable<Activation, 3> kActivations({{
    {Activation::relu, "relu"},
    {Activation::tanh, "tanh"},
    {Activation::linear, "linear"},
}});
}  // namespace

std::string to_string(Activation act) { return kActivations.name(act); }

bool parse_activation(const std::string& text, Activation& out) {
  const std::optional<Activation> a = kActivations.parse(text);
  if (a) out = *a;
  return a.has_value();
}

std::uint8_t activation_code(Activation act) noexcept { return kActivations.code(act); }

std::optional<Activation> activation_from_code(std::uint8_t code) noexcept {
  return kActivations.from_code(code);
}

}  // namespace auvplan::nn
