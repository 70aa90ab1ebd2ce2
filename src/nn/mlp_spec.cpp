#include "auvplan/nn/mlp_spec.hpp"

#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::nn {

namespace {

void check_width(const IssueSink& sink, const std::string& key, int w) {
  if (w < 1 || w > kMaxLayerWidth)
    sink.add(key, "must be an integer in [1, " + std::to_string(kMaxLayerWidth) + "], got " +
                      std::to_string(w));
}

void check_activation(const IssueSink& sink, const std::string& key, Activation a) {
  if (a != Activation::relu && a != Activation::tanh && a != Activation::linear)
    sink.add(key, "must be one of relu, tanh, linear, got enum value " +
                      std::to_string(static_cast<int>(a)));
}

}  // namespace

Issues validate(const MlpSpec& spec) {
  Issues issues;
  const IssueSink sink(issues);
  check_width(sink, "input", spec.input);
  for (std::size_t i = 0; i < spec.hidden.size(); ++i)
    check_width(sink, "hidden[" + std::to_string(i) + "]", spec.hidden[i]);
  check_width(sink, "output", spec.output);
  check_activation(sink, "hidden_act", spec.hidden_act);
  check_activation(sink, "output_act", spec.output_act);
  // A zero range would make every output identical and stall the critic's gradient flow.
  if (!(spec.final_layer_init > 0.0 && spec.final_layer_init <= 1.0))
    sink.add("final_layer_init", "must be in (0, 1], got " + IssueSink::num(spec.final_layer_init));
  return issues;
}

}  // namespace auvplan::nn
