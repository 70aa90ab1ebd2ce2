#include "auvplan/io/policy_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/ddpg_trainer.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "rl/ddpg_test_util.hpp"
#include "support/byte_stream.hpp"

namespace auvplan::io {
namespace {

namespace fs = std::filesystem;
using namespace rl;
using rl::test::same_bits;
using rl::test::small_params;

constexpr int kObs = 4;

std::string tmp_path(const std::string& name) {
  // One folder per test: ctest -j runs tests of this file in parallel processes.
  const fs::path dir = fs::path(AUVPLAN_TEST_TMP) / "policy_file" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return (dir / name).string();
}

DdpgPolicy trained_policy() {
  DdpgAgent agent(small_params(), kObs, Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(3.0, 1.0));
  Rng rng(1);
  Eigen::VectorXf o(kObs);
  for (int k = 0; k < 40; ++k) {
    for (int i = 0; i < kObs; ++i) o[i] = static_cast<float>(rng.normal(i, 2.0));
    agent.observe(o);
  }
  for (int k = 0; k < 5; ++k)
    agent.update(rl::test::random_batch(kObs, Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(3.0, 1.0),
                                        8, rng));
  return agent.policy();
}

std::string encoded_policy(const DdpgPolicy& policy, RlFileKind kind = RlFileKind::policy) {
  ::auvplan::test::ByteStream payload;
  policy.actor().save(payload);
  return encode_rl_file(make_header(kind, policy, "test_preset", 0x1234), payload.str());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects an IoError whose message starts with the file name and contains `needle`.
template <class F>
void expect_refusal(F&& f, const std::string& source, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected IoError containing '" << needle << "'";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(source + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

TEST(PolicyFile, Fnv1a64GoldenValues) {
  // The published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(PolicyFile, HeaderLayoutIsTheDocumentedOne) {
  const DdpgPolicy policy = trained_policy();
  const std::string bytes = encoded_policy(policy);
  EXPECT_EQ(std::memcmp(bytes.data(), "AUVRL\r\n\x1a", 8), 0);
  std::uint32_t version = 0, kind = 0, preset_len = 0;
  std::uint64_t size = 0, hash = 0, checksum = 0;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&kind, bytes.data() + 12, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  std::memcpy(&hash, bytes.data() + 24, 8);
  std::memcpy(&preset_len, bytes.data() + 32, 4);
  std::memcpy(&checksum, bytes.data() + bytes.size() - 8, 8);
  EXPECT_EQ(version, 3u);
  EXPECT_EQ(kind, 1u);
  EXPECT_EQ(size, bytes.size());
  EXPECT_EQ(hash, 0x1234u);
  EXPECT_EQ(preset_len, 11u);
  EXPECT_EQ(bytes.substr(36, 11), "test_preset");
  std::int32_t obs = 0, act = 0;
  std::memcpy(&obs, bytes.data() + 47, 4);
  std::memcpy(&act, bytes.data() + 51, 4);
  EXPECT_EQ(obs, kObs);
  EXPECT_EQ(act, 2);
  double low0 = 0, high1 = 0;
  std::memcpy(&low0, bytes.data() + 55, 8);
  std::memcpy(&high1, bytes.data() + 55 + 24, 8);
  EXPECT_EQ(low0, -1.0);
  EXPECT_EQ(high1, 1.0);
  EXPECT_EQ(checksum, fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8)));
}

// Version 2 had no method byte and no network flag after the normaliser: a version-3
// DDPG file with those two bytes cut, its version, size and checksum patched, is one.
std::string as_version2(std::string v3) {
  const RlFileHeader h = decode_rl_file(v3, "v3", RlFileKind::policy).header;
  const std::size_t method_at =
      8 + 4 + 4 + 8 + 8 + 4 + h.obs_preset.size() + 4 + 4 +
      16 * static_cast<std::size_t>(h.action_size) + 1 +
      (h.has_normalizer ? 24 + 16 * static_cast<std::size_t>(h.obs_size) : 0);
  EXPECT_EQ(v3[method_at], 0) << "DDPG's method code";
  EXPECT_EQ(v3[method_at + 1], 1) << "network present";
  std::string v2 = v3.erase(method_at, 2);
  v2.resize(v2.size() - 8);
  const std::uint32_t version = 2;
  const std::uint64_t size = v2.size() + 8;
  std::memcpy(v2.data() + 8, &version, 4);
  std::memcpy(v2.data() + 16, &size, 8);
  const std::uint64_t sum = fnv1a64(v2);
  v2.append(reinterpret_cast<const char*>(&sum), 8);
  return v2;
}

TEST(PolicyFile, VersionTwoFilesStillLoadAsDdpgPolicies) {
  const DdpgPolicy policy = trained_policy();
  const RlFile old = decode_rl_file(as_version2(encoded_policy(policy)), "v2", RlFileKind::policy);
  EXPECT_EQ(old.header.version, 2u);
  EXPECT_EQ(old.header.method, Method::ddpg);
  ASSERT_TRUE(old.header.actor.has_value());
  EXPECT_EQ(*old.header.actor, policy.actor().spec());
  EXPECT_EQ(old.header.config_hash, 0x1234u);
}

TEST(PolicyFile, SavedPolicyActsBitForBitAfterLoading) {
  DdpgPolicy policy = trained_policy();
  const std::string path = tmp_path("roundtrip.policy");
  save_policy_file(path, policy, "test_preset", 99, "seed: 7\nreward: {k1: 0.7}\n");
  // Atomic write: no temporary is left behind.
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  const std::unique_ptr<Policy> file_policy =
      load_policy_file(path, "test_preset", kObs, 2, Method::ddpg);
  DdpgPolicy& loaded = dynamic_cast<DdpgPolicy&>(*file_policy);
  EXPECT_TRUE(same_bits(loaded.actor().parameters(), policy.actor().parameters()));
  EXPECT_TRUE(loaded.normalizer().frozen());
  Rng rng(2);
  Eigen::VectorXf obs(kObs), a(2), b(2);
  for (int k = 0; k < 50; ++k) {
    for (int i = 0; i < kObs; ++i) obs[i] = static_cast<float>(rng.uniform(-6.0, 6.0));
    policy.act(obs, a);
    loaded.act(obs, b);
    ASSERT_TRUE(same_bits(a, b)) << a.transpose() << " vs " << b.transpose();
  }
  const RlFile file = read_rl_file(path, RlFileKind::policy);
  EXPECT_EQ(file.header.config_hash, 99u);
  EXPECT_EQ(file.header.config_text, "seed: 7\nreward: {k1: 0.7}\n");
  EXPECT_EQ(file.header.obs_preset, "test_preset");
  EXPECT_TRUE(file.header.has_normalizer);
  EXPECT_FALSE(file.header.critic.has_value());
}

TEST(PolicyFile, RefusesDamagedFilesWithOneLineNamingTheFile) {
  const std::string good = encoded_policy(trained_policy());
  const std::string path = tmp_path("damaged.policy");
  auto load = [&](const std::string& bytes) {
    write_bytes(path, bytes);
    return [&path] { load_policy_file(path, "test_preset", kObs, 2); };
  };
  expect_refusal(load(good.substr(0, good.size() - 100)), path, "truncated");
  expect_refusal(load(good.substr(0, 10)), path, "shorter than any policy");
  std::string bad = good;
  bad[0] = 'X';
  expect_refusal(load(bad), path, "bad magic");
  bad = good;
  bad[8] = 1;  // version 1, the format before the config text
  expect_refusal(load(bad), path, "format version 1 is not supported");
  bad = good;
  bad[good.size() / 2] ^= 0x01;  // a payload bit
  expect_refusal(load(bad), path, "checksum mismatch");
  expect_refusal(load(good + "xyz"), path, "trailing data");
  expect_refusal([&] { load_policy_file(tmp_path("missing.policy"), "test_preset", kObs, 2); },
                 tmp_path("missing.policy"), "cannot open");
}

TEST(PolicyFile, EverySingleByteFlipIsRefused) {
  const std::string good = encoded_policy(trained_policy());
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x20);
    EXPECT_THROW(decode_rl_file(bad, "mem", RlFileKind::policy), IoError) << "byte " << i;
  }
  EXPECT_NO_THROW(decode_rl_file(good, "mem", RlFileKind::policy));
}

