// Binary parameter I/O of MlpT. Layout, every field little-endian:
//   offset  size  field
//   0       8     magic "AUVNNMLP"
//   8       4     u32 format version (1)
//   12      4     u32 bytes per parameter (4 = float, 8 = double)
//   16      4     i32 input width
//   20      4     i32 output width
//   24      4     u32 number of hidden layers H
//   28      4*H   i32 hidden widths
//   ..      1     u8 hidden activation (0 relu, 1 tanh, 2 linear)
//   ..      1     u8 output activation
//   ..      8     f64 final_layer_init
//   ..      8     u64 parameter count P
//   ..      P*s   raw IEEE-754 parameters in flat-buffer order
// The io module wraps this blob in its versioned, checksummed policy format.

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/nn/mlp.hpp"

namespace auvplan::nn {

namespace {

constexpr std::array<char, 8> kMagic = {'A', 'U', 'V', 'N', 'N', 'M', 'L', 'P'};
constexpr std::uint32_t kVersion = 1;
// Reject absurd hidden-layer counts before allocating anything for them.
constexpr std::uint32_t kMaxHiddenLayers = 1024;

template <class U>
U to_little(U v) noexcept {
  if constexpr (std::endian::native == std::endian::big) {
    auto bytes = std::bit_cast<std::array<unsigned char, sizeof(U)>>(v);
    for (std::size_t i = 0; i < sizeof(U) / 2; ++i) std::swap(bytes[i], bytes[sizeof(U) - 1 - i]);
    return std::bit_cast<U>(bytes);
  } else {
    return v;
  }
}

template <class U>
void put(std::ostream& os, U v) {
  const U le = to_little(v);
  os.write(reinterpret_cast<const char*>(&le), sizeof(U));
}

template <class U>
U get(std::istream& is, const char* what) {
  U v{};
  if (!is.read(reinterpret_cast<char*>(&v), sizeof(U)))
    throw IoError(std::string("MLP blob truncated while reading ") + what);
  return to_little(v);  // the byte swap is its own inverse
}

template <class U>
void read_values(std::istream& is, std::uint64_t count, std::vector<U>& out) {
  out.resize(static_cast<std::size_t>(count));
  if (!is.read(reinterpret_cast<char*>(out.data()),
               static_cast<std::streamsize>(count * sizeof(U))))
    throw IoError("MLP blob truncated in the parameters: expected " + std::to_string(count) +
                  " values");
  if constexpr (std::endian::native == std::endian::big)
    for (U& v : out) v = to_little(v);
}

bool activation_from_code(std::uint8_t code, Activation& out) {
  if (code > static_cast<std::uint8_t>(Activation::linear)) return false;
  out = static_cast<Activation>(code);
  return true;
}

}  // namespace

template <class T>
void MlpT<T>::save(std::ostream& os) const {
  os.write(kMagic.data(), kMagic.size());
  put<std::uint32_t>(os, kVersion);
  put<std::uint32_t>(os, sizeof(T));
  put<std::int32_t>(os, spec_.input);
  put<std::int32_t>(os, spec_.output);
  put<std::uint32_t>(os, static_cast<std::uint32_t>(spec_.hidden.size()));
  for (int w : spec_.hidden) put<std::int32_t>(os, w);
  put<std::uint8_t>(os, static_cast<std::uint8_t>(spec_.hidden_act));
  put<std::uint8_t>(os, static_cast<std::uint8_t>(spec_.output_act));
  put<double>(os, spec_.final_layer_init);
  put<std::uint64_t>(os, static_cast<std::uint64_t>(params_.size()));
  if constexpr (std::endian::native == std::endian::little) {
    os.write(reinterpret_cast<const char*>(params_.data()),
             static_cast<std::streamsize>(params_.size() * sizeof(T)));
  } else {
    for (Eigen::Index i = 0; i < params_.size(); ++i) put<T>(os, params_[i]);
  }
  if (!os) throw IoError("MLP blob: the output stream failed while writing");
}

template <class T>
MlpT<T> MlpT<T>::load(std::istream& is) {
  std::array<char, 8> magic{};
  if (!is.read(magic.data(), magic.size()) || magic != kMagic)
    throw IoError(
        "MLP blob: bad magic, expected \"AUVNNMLP\" (not an auvplan network, or truncated)");
  const auto version = get<std::uint32_t>(is, "the version");
  if (version != kVersion)
    throw IoError("MLP blob: unsupported version " + std::to_string(version) + ", expected " +
                  std::to_string(kVersion));
  const auto scalar_bytes = get<std::uint32_t>(is, "the scalar size");
  if (scalar_bytes != 4 && scalar_bytes != 8)
    throw IoError("MLP blob: bytes per parameter must be 4 or 8, got " +
                  std::to_string(scalar_bytes));

  MlpSpec spec;
  spec.input = get<std::int32_t>(is, "the input width");
  spec.output = get<std::int32_t>(is, "the output width");
  const auto n_hidden = get<std::uint32_t>(is, "the hidden-layer count");
  if (n_hidden > kMaxHiddenLayers)
    throw IoError("MLP blob: " + std::to_string(n_hidden) + " hidden layers, at most " +
                  std::to_string(kMaxHiddenLayers) + " expected");
  spec.hidden.resize(n_hidden);
  for (auto& w : spec.hidden) w = get<std::int32_t>(is, "a hidden width");
  const auto hidden_code = get<std::uint8_t>(is, "the hidden activation");
  const auto output_code = get<std::uint8_t>(is, "the output activation");
  if (!activation_from_code(hidden_code, spec.hidden_act) ||
      !activation_from_code(output_code, spec.output_act))
    throw IoError("MLP blob: activation codes must be 0 (relu), 1 (tanh) or 2 (linear), got " +
                  std::to_string(hidden_code) + " and " + std::to_string(output_code));
  spec.final_layer_init = get<double>(is, "final_layer_init");

  MlpT net;
  try {
    net.build(spec);
  } catch (const ConfigError& e) {
    throw IoError(std::string("MLP blob holds an invalid spec: ") + e.what());
  }
  const auto count = get<std::uint64_t>(is, "the parameter count");
  if (count != static_cast<std::uint64_t>(net.params_.size()))
    throw IoError("MLP blob: the spec needs " + std::to_string(net.params_.size()) +
                  " parameters, the blob has " + std::to_string(count));

  // Same scalar type: read straight into the flat buffer so the round trip is bit-exact.
  if (scalar_bytes == sizeof(T) && std::endian::native == std::endian::little) {
    if (!is.read(reinterpret_cast<char*>(net.params_.data()),
                 static_cast<std::streamsize>(count * sizeof(T))))
      throw IoError("MLP blob truncated in the parameters: expected " + std::to_string(count) +
                    " values");
  } else if (scalar_bytes == 4) {
    std::vector<float> values;
    read_values(is, count, values);
    for (std::size_t i = 0; i < values.size(); ++i)
      net.params_[static_cast<Eigen::Index>(i)] = static_cast<T>(values[i]);
  } else {
    std::vector<double> values;
    read_values(is, count, values);
    for (std::size_t i = 0; i < values.size(); ++i)
      net.params_[static_cast<Eigen::Index>(i)] = static_cast<T>(values[i]);
  }
  return net;
}

template void MlpT<float>::save(std::ostream&) const;
template void MlpT<double>::save(std::ostream&) const;
template MlpT<float> MlpT<float>::load(std::istream&);
template MlpT<double> MlpT<double>::load(std::istream&);

}  // namespace auvplan::nn
