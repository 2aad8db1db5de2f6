// `mmm morph A.obj B.obj --t T -o OUT.obj`: the morphed, triangulated mesh (with A's lines and
// points) as OBJ text.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "flag_values.hpp"
#include "messages.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/obj.hpp"
#include "mmm/morph/morph.hpp"
#include "mmm/scene/scene.hpp"
#include "render_flags.hpp"
#include "render_output.hpp"

namespace mmm::cli {

namespace {

/// The mtllib line for the output: A's MTL file, relative to the folder OUT is written to, so
/// the written OBJ finds A's materials (and through them the textures).
std::string mtllib_for(const loaders::Mesh& a, const std::filesystem::path& output) {
    if (a.materials.empty() || a.materials[0].defined_at.file.empty()) return {};
    const std::filesystem::path mtl = a.materials[0].defined_at.file;
    std::filesystem::path folder = output.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    const std::filesystem::path relative = std::filesystem::relative(mtl, folder, ec);
    if (ec || relative.empty()) return std::filesystem::absolute(mtl, ec).generic_string();
    return relative.generic_string();
}

}  // namespace

int cmd_morph(int argc, char** argv) {
    CLI::App app{"Write the mesh morphed from A.obj towards B.obj at --t as a triangulated OBJ, with A's\n"
                 "lines and points. Floats are printed shortest-round-trip: reading OUT.obj back gives the\n"
                 "same float bits.",
                 "mmm morph"};
    std::string path_a, path_b, output, t_text;
    bool no_morph_texcoords = false, quiet = false, clean = false;
    core::OutputOptions output_options;
    app.add_option("A", path_a, "first mesh (t = 0)")->required();
    app.add_option("B", path_b, "second mesh (t = 1), same face list as A")->required();
    app.add_option("--t", t_text, "morph factor: 0 = A, 1 = B")->required();
    app.add_option("-o,--output", output, "output OBJ file, - for standard output")->required();
    app.add_flag("--no-morph-texcoords", no_morph_texcoords, "keep A's texcoords");
    app.add_flag("-q,--quiet", quiet, "print nothing on success");
    app.add_flag("--clean", clean, k_clean_temporaries_help);
    add_force_flag(app, output_options.force);
    if (const int code = parse_arguments(app, argc, argv); code >= 0) return code;
    float t = 0.0f;
    try {
        t = float_flag("--t", t_text, -1e6f, 1e6f);
    } catch (const UsageError& e) {
        return usage_error(app, e.message);
    }

    std::vector<core::Diagnostic> refused;
    for (const std::string& path : {path_a, path_b}) {
        if (std::optional<core::Diagnostic> problem = scene::mesh_file_problem(path)) refused.push_back(std::move(*problem));
    }
    if (!refused.empty()) {
        print_diagnostics(refused);
        return k_exit_failed;
    }
    if (output != "-" && !handle_stale_temporaries(std::filesystem::path(output).parent_path(), clean, quiet)) {
        return k_exit_failed;
    }
    loaders::ObjResult a = loaders::read_mesh_file(path_a);
    loaders::ObjResult b = loaders::read_mesh_file(path_b);
    print_diagnostics(a.diagnostics);
    print_diagnostics(b.diagnostics);
    if (!a.ok() || !b.ok()) return k_exit_failed;
    const morph::Frame frame_a = scene::frame_from_mesh(a.mesh);
    const morph::Frame frame_b = scene::frame_from_mesh(b.mesh);
    if (const std::string problem = morph::check_compatible(frame_a, frame_b, path_a, path_b); !problem.empty()) {
        // The same diagnostic `mmm render` gives for this pair (see scene::load_assets).
        core::Diagnostic d;
        d.code = core::DiagCode::mesh_mismatch;
        d.where.file = path_b;
        d.message = "cannot morph: " + problem;
        print_diagnostics({d});
        return k_exit_failed;
    }
    morph::MorphOptions options;
    options.morph_texcoords = !no_morph_texcoords;
    morph::Frame morphed = morph::morph(frame_a, frame_b, t, options);
    if (const std::string problem = scene::morph_overflow(morphed, t); !problem.empty()) {
        print_error("mmm morph", core::DiagCode::non_finite_number, problem);
        return k_exit_failed;
    }

    loaders::Mesh out = std::move(a.mesh);  // A's materials, groups and face list
    out.positions = std::move(morphed.positions);
    out.normals = std::move(morphed.normals);
    out.texcoords = std::move(morphed.texcoords);
    out.colors = std::move(morphed.colors);
    const std::string text = loaders::format_obj(out, mtllib_for(out, output));
    print_diagnostics(loaders::obj_write_warnings(out, output == "-" ? "mmm morph" : output));
    if (const std::string error = core::write_file_atomically(output, text, output_options); !error.empty()) {
        print_file_error(output, error);
        return k_exit_failed;
    }
    if (!quiet && output != "-") {  // on standard output only the OBJ text
        std::string lines_and_points;  // as `mmm info`: only when there are some
        if (out.line_count() > 0) lines_and_points += ", " + std::to_string(out.line_count()) + " lines";
        if (out.point_count() > 0) lines_and_points += ", " + std::to_string(out.point_count()) + " points";
        std::printf("wrote %s (%zu vertices, %zu triangles%s)\n", output.c_str(), out.vertex_count(), out.triangle_count(),
                    lines_and_points.c_str());
    }
    return k_exit_ok;
}

}  // namespace mmm::cli
