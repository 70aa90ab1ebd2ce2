#include "auvplan/rl/policy_file.hpp"

#include <unistd.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "auvplan/core/error.hpp"
#include "rl/binary_stream.hpp"

namespace auvplan::rl {

static_assert(std::endian::native == std::endian::little, "policy files are little-endian");

namespace {

constexpr char kMagic[8] = {'A', 'U', 'V', 'R', 'L', '\r', '\n', '\x1a'};
// magic, version, kind, file size, config hash.
constexpr std::size_t kFixedHeader = 8 + 4 + 4 + 8 + 8;
constexpr std::size_t kChecksumBytes = 8;
// Upper bounds that reject garbage sizes before anything is allocated.
constexpr std::uint32_t kMaxPresetBytes = 4096;
constexpr std::uint32_t kMaxConfigBytes = 16u << 20;
constexpr std::int32_t kMaxDim = 1 << 20;
constexpr std::uint32_t kMaxHidden = 64;

// ---- encoding ----

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  void str(const std::string& s) {
    pod<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void vec(const Eigen::VectorXd& v) {
    raw(v.data(), static_cast<std::size_t>(v.size()) * sizeof(double));
  }
  void spec(const nn::MlpSpec& s) {
    pod<std::int32_t>(s.input);
    pod<std::int32_t>(s.output);
    pod<std::uint32_t>(static_cast<std::uint32_t>(s.hidden.size()));
    for (int w : s.hidden) pod<std::int32_t>(w);
    pod<std::uint8_t>(activation_code(s.hidden_act));
    pod<std::uint8_t>(activation_code(s.output_act));
    pod<double>(s.final_layer_init);
  }
  std::string& bytes() { return bytes_; }

  static std::uint8_t activation_code(nn::Activation a) {
    switch (a) {
      case nn::Activation::relu:
        return 0;
      case nn::Activation::tanh:
        return 1;
      case nn::Activation::linear:
        return 2;
    }
    return 255;
  }

 private:
  std::string bytes_;
};

// ---- decoding: every read is bounds-checked and names the file ----

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const { throw IoError(source_ + ": " + what); }

