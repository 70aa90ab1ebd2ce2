// Binary save/load of MlpT: bit-exact round trip, documented layout, corrupt input.

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <sstream>

#include "auvplan/nn/mlp.hpp"
#include "support/byte_stream.hpp"

namespace auvplan::nn {
namespace {

MlpSpec sample_spec() {
  MlpSpec spec;
  spec.input = 11;
  spec.hidden = {64, 32};
  spec.output = 4;
  spec.hidden_act = Activation::tanh;
  spec.output_act = Activation::tanh;
  spec.final_layer_init = 0.01;
  return spec;
}

template <class T>
bool bit_equal(const Eigen::Matrix<T, Eigen::Dynamic, 1>& a,
               const Eigen::Matrix<T, Eigen::Dynamic, 1>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(T) * static_cast<std::size_t>(a.size())) == 0;
}

template <class T>
void check_round_trip() {
  MlpT<T> net(sample_spec(), 3);
  // Values a text format or a careless conversion would lose.
  auto p = net.mutable_parameters();
  p[0] = T(-0.0);
  p[1] = std::numeric_limits<T>::denorm_min();
  p[2] = std::numeric_limits<T>::min();
  p[3] = -std::numeric_limits<T>::max();
  p[4] = std::nextafter(T(1), T(2));
  ::auvplan::test::ByteStream ss;
  net.save(ss);
  const MlpT<T> back = MlpT<T>::load(ss);
  EXPECT_EQ(back.spec(), net.spec());
  EXPECT_TRUE(bit_equal(back.parameters(), net.parameters()));
  EXPECT_EQ(ss.unread(), 0u);  // consumed exactly the blob
}

// Training never saves a non-finite network (a non-finite step keeps the last good
// checkpoint), so one in a file is corruption: it would turn every action into NaN.
template <class T>
void check_non_finite_refused(T bad) {
  MlpT<T> net(sample_spec(), 3);
  net.mutable_parameters()[7] = bad;
  ::auvplan::test::ByteStream ss;
  net.save(ss);
  try {
    (void)MlpT<T>::load(ss);
    ADD_FAILURE() << "a network with " << bad << " was loaded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite parameters"), std::string::npos) << e.what();
  }
}

TEST(MlpIo, RoundTripIsBitExact) {
  check_round_trip<float>();
  check_round_trip<double>();
}

TEST(MlpIo, NonFiniteParametersAreRefused) {
  check_non_finite_refused(std::numeric_limits<float>::quiet_NaN());
  check_non_finite_refused(-std::numeric_limits<float>::infinity());
  check_non_finite_refused(std::numeric_limits<double>::quiet_NaN());
  check_non_finite_refused(std::numeric_limits<double>::infinity());
}

TEST(MlpIo, LayoutMatchesTheDocumentedHeader) {
  const Mlp net(sample_spec(), 4);
  ::auvplan::test::ByteStream ss;
  net.save(ss);
  const std::string blob = ss.str();
  // 8 magic + 4 version + 4 scalar + 4 input + 4 output + 4 count + 2 x 4 hidden
  // + 1 + 1 activations + 8 final init + 8 parameter count = 54 bytes of header.
  const std::size_t header = 54;
  ASSERT_EQ(blob.size(), header + 4 * static_cast<std::size_t>(net.num_parameters()));
  EXPECT_EQ(blob.substr(0, 8), "AUVNNMLP");
  auto u32_at = [&](std::size_t off) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i)
      v = (v << 8) | static_cast<unsigned char>(blob[off + static_cast<std::size_t>(i)]);
    return v;
  };
  EXPECT_EQ(u32_at(8), 1u);    // version
  EXPECT_EQ(u32_at(12), 4u);   // float
  EXPECT_EQ(u32_at(16), 11u);  // input
  EXPECT_EQ(u32_at(20), 4u);   // output
  EXPECT_EQ(u32_at(24), 2u);   // hidden count
  EXPECT_EQ(u32_at(28), 64u);
  EXPECT_EQ(u32_at(32), 32u);
  EXPECT_EQ(blob[36], 1);  // tanh
  EXPECT_EQ(blob[37], 1);  // tanh
  double init = 0;
  std::memcpy(&init, blob.data() + 38, 8);
  EXPECT_EQ(init, 0.01);
  EXPECT_EQ(u32_at(46), static_cast<std::uint32_t>(net.num_parameters()));
  EXPECT_EQ(u32_at(50), 0u);  // high word of the u64 count
  float first = 0;
  std::memcpy(&first, blob.data() + header, 4);
  EXPECT_EQ(first, net.parameters()[0]);
}

