#pragma once
// `--parallax-model points|shapes`, shared by the subcommands that run the rendered cameras:
// one flag, one check, one way to lay it over the config's cameras.parallax_model.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "auvplan/perception/detect.hpp"

namespace auvplan::cli {

/// Adds the flag; `model` stays empty unless it is given.
inline CLI::Option* add_parallax_model_flag(CLI::App& app, std::optional<std::string>& model) {
  return app
      .add_option("--parallax-model", model,
                  "Rendered cameras: eq. (17) over each match's blob points (points) or over the "
                  "sphere or column fitted to its blobs (shapes); default the config's "
                  "cameras.parallax_model")
      ->check(CLI::IsMember({"points", "shapes"}));
}

/// The flag, where given, over `model` (CLI11 has checked its value).
inline void apply_parallax_model_flag(const std::optional<std::string>& flag,
                                      perception::ParallaxModel& model) {
  if (flag) perception::parse_parallax_model(*flag, model);
}

}  // namespace auvplan::cli