  void need(std::size_t n, const char* field) const {
    if (pos_ + n > end_)
      fail(std::string("file ends inside the ") + field + "; it is truncated or corrupt");
  }
  template <class T>
  T pod(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str(const char* field, std::uint32_t max_bytes = kMaxPresetBytes) {
    const auto n = pod<std::uint32_t>(field);
    if (n > max_bytes)
      fail(std::string(field) + " is " + std::to_string(n) + " bytes long; corrupt file");
    need(n, field);
    std::string s(bytes_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  Eigen::VectorXd vec(Eigen::Index n, const char* field) {
    need(static_cast<std::size_t>(n) * sizeof(double), field);
    Eigen::VectorXd v(n);
    std::memcpy(v.data(), bytes_.data() + pos_, static_cast<std::size_t>(n) * sizeof(double));
    pos_ += static_cast<std::size_t>(n) * sizeof(double);
    return v;
  }
  nn::Activation activation(const char* field) {
    switch (pod<std::uint8_t>(field)) {
      case 0:
        return nn::Activation::relu;
      case 1:
        return nn::Activation::tanh;
      case 2:
        return nn::Activation::linear;
      default:
        fail(std::string("unknown activation code in the ") + field);
    }
  }
  nn::MlpSpec spec(const char* which) {
    nn::MlpSpec s;
    s.input = pod<std::int32_t>(which);
    s.output = pod<std::int32_t>(which);
    const auto n = pod<std::uint32_t>(which);
    if (n > kMaxHidden)
      fail(std::string(which) + " spec lists " + std::to_string(n) +
           " hidden layers; corrupt file");
    s.hidden.resize(n);
    for (int& w : s.hidden) w = pod<std::int32_t>(which);
    s.hidden_act = activation(which);
    s.output_act = activation(which);
    s.final_layer_init = pod<double>(which);
    if (!validate(s).empty())
      fail(std::string("invalid ") + which + " spec: " + format_issues(validate(s)));
    return s;
  }
  std::size_t pos() const { return pos_; }
  void set_end(std::size_t end) { end_ = end; }
  const std::string& source() const { return source_; }

 private:
  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t end_ = std::string_view::npos;
};

std::uint8_t method_code(Method m) {
  switch (m) {
    case Method::ddpg:
      return 0;
    case Method::dqn:
      return 1;
    case Method::qlearning:
      return 2;
  }
  return 255;
}

// Version 2 files are DDPG policies and always hold the actor.
void read_method_and_network(Reader& r, std::uint32_t version, RlFileHeader& h) {
  bool has_network = true;
  if (version >= 3) {
    const auto code = r.pod<std::uint8_t>("method");
    if (code > 2) r.fail("unknown method code " + std::to_string(code) + "; corrupt file");
    h.method = code == 0 ? Method::ddpg : code == 1 ? Method::dqn : Method::qlearning;
    has_network = r.pod<std::uint8_t>("network flag") != 0;
  }
  if (has_network != (h.method != Method::qlearning))
    r.fail("a " + to_string(h.method) + " file " + (has_network ? "with" : "without") + " a network; corrupt file");
  if (!has_network) return;
  h.actor = r.spec("network");
  const bool outputs_fit = h.method == Method::ddpg ? h.actor->output == h.action_size : h.actor->output >= 2;
  if (h.actor->input != h.obs_size || !outputs_fit)
    r.fail("the network maps " + std::to_string(h.actor->input) + " -> " + std::to_string(h.actor->output) +
           " but the file declares " + std::to_string(h.obs_size) + " observations and " +
           std::to_string(h.action_size) + " actions; corrupt file");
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

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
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
  Writer w;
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
  w.vec(h.action_low);
  w.vec(h.action_high);
  w.pod<std::uint8_t>(h.has_normalizer ? 1 : 0);
  if (h.has_normalizer) {
    w.pod<double>(h.norm_clip);
    w.pod<double>(h.norm_eps);
    w.pod<double>(h.norm_count);
    w.vec(h.norm_mean);
    w.vec(h.norm_var);
  }
  // Method, network specs, payload, checksum.
  w.pod<std::uint8_t>(method_code(h.method));
  w.pod<std::uint8_t>(h.actor ? 1 : 0);
  if (h.actor) w.spec(*h.actor);
  w.pod<std::uint8_t>(h.critic ? 1 : 0);
  if (h.critic) w.spec(*h.critic);
  w.str(h.config_text);
  w.pod<std::uint64_t>(payload.size());
  w.raw(payload.data(), payload.size());
  std::string& bytes = w.bytes();
  const std::uint64_t size = bytes.size() + kChecksumBytes;
  std::memcpy(bytes.data() + 16, &size, sizeof size);
  const std::uint64_t sum = fnv1a64(bytes);
  w.pod<std::uint64_t>(sum);
  return std::move(bytes);
}

RlFile decode_rl_file(std::string_view bytes, const std::string& source, RlFileKind expected) {
  Reader r(bytes, source);
  // 1. Long enough, magic, version, declared size: the cheap refusals first.
  if (bytes.size() < kFixedHeader + kChecksumBytes)
    r.fail("only " + std::to_string(bytes.size()) +
           " bytes, shorter than any policy or checkpoint file (" +
           std::to_string(kFixedHeader + kChecksumBytes) + "); it is truncated or not such a file");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    r.fail(
        "bad magic: not an auvplan policy or checkpoint file (or damaged by a text-mode transfer)");
  r.set_end(bytes.size());
  r.pod<std::uint64_t>("magic");
  const auto version = r.pod<std::uint32_t>("format version");
  if (version < kOldestPolicyFileVersion || version > kPolicyFileVersion)
    r.fail("format version " + std::to_string(version) + " is not supported; this build reads versions " +
           std::to_string(kOldestPolicyFileVersion) + " to " + std::to_string(kPolicyFileVersion));
  const auto kind = r.pod<std::uint32_t>("kind");
  const auto size = r.pod<std::uint64_t>("file size");
  if (size > bytes.size())
    r.fail("truncated: the header says " + std::to_string(size) + " bytes, the file has " +
           std::to_string(bytes.size()));
  if (size < bytes.size())
    r.fail("the header says " + std::to_string(size) + " bytes but the file has " +
           std::to_string(bytes.size()) + "; trailing data, the file is corrupt");
  // 2. The checksum covers everything before it.
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - kChecksumBytes, kChecksumBytes);
  if (fnv1a64(bytes.substr(0, bytes.size() - kChecksumBytes)) != stored)
    r.fail("checksum mismatch: the file is corrupt (damaged on disk or in transfer)");
  // 3. The kind the caller wants.
  if (kind != static_cast<std::uint32_t>(expected))
    r.fail("holds a " + to_string(static_cast<RlFileKind>(kind)) + ", expected a " +
           to_string(expected) + " file");
  // 4. The fields.
  r.set_end(bytes.size() - kChecksumBytes);
  RlFile file;
  RlFileHeader& h = file.header;
  h.kind = expected;
  h.version = version;
  h.config_hash = r.pod<std::uint64_t>("config hash");
  h.obs_preset = r.str("observation preset");
  h.obs_size = r.pod<std::int32_t>("observation size");
  h.action_size = r.pod<std::int32_t>("action size");
  if (h.obs_size < 1 || h.obs_size > kMaxDim || h.action_size < 1 || h.action_size > kMaxDim)
    r.fail("implausible observation size " + std::to_string(h.obs_size) + " or action size " +
           std::to_string(h.action_size) + "; corrupt file");
  h.action_low = r.vec(h.action_size, "action low bounds");
  h.action_high = r.vec(h.action_size, "action high bounds");
  if (!(h.action_low.allFinite() && h.action_high.allFinite() &&
        (h.action_low.array() < h.action_high.array()).all()))
    r.fail("action bounds are not finite with low < high; corrupt file");
  h.has_normalizer = r.pod<std::uint8_t>("normaliser flag") != 0;
  if (h.has_normalizer) {
    h.norm_clip = r.pod<double>("normaliser");
    h.norm_eps = r.pod<double>("normaliser");
    h.norm_count = r.pod<double>("normaliser");
    h.norm_mean = r.vec(h.obs_size, "normaliser mean");
    h.norm_var = r.vec(h.obs_size, "normaliser variance");
    if (!(h.norm_clip > 0 && h.norm_eps > 0 && h.norm_count >= 0 && h.norm_mean.allFinite() &&
          h.norm_var.allFinite() && (h.norm_var.array() >= 0).all()))
      r.fail("normaliser statistics are invalid; corrupt file");
  }
  read_method_and_network(r, version, h);
  if (r.pod<std::uint8_t>("critic flag") != 0) h.critic = r.spec("critic");
  h.config_text = r.str("config text", kMaxConfigBytes);
  const auto payload = r.pod<std::uint64_t>("payload size");
  if (payload != bytes.size() - kChecksumBytes - r.pos())
    r.fail("payload size " + std::to_string(payload) + " does not match the " +
           std::to_string(bytes.size() - kChecksumBytes - r.pos()) + " bytes left; corrupt file");
  file.payload.assign(bytes.data() + r.pos(), payload);
  return file;
}

// ---- files ---------------------------------------------------------------------------

void write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw IoError(path + ": cannot create the temporary file " + tmp +
                    " (does the directory exist?)");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw IoError(path + ": writing " + std::to_string(bytes.size()) +
                    " bytes failed (disk full?)");
    }
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw IoError(path + ": closing the temporary file failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename " + tmp + " over it");
  }
}

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open the file for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw IoError(path + ": reading the file failed");
  return std::move(buf).str();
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

