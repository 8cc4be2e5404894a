// libFuzzer target: any bytes as a problem file. The reader must return true or false with a
// message, never crash, hang or throw; a file it accepts and the library deems valid is flown
// (with a small step budget so that every input is quick), and the flight must end with a
// reason and finite figures. A refusal's message shows the control characters it quotes instead
// of holding them (boomerang/core/visible_text.h): a terminal must not obey the input.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "boomerang/core/visible_text.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/io/problem_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  boomerang::ProblemFile file;
  std::string error;
  if (!boomerang::ParseProblemText(text, "fuzz.toml", {}, &file, &error)) {
    if (error.empty()) std::abort();  // a refusal must say why
    if (boomerang::internal::WithControlCharactersShown(error) != error) std::abort();
    return 0;
  }
  boomerang::Problem& problem = file.problem;
  if (!boomerang::IsValid(problem, &error)) return 0;
  problem.simulation.max_steps = std::min<long>(problem.simulation.max_steps, 20000);
  problem.simulation.output_interval = std::max(problem.simulation.output_interval, 0.05);
  const boomerang::FlightResult r = boomerang::Simulate(problem);
  if (r.Message().empty()) std::abort();
  for (double v : {r.flight_time, r.max_height, r.max_range, r.outbound_range,
                   r.return_point.miss_distance, r.return_point.time}) {
    if (!std::isfinite(v)) std::abort();
  }
  for (const boomerang::FlightSample& s : r.samples) {
    if (!s.state.allFinite()) std::abort();
  }
  return 0;
}
