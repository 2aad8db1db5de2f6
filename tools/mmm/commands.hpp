#pragma once
// One function per `mmm` subcommand. Each parses its own arguments (argv[0] is the subcommand
// name), prints its own --help, and returns the process exit code:
//   0 success, 1 the input or a check failed, 2 a usage error (exit_codes.hpp).
#include "exit_codes.hpp"

namespace mmm::cli {
int cmd_render(int argc, char** argv);
int cmd_morph(int argc, char** argv);
int cmd_info(int argc, char** argv);
int cmd_sequence(int argc, char** argv);
int cmd_demo(int argc, char** argv);
int cmd_diff(int argc, char** argv);
int cmd_golden(int argc, char** argv);
int cmd_golden_merge(int argc, char** argv);   ///< `mmm golden merge` (golden_merge.cpp)
int cmd_golden_review(int argc, char** argv);  ///< `mmm golden review` (golden_review.cpp)
int cmd_selftest(int argc, char** argv);
int cmd_trace(int argc, char** argv);
/// Runs the viewer program mmm-view next to mmm with these arguments (view_launch.cpp).
int cmd_view(int argc, char** argv);
}  // namespace mmm::cli
