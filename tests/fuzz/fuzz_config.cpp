// The run config reader (io::parse_config), relative paths against configs/.
#include "auvplan/io/config.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse([&] {
    const io::RunConfig c =
        io::parse_config(fuzz::as_text(data, size), AUVPLAN_SOURCE_DIR "/configs/fuzz.yaml");
    (void)io::to_yaml(c);
  });
  return 0;
}
