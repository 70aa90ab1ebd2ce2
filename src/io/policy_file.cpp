#include "auvplan/io/policy_file.hpp"

#include <array>
#include <cstring>
#include <string>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/io/files.hpp"

namespace auvplan::io {

namespace {

constexpr char kMagic[8] = {'A', 'U', 'V', 'R', 'L', '\r', '\n', '\x1a'};
// magic, version, kind, file size, config hash.
constexpr std::size_t kFixedHeader = 8 + 4 + 4 + 8 + 8;
constexpr std::size_t kSizeOffset = 16;
constexpr std::size_t kChecksumBytes = 8;
// Upper bounds that reject garbage sizes before anything is allocated.
constexpr std::size_t kMaxPresetBytes = 4096;
constexpr std::size_t kMaxConfigBytes = 16u << 20;
constexpr std::int32_t kMaxDim = 1 << 20;

Eigen::VectorXd read_doubles(ByteReader& r, Eigen::Index n, const char* field) {
  r.checked_count(static_cast<std::uint64_t>(n), field, static_cast<std::size_t>(kMaxDim),
                  sizeof(double));
  Eigen::VectorXd v(n);
  r.values(v, field);
  return v;
}

void read_normalizer(ByteReader& r, RlFileHeader& h) {
  h.has_normalizer = r.boolean("normaliser flag");
  if (!h.has_normalizer) return;
  h.norm_clip = r.pod<double>("normaliser");
  h.norm_eps = r.pod<double>("normaliser");
  h.norm_count = r.pod<double>("normaliser");
  h.norm_mean = read_doubles(r, h.obs_size, "normaliser mean");
  h.norm_var = read_doubles(r, h.obs_size, "normaliser variance");
  if (!(h.norm_clip > 0 && h.norm_eps > 0 && h.norm_count >= 0 && h.norm_mean.allFinite() &&
        h.norm_var.allFinite() && (h.norm_var.array() >= 0).all()))
    r.fail("normaliser statistics are invalid; corrupt file");
}

// Version 2 files are DDPG policies and always hold the actor.
void read_method_and_network(ByteReader& r, std::uint32_t version, RlFileHeader& h) {
  bool has_network = true;
  if (version >= 3) {
    const auto code = r.pod<std::uint8_t>("method");
    const std::optional<rl::Method> method = rl::method_from_code(code);
    if (!method) r.fail("unknown method code " + std::to_string(code) + "; corrupt file");
    h.method = *method;
    has_network = r.boolean("network flag");
  }
  if (has_network != (h.method != rl::Method::qlearning))
    r.fail("a " + to_string(h.method) + " file " + (has_network ? "with" : "without") +
           " a network; corrupt file");
  if (!has_network) return;
  h.actor = nn::load_spec(r, "network");
  const bool outputs_fit =
      h.method == rl::Method::ddpg ? h.actor->output == h.action_size : h.actor->output >= 2;
  if (h.actor->input != h.obs_size || !outputs_fit)
    r.fail("the network maps " + std::to_string(h.actor->input) + " -> " +
           std::to_string(h.actor->output) + " but the file declares " +
           std::to_string(h.obs_size) + " observations and " + std::to_string(h.action_size) +
           " actions; corrupt file");
}

// What the header says of the policy beside its payload.
rl::PolicyContract contract_of(const RlFileHeader& h) {
  rl::PolicyContract c;
  c.method = h.method;
  c.observation_size = h.obs_size;
  c.actions = rl::ActionMap(h.action_low, h.action_high);
  c.network = h.actor;
  c.normalizer =
      rl::ObsNormalizer(h.obs_size, h.has_normalizer, h.has_normalizer ? h.norm_clip : 10.0,
                        h.has_normalizer ? h.norm_eps : 1e-8);
  if (h.has_normalizer) c.normalizer.set_statistics(h.norm_mean, h.norm_var, h.norm_count);
  return c;
}

}  // namespace

std::string to_string(RlFileKind kind) {
  switch (kind) {
    case RlFileKind::policy:
      return "policy";
    case RlFileKind::checkpoint:
      return "checkpoint";
  }
  return "kind " + std::to_string(static_cast<std::uint32_t>(kind));
}

// ---- container -----------------------------------------------------------------------

std::string encode_rl_file(const RlFileHeader& h, std::string_view payload) {
  AUVPLAN_CHECK(h.obs_size >= 1 && h.action_size >= 1 && h.action_low.size() == h.action_size &&
                    h.action_high.size() == h.action_size,
                "encode_rl_file: inconsistent sizes (obs "
                    << h.obs_size << ", action " << h.action_size << ", bounds "
                    << h.action_low.size() << "/" << h.action_high.size() << ")");
  AUVPLAN_CHECK(
      !h.has_normalizer || (h.norm_mean.size() == h.obs_size && h.norm_var.size() == h.obs_size),
      "encode_rl_file: normaliser statistics must have " << h.obs_size << " entries");
  AUVPLAN_CHECK(h.obs_preset.size() <= kMaxPresetBytes,
                "encode_rl_file: observation preset name too long");
  AUVPLAN_CHECK(h.config_text.size() <= kMaxConfigBytes, "encode_rl_file: config text too long");
  ByteWriter w;
  // Fixed header; the file size is patched in once known.
  w.raw(kMagic, sizeof kMagic);
  w.pod<std::uint32_t>(kPolicyFileVersion);
  w.pod<std::uint32_t>(static_cast<std::uint32_t>(h.kind));
  w.pod<std::uint64_t>(0);
  w.pod<std::uint64_t>(h.config_hash);
  // Environment contract and the frozen normaliser.
  w.str(h.obs_preset);
  w.pod<std::int32_t>(h.obs_size);
  w.pod<std::int32_t>(h.action_size);
  w.values(h.action_low);
  w.values(h.action_high);
  w.boolean(h.has_normalizer);
  if (h.has_normalizer) {
    w.pod<double>(h.norm_clip);
    w.pod<double>(h.norm_eps);
    w.pod<double>(h.norm_count);
    w.values(h.norm_mean);
    w.values(h.norm_var);
  }
  // Method, network specs, payload, checksum.
  w.pod<std::uint8_t>(rl::method_code(h.method));
  w.boolean(h.actor.has_value());
  if (h.actor) nn::save_spec(w, *h.actor);
  w.boolean(h.critic.has_value());
  if (h.critic) nn::save_spec(w, *h.critic);
  w.str(h.config_text);
  w.blob(payload);
  w.patch_u64(kSizeOffset, w.size() + kChecksumBytes);
  w.pod<std::uint64_t>(fnv1a64(w.bytes()));
  return std::move(w).take();
}

RlFile decode_rl_file(std::string_view bytes, const std::string& source, RlFileKind expected) {
  ByteReader whole(bytes, source);
  // 1. Long enough, magic, version, declared size: the cheap refusals first.
  if (bytes.size() < kFixedHeader + kChecksumBytes)
    whole.fail("only " + std::to_string(bytes.size()) +
               " bytes, shorter than any policy or checkpoint file (" +
               std::to_string(kFixedHeader + kChecksumBytes) +
               "); it is truncated or not such a file");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    whole.fail(
        "bad magic: not an auvplan policy or checkpoint file (or damaged by a text-mode transfer)");
  whole.pod<std::uint64_t>("magic");
  const auto version = whole.pod<std::uint32_t>("format version");
  if (version < kOldestPolicyFileVersion || version > kPolicyFileVersion)
    whole.fail("format version " + std::to_string(version) +
               " is not supported; this build reads versions " +
               std::to_string(kOldestPolicyFileVersion) + " to " +
               std::to_string(kPolicyFileVersion));
  const auto kind = whole.pod<std::uint32_t>("kind");
  const auto size = whole.pod<std::uint64_t>("file size");
  if (size > bytes.size())
    whole.fail("truncated: the header says " + std::to_string(size) + " bytes, the file has " +
               std::to_string(bytes.size()));
  if (size < bytes.size())
    whole.fail("the header says " + std::to_string(size) + " bytes but the file has " +
               std::to_string(bytes.size()) + "; trailing data, the file is corrupt");
  // 2. The checksum covers everything before it.
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - kChecksumBytes, kChecksumBytes);
  if (fnv1a64(bytes.substr(0, bytes.size() - kChecksumBytes)) != stored)
    whole.fail("checksum mismatch: the file is corrupt (damaged on disk or in transfer)");
  // 3. The kind the caller wants.
  if (kind != static_cast<std::uint32_t>(expected))
    whole.fail("holds a " + to_string(static_cast<RlFileKind>(kind)) + ", expected a " +
               to_string(expected) + " file");
  // 4. The fields, up to the checksum.
  ByteReader r(bytes.substr(0, bytes.size() - kChecksumBytes), source);
  std::array<char, kFixedHeader - 8> fixed{};  // magic, version, kind, size: checked above
  r.raw(fixed.data(), fixed.size(), "fixed header");
  RlFile file;
  RlFileHeader& h = file.header;
  h.kind = expected;
  h.version = version;
  h.config_hash = r.pod<std::uint64_t>("config hash");
  h.obs_preset = r.str("observation preset", kMaxPresetBytes);
  h.obs_size = r.pod<std::int32_t>("observation size");
  h.action_size = r.pod<std::int32_t>("action size");
  if (h.obs_size < 1 || h.obs_size > kMaxDim || h.action_size < 1 || h.action_size > kMaxDim)
    r.fail("implausible observation size " + std::to_string(h.obs_size) + " or action size " +
           std::to_string(h.action_size) + "; corrupt file");
  h.action_low = read_doubles(r, h.action_size, "action low bounds");
  h.action_high = read_doubles(r, h.action_size, "action high bounds");
  if (!(h.action_low.allFinite() && h.action_high.allFinite() &&
        (h.action_low.array() < h.action_high.array()).all()))
    r.fail("action bounds are not finite with low < high; corrupt file");
  // The policy maps actions in float: a finite double bound beyond float's range would
  // become infinite there and every action NaN (found by fuzz_policy).
  if (h.action_low.cwiseAbs().maxCoeff() > kMaxActionBound ||
      h.action_high.cwiseAbs().maxCoeff() > kMaxActionBound)
    r.fail("action bounds beyond +-" + std::to_string(static_cast<long long>(kMaxActionBound)) +
           " (env units); corrupt file");
  read_normalizer(r, h);
  read_method_and_network(r, version, h);
  if (r.boolean("critic flag")) h.critic = nn::load_spec(r, "critic");
  h.config_text = r.str("config text", kMaxConfigBytes);
  const auto payload = r.pod<std::uint64_t>("payload size");
  if (payload != r.remaining())
    r.fail("payload size " + std::to_string(payload) + " does not match the " +
           std::to_string(r.remaining()) + " bytes left; corrupt file");
  file.payload.resize(static_cast<std::size_t>(payload));
  r.raw(file.payload.data(), file.payload.size(), "payload");
  return file;
}