// ---- policies and checkpoints --------------------------------------------------------

namespace {

RlFileHeader base_header(RlFileKind kind, Method method, const Policy& policy, const std::string& obs_preset,
                         std::uint64_t config_hash, const std::string& config_text) {
  RlFileHeader h;
  h.kind = kind;
  h.method = method;
  h.config_hash = config_hash;
  h.config_text = config_text;
  h.obs_preset = obs_preset;
  h.obs_size = policy.observation_size();
  h.action_size = policy.action_size();
  h.action_low = policy.actions().low;
  h.action_high = policy.actions().high;
  return h;
}

}  // namespace

RlFileHeader make_header(RlFileKind kind, const DdpgPolicy& policy, const std::string& obs_preset,
                         std::uint64_t config_hash, const std::string& config_text) {
  RlFileHeader h = base_header(kind, Method::ddpg, policy, obs_preset, config_hash, config_text);
  const ObsNormalizer& n = policy.normalizer();
  h.has_normalizer = n.enabled();
  if (h.has_normalizer) {
    h.norm_clip = n.clip();
    h.norm_eps = n.eps();
    h.norm_count = n.count();
    h.norm_mean = n.mean();
    h.norm_var = n.variance();
  }
  h.actor = policy.actor().spec();
  return h;
}

void save_policy_file(const std::string& path, const DdpgPolicy& policy,
                      const std::string& obs_preset, std::uint64_t config_hash,
                      const std::string& config_text) {
  std::ostringstream payload;
  policy.actor().save(payload);
  if (!payload) throw IoError(path + ": serialising the actor failed");
  write_file_atomic(path,
                    encode_rl_file(make_header(RlFileKind::policy, policy, obs_preset, config_hash, config_text),
                                   std::move(payload).str()));
}

