#pragma once
// The shape of a multilayer perceptron: layer widths, activations, final-layer init range.

#include <cstdint>
#include <vector>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/nn/activation.hpp"

namespace auvplan::nn {

/// Inclusive upper bound on any layer width; keeps parameter counts and workspace sizes
/// far from integer overflow.
inline constexpr int kMaxLayerWidth = 1 << 20;
/// Upper bound on the hidden layers a stored spec may list (checked before the
/// widths are read).
inline constexpr std::size_t kMaxStoredHiddenLayers = 64;

/// Architecture of an MLP: input -> hidden[0] -> ... -> hidden[n-1] -> output.
/// Every hidden layer uses `hidden_act`, the last layer `output_act`. With no hidden
/// layers the network is the single layer input -> output.
struct MlpSpec {
  int input = 1;            // input width, [1, kMaxLayerWidth]
  std::vector<int> hidden;  // hidden widths, each [1, kMaxLayerWidth]; may be empty
  int output = 1;           // output width, [1, kMaxLayerWidth]
  Activation hidden_act = Activation::relu;    // activation of every hidden layer
  Activation output_act = Activation::linear;  // activation of the last layer
  double final_layer_init = 3e-3;  // last layer W, b ~ U(-v, v) (Lillicrap 2016), (0, 1]

  bool operator==(const MlpSpec&) const = default;
};

/// Collects every problem of `spec`, with key paths such as "hidden[1]".
Issues validate(const MlpSpec& spec);

/// Weights and biases of the network `spec` describes, counted without building it (so a
/// stored spec can be checked against the bytes that carry its parameters first). Widths
/// within kMaxLayerWidth and at most kMaxStoredHiddenLayers + 1 layers keep it below 2^47.
std::uint64_t parameter_count(const MlpSpec& spec);

/// Writes `spec` in the layout every binary format uses: i32 input, i32 output,
/// u32 n_hidden, i32 hidden[n_hidden], u8 hidden_act, u8 output_act (activation_code),
/// f64 final_layer_init.
void save_spec(ByteWriter& out, const MlpSpec& spec);

/// Reads what save_spec wrote and validates it; failures name `which` (e.g. "actor").
MlpSpec load_spec(ByteReader& in, const std::string& which);

}  // namespace auvplan::nn
