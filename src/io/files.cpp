#include "auvplan/io/files.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "auvplan/core/error.hpp"

namespace auvplan::io {

namespace fs = std::filesystem;

namespace {

// `NAME.tmp.PID`: the pid keeps two processes writing the same target from sharing a
// temporary, and is_temporary_name recognises what a killed writer left.
std::string temporary_name(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

std::string write_error_reason(int err) {
  if (err == ENOSPC) return std::string("disk full: ") + std::strerror(err);
  if (err != 0) return std::strerror(err);
  return "disk full or not writable?";
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  tmp_ = temporary_name(path_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError(path_ + ": cannot create the file (" + std::strerror(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  bool ok = static_cast<bool>(out_);
  // The failed write's reason (ENOSPC, EFBIG, EIO): the stream's last system call set it,
  // here or while the caller wrote, and close() may set another.
  int err = ok ? 0 : errno;
  out_.close();
  if (ok && out_.fail()) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmp_.c_str());
    committed_ = true;
    // The target is untouched: the last good file survives a full disk.
    throw IoError(path_ + ": write failed (" + write_error_reason(err) +
                  "); the previous file, if any, is unchanged");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_.c_str());
    committed_ = true;
    throw IoError(path_ + ": cannot move the finished file into place (" + why + ")");
  }
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  f.commit();
}

std::string input_file_problem(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) return "cannot open the file for reading (" + ec.message() + ")";
  if (fs::is_directory(st)) return "is a directory, expected a file";
  if (!fs::is_regular_file(st))
    return "is not a regular file (a device, pipe or socket); expected a file";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "cannot read the file size (" + ec.message() + ")";
  if (size > max_bytes)
    return "is " + std::to_string(size) + " bytes; at most " + std::to_string(max_bytes) +
           " are read";
  return {};
}

std::string read_file_bytes(const std::string& path, std::uintmax_t max_bytes) {
  if (const std::string why = input_file_problem(path, max_bytes); !why.empty())
    throw IoError(path + ": " + why);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw IoError(path + ": cannot open the file for reading (" + std::strerror(errno) + ")");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw IoError(path + ": reading the file failed (" + std::strerror(errno) + ")");
  std::string bytes = std::move(buf).str();
  // The file may have grown since it was measured.
  if (bytes.size() > max_bytes)
    throw IoError(path + ": grew past " + std::to_string(max_bytes) +
                  " bytes while being read; at most that many are read");
  return bytes;
}

FolderLock::FolderLock(const std::string& folder) {
  make_directories(folder);
  const std::string path = (fs::path(folder) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(path + ": cannot open the lock file (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw IoError(path + ": cannot lock the folder (" + std::strerror(err) + ")");
    const std::string holder =
        n > 0 ? "process " + std::string(pid, static_cast<std::size_t>(n)) : "another process";
    throw IoError(folder + ": in use by " + holder + " (it holds " + path +
                  "); wait for it to end or choose another folder");
  }
  const std::string me = std::to_string(::getpid());
  // The pid is only for the message: a failed write leaves the lock itself intact.
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the flock
}

namespace {

// What temporary_name makes.
bool is_temporary_name(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 == name.size()) return false;
  return name.find_first_not_of("0123456789", at + 5) == std::string::npos;
}

}  // namespace

int remove_stale_temporaries(const std::string& folder) {
  std::error_code ec;
  int removed = 0;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_temporary_name(it->path().filename().string()) &&
        fs::remove(it->path(), ec))
      ++removed;
  return removed;
}

void check_writable_directory(const std::string& folder) {
  make_directories(folder);
  const std::string probe = temporary_name((fs::path(folder) / ".write-probe").string());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(folder + ": cannot write in the folder (" + std::strerror(errno) + ")");
  ::close(fd);
  std::remove(probe.c_str());
}

void make_directories(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw IoError(path + ": cannot create the directory (" + ec.message() + ")");
}

void make_parent_directories(const std::string& file_path) {
  const fs::path parent = fs::path(file_path).parent_path();
  if (!parent.empty()) make_directories(parent.string());
}

namespace {
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

CsvTable read_csv(const std::string& path, bool allow_infinite, bool allow_nan) {
  std::string text;
  try {
    text = read_file_bytes(path, kMaxCsvFileBytes);
  } catch (const IoError& e) {
    throw ConfigError(e.what());
  }
  return parse_csv(text, path, allow_infinite, allow_nan);
}

CsvTable parse_csv(const std::string& text, const std::string& path, bool allow_infinite,
                   bool allow_nan) {
  std::istringstream in(text);
  CsvTable t;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!line.empty() && line[0] == '#') continue;
    auto cells = split_csv_line(line);
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size())
      throw ConfigError(path + ":" + std::to_string(lineno) + ": row has " +
                        std::to_string(cells.size()) + " values; expected " +
                        std::to_string(t.header.size()) + " as in the header");
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& s = cells[c];
      double v = 0;
      const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
      const bool parsed = res.ec == std::errc() && res.ptr == s.data() + s.size();
      if (!parsed || (std::isnan(v) && !allow_nan) || (!allow_infinite && std::isinf(v)))
        throw ConfigError(path + ":" + std::to_string(lineno) + ": column '" + t.header[c] +
                          "': '" + s + "' is not a " +
                          (allow_infinite ? "number" : "finite number"));
      row[c] = v;
    }
    t.rows.push_back(std::move(row));
  }
  if (t.header.empty()) throw ConfigError(path + ": the file is empty; expected a header row");
  return t;
}

std::string resolve_relative(const std::string& base_file, const std::string& relative) {
  const fs::path rel(relative);
  if (rel.is_absolute()) return relative;
  return (fs::path(base_file).parent_path() / rel).lexically_normal().string();
}

void write_csv(const std::string& path, const Table& table) {
  AtomicFile f(path);
  std::ostream& os = f.stream();
  for (std::size_t c = 0; c < table.header.size(); ++c) os << (c ? "," : "") << table.header[c];
  os << '\n';
  char buf[64];
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      // Shortest representation that reads back to the same double.
      const auto res = std::to_chars(buf, buf + sizeof buf, row[c]);
      if (c) os << ',';
      os.write(buf, res.ptr - buf);
    }
    os << '\n';
  }
  f.commit();
}

}  // namespace auvplan::io
