#pragma once
// The paper's simulation set-up (Section IV-A) as the tests use it.

#include <optional>
#include <vector>

#include "auvplan/core/types.hpp"
#include "auvplan/io/config.hpp"
#include "support/files.hpp"

namespace auvplan::test {

/// The three surface buoys of the paper scenario.
inline const std::vector<Vec3> kPaperBuoys = {Vec3(5, 2, 0), Vec3(4, 7.5, 0), Vec3(10, 9.5, 0)};

/// configs/scenarios/paper_sim.yaml as shipped.
inline std::optional<io::ScenarioFile> paper_scenario() {
  return io::load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
}

}  // namespace auvplan::test
