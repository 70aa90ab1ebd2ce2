// auvplan: one CLI, a subcommand per job. Exceptions from the library become
// one line on stderr and an exit code; nothing else happens here.

#include <filesystem>
#include <iostream>

#include "auvplan/core/error.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  using namespace auvplan::cli;
  CLI::App app{"auvplan: communication-aware motion planning of AUVs in obstacle-dense water"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  std::vector<Command> commands = {add_simulate(app),
                                   add_check_config(app),
                                   add_snr_map(app),
                                   add_train(app),
                                   add_evaluate(app),
                                   add_replay(app),
                                   add_experiment(app),
                                   add_report(app),
                                   add_docs(app),
                                   add_sensor_sweep(app),
                                   add_render(app),
                                   add_parallax(app),
                                   add_perception_accuracy(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "auvplan: " << e.what() << " (see 'auvplan --help')\n";
    return kExitBadInput;
  }

  for (const Command& c : commands) {
    if (!c.app->parsed()) continue;
    try {
      return c.run();
    } catch (const auvplan::ConfigError& e) {
      std::cerr << "auvplan " << c.app->get_name() << ": " << e.what() << '\n';
      return kExitBadInput;
    } catch (const auvplan::IoError& e) {
      std::cerr << "auvplan " << c.app->get_name() << ": " << e.what() << '\n';
      return kExitBadInput;
    } catch (const std::filesystem::filesystem_error& e) {
      // A path the user named that cannot be read or written (permissions, a file where a
      // folder is expected): their input, not our failure.
      std::cerr << "auvplan " << c.app->get_name() << ": " << e.path1().string() << ": "
                << e.code().message() << '\n';
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "auvplan " << c.app->get_name() << ": error: " << e.what() << '\n';
      return kExitFailure;
    }
  }
  return kExitBadInput;
}
