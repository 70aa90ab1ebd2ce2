#pragma once
// What the fuzz targets share. Each target is one file defining LLVMFuzzerTestOneInput; it
// links either with libFuzzer (-DAUVPLAN_FUZZ=ON, clang) or with replay_main.cpp, which runs
// a corpus (and seeded mutations of it) through the same function under any compiler.
//
// The oracle: a reader either accepts its input or refuses it with auvplan::Error whose
// what() is one non-empty line. Anything else, an escaping exception of another type, a
// crash, a sanitizer report, a leak, an allocation above the cap, is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "auvplan/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace auvplan::fuzz {

/// Aborts (a finding the fuzzer reports with its input) with `why`.
[[noreturn]] void finding(const std::string& why);

/// Runs `read`; a refusal is fine when its message is one non-empty line.
template <class Read>
void expect_accept_or_refuse(Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    const std::string_view what = e.what();
    if (what.empty() || what.find('\n') != std::string_view::npos)
      finding("a refusal that is not one line: '" + std::string(what) + "'");
  }
}

/// `bytes` with the RL file's size field and trailing checksum recomputed, so mutations
/// reach the fields behind the checksum; inputs too short for the fixed header come back
/// unchanged.
std::string reseal_rl_file(std::string_view bytes);

/// The input as text.
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace auvplan::fuzz