// The checksum is easy to recompute, so each field must be checked on its own: a field
// changed and the checksum made valid again reaches that field's check, and its message.
std::string with_valid_checksum(std::string bytes) {
  const std::uint64_t sum = fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  return bytes;
}

template <class T>
std::string patched(const std::string& good, std::size_t at, T value) {
  std::string bad = good;
  std::memcpy(bad.data() + at, &value, sizeof value);
  return with_valid_checksum(std::move(bad));
}

TEST(PolicyFile, EveryFieldIsCheckedBehindAValidChecksum) {
  const DdpgPolicy policy = trained_policy();
  const std::string good = encoded_policy(policy);
  const RlFileHeader h = decode_rl_file(good, "mem", RlFileKind::policy).header;
  const std::size_t obs_at = 36 + h.obs_preset.size(), act_at = obs_at + 4, low_at = act_at + 4;
  const std::size_t norm_flag_at = low_at + 16 * static_cast<std::size_t>(h.action_size);
  const std::size_t method_at =
      norm_flag_at + 1 + (h.has_normalizer ? 24 + 16 * static_cast<std::size_t>(h.obs_size) : 0);
  const std::size_t spec_at = method_at + 2;  // method code, network flag
  const std::size_t hidden_count_at = spec_at + 8;
  const std::size_t act_codes_at = hidden_count_at + 4 + 4 * h.actor->hidden.size();
  const std::size_t critic_flag_at = act_codes_at + 2 + 8;
  const std::size_t config_at = critic_flag_at + 1;
  const std::size_t payload_size_at = config_at + 4 + h.config_text.size();
  // The payload is the actor's blob: magic, version, scalar size, the spec again, the count.
  const std::size_t blob_count_at = payload_size_at + 8 + 16 + (critic_flag_at - spec_at);
  auto refused = [&](const std::string& bytes, const std::string& needle) {
    expect_refusal(
        [&] {
          const RlFile f = decode_rl_file(bytes, "f.auvpol", RlFileKind::policy);
          (void)decode_policy(f, "f.auvpol");
        },
        "f.auvpol", needle);
  };
  refused(patched<std::int32_t>(good, obs_at, 0), "implausible observation size 0");
  refused(patched<std::int32_t>(good, act_at, (1 << 20) + 1), "or action size 1048577");
  refused(patched<double>(good, low_at, 5.0), "action bounds are not finite with low < high");
  refused(patched<double>(good, low_at, std::nan("")), "action bounds are not finite");
  // Found by fuzz_policy: finite as a double, infinite as the float the policy maps it in.
  refused(patched<double>(good, low_at, -1e153), "action bounds beyond +-1000000000");
  refused(patched<std::uint8_t>(good, norm_flag_at, 2), "normaliser flag is 2, expected 0 or 1");
  if (h.has_normalizer)
    refused(patched<double>(good, norm_flag_at + 1, -1.0), "normaliser statistics are invalid");
  refused(patched<std::uint8_t>(good, method_at, 9), "unknown method code 9");
  refused(patched<std::uint8_t>(good, method_at + 1, 0), "a ddpg file without a network");
  refused(patched<std::int32_t>(good, spec_at, kObs + 1), "the network maps 5 -> 2");
  refused(patched<std::uint32_t>(good, hidden_count_at, 65),
          "hidden-layer count is 65, more than the bound 64");
  refused(patched<std::int32_t>(good, hidden_count_at + 4, 0), "hidden[0]: must be an integer");
  refused(patched<std::uint8_t>(good, act_codes_at, 7), "activation codes must be 0 (relu)");
  refused(patched<std::uint8_t>(good, critic_flag_at, 3), "critic flag is 3, expected 0 or 1");
  refused(patched<std::uint32_t>(good, config_at, 1u << 30), "config text");
  refused(patched<std::uint64_t>(good, payload_size_at, 1), "payload size 1 does not match");
  refused(patched<std::uint64_t>(good, blob_count_at, 7), "parameters, the blob has 7");
  // Found by fuzz_policy: a NaN weight passed every size check and made every action NaN.
  refused(patched<float>(good, blob_count_at + 8, std::nanf("")), "non-finite parameters");
  refused(patched<float>(good, blob_count_at + 8, std::numeric_limits<float>::infinity()),
          "non-finite parameters");
  // The control: the unpatched file passes every check.
  EXPECT_NO_THROW((void)decode_policy(decode_rl_file(good, "f", RlFileKind::policy), "f"));
}

