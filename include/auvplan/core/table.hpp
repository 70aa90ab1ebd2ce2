#pragma once
// A numeric table with named columns: what CSV logs hold in memory.

#include <string>
#include <vector>

namespace auvplan {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  /// Index of a column, or -1.
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace auvplan
