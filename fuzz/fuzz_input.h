#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tracked_planner/common/status.h"

namespace tracked_planner::fuzz {

/// @brief Writes a fuzz input to a per-process file with the given extension, so the loaders
/// are exercised exactly as users call them (by path; PCL's readers only read files).
///
/// The file lives in /dev/shm when it exists (no disk writes per execution), else in $TMPDIR.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const std::string path = [&] {
    const char* tmp = std::getenv("TMPDIR");
    const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : (tmp ? tmp : "/tmp");
    return dir + "/tracked_planner_fuzz_" + std::to_string(getpid());
  }();
  const std::string file = path + ext;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness itself failed, not the code under test
  return file;
}

/// @brief Runs `load`; a typed tracked_planner::Error is the expected answer to bad input.
///
/// Anything else (a crash, a sanitizer report, another exception type escaping) is a finding:
/// libFuzzer reports an escaping exception as a crash.
template <typename Load>
void expectTypedErrorOrSuccess(Load&& load) {
  try {
    load();
  } catch (const Error& e) {
    if (e.status() != Status::kInvalidInput) std::abort();  // loaders only answer invalid_input
  }
}

}  // namespace tracked_planner::fuzz
