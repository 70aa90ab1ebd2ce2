// The driver of a fuzz target built without libFuzzer (any compiler, e.g. GCC under
// ASan/UBSan in CI): runs every file of the given files and folders through
// LLVMFuzzerTestOneInput, then `-mutations=N` seeded mutations of each (byte flips, byte
// and token insertions, deletions, duplications, splices with another input), so a
// corpus replay also explores around its inputs. Deterministic for a given -seed.
//   fuzz_config [-mutations=N] [-seed=S] PATH...
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.hpp"

namespace {

namespace fs = std::filesystem;

// Tokens that reach the readers' edge cases faster than random bytes do.
const char* const kTokens[] = {
    "\n",    ": ",     "- ",  "[",   "]",    "{",          "}",          ",",
    "? ",    "&a ",    "*a",  "!!",  "0x10", "010",        "-1",         "0",
    "1e308", "-1e308", "nan", "inf", ".inf", "4294967296", "2147483647", "9223372036854775807",
    "\"",    "'",      "#",   "\t",  "~"};

std::vector<std::string> read_inputs(const std::vector<std::string>& paths) {
  std::vector<fs::path> files;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.emplace_back(p);
    }
  }
  std::sort(files.begin(), files.end());  // the order, and so the mutations, are fixed
  std::vector<std::string> inputs;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: cannot be read\n", f.c_str());
      std::exit(2);
    }
    inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return inputs;
}

std::string mutate(std::string s, const std::vector<std::string>& inputs, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits; ++k) {
    const std::size_t at = pick(s.size() + 1);
    switch (rng() % 6) {
      case 0:
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << (rng() % 8));
        break;
      case 1:
        s.insert(at, 1, static_cast<char>(rng() & 0xff));
        break;
      case 2:
        s.insert(at, kTokens[pick(std::size(kTokens))]);
        break;
      case 3:
        s.erase(at, 1 + pick(16));
        break;
      case 4:
        if (at < s.size()) s.insert(pick(s.size() + 1), s.substr(at, 1 + pick(32)));
        break;
      default: {
        const std::string& other = inputs[pick(inputs.size())];
        const std::size_t from = pick(other.size() + 1);
        s = s.substr(0, at) + other.substr(from);
      }
    }
  }
  return s;
}

// The input being run, written to ./crash-<program> by the handler of a finding's signal (as
// libFuzzer writes crash-<sha1>), so a finding of a mutation can be replayed and kept.
const std::string* g_current = nullptr;
std::string g_crash_file = "crash-input";  // set once in main, read by the handler

extern "C" void save_current_input(int sig) {
  if (g_current != nullptr) {
    const int fd = ::open(g_crash_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const ssize_t written = ::write(fd, g_current->data(), g_current->size());
      (void)written;
      ::close(fd);
    }
    static const char msg[] = "replay: the input is in ./";
    const ssize_t said = ::write(2, msg, sizeof msg - 1) +
                         ::write(2, g_crash_file.data(), g_crash_file.size()) + ::write(2, "\n", 1);
    (void)said;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void run(const std::string& input) {
  g_current = &input;
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  g_current = nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 0;
  unsigned long long seed = 1;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("-mutations=", 0) == 0) {
      mutations = std::strtol(a.c_str() + 11, nullptr, 10);
    } else if (a.rfind("-seed=", 0) == 0) {
      seed = std::strtoull(a.c_str() + 6, nullptr, 10);
    } else {
      paths.push_back(a);
    }
  }
  if (paths.empty() || mutations < 0) {
    std::fprintf(stderr, "usage: %s [-mutations=N] [-seed=S] FILE_OR_FOLDER...\n", argv[0]);
    return 2;
  }
  g_crash_file = "crash-" + fs::path(argv[0]).filename().string();
  for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL})
    std::signal(sig, save_current_input);
  const std::vector<std::string> inputs = read_inputs(paths);
  std::mt19937_64 rng(seed);
  long executions = 0;
  for (const std::string& input : inputs) {
    run(input);
    ++executions;
    for (long m = 0; m < mutations; ++m, ++executions) {
      const std::string mutant = mutate(input, inputs, rng);
      run(mutant);
    }
  }
  std::printf("%s: %zu inputs, %ld executions, no finding\n", argv[0], inputs.size(), executions);
  return 0;
}
