#pragma once
// The exit codes of every command (ccsim --help) and the one place that turns a failure into its message on stderr
// and its code. `ccsim compare` and `imgdiff` keep their own codes (1 means "outside the tolerances" there).
#include <exception>

#include "ccsim/scenario/scenario.hpp"

enum Exit : int { kOk = 0, kRuntime = 1, kUsage = 2, kInvalid = 3, kOutputDir = 4 };

// The scenario's problems, one a line, then "ccsim: invalid scenario (N problems)": kInvalid.
int printScenarioErrors(const ccsim::scenario::ScenarioError& e);

// The message and the exit code for a failure (call from a catch (...) with std::current_exception()):
//   an interruption (a run, a re-render, a sweep)  128 + the signal; nothing half-written is left (a sweep: resumable)
//   an invalid scenario or campaign                kInvalid, each problem on its own line first
//   a campaign asked for what it does not have     kUsage
//   an output path refused or not writable         kOutputDir
//   a render, output or I/O failure, a divergence  kRuntime
// quiet: no blank line to end a progress line before the interruption's message.
int failure(const std::exception_ptr& error, bool quiet);
