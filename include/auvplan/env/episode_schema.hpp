#pragma once
// The episode log's schema: every column name, the order env::EpisodeLog writes
// them in, the integer codes of the `end` column, and a view that resolves a
// parsed table's columns once so readers index rows by column, not by string.
// Every writer and reader of episode logs (env, eval, viz, runs, experiment)
// goes through this header; no other file spells a column name.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvplan/core/table.hpp"

namespace auvplan::env {

/// Why an episode ended (or `running`). The value is the integer code the
/// episode log stores in its `end` column; the codes are part of the file format.
enum class EpisodeEnd : int {
  running = 0,
  reached_target = 1,
  collision = 2,
  out_of_bounds = 3,
  step_limit = 4,
  non_finite = 5,
};
std::string to_string(EpisodeEnd e);

/// Number of EpisodeEnd codes (0 .. kEpisodeEndCount - 1).
inline constexpr int kEpisodeEndCount = 6;

/// The number stored in the `end` column for `e`.
constexpr double end_code(EpisodeEnd e) noexcept {
  return static_cast<double>(static_cast<int>(e));
}

/// The EpisodeEnd that a stored `end` value codes. Throws ConfigError
/// "episode table: row <row> column 'end': expected an EpisodeEnd code 0..5, got <v>"
/// when `v` is not one of the integer codes (NaN, fractional, out of range).
EpisodeEnd episode_end_from_code(double v, std::size_t row);

/// The single columns of the episode log, in the order they are written (the
/// families below are placed between them, see kFamilyAfter).
enum class EpisodeColumn : int {
  k,  // step index, 0 at reset
  t,  // s, k * dt
  x,
  y,
  z,
  psi,  // pose eta, m and rad (inertial frame, z up)
  u,
  v,
  w,
  r,  // velocity nu in body, m/s and rad/s
  tau_cmd_u,
  tau_cmd_v,
  tau_cmd_w,
  tau_cmd_r,  // commanded wrench, N and N m
  tau_u,
  tau_v,
  tau_w,
  tau_r,  // achieved wrench H F, N and N m
  thrust_1,
  thrust_2,
  thrust_3,
  thrust_4,
  thrust_5,
  thrust_6,  // F1..F6, N
  sat_1,
  sat_2,
  sat_3,
  sat_4,
  sat_5,
  sat_6,          // 1 when saturated
  min_clearance,  // m, +inf when nothing is in sensing range
  collision,      // 1 at a contact
  out_of_bounds,  // 1 outside the bounds
  snr_max,        // predicted SNR_max, dB
  sonar_range,    // m
  reward_track,
  reward_avoid,
  reward_comm,
  reward_terminal,
  reward,  // reward terms (20) and total
  end,     // EpisodeEnd code
};
inline constexpr std::size_t kEpisodeColumnCount = static_cast<std::size_t>(EpisodeColumn::end) + 1;

/// Column families: one column per buoy or per obstacle, named prefix + member
/// (snr_true_B1, theta_h_C1, clearance_C1, ...).
enum class EpisodeFamily : int {
  snr_true,   // per buoy: the true channel's mean SNR, dB
  snr_pred,   // per buoy: the predictor's SNR, eq. (3), dB
  theta_h,    // per obstacle: horizontal parallax, rad
  theta_v,    // per obstacle: vertical parallax, rad
  clearance,  // per obstacle: m, +inf when out of range
};
inline constexpr std::size_t kEpisodeFamilyCount =
    static_cast<std::size_t>(EpisodeFamily::clearance) + 1;

/// Header name of each EpisodeColumn, indexed by its value.
inline constexpr std::array<std::string_view, kEpisodeColumnCount> kEpisodeColumnNames = {
    "k",
    "t",
    "x",
    "y",
    "z",
    "psi",
    "u",
    "v",
    "w",
    "r",
    "tau_cmd_u",
    "tau_cmd_v",
    "tau_cmd_w",
    "tau_cmd_r",
    "tau_u",
    "tau_v",
    "tau_w",
    "tau_r",
    "F1",
    "F2",
    "F3",
    "F4",
    "F5",
    "F6",
    "sat1",
    "sat2",
    "sat3",
    "sat4",
    "sat5",
    "sat6",
    "min_clearance",
    "collision",
    "out_of_bounds",
    "snr_max",
    "sonar_range",
    "reward_track",
    "reward_avoid",
    "reward_comm",
    "reward_terminal",
    "reward",
    "end"};

/// Name prefix of each EpisodeFamily, indexed by its value.
inline constexpr std::array<std::string_view, kEpisodeFamilyCount> kEpisodeFamilyPrefixes = {
    "snr_true_", "snr_pred_", "theta_h_", "theta_v_", "clearance_"};

/// Whether a family has one column per buoy (else one per obstacle).
constexpr bool per_buoy(EpisodeFamily f) noexcept {
  return f == EpisodeFamily::snr_true || f == EpisodeFamily::snr_pred;
}

/// Member name of buoy / obstacle `i` (0-based) when the scenario leaves it unnamed: B1, O1, ...
std::string default_buoy_name(std::size_t i);
std::string default_obstacle_name(std::size_t i);

/// The written order: the single columns in EpisodeColumn order, each family
/// right after the single column given here (families after the same column in
/// EpisodeFamily order): k .. out_of_bounds, snr_true_*, snr_pred_*, snr_max,
/// theta_h_*, theta_v_*, clearance_*, sonar_range, reward_*, reward, end.
/// Extra columns of the caller (kActorColumns for evaluations) follow.
inline constexpr std::array<EpisodeColumn, kEpisodeFamilyCount> kFamilyAfter = {
    EpisodeColumn::out_of_bounds, EpisodeColumn::out_of_bounds, EpisodeColumn::snr_max,
    EpisodeColumn::snr_max, EpisodeColumn::snr_max};

/// The evaluation log's extra columns: the policy's outputs u_1..u_4 in [-1, 1].
inline constexpr std::array<std::string_view, 4> kActorColumns = {"actor_u", "actor_v", "actor_w",
                                                                  "actor_r"};

constexpr std::string_view name(EpisodeColumn c) noexcept {
  return kEpisodeColumnNames[static_cast<std::size_t>(c)];
}
constexpr std::string_view prefix(EpisodeFamily f) noexcept {
  return kEpisodeFamilyPrefixes[static_cast<std::size_t>(f)];
}

/// The header env::EpisodeLog writes for these buoys and obstacles, in the
/// order of kFamilyAfter. An empty member name is replaced by its default
/// (default_buoy_name / default_obstacle_name).
std::vector<std::string> episode_header(const std::vector<std::string>& buoy_names,
                                        const std::vector<std::string>& obstacle_names);

/// Where each schema column sits in one table's header, resolved once. A
/// column the header lacks is kMissing; a family's members are the header
/// entries "prefix + name" with a non-empty name, in header order. Extra
/// columns are ignored.
class EpisodeColumns {
 public:
  static constexpr std::size_t kMissing = static_cast<std::size_t>(-1);

