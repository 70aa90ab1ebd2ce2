#include "fuzz/fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "auvplan/core/byte_codec.hpp"

namespace auvplan::fuzz {

namespace {
// The RL file layout (io/policy_file.hpp): u64 file size at offset 16, checksum last.
constexpr std::size_t kSizeOffset = 16, kFixedHeader = 32, kChecksumBytes = 8;
}  // namespace

void finding(const std::string& why) {
  std::fprintf(stderr, "fuzz finding: %s\n", why.c_str());
  std::abort();
}

std::string reseal_rl_file(std::string_view bytes) {
  std::string out(bytes);
  if (out.size() < kFixedHeader) return out;
  const std::uint64_t size = out.size();
  std::memcpy(out.data() + kSizeOffset, &size, sizeof size);
  const std::uint64_t sum = fnv1a64(std::string_view(out).substr(0, out.size() - kChecksumBytes));
  std::memcpy(out.data() + out.size() - kChecksumBytes, &sum, sizeof sum);
  return out;
}

}  // namespace auvplan::fuzz
