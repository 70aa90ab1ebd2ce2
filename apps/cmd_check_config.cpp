// auvplan check-config FILE: validates a config, scenario or experiment file and
// prints the resolved values (every default filled in) as YAML, or every problem
// found, one line each.

#include <iostream>

#include "auvplan/core/error.hpp"
#include "auvplan/experiment/experiment_config.hpp"
#include "auvplan/io/config.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

void check(const std::string& file) {
  switch (io::detect_file_kind(file)) {
    case io::FileKind::scenario: {
      const io::ScenarioFile s = io::load_scenario(file);
      std::cout << "# " << file << ": valid scenario file\n" << io::to_yaml(s);
      return;
    }
    case io::FileKind::experiment: {
      const experiment::ExperimentConfig e = experiment::load_experiment(file);
      std::cout << "# " << file << ": valid experiment file: " << e.methods.size()
                << " method(s) x " << e.scenarios.size() << " scenario(s) x " << e.seeds.size()
                << " seed(s)\n";
      return;
    }
    case io::FileKind::config: {
      const io::RunConfig c = io::load_config(file);
      std::cout << "# " << file << ": valid config file\n" << io::to_yaml(c);
      if (!c.scenario_path.empty()) {
        io::load_scenario(c.scenario_path);
        std::cout << "# its scenario " << c.scenario_path << " is valid too\n";
      }
      return;
    }
  }
}

}  // namespace

Command add_check_config(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "check-config",
      "Validate a config, scenario or experiment file and print its resolved values");
  auto file = std::make_shared<std::string>();
  app->add_option("file", *file, "Config, scenario or experiment YAML file")->required();
  return {app, [file]() {
            // Listing every problem is this command's job; the others print the first (main.cpp).
            try {
              check(*file);
            } catch (const ConfigError& e) {
              for (const LocatedIssue& issue : e.issues())
                std::cerr << "auvplan check-config: " << to_string(issue) << '\n';
              return kExitBadInput;
            }
            return kExitOk;
          }};
}

}  // namespace auvplan::cli
