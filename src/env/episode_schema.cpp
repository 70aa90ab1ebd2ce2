#include "auvplan/env/episode_schema.hpp"

#include <cmath>
#include <sstream>

#include "auvplan/core/enum_table.hpp"
#include "auvplan/core/error.hpp"

namespace auvplan::env {

namespace {

// Each name table must be complete: a short initialiser list would leave empty
// names at its end. (Order and uniqueness are checked by episode_schema_test.)
constexpr bool all_named() {
  for (std::string_view n : kEpisodeColumnNames)
    if (n.empty()) return false;
  for (std::string_view p : kEpisodeFamilyPrefixes)
    if (p.empty()) return false;
  return true;
}
static_assert(all_named(), "every EpisodeColumn and EpisodeFamily needs a name");

std::string member_or_default(const std::vector<std::string>& names, std::size_t i,
                              const char* letter) {
  if (i < names.size() && !names[i].empty()) return names[i];
  return letter + std::to_string(i + 1);
}

}  // namespace

namespace {
// In code order: a stored code is the index.
constexpr EnumTable<EpisodeEnd, kEpisodeEndCount> kEnds({{
    {EpisodeEnd::running, "running"},
    {EpisodeEnd::reached_target, "reached_target"},
    {EpisodeEnd::collision, "collision"},
    {EpisodeEnd::out_of_bounds, "out_of_bounds"},
    {EpisodeEnd::step_limit, "step_limit"},
    {EpisodeEnd::non_finite, "non_finite"},
}});
}  // namespace

std::string to_string(EpisodeEnd e) { return kEnds.name(e); }

EpisodeEnd episode_end_from_code(double v, std::size_t row) {
  if (!(v >= 0.0 && v <= kEpisodeEndCount - 1) || v != std::floor(v)) {
    std::ostringstream os;
    os << "episode table: row " << row << " column '" << name(EpisodeColumn::end)
       << "': expected an EpisodeEnd code 0.." << kEpisodeEndCount - 1 << ", got " << v;
    throw ConfigError(os.str());
  }
  return static_cast<EpisodeEnd>(static_cast<int>(v));
}

std::string default_buoy_name(std::size_t i) { return member_or_default({}, i, "B"); }
std::string default_obstacle_name(std::size_t i) { return member_or_default({}, i, "O"); }

std::vector<std::string> episode_header(const std::vector<std::string>& buoy_names,
                                        const std::vector<std::string>& obstacle_names) {
  std::vector<std::string> h;
  for (std::size_t c = 0; c < kEpisodeColumnCount; ++c) {
    h.emplace_back(kEpisodeColumnNames[c]);
    // The families placed after this column, in family order.
    for (std::size_t f = 0; f < kEpisodeFamilyCount; ++f) {
      if (static_cast<std::size_t>(kFamilyAfter[f]) != c) continue;
      const auto family = static_cast<EpisodeFamily>(f);
      const bool buoys = per_buoy(family);
      const std::vector<std::string>& names = buoys ? buoy_names : obstacle_names;
      for (std::size_t i = 0; i < names.size(); ++i)
        h.push_back(std::string(prefix(family)) + member_or_default(names, i, buoys ? "B" : "O"));
    }
  }
  return h;
}

EpisodeColumns::EpisodeColumns(const std::vector<std::string>& header) {
  index_.fill(kMissing);
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    // The first column of a name wins, as Table::column finds it.
    for (std::size_t c = 0; c < kEpisodeColumnCount; ++c)
      if (index_[c] == kMissing && h == kEpisodeColumnNames[c]) index_[c] = i;
    for (std::size_t f = 0; f < kEpisodeFamilyCount; ++f) {
      const std::string_view p = kEpisodeFamilyPrefixes[f];
      if (h.size() > p.size() && h.starts_with(p)) {
        family_[f].push_back(i);
        members_[f].push_back(h.substr(p.size()));
      }
    }
  }
}

std::optional<EpisodeColumn> EpisodeColumns::first_missing(
    const std::vector<EpisodeColumn>& required) const {
  for (EpisodeColumn c : required)
    if (!has(c)) return c;
  return std::nullopt;
}

std::vector<double> EpisodeTableView::column(EpisodeColumn c) const {
  const std::size_t j = columns_.index(c);
  std::vector<double> out;
  out.reserve(rows());
  for (const auto& r : table_->rows) out.push_back(r[j]);
  return out;
}

}  // namespace auvplan::env
