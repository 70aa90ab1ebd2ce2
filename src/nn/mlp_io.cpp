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
#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/nn/mlp.hpp"

namespace auvplan::nn {

namespace {

constexpr std::array<char, 8> kMagic = {'A', 'U', 'V', 'N', 'N', 'M', 'L', 'P'};
constexpr std::uint32_t kVersion = 1;

// Reads `count` stored values of type U into `params`, converting to T.
template <class U, class T>
void read_parameters(ByteReader& in, std::uint64_t count,
                     Eigen::Matrix<T, Eigen::Dynamic, 1>& params) {
  if (in.remaining() / sizeof(U) < count)
    in.fail("truncated in the parameters: expected " + std::to_string(count) + " values");
  if constexpr (std::is_same_v<U, T>) {
    in.values(params, "the parameters");
  } else {
    Eigen::Matrix<U, Eigen::Dynamic, 1> stored(params.size());
    in.values(stored, "the parameters");
    params = stored.template cast<T>();
  }
}

}  // namespace

template <class T>
void MlpT<T>::save(ByteWriter& out) const {
  out.raw(kMagic.data(), kMagic.size());
  out.pod<std::uint32_t>(kVersion);
  out.pod<std::uint32_t>(sizeof(T));
  save_spec(out, spec_);
  out.pod<std::uint64_t>(static_cast<std::uint64_t>(params_.size()));
  out.values(params_);
}

template <class T>
MlpT<T> MlpT<T>::load(ByteReader& in) {
  std::array<char, 8> magic{};
  if (in.remaining() < magic.size())
    in.fail("bad magic, expected \"AUVNNMLP\" (not an auvplan network, or truncated)");
  in.raw(magic.data(), magic.size(), "magic");
  if (magic != kMagic)
    in.fail("bad magic, expected \"AUVNNMLP\" (not an auvplan network, or truncated)");
  const auto version = in.pod<std::uint32_t>("the version");
  if (version != kVersion)
    in.fail("unsupported version " + std::to_string(version) + ", expected " +
            std::to_string(kVersion));
  const auto scalar_bytes = in.pod<std::uint32_t>("the scalar size");
  if (scalar_bytes != 4 && scalar_bytes != 8)
    in.fail("bytes per parameter must be 4 or 8, got " + std::to_string(scalar_bytes));
  const MlpSpec spec = load_spec(in, "network");
  const std::uint64_t needed = parameter_count(spec);
  const auto count = in.pod<std::uint64_t>("the parameter count");
  if (count != needed)
    in.fail("the spec needs " + std::to_string(needed) + " parameters, the blob has " +
            std::to_string(count));
  // Checked before building: a spec with huge widths must not allocate what the blob lacks.
  if (in.remaining() / scalar_bytes < count)
    in.fail("truncated in the parameters: expected " + std::to_string(count) + " values of " +
            std::to_string(scalar_bytes) + " bytes, " + std::to_string(in.remaining()) +
            " bytes are left");
  MlpT net;
  net.build(spec);
  // Same scalar type: the round trip is bit-exact.
  if (scalar_bytes == 4)
    read_parameters<float>(in, count, net.params_);
  else
    read_parameters<double>(in, count, net.params_);
  // A NaN weight passes every size check and then turns every action into NaN.
  if (!net.params_.allFinite()) in.fail("non-finite parameters (NaN or infinity); corrupt file");
  return net;
}

template void MlpT<float>::save(ByteWriter&) const;
template void MlpT<double>::save(ByteWriter&) const;
template MlpT<float> MlpT<float>::load(ByteReader&);
template MlpT<double> MlpT<double>::load(ByteReader&);

}  // namespace auvplan::nn