DdpgPolicy load_policy_file(const std::string& path, const std::string& obs_preset, int obs_size,
                            int action_size) {
  const RlFile file = read_rl_file(path, RlFileKind::policy);
  const RlFileHeader& h = file.header;
  check_compatible(h, path, obs_preset, obs_size, action_size);
  // The actor, then the frozen normaliser and the action map of the header.
  nn::Mlp actor;
  try {
    std::istringstream in(file.payload);
    actor = nn::Mlp::load(in);
  } catch (const IoError& e) {
    throw IoError(path + ": actor payload: " + e.what());
  }
  if (h.method != Method::ddpg)
    throw IoError(path + ": holds a " + to_string(h.method) + " policy, expected a ddpg one");
  if (!(actor.spec() == h.actor) || actor.spec().output_act != nn::Activation::tanh)
    throw IoError(
        path +
        ": the actor in the payload does not match the header's spec (or lacks a tanh output)");
  ObsNormalizer norm(h.obs_size, h.has_normalizer, h.has_normalizer ? h.norm_clip : 10.0,
                     h.has_normalizer ? h.norm_eps : 1e-8);
  if (h.has_normalizer) norm.set_statistics(h.norm_mean, h.norm_var, h.norm_count);
  return DdpgPolicy(std::move(actor), std::move(norm), ActionMap(h.action_low, h.action_high));
}

void save_checkpoint_file(const std::string& path, const Trainer& trainer,
                          const std::string& obs_preset, std::uint64_t config_hash,
                          const std::string& config_text) {
  std::ostringstream payload;
  trainer.save_checkpoint(payload);
  RlFileHeader h =
      make_header(RlFileKind::checkpoint, trainer.agent().policy(), obs_preset, config_hash, config_text);
  h.critic = trainer.agent().critic().spec();
  write_file_atomic(path, encode_rl_file(h, std::move(payload).str()));
}

