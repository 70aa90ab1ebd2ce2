// The episode metadata reader (io::parse_episode_meta, which parses the embedded config and
// scenario too).
#include "auvplan/io/episode_meta.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse(
      [&] { (void)io::parse_episode_meta(fuzz::as_text(data, size), "fuzz.meta.yaml"); });
  return 0;
}
