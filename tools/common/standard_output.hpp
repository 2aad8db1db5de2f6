#pragma once
// Standard output checked as every file mmm writes is (docs/commands.md, "Outputs").
namespace mmm::cli {

/// Standard output flushed and checked: a failed write (a full disk, the file size limit)
/// prints "standard output: error: cannot write standard output: REASON" and turns
/// `exit_code` 0 into 1. Called once, when a program has printed everything (the mains of mmm
/// and mmm-view).
int finish_standard_output(int exit_code);

}  // namespace mmm::cli
