#pragma once
// What a pilot of the --accuracy preset tells as it goes: one line per pilot run as it ends
// ("sph pair N = 1000 and 2000: 0.42 s"), so a command can show progress on a pilot that takes
// seconds (the SPH and spectral pilots run up to tens of them on strong flows).
#include <functional>
#include <string>

namespace kinsph {

using PilotProgress = std::function<void(const std::string& line)>;

}  // namespace kinsph
