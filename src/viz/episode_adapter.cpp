#include "auvplan/viz/episode_adapter.hpp"

#include "auvplan/core/error.hpp"
#include "auvplan/env/episode_schema.hpp"

namespace auvplan::viz {

namespace {

using env::EpisodeColumn;
using env::EpisodeFamily;

Eigen::MatrixXd matrix(const Table& log, const std::vector<std::size_t>& columns) {
  if (columns.empty()) return {};
  Eigen::MatrixXd m(static_cast<Eigen::Index>(log.rows.size()),
                    static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < log.rows.size(); ++k)
    for (std::size_t j = 0; j < columns.size(); ++j)
      m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = log.rows[k][columns[j]];
  return m;
}

}  // namespace

EpisodeView episode_view(const Table& log, const EpisodeViewOptions& options) {
  for (std::size_t k = 0; k < log.rows.size(); ++k)
    if (log.rows[k].size() != log.header.size())
      throw ConfigError("episode log: row " + std::to_string(k) + " has " +
                        std::to_string(log.rows[k].size()) + " values; expected " +
                        std::to_string(log.header.size()) + " as in the header");
  const env::EpisodeTableView table(log);
  const env::EpisodeColumns& cols = table.columns();

  // Time and pose (required).
  const std::vector<EpisodeColumn> required = {EpisodeColumn::t, EpisodeColumn::x, EpisodeColumn::y,
                                               EpisodeColumn::z, EpisodeColumn::psi};
  if (const auto missing = cols.first_missing(required)) {
    std::string names;
    for (EpisodeColumn c : required)
      names += (names.empty() ? "" : ", ") + std::string(env::name(c));
    throw ConfigError("episode log: column '" + std::string(env::name(*missing)) +
                      "' is missing; expected " + names);
  }
  EpisodeView v;
  v.t = table.column(EpisodeColumn::t);
  v.x = table.column(EpisodeColumn::x);
  v.y = table.column(EpisodeColumn::y);
  v.z = table.column(EpisodeColumn::z);
  v.psi = table.column(EpisodeColumn::psi);
  v.name = options.name;
  v.snr_threshold_db = options.snr_threshold_db;

  // SNR per buoy and SNR_max.
  const EpisodeFamily snr =
      options.snr == EpisodeSnr::predicted ? EpisodeFamily::snr_pred : EpisodeFamily::snr_true;
  v.snr_db = matrix(log, cols.family(snr));
  v.buoy_names = cols.members(snr);
  if (cols.has(EpisodeColumn::snr_max)) {
    const std::vector<double> s = table.column(EpisodeColumn::snr_max);
    v.snr_max_db = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
  }

  // Clearance per obstacle.
  v.clearance = matrix(log, cols.family(EpisodeFamily::clearance));
  v.obstacle_names = cols.members(EpisodeFamily::clearance);

  // Achieved wrench, when all four components were logged.
  std::vector<std::size_t> tau;
  for (EpisodeColumn c :
       {EpisodeColumn::tau_u, EpisodeColumn::tau_v, EpisodeColumn::tau_w, EpisodeColumn::tau_r})
    if (cols.has(c)) tau.push_back(cols.index(c));
  if (tau.size() == 4) v.tau = matrix(log, tau);
  return v;
}

}  // namespace auvplan::viz