RlFile read_rl_file(const std::string& path, RlFileKind expected) {
  return decode_rl_file(read_file_bytes(path), path, expected);
}

void check_compatible(const RlFileHeader& h, const std::string& source,
                      const std::string& obs_preset, int obs_size, int action_size) {
  if (h.obs_preset != obs_preset || h.obs_size != obs_size)
    throw IoError(source + ": made for observation preset '" + h.obs_preset + "' (" +
                  std::to_string(h.obs_size) +
                  " entries), which does not match this environment's '" + obs_preset + "' (" +
                  std::to_string(obs_size) + " entries)");
  if (h.action_size != action_size)
    throw IoError(source + ": made for " + std::to_string(h.action_size) +
                  " action dimensions, which does not match this environment's " +
                  std::to_string(action_size));
}

// ---- policies ------------------------------------------------------------------------

RlFileHeader make_header(RlFileKind kind, const rl::Policy& policy, const std::string& obs_preset,
                         std::uint64_t config_hash, const std::string& config_text) {
  const rl::PolicyContract c = policy.contract();
  RlFileHeader h;
  h.kind = kind;
  h.method = c.method;
  h.config_hash = config_hash;
  h.config_text = config_text;
  h.obs_preset = obs_preset;
  h.obs_size = c.observation_size;
  h.action_size = c.actions.size();
  h.action_low = c.actions.low;
  h.action_high = c.actions.high;
  h.actor = c.network;
  h.has_normalizer = c.normalizer.enabled();
  if (h.has_normalizer) {
    h.norm_clip = c.normalizer.clip();
    h.norm_eps = c.normalizer.eps();
    h.norm_count = c.normalizer.count();
    h.norm_mean = c.normalizer.mean();
    h.norm_var = c.normalizer.variance();
  }
  return h;
}

