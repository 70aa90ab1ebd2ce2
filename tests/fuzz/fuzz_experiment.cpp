// The experiment file reader (experiment::parse_experiment), relative paths against
// configs/experiments/ so the shipped files' base configs and scenarios resolve.
#include "auvplan/experiment/experiment_config.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse([&] {
    (void)experiment::parse_experiment(fuzz::as_text(data, size),
                                       AUVPLAN_SOURCE_DIR "/configs/experiments/fuzz.yaml");
  });
  return 0;
}
