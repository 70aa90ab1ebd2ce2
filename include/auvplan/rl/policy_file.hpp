#pragma once
// Policy and checkpoint files: one versioned, checksummed binary container for a
// trained policy (what `evaluate` and `replay` load) and for a full training
// checkpoint (what `train --resume` loads).
//
// Layout, format version 3 (version 2, which had no method field and always an actor,
// is still read: its files are DDPG policies). All integers little-endian, f64 IEEE-754 binary64, no
// padding; a "str" is a u32 byte count followed by that many bytes (no terminator);
// a "spec" is an MLP architecture:
//   i32 input, i32 output, u32 n_hidden, i32 hidden[n_hidden], u8 hidden_act,
//   u8 output_act (0 relu, 1 tanh, 2 linear), f64 final_layer_init.
//
//   offset  type        field
//   0       u8[8]       magic "AUVRL" 0x0D 0x0A 0x1A ("AUVRL\r\n\x1a": catches text-mode
//                       and truncated-transfer damage, like PNG's signature)
//   8       u32         format version (3)
//   12      u32         kind: 1 = policy, 2 = checkpoint
//   16      u64         file size in bytes, including the trailing checksum
//   24      u64         config hash (the caller's 64-bit hash of the config text,
//                       e.g. fnv1a64 of the resolved YAML; 0 = none)
//   32      str         observation preset name (caller-supplied, e.g. "paper_full")
//           i32         observation size S
//           i32         action size A
//           f64[A]      action low  (env units)
//           f64[A]      action high (env units)
//           u8          normaliser present (0/1); if 1:
//             f64         clip, f64 eps, f64 count,
//             f64[S]      mean, f64[S] variance  (frozen: n = clip((s - mean) / sqrt(var + eps)))
//           u8          method: 0 = DDPG, 1 = DQN, 2 = tabular Q-learning   (version 3)
//           u8          network present (0/1); if 1: spec network          (version 3;
//                       version 2 always has it): DDPG's actor (S -> A, tanh output),
//                       DQN's Q-network (S -> M action values, linear); Q-learning has none
//           u8          critic present (0/1); if 1: spec critic
//           str         config text (the caller's resolved config, e.g. YAML; may be
//                       empty): what `evaluate` rebuilds the environment from
//           u64         payload size P
//           u8[P]       payload
//   size-8  u64         checksum: FNV-1a 64 of bytes [0, size - 8)
//
// Payload of a policy:
//   DDPG        the actor in nn::MlpT::save's format (float parameters, bit-exact);
//   DQN         u32 A, i32 action levels[A], then the Q-network in nn::MlpT::save's format;
//   Q-learning  u32 A, i32 action levels[A], u32 n, i32 bins[n], f64 low[n], f64 high[n], then
//               QTable::save's record (cells in first-visit order, float values).
// Payload of a checkpoint: Trainer::save_checkpoint's stream (DDPG: agent, memory pool,
// random streams, counters, env state) or DiscreteTrainer::save_checkpoint's.
//
// Files are written atomically: to "<path>.tmp.<pid>", flushed and closed, then renamed
// over <path> (std::rename; POSIX rename is atomic within a file system), so a reader
// never sees half a file and a crash leaves the previous file intact. There is no
// fsync: a power loss may lose the newest file, never corrupt the old one's name.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "auvplan/nn/mlp_spec.hpp"
#include <memory>

#include "auvplan/rl/ddpg_policy.hpp"
#include "auvplan/rl/discrete_params.hpp"
#include "auvplan/rl/discrete_policy.hpp"
#include "auvplan/rl/discrete_trainer.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::rl {

/// The format version this build writes.
inline constexpr std::uint32_t kPolicyFileVersion = 3;
/// The oldest version this build still reads.
inline constexpr std::uint32_t kOldestPolicyFileVersion = 2;

/// What a file holds.
enum class RlFileKind : std::uint32_t { policy = 1, checkpoint = 2 };

/// "policy" or "checkpoint".
std::string to_string(RlFileKind kind);

/// Everything in a file before its payload.
struct RlFileHeader {
  RlFileKind kind = RlFileKind::policy;
  std::uint32_t version = kPolicyFileVersion;  // as read; always kPolicyFileVersion when written
  std::uint64_t config_hash = 0;               // caller's hash of the config text, 0 = none
  std::string obs_preset;                      // observation preset name
  int obs_size = 0;                            // S
  int action_size = 0;                         // A
  Eigen::VectorXd action_low;                  // A, env units
  Eigen::VectorXd action_high;                 // A, env units
  bool has_normalizer = false;                 // the fields below are meaningful only if true
  double norm_clip = 0.0;
  double norm_eps = 0.0;
  double norm_count = 0.0;
  Eigen::VectorXd norm_mean;  // S
  Eigen::VectorXd norm_var;   // S
  Method method = Method::ddpg;         // which learner made it
  std::optional<nn::MlpSpec> actor;     // the policy's network (see the layout), none for a table
  std::optional<nn::MlpSpec> critic;
  std::string config_text;  // the resolved config the policy was trained with ("" = none)
};