std::unique_ptr<rl::Policy> decode_policy(const RlFile& file, const std::string& source) {
  ByteReader payload(file.payload, source + ": " + to_string(file.header.method) + " payload");
  return rl::load_policy_payload(contract_of(file.header), payload);
}

void save_policy_file(const std::string& path, const rl::Policy& policy,
                      const std::string& obs_preset, std::uint64_t config_hash,
                      const std::string& config_text) {
  ByteWriter payload;
  policy.save_payload(payload);
  write_file_atomic(path, encode_rl_file(make_header(RlFileKind::policy, policy, obs_preset,
                                                     config_hash, config_text),
                                         payload.bytes()));
}

std::unique_ptr<rl::Policy> load_policy_file(const std::string& path, const std::string& obs_preset,
                                             int obs_size, int action_size,
                                             std::optional<rl::Method> expected) {
  const RlFile file = read_rl_file(path, RlFileKind::policy);
  check_compatible(file.header, path, obs_preset, obs_size, action_size);
  if (expected && file.header.method != *expected)
    throw IoError(path + ": holds a " + to_string(file.header.method) + " policy, expected a " +
                  to_string(*expected) + " one");
  return decode_policy(file, path);
}

// ---- checkpoints ---------------------------------------------------------------------

void save_checkpoint_file(const std::string& path, const rl::Trainer& trainer,
                          const std::string& obs_preset, std::uint64_t config_hash,
                          const std::string& config_text) {
  ByteWriter payload;
  trainer.save_checkpoint(payload);
  const rl::Learner& learner = trainer.learner();
  RlFileHeader h = make_header(RlFileKind::checkpoint, *learner.make_policy(), obs_preset,
                               config_hash, config_text);
  h.critic = learner.critic_spec();
  write_file_atomic(path, encode_rl_file(h, payload.bytes()));
}