void load_checkpoint_file(const std::string& path, Trainer& trainer, const std::string& obs_preset,
                          std::optional<std::uint64_t> expected_config_hash) {
  const RlFile file = read_rl_file(path, RlFileKind::checkpoint);
  const RlFileHeader& h = file.header;
  Env& env = trainer.env();
  check_compatible(h, path, obs_preset, env.observation_size(), env.action_size());
  if (expected_config_hash && *expected_config_hash != h.config_hash)
    throw IoError(path + ": written with another config (hash " + std::to_string(h.config_hash) +
                  ", this one " + std::to_string(*expected_config_hash) +
                  "); resume with the checkpoint's own config");
  if (h.method != Method::ddpg)
    throw IoError(path + ": a " + to_string(h.method) + " checkpoint, this run trains ddpg");
  if (!(h.actor == trainer.agent().actor().spec()) || !h.critic ||
      !(*h.critic == trainer.agent().critic().spec()))
    throw IoError(path +
                  ": its networks have other sizes than the config's actor_hidden / critic_hidden");
  try {
    std::istringstream in(file.payload);
    trainer.load_checkpoint(in);
  } catch (const IoError& e) {
    throw IoError(path + ": " + e.what());
  }
}

// ---- the discrete learners' policies and checkpoints --------------------------------

namespace {

void write_grid(std::ostream& out, const StateGrid& g) {
  detail::write_pod<std::uint32_t>(out, static_cast<std::uint32_t>(g.dimensions()));
  for (int b : g.bins()) detail::write_pod<std::int32_t>(out, b);
  for (double v : g.low()) detail::write_pod<double>(out, v);
  for (double v : g.high()) detail::write_pod<double>(out, v);
}

StateGrid read_grid(std::istream& in, const char* owner, int obs_size) {
  const auto n = detail::read_pod<std::uint32_t>(in, owner, "grid size");
  if (static_cast<int>(n) != obs_size)
    throw IoError(std::string(owner) + ": the grid has " + std::to_string(n) + " entries, the observation " +
                  std::to_string(obs_size) + "; corrupt file");
  std::vector<int> bins(n);
  std::vector<double> low(n), high(n);
  for (int& b : bins) b = detail::read_pod<std::int32_t>(in, owner, "grid bins");
  for (double& v : low) v = detail::read_pod<double>(in, owner, "grid low");
  for (double& v : high) v = detail::read_pod<double>(in, owner, "grid high");
  for (std::uint32_t i = 0; i < n; ++i)
    if (bins[i] < 1 || !(low[i] < high[i]))
      throw IoError(std::string(owner) + ": grid entry " + std::to_string(i) + " is invalid; corrupt file");
  return StateGrid(std::move(bins), std::move(low), std::move(high));
}

void write_levels(std::ostream& out, const std::vector<int>& levels) {
  detail::write_pod<std::uint32_t>(out, static_cast<std::uint32_t>(levels.size()));
  for (int n : levels) detail::write_pod<std::int32_t>(out, n);
}

std::string discrete_payload(const Policy& policy, Method& method, std::optional<nn::MlpSpec>& network) {
  std::ostringstream out;
  if (const auto* dqn = dynamic_cast<const DqnPolicy*>(&policy)) {
    method = Method::dqn;
    network = dqn->network().spec();
    write_levels(out, dqn->discrete_actions().levels());
    dqn->network().save(out);
  } else if (const auto* table = dynamic_cast<const QTablePolicy*>(&policy)) {
    method = Method::qlearning;
    write_levels(out, table->discrete_actions().levels());
    write_grid(out, table->grid());
    table->table().save(out);
  } else {
    AUVPLAN_CHECK(false, "save_any_policy_file: unknown policy type");
  }
  return std::move(out).str();
}

DiscreteActions read_actions(std::istream& in, const RlFileHeader& h, const char* owner) {
  const auto n = detail::read_pod<std::uint32_t>(in, owner, "action level count");
  if (static_cast<int>(n) != h.action_size)
    throw IoError(std::string(owner) + ": " + std::to_string(n) + " action level counts for " +
                  std::to_string(h.action_size) + " action dimensions; corrupt file");
  std::vector<int> levels(n);
  for (int& k : levels) {
    k = detail::read_pod<std::int32_t>(in, owner, "action levels");
    if (k < 1 || k > 9 || k % 2 == 0)
      throw IoError(std::string(owner) + ": action levels " + std::to_string(k) + " is not odd in [1, 9]; corrupt file");
  }
  return DiscreteActions(ActionMap(h.action_low, h.action_high), std::move(levels));
}

std::unique_ptr<Policy> decode_discrete_policy(const RlFile& file, const std::string& path) {
  const RlFileHeader& h = file.header;
  std::istringstream in(file.payload);
  const std::string owner = path + ": " + to_string(h.method) + " payload";
  DiscreteActions actions = read_actions(in, h, owner.c_str());
  if (h.method == Method::dqn) {
    nn::Mlp q = nn::Mlp::load(in);
    if (!(q.spec() == h.actor) || q.output_size() != actions.size())
      throw IoError(path + ": the Q-network in the payload does not match the header's spec and action levels");
    return std::make_unique<DqnPolicy>(std::move(q), std::move(actions));
  }
  StateGrid grid = read_grid(in, owner.c_str(), h.obs_size);
  QTable table(actions.size(), 0.0f, 1);
  table.load(in, owner.c_str());
  return std::make_unique<QTablePolicy>(std::move(grid), std::move(table), std::move(actions));
}

}  // namespace

