#include "auvplan/channel/snr_map.hpp"

#include <cmath>
#include <iomanip>
#include <string>

#include "auvplan/core/validate.hpp"

namespace auvplan::channel {

namespace {
constexpr double kMaxCells = 1e7;

int samples(double lo, double hi, double res) noexcept {
  // Tolerance so that 0 .. 10 at 0.1 gives 101 samples despite rounding in (hi - lo) / res.
  return static_cast<int>(std::floor((hi - lo) / res + 1e-9)) + 1;
}
}  // namespace

Issues validate(const GridSpec& g, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  s.finite("x_min", g.x_min);
  s.finite("x_max", g.x_max);
  s.finite("y_min", g.y_min);
  s.finite("y_max", g.y_max);
  s.finite("z", g.z);
  s.positive("resolution", g.resolution);
  if (std::isfinite(g.x_min) && std::isfinite(g.x_max) && g.x_max < g.x_min)
    s.add("x_max",
          "must be >= x_min (" + IssueSink::num(g.x_min) + "), got " + IssueSink::num(g.x_max));
  if (std::isfinite(g.y_min) && std::isfinite(g.y_max) && g.y_max < g.y_min)
    s.add("y_max",
          "must be >= y_min (" + IssueSink::num(g.y_min) + "), got " + IssueSink::num(g.y_max));
  if (issues.empty()) {
    const double cells = (std::floor((g.x_max - g.x_min) / g.resolution) + 1.0) *
                         (std::floor((g.y_max - g.y_min) / g.resolution) + 1.0);
    if (!(cells <= kMaxCells))
      s.add("resolution", "gives " + IssueSink::num(cells) + " cells, more than " +
                              IssueSink::num(kMaxCells) + "; use a coarser resolution");
  }
  return issues;
}

int grid_cols(const GridSpec& g) noexcept { return samples(g.x_min, g.x_max, g.resolution); }
int grid_rows(const GridSpec& g) noexcept { return samples(g.y_min, g.y_max, g.resolution); }

Eigen::MatrixXd snr_map(const GridSpec& grid, const MultiBuoyPredictor& predictor) {
  return snr_map(grid, [&](const Vec3& p) { return predictor.predict_max(p).snr_db; });
}

Eigen::MatrixXd snr_map(const GridSpec& grid, const Channel& channel) {
  return snr_map(grid, [&](const Vec3& p) { return channel.max_mean_snr(p).snr_db; });
}

void write_snr_map_csv(std::ostream& os, const GridSpec& grid, const Eigen::MatrixXd& map) {
  const Issues issues = validate(grid);
  if (!issues.empty()) throw ConfigError("write_snr_map_csv: " + format_issues(issues));
  const int rows = grid_rows(grid), cols = grid_cols(grid);
  if (map.rows() != rows || map.cols() != cols)
    throw ConfigError("write_snr_map_csv: map is " + std::to_string(map.rows()) + " x " +
                      std::to_string(map.cols()) + " but the grid is " + std::to_string(rows) +
                      " x " + std::to_string(cols) + " (rows = y samples, cols = x samples)");
  const std::ios_base::fmtflags flags = os.flags();
  const std::streamsize precision = os.precision();
  os << std::setprecision(10) << "x,y,z,snr_db\n";
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      os << grid.x_min + c * grid.resolution << ',' << grid.y_min + r * grid.resolution << ','
         << grid.z << ',' << map(r, c) << '\n';
  os.flags(flags);
  os.precision(precision);
}

}  // namespace auvplan::channel
