// mmm — the Mighty Morphing Mesh Machine: dispatches to one function per subcommand.
#include <cstdio>
#include <cstring>
#include <string_view>

#include "commands.hpp"
#include "mmm/loaders/output.hpp"

namespace {

struct Command {
    const char* name;
    int (*run)(int, char**);
    const char* summary;
};

constexpr Command k_commands[] = {
    {"render", mmm::cli::cmd_render, "render A.obj [B.obj] at morph factor t to an image"},
    {"morph", mmm::cli::cmd_morph, "write the morphed, triangulated mesh as OBJ"},
    {"info", mmm::cli::cmd_info, "counts and diagnostics of an OBJ file"},
    {"sequence", mmm::cli::cmd_sequence, "render a morph or keyframe animation to numbered frames"},
    {"demo", mmm::cli::cmd_demo, "render the built-in demo morph (cube to a twisted cube)"},
    {"diff", mmm::cli::cmd_diff, "compare two images (idiff-like thresholds, PSNR, SSIM)"},
    {"golden", mmm::cli::cmd_golden, "check or update the golden scenes"},
};

void print_usage(std::FILE* to) {
    std::fputs("usage: mmm <command> [options]   (mmm <command> --help for details)\n\ncommands:\n", to);
    for (const Command& c : k_commands) std::fprintf(to, "  %-9s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
    mmm::loaders::install_cleanup_on_signal();  // no temporary file outlives an interrupted write
    if (argc < 2) {
        print_usage(stderr);
        return mmm::cli::k_exit_usage;
    }
    const std::string_view name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        print_usage(stdout);
        return mmm::cli::k_exit_ok;
    }
    for (const Command& c : k_commands) {
        if (name == c.name) return c.run(argc - 1, argv + 1);
    }
    std::fprintf(stderr, "mmm: error: unknown command '%s'\n", argv[1]);
    print_usage(stderr);
    return mmm::cli::k_exit_usage;
}
