// `mmm golden merge` and `review` in a build without them (MMM_GOLDEN_MERGE_REVIEW=OFF, the
// default with libc++: pugixml and cpp-httplib are C++ libraries built against libstdc++).
#include "commands.hpp"
#include "exit_codes.hpp"
#include "messages.hpp"

namespace mmm::cli {
namespace {

int unavailable(const char* command) {
    print_error(command, core::DiagCode::format_unavailable,
                "this mmm was built without it (MMM_GOLDEN_MERGE_REVIEW=OFF: it needs pugixml and cpp-httplib)");
    return k_exit_usage;
}

}  // namespace

int cmd_golden_merge(int, char**) { return unavailable("mmm golden merge"); }
int cmd_golden_review(int, char**) { return unavailable("mmm golden review"); }

}  // namespace mmm::cli
