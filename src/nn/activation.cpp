#include "auvplan/nn/activation.hpp"

namespace auvplan::nn {

std::string to_string(Activation act) {
  switch (act) {
    case Activation::relu:
      return "relu";
    case Activation::tanh:
      return "tanh";
    case Activation::linear:
      return "linear";
  }
  return "unknown";
}

bool parse_activation(const std::string& text, Activation& out) {
  for (Activation a : {Activation::relu, Activation::tanh, Activation::linear}) {
    if (text == to_string(a)) {
      out = a;
      return true;
    }
  }
  return false;
}

}  // namespace auvplan::nn
