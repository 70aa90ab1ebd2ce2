#pragma once
// Policy and checkpoint files: one versioned, checksummed binary container for a
// trained policy (what `evaluate` and `replay` load) and for a full training
// checkpoint (what `train --resume` loads), written and read through the one byte
// codec (core/byte_codec.hpp).
//
// Layout, format version 3 (version 2, which had no method field and always an actor,
// is still read: its files are DDPG policies). All integers little-endian, f64 IEEE-754 binary64,
// no padding; a "str" is a u32 byte count followed by that many bytes (no terminator); a "spec" is
// an MLP architecture:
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
// Payload of a policy is the policy's own (rl::Policy::save_payload), read back by the
// loader of the header's method (rl::load_policy_payload). Payload of a checkpoint:
// rl::Trainer::save_checkpoint's record (counters, random streams, env state, and the
// learner's networks, optimisers and memory pool).
//
// Files are written atomically (io::write_file_atomic): a reader never sees half a
// file and a crash leaves the previous file intact.
//
// Bounds checked before anything is allocated: the preset name is at most 4 KiB, the
// config text at most 16 MiB, observation and action sizes at most 2^20, |action bounds| at
// most kMaxActionBound, a network
// spec at most 64 hidden layers; every vector and the payload must fit the bytes left.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "auvplan/nn/mlp_spec.hpp"
#include "auvplan/rl/method.hpp"
#include "auvplan/rl/policy.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::io {

/// The format version this build writes.
inline constexpr std::uint32_t kPolicyFileVersion = 3;
/// The oldest version this build still reads.
inline constexpr std::uint32_t kOldestPolicyFileVersion = 2;
/// The largest |action bound| a file may hold (env units: forces in N, moments in N m); a
/// policy computes its actions in float.
inline constexpr double kMaxActionBound = 1e9;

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
  Eigen::VectorXd norm_mean;             // S
  Eigen::VectorXd norm_var;              // S
  rl::Method method = rl::Method::ddpg;  // which learner made it
  std::optional<nn::MlpSpec> actor;      // the policy's network (see the layout), none for a table
  std::optional<nn::MlpSpec> critic;
  std::string config_text;  // the resolved config the policy was trained with ("" = none)
};

/// A decoded file: its header and payload bytes.
struct RlFile {
  RlFileHeader header;
  std::string payload;
};

/// Serialises header and payload in the layout above (version and file size are
/// filled in). Aborts on inconsistent sizes in the header.
std::string encode_rl_file(const RlFileHeader& header, std::string_view payload);

/// Parses `bytes` (a whole file), checking in this order: long enough for the fixed
/// header, magic, version, declared file size (truncated or trailing data), checksum,
/// kind == `expected`, then every field. Throws auvplan::IoError with one line
/// "<source>: <what is wrong>" on the first failure.
RlFile decode_rl_file(std::string_view bytes, const std::string& source, RlFileKind expected);

/// Reads and decodes `path` (read_file_bytes + decode_rl_file).
RlFile read_rl_file(const std::string& path, RlFileKind expected);

/// Refuses a file made for another environment: throws auvplan::IoError
/// "<source>: ... does not match ..." when the observation preset name or size, or the
/// action size, differ from the caller's environment.
void check_compatible(const RlFileHeader& header, const std::string& source,
                      const std::string& obs_preset, int obs_size, int action_size);

/// The header a policy or checkpoint of `policy` gets (kind, method, sizes, bounds,
/// normaliser, network spec); the critic spec is left empty.
RlFileHeader make_header(RlFileKind kind, const rl::Policy& policy, const std::string& obs_preset,
                         std::uint64_t config_hash, const std::string& config_text = {});

/// The policy of a decoded policy file (the loader of its method). Throws
/// auvplan::IoError naming `source` when the payload is corrupt.
std::unique_ptr<rl::Policy> decode_policy(const RlFile& file, const std::string& source);

/// Saves `policy` (any method) as a policy file at `path` (atomic). Throws auvplan::IoError.
void save_policy_file(const std::string& path, const rl::Policy& policy,
                      const std::string& obs_preset, std::uint64_t config_hash,
                      const std::string& config_text = {});

/// Loads a policy file and checks it against the caller's environment
/// (check_compatible) and, when given, the method. Throws auvplan::IoError naming the file.
std::unique_ptr<rl::Policy> load_policy_file(const std::string& path, const std::string& obs_preset,
                                             int obs_size, int action_size,
                                             std::optional<rl::Method> expected = std::nullopt);

/// Saves the trainer's complete state as a checkpoint file at `path` (atomic). Throws
/// auvplan::IoError (also mid-episode with an env that cannot snapshot its state).
void save_checkpoint_file(const std::string& path, const rl::Trainer& trainer,
                          const std::string& obs_preset, std::uint64_t config_hash,
                          const std::string& config_text = {});

/// Loads a checkpoint file into `trainer` (built from the checkpoint's config). Checks
/// the kind, the environment (check_compatible against trainer.env()), the config hash
/// when `expected_config_hash` is given, the method and the network specs. Throws
/// auvplan::IoError naming the file.
void load_checkpoint_file(const std::string& path, rl::Trainer& trainer,
                          const std::string& obs_preset,
                          std::optional<std::uint64_t> expected_config_hash = std::nullopt);

/// load_checkpoint_file on a checkpoint already read (read_rl_file), so a caller can check
/// its header first without reading a large file twice; `path` names it in errors.
void restore_checkpoint(const RlFile& file, const std::string& path, rl::Trainer& trainer,
                        const std::string& obs_preset,
                        std::optional<std::uint64_t> expected_config_hash = std::nullopt);

}  // namespace auvplan::io
