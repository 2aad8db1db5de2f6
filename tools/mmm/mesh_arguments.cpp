#include "mesh_arguments.hpp"

#include <variant>

#include "arguments.hpp"
#include "exit_codes.hpp"
#include "info_gltf.hpp"
#include "info_md2.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::cli {

int build_mesh_spec(const CLI::App& app, const RenderFlags& flags, const std::string& path_a, const std::string& path_b,
                    scene::SceneSpec& spec) {
    // An MD2 (or MD3, MDL) model plays its own frames: its source is set before the scene and the
    // flags, so --frame and --animation apply to it.
    const bool md2 = scene::is_keyframe_model(path_a);
    if (md2) {
        scene::Md2Keyframes model;
        model.path = path_a;
        spec.source = model;
    }
    // A glTF model likewise: its hierarchy and animation say what is drawn.
    const bool gltf = is_gltf_path(path_a);
    if (gltf) {
        scene::GltfScene model;
        model.path = path_a;
        spec.source = model;
    }
    int exit_code = k_exit_ok;
    if (!build_spec(app, flags, spec, exit_code)) return exit_code;
    if (md2 && !path_b.empty())
        return usage_error(app, std::string(is_md2_path(path_a)   ? "an MD2"
                                            : is_mdl_path(path_a) ? "an MDL"
                                                                  : "an MD3") +
                                    " model has its own frames: give no B.obj");
    if (gltf && !path_b.empty()) return usage_error(app, "a glTF model has its own morph targets: give no B.obj");
    if (std::holds_alternative<scene::GltfScene>(spec.source) && !path_b.empty()) {
        return usage_error(app, "the scene has gltf: its file says what is drawn, give no B.obj");
    }
    if (std::holds_alternative<scene::Keyframes>(spec.source) && (!path_a.empty() || !path_b.empty())) {
        return usage_error(app, "the scene has keyframes: its meshes are keyframes.meshes, give no A.obj or B.obj");
    }
    if (std::holds_alternative<scene::BlendShapes>(spec.source) && !path_b.empty()) {
        return usage_error(app, "the scene has blend_shapes: its targets are blend_shapes.targets, give no B.obj");
    }
    if (!path_a.empty()) scene::set_mesh_a(spec.source, path_a);
    if (!path_b.empty()) scene::set_mesh_b(spec.source, path_b);
    if (scene::first_mesh(spec.source).empty()) return usage_error(app, "no mesh given (A.obj, or mesh_a in --scene)");
    return -1;
}

}  // namespace mmm::cli
