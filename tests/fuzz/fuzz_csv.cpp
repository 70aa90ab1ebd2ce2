// The two CSV readers: numeric tables (io::parse_csv: actions, episode logs, train logs),
// with each of its number rules, and an experiment's results.csv
// (experiment::parse_results_csv).
#include "auvplan/experiment/report.hpp"
#include "auvplan/io/files.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  const std::string text = fuzz::as_text(data, size);
  for (const bool inf : {false, true})
    for (const bool nan : {false, true})
      fuzz::expect_accept_or_refuse([&] {
        const io::CsvTable t = io::parse_csv(text, "fuzz.csv", inf, nan);
        for (const auto& row : t.rows)
          if (row.size() != t.header.size())
            fuzz::finding("a row wider or narrower than its header");
      });
  fuzz::expect_accept_or_refuse([&] { (void)experiment::parse_results_csv(text, "results.csv"); });
  return 0;
}