  explicit EpisodeColumns(const std::vector<std::string>& header);

  bool has(EpisodeColumn c) const noexcept { return index(c) != kMissing; }
  /// Header index of `c`, or kMissing.
  std::size_t index(EpisodeColumn c) const noexcept { return index_[static_cast<std::size_t>(c)]; }
  /// Header indices of the family's members, in header order.
  const std::vector<std::size_t>& family(EpisodeFamily f) const noexcept {
    return family_[static_cast<std::size_t>(f)];
  }
  /// The members' names (the header entry without the prefix), in header order.
  const std::vector<std::string>& members(EpisodeFamily f) const noexcept {
    return members_[static_cast<std::size_t>(f)];
  }
  /// The first of `required` that the header lacks, if any.
  std::optional<EpisodeColumn> first_missing(const std::vector<EpisodeColumn>& required) const;

 private:
  std::array<std::size_t, kEpisodeColumnCount> index_{};
  std::array<std::vector<std::size_t>, kEpisodeFamilyCount> family_;
  std::array<std::vector<std::string>, kEpisodeFamilyCount> members_;
};

/// One row of an episode table, read through resolved columns.
class EpisodeRow {
 public:
  EpisodeRow(const std::vector<double>& values, const EpisodeColumns& columns,
             std::size_t row) noexcept
      : values_(&values), columns_(&columns), row_(row) {}

  /// The value of `c`. Precondition: the table has `c` (EpisodeColumns::has).
  double operator[](EpisodeColumn c) const noexcept { return (*values_)[columns_->index(c)]; }
  /// The value of member `j` of family `f`. Precondition: j < family(f).size().
  double member(EpisodeFamily f, std::size_t j) const noexcept {
    return (*values_)[columns_->family(f)[j]];
  }
  /// The row's `end`, decoded; throws ConfigError naming this row for a bad code.
  EpisodeEnd end() const { return episode_end_from_code((*this)[EpisodeColumn::end], row_); }
  std::size_t index() const noexcept { return row_; }

 private:
  const std::vector<double>* values_;
  const EpisodeColumns* columns_;
  std::size_t row_;
};

/// A parsed episode table (io::read_csv or EpisodeLog::table()) with its
/// columns resolved. Holds a reference: `table` must outlive the view. Rows
/// must be as wide as the header (readers check that before reading rows).
class EpisodeTableView {
 public:
  explicit EpisodeTableView(const Table& table) : table_(&table), columns_(table.header) {}

  const Table& table() const noexcept { return *table_; }
  const EpisodeColumns& columns() const noexcept { return columns_; }
  std::size_t rows() const noexcept { return table_->rows.size(); }
  EpisodeRow row(std::size_t i) const noexcept { return {table_->rows[i], columns_, i}; }
  /// Every row's value of `c`. Precondition: columns().has(c).
  std::vector<double> column(EpisodeColumn c) const;

 private:
  const Table* table_;
  EpisodeColumns columns_;
};

}  // namespace auvplan::env
