#pragma once
// The exit codes of mmm and mmm-view (docs/commands.md, "Exit codes"): every command returns one of
// these, so a script can tell a bad input from a bad command line.
namespace mmm::cli {

constexpr int k_exit_ok = 0;
constexpr int k_exit_failed = 1;  ///< an input, an output or a check failed
constexpr int k_exit_usage = 2;   ///< the command line cannot be run

}  // namespace mmm::cli