TEST(MlpIo, OtherScalarTypeIsConverted) {
  const Mlp f(sample_spec(), 5);
  ::auvplan::test::ByteStream ss;
  f.save(ss);
  const MlpD d = MlpD::load(ss);
  EXPECT_EQ(d.parameters(), f.parameters().cast<double>());
}

std::string blob_of(const Mlp& net) {
  ::auvplan::test::ByteStream ss;
  net.save(ss);
  return ss.str();
}

void expect_io_error(const std::string& blob, const std::string& fragment) {
  ::auvplan::test::ByteStream ss(blob);
  try {
    (void)Mlp::load(ss);
    FAIL() << "expected IoError containing '" << fragment << "'";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(MlpIo, CorruptBlobsAreRejectedWithAReason) {
  const std::string good = blob_of(Mlp(sample_spec(), 6));
  std::string bad_magic = good;
  bad_magic[0] = 'X';
  expect_io_error(bad_magic, "bad magic");
  std::string bad_version = good;
  bad_version[8] = 2;
  expect_io_error(bad_version, "unsupported version 2");
  std::string bad_scalar = good;
  bad_scalar[12] = 2;
  expect_io_error(bad_scalar, "bytes per parameter must be 4 or 8, got 2");
  std::string bad_input = good;
  bad_input[16] = 0;
  expect_io_error(bad_input, "input: must be an integer in [1, 1048576], got 0");
  std::string bad_act = good;
  bad_act[36] = 7;
  expect_io_error(bad_act,
                  "activation codes must be 0 (relu), 1 (tanh) or 2 (linear), got 7 and 1");
  std::string bad_count = good;
  bad_count[46] = static_cast<char>(bad_count[46] + 1);
  expect_io_error(bad_count, "the blob has");
  expect_io_error(good.substr(0, good.size() - 1), "truncated in the parameters");
  expect_io_error(good.substr(0, 30), "truncated while reading a hidden width");
  expect_io_error("", "bad magic");
}

// A spec of 2^40 weights whose blob holds none must fail on the bytes left, before the
// network is built (which would allocate terabytes).
TEST(MlpIo, HugeWidthsWithoutTheirBytesFailBeforeAllocating) {
  MlpSpec huge;
  huge.input = kMaxLayerWidth;
  huge.hidden = {kMaxLayerWidth};
  huge.output = 1;
  ByteWriter w;
  w.raw("AUVNNMLP", 8);
  w.pod<std::uint32_t>(1);
  w.pod<std::uint32_t>(4);
  save_spec(w, huge);
  w.pod<std::uint64_t>(parameter_count(huge));
  w.pod<float>(0.0f);
  expect_io_error(std::move(w).take(), "truncated in the parameters: expected 1099513724929");
}

TEST(MlpIo, ParameterCountMatchesTheBuiltNetwork) {
  for (const MlpSpec& spec : {sample_spec(), MlpSpec{}}) {
    const Mlp net(spec, 1);
    EXPECT_EQ(parameter_count(spec), static_cast<std::uint64_t>(net.parameters().size()));
  }
  MlpSpec none = sample_spec();
  none.hidden.clear();
  EXPECT_EQ(parameter_count(none), (11u + 1u) * 4u);
}

}  // namespace
}  // namespace auvplan::nn