/// A decoded file: its header and payload bytes.
struct RlFile {
  RlFileHeader header;
  std::string payload;
};

/// 64-bit FNV-1a of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3),
/// e.g. for the config hash.
std::uint64_t fnv1a64(std::string_view bytes) noexcept;

/// Serialises header and payload in the layout above (version and file size are
/// filled in). Aborts on inconsistent sizes in the header.
std::string encode_rl_file(const RlFileHeader& header, std::string_view payload);

/// Parses `bytes` (a whole file), checking in this order: long enough for the fixed
/// header, magic, version, declared file size (truncated or trailing data), checksum,
/// kind == `expected`, then every field. Throws auvplan::IoError with one line
/// "<source>: <what is wrong>" on the first failure.
RlFile decode_rl_file(std::string_view bytes, const std::string& source, RlFileKind expected);

/// Writes `bytes` to `path` atomically (see the header comment). Throws
/// auvplan::IoError naming the path on any failure; the temporary is removed then.
void write_file_atomic(const std::string& path, std::string_view bytes);

/// Reads the whole of `path`. Throws auvplan::IoError naming the path if it cannot.
std::string read_file_bytes(const std::string& path);

/// Reads and decodes `path` (read_file_bytes + decode_rl_file).
RlFile read_rl_file(const std::string& path, RlFileKind expected);

/// Refuses a file made for another environment: throws auvplan::IoError
/// "<source>: ... does not match ..." when the observation preset name or size, or the
/// action size, differ from the caller's environment.
void check_compatible(const RlFileHeader& header, const std::string& source,
                      const std::string& obs_preset, int obs_size, int action_size);

/// The header a policy or checkpoint of `policy` gets (kind, sizes, bounds, normaliser,
/// actor spec); the critic spec is left empty.
RlFileHeader make_header(RlFileKind kind, const DdpgPolicy& policy, const std::string& obs_preset,
                         std::uint64_t config_hash, const std::string& config_text = {});

/// Saves `policy` as a policy file at `path` (atomic). Throws auvplan::IoError.
void save_policy_file(const std::string& path, const DdpgPolicy& policy,
                      const std::string& obs_preset, std::uint64_t config_hash,
                      const std::string& config_text = {});

/// Loads a DDPG policy file and checks it against the caller's environment
/// (check_compatible). Throws auvplan::IoError naming the file (also for another method's).
DdpgPolicy load_policy_file(const std::string& path, const std::string& obs_preset, int obs_size,
                            int action_size);

/// Saves a DQN, Q-learning or DDPG greedy policy (whichever `policy` is) at `path`.
void save_any_policy_file(const std::string& path, const Policy& policy, const std::string& obs_preset,
                          std::uint64_t config_hash, const std::string& config_text = {});

/// Loads a policy file of any method and checks it against the caller's environment.
/// Throws auvplan::IoError naming the file.
std::unique_ptr<Policy> load_any_policy_file(const std::string& path, const std::string& obs_preset, int obs_size,
                                             int action_size);

/// The discrete learners' checkpoint, as save_checkpoint_file / load_checkpoint_file
/// for DDPG (the header records the method and the Q-network's spec, if any).
void save_checkpoint_file(const std::string& path, const DiscreteTrainer& trainer, const std::string& obs_preset,
                          std::uint64_t config_hash, const std::string& config_text = {});
void load_checkpoint_file(const std::string& path, DiscreteTrainer& trainer, const std::string& obs_preset,
                          std::optional<std::uint64_t> expected_config_hash = std::nullopt);

/// Saves the trainer's complete state as a checkpoint file at `path` (atomic). Throws
/// auvplan::IoError (also mid-episode with an env that cannot snapshot its state).
void save_checkpoint_file(const std::string& path, const Trainer& trainer,
                          const std::string& obs_preset, std::uint64_t config_hash,
                          const std::string& config_text = {});

/// Loads a checkpoint file into `trainer` (built from the checkpoint's config). Checks
/// the kind, the environment (check_compatible against trainer.env()), the network
/// specs, and, when `expected_config_hash` is given, that the config hash is the same.
/// Throws auvplan::IoError naming the file.
void load_checkpoint_file(const std::string& path, Trainer& trainer, const std::string& obs_preset,
                          std::optional<std::uint64_t> expected_config_hash = std::nullopt);

}  // namespace auvplan::rl
