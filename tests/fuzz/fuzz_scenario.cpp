// The scenario reader (io::parse_scenario).
#include "auvplan/io/config.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse([&] {
    const io::ScenarioFile s = io::parse_scenario(
        fuzz::as_text(data, size), AUVPLAN_SOURCE_DIR "/configs/scenarios/fuzz.yaml");
    (void)io::to_yaml(s);
  });
  return 0;
}