TEST(PolicyFile, RefusesAnotherKindAndAnotherEnvironment) {
  const DdpgPolicy policy = trained_policy();
  const std::string path = tmp_path("kinds.policy");
  write_bytes(path, encoded_policy(policy, RlFileKind::checkpoint));
  expect_refusal([&] { load_policy_file(path, "test_preset", kObs, 2); }, path,
                 "holds a checkpoint, expected a policy file");
  save_policy_file(path, policy, "test_preset", 0);
  expect_refusal(
      [&] { load_policy_file(path, "other_preset", kObs, 2); }, path,
      "observation preset 'test_preset' (4 entries), which does not match this environment's "
      "'other_preset' (4 entries)");
  expect_refusal([&] { load_policy_file(path, "test_preset", kObs + 1, 2); }, path, "(5 entries)");
  expect_refusal([&] { load_policy_file(path, "test_preset", kObs, 3); }, path,
                 "made for 2 action dimensions, which does not match this environment's 3");
}

TEST(PolicyFile, CheckpointFileResumesTrainingExactly) {
  DdpgParams p = small_params(5);
  p.batch_size = 16;
  TrainerParams t;
  t.max_env_steps = 450;
  Pendulum env_a, env_b, env_c;
  DdpgTrainer straight(p, t, env_a);
  straight.run();
  const std::string path = tmp_path("run.checkpoint");
  {
    DdpgTrainer first(p, t, env_b);
    first.advance(250);
    save_checkpoint_file(path, first, "pendulum", 77);
  }
  DdpgTrainer resumed(p, t, env_c);
  load_checkpoint_file(path, resumed, "pendulum", 77);
  resumed.run();
  EXPECT_TRUE(
      same_bits(straight.agent().actor().parameters(), resumed.agent().actor().parameters()));
  EXPECT_TRUE(
      same_bits(straight.agent().critic().parameters(), resumed.agent().critic().parameters()));
  EXPECT_TRUE(same_bits(straight.agent().actor_target().parameters(),
                        resumed.agent().actor_target().parameters()));
  EXPECT_TRUE(same_bits(straight.agent().critic_target().parameters(),
                        resumed.agent().critic_target().parameters()));
  // The header describes the run; a changed config or other network sizes are refused.
  const RlFile file = read_rl_file(path, RlFileKind::checkpoint);
  ASSERT_TRUE(file.header.critic.has_value());
  EXPECT_EQ(file.header.critic->input, 4);
  Pendulum env_d;
  DdpgTrainer again(p, t, env_d);
  expect_refusal([&] { load_checkpoint_file(path, again, "pendulum", 78); }, path,
                 "written with another config");
  DdpgParams q = p;
  q.critic_hidden = {16, 16};
  DdpgTrainer other(q, t, env_d);
  expect_refusal([&] { load_checkpoint_file(path, other, "pendulum"); }, path, "other sizes");
  expect_refusal([&] { load_policy_file(path, "pendulum", 3, 1); }, path, "holds a checkpoint");
}

}  // namespace
}  // namespace auvplan::io