void save_any_policy_file(const std::string& path, const Policy& policy, const std::string& obs_preset,
                          std::uint64_t config_hash, const std::string& config_text) {
  if (const auto* ddpg = dynamic_cast<const DdpgPolicy*>(&policy))
    return save_policy_file(path, *ddpg, obs_preset, config_hash, config_text);
  Method method = Method::dqn;
  std::optional<nn::MlpSpec> network;
  const std::string payload = discrete_payload(policy, method, network);
  RlFileHeader h = base_header(RlFileKind::policy, method, policy, obs_preset, config_hash, config_text);
  h.actor = network;
  write_file_atomic(path, encode_rl_file(h, payload));
}

std::unique_ptr<Policy> load_any_policy_file(const std::string& path, const std::string& obs_preset, int obs_size,
                                             int action_size) {
  const RlFile file = read_rl_file(path, RlFileKind::policy);
  check_compatible(file.header, path, obs_preset, obs_size, action_size);
  if (file.header.method == Method::ddpg)
    return std::make_unique<DdpgPolicy>(load_policy_file(path, obs_preset, obs_size, action_size));
  try {
    return decode_discrete_policy(file, path);
  } catch (const IoError& e) {
    throw IoError(path + ": " + e.what());
  }
}

void save_checkpoint_file(const std::string& path, const DiscreteTrainer& trainer, const std::string& obs_preset,
                          std::uint64_t config_hash, const std::string& config_text) {
  std::ostringstream payload;
  trainer.save_checkpoint(payload);
  const std::unique_ptr<Policy> policy = trainer.agent().make_policy();
  RlFileHeader h =
      base_header(RlFileKind::checkpoint, trainer.agent().method(), *policy, obs_preset, config_hash, config_text);
  h.actor = trainer.agent().network_spec();
  write_file_atomic(path, encode_rl_file(h, std::move(payload).str()));
}

void load_checkpoint_file(const std::string& path, DiscreteTrainer& trainer, const std::string& obs_preset,
                          std::optional<std::uint64_t> expected_config_hash) {
  const RlFile file = read_rl_file(path, RlFileKind::checkpoint);
  const RlFileHeader& h = file.header;
  check_compatible(h, path, obs_preset, trainer.env().observation_size(), trainer.env().action_size());
  if (h.method != trainer.agent().method())
    throw IoError(path + ": a " + to_string(h.method) + " checkpoint, this run trains " +
                  to_string(trainer.agent().method()));
  if (expected_config_hash && *expected_config_hash != h.config_hash)
    throw IoError(path + ": written with another config (hash " + std::to_string(h.config_hash) + ", this one " +
                  std::to_string(*expected_config_hash) + "); resume with the checkpoint's own config");
  if (h.actor != trainer.agent().network_spec())
    throw IoError(path + ": its Q-network has other sizes than the config's dqn.hidden");
  try {
    std::istringstream in(file.payload);
    trainer.load_checkpoint(in);
  } catch (const IoError& e) {
    throw IoError(path + ": " + e.what());
  }
}

}  // namespace auvplan::rl
