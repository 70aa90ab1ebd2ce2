#include "auvplan/viz/views.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::viz {

namespace {

std::string idx(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

std::string shape(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

void finite3(const IssueSink& s, const std::string& key, const Vec3& v) {
  for (int k = 0; k < 3; ++k) s.finite(key + "[" + std::to_string(k) + "]", v(k));
}

// A logged matrix is either absent (0 x 0) or has one row per step.
void logged_matrix(const IssueSink& s, const std::string& key, const Eigen::MatrixXd& m,
                   std::size_t n, Eigen::Index cols_required) {
  if (m.size() == 0) return;
  if (static_cast<std::size_t>(m.rows()) != n)
    s.add(key, "must have one row per step (" + std::to_string(n) + "), got " +
                   shape(m.rows(), m.cols()));
  if (cols_required >= 0 && m.cols() != cols_required)
    s.add(key, "must have " + std::to_string(cols_required) + " columns, got " +
                   shape(m.rows(), m.cols()));
}

// "<prefix><i + 1>" unless a name is given. Appending (not operator+ on a
// literal) sidesteps GCC 12's false -Wrestrict in inlined string code (PR 105329).
std::string label(const std::string& name, char prefix, std::size_t i) {
  if (!name.empty()) return name;
  std::string out(1, prefix);
  out.append(std::to_string(i + 1));
  return out;
}

}  // namespace

std::vector<std::string> obstacle_labels(const SceneView& scene) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scene.spheres.size(); ++i)
    out.push_back(label(scene.spheres[i].name, 'S', i));
  for (std::size_t i = 0; i < scene.columns.size(); ++i)
    out.push_back(label(scene.columns[i].name, 'C', i));
  return out;
}

std::vector<std::string> buoy_labels(const SceneView& scene) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < scene.buoys.size(); ++j)
    out.push_back(label(scene.buoys[j].name, 'B', j));
  return out;
}

Issues validate(const SceneView& scene) {
  Issues out;
  const IssueSink s(out);
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const IssueSink e = s.sub(idx("spheres", i));
    const SphereView& v = scene.spheres[i];
    e.finite("x", v.x);
    e.finite("y", v.y);
    e.finite("z", v.z);
    e.positive("r", v.r);
  }
  for (std::size_t i = 0; i < scene.columns.size(); ++i) {
    const IssueSink e = s.sub(idx("columns", i));
    const ColumnView& v = scene.columns[i];
    e.finite("x", v.x);
    e.finite("y", v.y);
    e.finite("base_z", v.base_z);
    e.positive("r", v.r);
    e.positive("h", v.h);
  }
  for (std::size_t j = 0; j < scene.buoys.size(); ++j) {
    const IssueSink e = s.sub(idx("buoys", j));
    e.finite("x", scene.buoys[j].x);
    e.finite("y", scene.buoys[j].y);
    e.finite("z", scene.buoys[j].z);
  }
  finite3(s, "start", scene.start);
  finite3(s, "target", scene.target);
  s.non_negative("target_tolerance", scene.target_tolerance);
  finite3(s, "bounds_min", scene.bounds_min);
  finite3(s, "bounds_max", scene.bounds_max);
  for (int k = 0; k < 3; ++k)
    if (std::isfinite(scene.bounds_min(k)) && std::isfinite(scene.bounds_max(k)) &&
        !(scene.bounds_min(k) < scene.bounds_max(k)))
      s.add("bounds_max[" + std::to_string(k) + "]",
            "must be > bounds_min[" + std::to_string(k) +
                "] = " + IssueSink::num(scene.bounds_min(k)) + ", got " +
                IssueSink::num(scene.bounds_max(k)));
  s.finite("floor_z", scene.floor_z);
  s.finite("surface_z", scene.surface_z);
  if (std::isfinite(scene.floor_z) && std::isfinite(scene.surface_z) &&
      !(scene.floor_z < scene.surface_z))
    s.add("floor_z", "must be < surface_z = " + IssueSink::num(scene.surface_z) + ", got " +
                         IssueSink::num(scene.floor_z));
  return out;
}

