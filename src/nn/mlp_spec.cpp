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

std::uint64_t parameter_count(const MlpSpec& spec) {
  std::uint64_t count = 0;
  std::uint64_t fan_in = static_cast<std::uint64_t>(spec.input);
  auto add_layer = [&](int width) {
    const auto w = static_cast<std::uint64_t>(width);
    count += (fan_in + 1) * w;
    fan_in = w;
  };
  for (int w : spec.hidden) add_layer(w);
  add_layer(spec.output);
  return count;
}

void save_spec(ByteWriter& out, const MlpSpec& spec) {
  out.pod<std::int32_t>(spec.input);
  out.pod<std::int32_t>(spec.output);
  out.pod<std::uint32_t>(static_cast<std::uint32_t>(spec.hidden.size()));
  for (int w : spec.hidden) out.pod<std::int32_t>(w);
  out.pod<std::uint8_t>(activation_code(spec.hidden_act));
  out.pod<std::uint8_t>(activation_code(spec.output_act));
  out.pod<double>(spec.final_layer_init);
}

MlpSpec load_spec(ByteReader& in, const std::string& which) {
  MlpSpec spec;
  spec.input = in.pod<std::int32_t>(which + " input width");
  spec.output = in.pod<std::int32_t>(which + " output width");
  // Bounded by the count alone, so a short blob fails at the width it lacks.
  spec.hidden.resize(
      in.count<std::uint32_t>(which + " hidden-layer count", kMaxStoredHiddenLayers, 0));
  for (int& w : spec.hidden) w = in.pod<std::int32_t>("a hidden width");
  const auto hidden_code = in.pod<std::uint8_t>(which + " hidden activation");
  const auto output_code = in.pod<std::uint8_t>(which + " output activation");
  const std::optional<Activation> hidden_act = activation_from_code(hidden_code);
  const std::optional<Activation> output_act = activation_from_code(output_code);
  if (!hidden_act || !output_act)
    in.fail(which + " activation codes must be 0 (relu), 1 (tanh) or 2 (linear), got " +
            std::to_string(hidden_code) + " and " + std::to_string(output_code));
  spec.hidden_act = *hidden_act;
  spec.output_act = *output_act;
  spec.final_layer_init = in.pod<double>(which + " final_layer_init");
  const Issues issues = validate(spec);
  if (!issues.empty()) in.fail("invalid " + which + " spec: " + format_issues(issues));
  return spec;
}

}  // namespace auvplan::nn
