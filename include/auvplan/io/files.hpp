#pragma once
// File helpers for the boundary of the library: atomic writes and small CSV tables.
// Only these functions (and the loaders) touch the file system, and only when called.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "auvplan/core/table.hpp"

namespace auvplan::io {

/// Writes a file under a temporary name beside the target and renames it into
/// place on commit(), so a reader never sees a half-written file. Destroying an
/// uncommitted AtomicFile removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws IoError when the temporary cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames; throws IoError on any failure.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` (text or binary) to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

/// The largest input file any reader reads whole (a checkpoint of a full replay memory is
/// the largest kind; a config or scenario is bounded lower, kMaxTextFileBytes).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{4} << 30;  // 4 GiB
/// The largest text file read (a YAML config, scenario, experiment or episode metadata file,
/// a run's result.json): 16 MiB, the bound of a config text embedded in a policy file.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{16} << 20;

/// Why `path` cannot be read whole as an input file of at most `max_bytes`: not there or not
/// openable (the system's reason), a directory, not a regular file (a device or pipe, which
/// could stream without end), or too large; "" when it can.
std::string input_file_problem(const std::string& path, std::uintmax_t max_bytes);

/// Reads the whole of `path` as bytes. Throws IoError "<path>: <input_file_problem>" when it
/// is not a readable regular file of at most `max_bytes`, or when reading fails.
std::string read_file_bytes(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes);

/// An exclusive advisory lock (flock) on `<folder>/.lock`, held for the object's lifetime,
/// so that two processes never write one run or experiment folder at once. The kernel drops
/// it when the holder exits or is killed, so no stale lock survives a crash; the file keeps
/// the holder's pid for the refusal message.
class FolderLock {
 public:
  /// Creates `folder` if needed; throws IoError naming the holder's pid when another open
  /// lock holds it, or why the lock file cannot be opened.
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// Removes the temporaries (`NAME.tmp.PID`, see AtomicFile) a killed writer left anywhere
/// under `folder`; call it only while holding the folder's FolderLock. Returns how many.
int remove_stale_temporaries(const std::string& folder);

/// Creates `folder` and checks that a file can be written in it (a probe temporary, removed
/// at once), so an unwritable output folder is refused before any work is done. Throws
/// IoError with the system's reason.
void check_writable_directory(const std::string& folder);

/// Creates a directory and its parents; throws IoError when that fails.
void make_directories(const std::string& path);

/// Creates the folder that will hold `file_path` (nothing when it has none).
void make_parent_directories(const std::string& file_path);

/// A numeric CSV table: a header row, then rows of numbers.
using CsvTable = Table;

/// Reads a numeric CSV with a header. Every row must have the header's width and
/// only numbers, finite unless `allow_infinite` ("inf", "-inf") and not NaN unless
/// `allow_nan` ("nan": a train log's loss before the first update); errors name the
/// file, line and column (ConfigError). At most kMaxCsvFileBytes.
CsvTable read_csv(const std::string& path, bool allow_infinite = false, bool allow_nan = false);
/// read_csv of text already read; `source` names it in errors.
CsvTable parse_csv(const std::string& text, const std::string& source, bool allow_infinite = false,
                   bool allow_nan = false);
/// The largest CSV read_csv reads (an episode log of 10^6 steps is about 300 MiB).
inline constexpr std::uintmax_t kMaxCsvFileBytes = std::uintmax_t{1} << 30;  // 1 GiB

/// Path of `relative` interpreted against the folder holding `base_file`
/// (absolute paths are returned unchanged).
std::string resolve_relative(const std::string& base_file, const std::string& relative);

}  // namespace auvplan::io

namespace auvplan::io {
/// Writes a table as CSV (header row, then one row per entry, shortest
/// round-trip formatting) atomically.
void write_csv(const std::string& path, const Table& table);
}  // namespace auvplan::io
