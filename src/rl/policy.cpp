#include "auvplan/rl/policy.hpp"

#include <array>

#include "auvplan/rl/ddpg_policy.hpp"
#include "auvplan/rl/discrete_policy.hpp"

namespace auvplan::rl {

namespace {

using PayloadLoader = std::unique_ptr<Policy> (*)(const PolicyContract&, ByteReader&);

struct LoaderEntry {
  Method method;
  PayloadLoader load;
};

// One entry per method: a new learner's policy adds its loader here.
constexpr std::array<LoaderEntry, 3> kLoaders = {{
    {Method::ddpg, &DdpgPolicy::load_payload},
    {Method::dqn, &DqnPolicy::load_payload},
    {Method::qlearning, &QTablePolicy::load_payload},
}};

}  // namespace

std::unique_ptr<Policy> load_policy_payload(const PolicyContract& contract, ByteReader& payload) {
  for (const LoaderEntry& e : kLoaders)
    if (e.method == contract.method) return e.load(contract, payload);
  payload.fail("no policy loader for method " + to_string(contract.method));
}

}  // namespace auvplan::rl