Issues validate(const HeatMap& map) {
  Issues out;
  const IssueSink s(out);
  s.finite("x0", map.x0);
  s.finite("x1", map.x1);
  s.finite("y0", map.y0);
  s.finite("y1", map.y1);
  if (std::isfinite(map.x0) && std::isfinite(map.x1) && !(map.x0 < map.x1))
    s.add("x1", "must be > x0 = " + IssueSink::num(map.x0) + ", got " + IssueSink::num(map.x1));
  if (std::isfinite(map.y0) && std::isfinite(map.y1) && !(map.y0 < map.y1))
    s.add("y1", "must be > y0 = " + IssueSink::num(map.y0) + ", got " + IssueSink::num(map.y1));
  if (map.values.rows() < 2 || map.values.cols() < 2)
    s.add("values", "must have at least 2 x 2 nodes (ny x nx), got " +
                        shape(map.values.rows(), map.values.cols()));
  for (Eigen::Index k = 0; k < map.values.size(); ++k)
    if (std::isinf(map.values(k))) {
      s.add("values", "must not contain infinities (use NaN for no data)");
      break;
    }
  const bool lo_set = !std::isnan(map.lo), hi_set = !std::isnan(map.hi);
  if (lo_set) s.finite("lo", map.lo);
  if (hi_set) s.finite("hi", map.hi);
  if (lo_set != hi_set)
    s.add(lo_set ? "hi" : "lo", "must be set together with " + std::string(lo_set ? "lo" : "hi"));
  if (lo_set && hi_set && std::isfinite(map.lo) && std::isfinite(map.hi) && !(map.lo < map.hi))
    s.add("hi", "must be > lo = " + IssueSink::num(map.lo) + ", got " + IssueSink::num(map.hi));
  return out;
}

Issues validate(const EpisodeView& ep) {
  Issues out;
  const IssueSink s(out);
  const std::size_t n = ep.t.size();
  if (n == 0) {
    s.add("t", "the episode is empty (0 steps); nothing to draw");
    return out;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(ep.t[k])) {
      s.add(idx("t", k), "must be a finite number, got " + IssueSink::num(ep.t[k]));
      break;
    }
    if (k > 0 && ep.t[k] < ep.t[k - 1]) {
      s.add(idx("t", k), "must not decrease, got " + IssueSink::num(ep.t[k]) + " after " +
                             IssueSink::num(ep.t[k - 1]));
      break;
    }
  }
  const auto same_length = [&](const char* key, std::size_t size) {
    if (size != n)
      s.add(key, "must have one entry per step (" + std::to_string(n) + "), got " +
                     std::to_string(size));
  };
  same_length("x", ep.x.size());
  same_length("y", ep.y.size());
  same_length("z", ep.z.size());
  same_length("psi", ep.psi.size());
  logged_matrix(s, "snr_db", ep.snr_db, n, -1);
  if (!ep.buoy_names.empty() && static_cast<Eigen::Index>(ep.buoy_names.size()) != ep.snr_db.cols())
    s.add("buoy_names", "must have one name per snr_db column (" +
                            std::to_string(ep.snr_db.cols()) + "), got " +
                            std::to_string(ep.buoy_names.size()));
  logged_matrix(s, "clearance", ep.clearance, n, -1);
  for (Eigen::Index k = 0; k < ep.clearance.size(); ++k)
    if (std::isinf(ep.clearance(k)) && ep.clearance(k) < 0) {
      s.add("clearance", "must not contain -inf (+inf means out of range)");
      break;
    }
  if (!ep.obstacle_names.empty() &&
      static_cast<Eigen::Index>(ep.obstacle_names.size()) != ep.clearance.cols())
    s.add("obstacle_names", "must have one name per clearance column (" +
                                std::to_string(ep.clearance.cols()) + "), got " +
                                std::to_string(ep.obstacle_names.size()));
  logged_matrix(s, "tau", ep.tau, n, 4);
  if (ep.snr_max_db.size() != 0 && static_cast<std::size_t>(ep.snr_max_db.size()) != n)
    s.add("snr_max_db", "must have one entry per step (" + std::to_string(n) + ") or none, got " +
                            std::to_string(ep.snr_max_db.size()));
  if (!std::isnan(ep.snr_threshold_db)) s.finite("snr_threshold_db", ep.snr_threshold_db);
  return out;
}

}  // namespace auvplan::viz