void load_checkpoint_file(const std::string& path, rl::Trainer& trainer,
                          const std::string& obs_preset,
                          std::optional<std::uint64_t> expected_config_hash) {
  restore_checkpoint(read_rl_file(path, RlFileKind::checkpoint), path, trainer, obs_preset,
                     expected_config_hash);
}

void restore_checkpoint(const RlFile& file, const std::string& path, rl::Trainer& trainer,
                        const std::string& obs_preset,
                        std::optional<std::uint64_t> expected_config_hash) {
  const RlFileHeader& h = file.header;
  const rl::Env& env = trainer.env();
  check_compatible(h, path, obs_preset, env.observation_size(), env.action_size());
  if (expected_config_hash && *expected_config_hash != h.config_hash)
    throw IoError(path + ": written with another config (hash " + std::to_string(h.config_hash) +
                  ", this one " + std::to_string(*expected_config_hash) +
                  "); resume with the checkpoint's own config");
  const rl::Learner& learner = trainer.learner();
  if (h.method != learner.method())
    throw IoError(path + ": a " + to_string(h.method) + " checkpoint, this run trains " +
                  to_string(learner.method()));
  if (h.actor != learner.make_policy()->contract().network || h.critic != learner.critic_spec())
    throw IoError(
        path +
        ": its networks have other sizes than the config's (actor_hidden / critic_hidden, "
        "dqn.hidden)");
  ByteReader payload(file.payload, path);
  trainer.load_checkpoint(payload);
}

}  // namespace auvplan::io
