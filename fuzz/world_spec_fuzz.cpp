// libFuzzer target: the `builtin:NAME[:k=v,...]` world string (world_spec.cpp parses it,
// builtin_worlds.cpp range-checks it and builds the world), at a resolution the input picks.
//
// Input layout: byte 0 picks the resolution from kResolutions, the rest is the spec text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_summary.h"

using namespace tracked_planner;

namespace {
// Usual map resolutions and extremes a user may pass with --resolution. Not 0.05 or finer
// among the accepted ones: a 200 m world there, or rescue at 2 cm, is legal work of tens of
// seconds under the sanitizers, not a finding.
constexpr double kResolutions[] = {0.1, 0.2, 0.5, 1.0, 0.3, 1e-3, 1e-9, 1e9};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const double resolution = kResolutions[data[0] % (sizeof(kResolutions) / sizeof(double))];
  const std::string spec(reinterpret_cast<const char*>(data + 1), size - 1);
  fuzz::expectTypedErrorOrSuccess(
      [&] { terrain::summarizeMap(*terrain::makeBuiltinWorld(spec, resolution).tree); });
  return 0;
}
