#include "auvplan/rl/env.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::rl {

void Env::save_state(ByteWriter& /*out*/) const {
  throw IoError(
      "env: this environment does not support state snapshots; checkpoint at episode ends");
}

void Env::load_state(ByteReader& /*in*/) {
  throw IoError(
      "env: this environment does not support state snapshots; checkpoint at episode ends");
}

}  // namespace auvplan::rl
