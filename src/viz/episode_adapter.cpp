#include "auvplan/viz/episode_adapter.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::viz {

namespace {

/// Columns whose name starts with `prefix`, in table order, with the rest of the name.
struct Group {
  std::vector<std::size_t> columns;
  std::vector<std::string> names;
};

Group columns_with_prefix(const Table& log, const std::string& prefix) {
  Group g;
  for (std::size_t c = 0; c < log.header.size(); ++c) {
    const std::string& h = log.header[c];
    if (h.size() > prefix.size() && h.compare(0, prefix.size(), prefix) == 0) {
      g.columns.push_back(c);
      g.names.push_back(h.substr(prefix.size()));
    }
  }
  return g;
}

std::vector<double> column(const Table& log, std::size_t c) {
  std::vector<double> out;
  out.reserve(log.rows.size());
  for (const auto& row : log.rows) out.push_back(row[c]);
  return out;
}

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
  const auto required = [&](const char* name) {
    const int c = log.column(name);
    if (c < 0)
      throw ConfigError(std::string("episode log: column '") + name +
                        "' is missing; expected t, x, y, z, psi");
    return column(log, static_cast<std::size_t>(c));
  };

  // Time and pose (required).
  EpisodeView v;
  v.t = required("t");
  v.x = required("x");
  v.y = required("y");
  v.z = required("z");
  v.psi = required("psi");
  v.name = options.name;
  v.snr_threshold_db = options.snr_threshold_db;

  // SNR per buoy and SNR_max.
  const Group snr =
      columns_with_prefix(log, options.snr == EpisodeSnr::predicted ? "snr_pred_" : "snr_true_");
  v.snr_db = matrix(log, snr.columns);
  v.buoy_names = snr.names;
  if (const int c = log.column("snr_max"); c >= 0) {
    const std::vector<double> s = column(log, static_cast<std::size_t>(c));
    v.snr_max_db = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
  }

  // Clearance per obstacle.
  const Group clear = columns_with_prefix(log, "clearance_");
  v.clearance = matrix(log, clear.columns);
  v.obstacle_names = clear.names;

  // Achieved wrench, when all four components were logged.
  std::vector<std::size_t> tau;
  for (const char* name : {"tau_u", "tau_v", "tau_w", "tau_r"})
    if (const int c = log.column(name); c >= 0) tau.push_back(static_cast<std::size_t>(c));
  if (tau.size() == 4) v.tau = matrix(log, tau);
  return v;
}

}  // namespace auvplan::viz
