// auvplan check-config FILE: validates a config or scenario file and prints the
// resolved values (every default filled in) as YAML.

#include <iostream>

#include "auvplan/io/config.hpp"
#include "command.hpp"

namespace auvplan::cli {

Command add_check_config(CLI::App& parent) {
  auto* app = parent.add_subcommand("check-config", "Validate a config or scenario file and print its resolved values");
  auto file = std::make_shared<std::string>();
  app->add_option("file", *file, "Config or scenario YAML file")->required();
  return {app, [file]() {
            if (io::detect_file_kind(*file) == io::FileKind::scenario) {
              const io::ScenarioFile s = io::load_scenario(*file);
              std::cout << "# " << *file << ": valid scenario file\n" << io::to_yaml(s);
            } else {
              const io::RunConfig c = io::load_config(*file);
              std::cout << "# " << *file << ": valid config file\n" << io::to_yaml(c);
              if (!c.scenario_path.empty()) {
                const io::ScenarioFile s = io::load_scenario(c.scenario_path);
                std::cout << "# its scenario " << c.scenario_path << " is valid too\n";
              }
            }
            return kExitOk;
          }};
}

}  // namespace auvplan::cli
