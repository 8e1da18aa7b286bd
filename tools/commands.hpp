#pragma once
#include "tools/options.hpp"

namespace kinsph::cli {
// Each takes the options parsed from its subcommand (command_line.hpp) and returns the exit status.
int run_command(Options& o);            // kinsph run ...
int exact_command(Options& o);          // kinsph exact ...
int compare_command(Options& o);        // kinsph compare ...
int reproduce_command(Options& o);      // kinsph reproduce fig4 ... fig12 | all
int converge_command(Options& o);       // kinsph converge ... (paper §5.2)
int extrapolate_command(Options& o);    // kinsph extrapolate ... (runs at N, 2N, 4N extrapolated in N)
int couette_command(Options& o);        // kinsph couette ... (micro-macro start-up of Couette flow)
int closure_error_command(Options& o);  // kinsph closure-error ... (a closure scored along a trajectory)
}  // namespace kinsph::cli
