// _mmm: the compiled half of the Python package `mmm` (python/mmm/__init__.py is the public
// face). A thin layer: every answer comes from mmm::scene, mmm::loaders, mmm::morph,
// mmm::imagediff or mmm::selftest; this file only converts between their types and NumPy arrays.
//
// Conventions:
//   - An image array is H x W x 4 (row 0 = the top row, as in the files), uint8 or float32.
//     uint8 values v are the floats v / 255 (what the PNG reader gives), float32 are taken as
//     they are. H x W x 3 gets alpha 1 and H x W grey gets R = G = B, as imageio::read_image
//     expands files.
//   - Problems with an input (a file, a scene) are thrown as DiagnosticError and arrive in
//     Python as mmm.Error; bad arguments are ValueError or TypeError, a failed write OSError.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/version.hpp"
#include "mmm/imagediff/imagediff.hpp"
#include "mmm/imagediff/report.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/assimp.hpp"
#include "mmm/loaders/obj.hpp"
#include "mmm/morph/morph.hpp"
#include "mmm/raster/trace.hpp"
#include "mmm/scene/player.hpp"
#include "mmm/scene/scene.hpp"
#include "mmm/scene/spec.hpp"
#include "mmm/selftest/selftest.hpp"
#include "trace_json.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace mmm::python {
namespace {

// ---- errors ---------------------------------------------------------------------------------

/// Diagnostics with at least one error; becomes mmm.Error (see the translator in the module).
struct DiagnosticError : std::runtime_error {
    explicit DiagnosticError(std::vector<core::Diagnostic> d)
        : std::runtime_error("mmm diagnostics"), diagnostics(std::move(d)) {}
    std::vector<core::Diagnostic> diagnostics;
};

void throw_if_errors(const std::vector<core::Diagnostic>& diagnostics) {
    if (core::has_errors(diagnostics)) throw DiagnosticError(diagnostics);
}

[[noreturn]] void throw_diagnostic(core::DiagCode code, const std::string& file, const std::string& message) {
    core::Diagnostic d;
    d.code = code;
    d.where.file = file;
    d.message = message;
    throw DiagnosticError({d});
}

/// mmm._errors.Error(diagnostic, diagnostics): the first error, and all of them.
void raise_python_error(const DiagnosticError& e) {
    const py::object error_class = py::module_::import("mmm._errors").attr("Error");
    const core::Diagnostic* first = &e.diagnostics.front();
    for (const core::Diagnostic& d : e.diagnostics) {
        if (d.severity == core::Severity::error) {
            first = &d;
            break;
        }
    }
    const py::object error = error_class(*first, e.diagnostics);
    PyErr_SetObject(error_class.ptr(), error.ptr());
}

// ---- arrays ---------------------------------------------------------------------------------

/// `array` made read-only: a mesh's arrays are views of the mesh, which stays as it was read.
py::array read_only(py::array array) {
    array.attr("setflags")(py::arg("write") = false);
    return array;
}

/// A read-only NumPy view of `rows` rows of `columns` floats (or indices) owned by `owner`.
template <typename T>
py::array view(const T* data, std::size_t rows, std::size_t columns, py::handle owner) {
    const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)};
    if (rows == 0) return read_only(py::array_t<T>(shape));
    return read_only(py::array_t<T>(shape, data, owner));
}

/// The RGBA image an array stands for (see the conventions at the top).
core::Image image_from_array(const py::array& array) {
    if (array.ndim() != 2 && array.ndim() != 3) throw py::value_error("an image array is H x W x 4, H x W x 3 or H x W");
    const py::ssize_t h = array.shape(0), w = array.shape(1);
    const py::ssize_t c = array.ndim() == 3 ? array.shape(2) : 1;
    if (c != 1 && c != 3 && c != 4) throw py::value_error("an image array has 1, 3 or 4 channels, got " + std::to_string(c));
    if (h > 16384 || w > 16384) throw py::value_error("an image side is at most 16384 pixels");
    core::Image image;
    image.width = static_cast<int>(w);
    image.height = static_cast<int>(h);
    image.rgba.resize(static_cast<std::size_t>(w * h * 4));
    auto fill = [&](auto values, auto to_float) {
        const auto* v = values.data();
        for (py::ssize_t p = 0; p < w * h; ++p) {
            float* out = &image.rgba[static_cast<std::size_t>(p * 4)];
            const auto* in = v + p * c;
            out[0] = to_float(in[0]);
            out[1] = to_float(in[c == 1 ? 0 : 1]);
            out[2] = to_float(in[c == 1 ? 0 : 2]);
            out[3] = c == 4 ? to_float(in[3]) : 1.0f;
        }
    };
    if (py::isinstance<py::array_t<std::uint8_t>>(array)) {
        fill(py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>(array),
             [](std::uint8_t v) { return static_cast<float>(v) / 255.0f; });
    } else if (py::isinstance<py::array_t<float>>(array)) {
        fill(py::array_t<float, py::array::c_style | py::array::forcecast>(array), [](float v) { return v; });
    } else {
        throw py::type_error("an image array is uint8 or float32, got " + py::str(array.dtype()).cast<std::string>());
    }
    return image;
}

/// imageio::read_image, after the same input check `mmm diff` makes.
core::Image read_image_file(const std::string& path) {
    if (const std::string problem = scene::input_file_problem(path); !problem.empty())
        throw_diagnostic(core::DiagCode::file_unreadable, path, problem);
    imageio::ImageResult result = imageio::read_image(path);
    throw_if_errors(result.diagnostics);
    return std::move(result.image);
}

/// A path (str or os.PathLike) is read; anything else must be an image array.
core::Image image_from_object(const py::object& object) {
    if (py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__"))
        return read_image_file(py::module_::import("os").attr("fspath")(object).cast<std::string>());
    return image_from_array(py::array::ensure(object));
}

py::array_t<float> float_array(const core::Image& image) {
    py::array_t<float> out({image.height, image.width, 4});
    if (!image.rgba.empty()) std::memcpy(out.mutable_data(), image.rgba.data(), image.rgba.size() * sizeof(float));
    return out;
}

/// The 8-bit values of an image whose every value is some v / 255 (as an 8-bit file decodes);
/// nullopt when a value is not, so no value is ever rounded silently.
std::optional<py::array_t<std::uint8_t>> uint8_array(const core::Image& image) {
    py::array_t<std::uint8_t> out({image.height, image.width, 4});
    std::uint8_t* bytes = out.mutable_data();
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        const float v = image.rgba[i];
        if (!(v >= 0.0f && v <= 1.0f)) return std::nullopt;
        const auto byte = static_cast<std::uint8_t>(std::lround(v * 255.0f));
        if (static_cast<float>(byte) / 255.0f != v) return std::nullopt;
        bytes[i] = byte;
    }
    return out;
}

// ---- meshes ---------------------------------------------------------------------------------

/// A loaded (or morphed) mesh; its arrays are NumPy views of these vectors.
struct Mesh {
    loaders::Mesh mesh;
    std::vector<core::Diagnostic> diagnostics;
    std::string name;  ///< the file, or how the mesh was made, for messages
};

Mesh load_obj(const std::string& path) {
    if (std::optional<core::Diagnostic> problem = scene::mesh_file_problem(path)) throw DiagnosticError({*problem});
    loaders::ObjResult result;
    {
        py::gil_scoped_release release;
        result = loaders::read_mesh_file(path);  // OBJ, or a format of the assimp module
    }
    throw_if_errors(result.diagnostics);
    return Mesh{std::move(result.mesh), std::move(result.diagnostics), path};
}

/// a → b at t, as `mmm morph` does it: A's materials, groups and faces, morphed vertex arrays.
Mesh morph_meshes(const Mesh& a, const Mesh& b, float t) {
    if (!std::isfinite(t) || std::fabs(t) > 1e6f) throw py::value_error("t must be a finite number in -1e6..1e6");
    const morph::Frame frame_a = scene::frame_from_mesh(a.mesh);
    const morph::Frame frame_b = scene::frame_from_mesh(b.mesh);
    if (const std::string problem = morph::check_compatible(frame_a, frame_b, a.name, b.name); !problem.empty())
        throw_diagnostic(core::DiagCode::mesh_mismatch, b.name, "cannot morph: " + problem);
    morph::Frame morphed;
    {
        py::gil_scoped_release release;
        morphed = morph::morph(frame_a, frame_b, t);
    }
    if (const std::string problem = scene::morph_overflow(morphed, t); !problem.empty()) throw py::value_error(problem);
    Mesh out{a.mesh, {}, "morph(" + a.name + ", " + b.name + ", " + imagediff::format_number(t) + ")"};
    out.mesh.positions = std::move(morphed.positions);
    out.mesh.normals = std::move(morphed.normals);
    out.mesh.texcoords = std::move(morphed.texcoords);
    out.mesh.colors = std::move(morphed.colors);
    return out;
}

// ---- render ---------------------------------------------------------------------------------

bool has_display_frames(const scene::SceneSpec& spec) {
    return std::holds_alternative<scene::Keyframes>(spec.source) || std::holds_alternative<scene::Md2Keyframes>(spec.source) ||
           std::holds_alternative<scene::GltfScene>(spec.source);
}

/// The keyword overrides of mmm.render(), given as scene keys (`overrides`: a JSON object of
/// t, blend, threads, debug_view) plus width and height, read over `spec` by the scene reader
/// itself so they are checked exactly as in a scene file. Reported as "render(): error: ...".
void apply_overrides(scene::SceneSpec& spec, const std::string& overrides, std::optional<int> width,
                     std::optional<int> height) {
    nlohmann::json j = nlohmann::json::parse(overrides);
    if (width || height) j["size"] = {width.value_or(spec.width), height.value_or(spec.height)};
    if (j.empty()) return;
    // A keyframe scene's t comes from its frame.
    if (has_display_frames(spec) && j.contains("t"))
        throw_diagnostic(core::DiagCode::invalid_scene, "render()", "t: the scene has keyframes; its frame picks t");
    scene::SceneSpecResult result = scene::parse_scene_json(j.dump(), "render()", fs::current_path(), spec);
    for (core::Diagnostic& d : result.diagnostics) d.where.line = d.where.column = 0;  // not a file
    throw_if_errors(result.diagnostics);
    spec = std::move(result.spec);
}

/// Runs `work(cancel)` on a thread of its own, without the GIL, while this thread (Python's
/// main thread, the only one its signal handlers run in) checks for signals every 50 ms. A
/// handler that raises (SIGINT's KeyboardInterrupt) sets `cancel`, which the draw polls between
/// tiles; once `work` has returned, the exception goes on to the caller. An exception of
/// `work`'s own is rethrown here.
template <typename Work>
void run_interruptibly(Work work) {
    std::atomic<bool> cancel{false};
    std::exception_ptr failure;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    bool interrupted = false;
    {
        py::gil_scoped_release release;
        std::thread worker([&] {
            try {
                work(cancel);
            } catch (...) {
                failure = std::current_exception();
            }
            const std::lock_guard<std::mutex> lock(mutex);
            done = true;
            finished.notify_one();
        });
        std::unique_lock<std::mutex> lock(mutex);
        while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
            if (interrupted) continue;
            lock.unlock();
            {
                py::gil_scoped_acquire gil;
                // -1 with the handler's exception set: it stays set while the draw winds down.
                interrupted = PyErr_CheckSignals() != 0;
            }
            if (interrupted) cancel.store(true, std::memory_order_relaxed);
            lock.lock();
        }
        lock.unlock();
        worker.join();
    }
    if (interrupted) throw py::error_already_set();
    if (failure) std::rethrow_exception(failure);
}

/// mmm.render(): the colour as `mmm render` writes it to PNG (to_rgba8), or with `want_float`
/// the float colours an EXR gets; with `want_depth` also the depth buffer (H x W float32).
/// A scene file's path or its JSON text, read; errors raised.
scene::SceneSpec read_scene(const std::string& source, bool is_text) {
    scene::SceneSpecResult loaded = is_text ? scene::parse_scene_json(source, "scene", fs::current_path())
                                            : scene::load_scene_json(source);
    throw_if_errors(loaded.diagnostics);
    return std::move(loaded.spec);
}

void require_mesh(const scene::SceneSpec& spec, const std::string& source, bool is_text) {
    if (scene::first_mesh(spec.source).empty()) throw_diagnostic(core::DiagCode::invalid_scene, is_text ? "scene" : source, "no mesh_a");
}

/// mmm.frame_count(): the frames of one pass of the scene's animation (scene::Timeline, as
/// `mmm sequence` and the viewer count them), read through scene::Player; 1 for a still scene.
std::int64_t frame_count(const std::string& source, bool is_text) {
    const scene::SceneSpec spec = read_scene(source, is_text);
    require_mesh(spec, source, is_text);
    std::optional<scene::Player> player;
    run_interruptibly([&](const std::atomic<bool>&) { player.emplace(spec, scene::KeyLoading::pairwise); });
    throw_if_errors(player->assets().diagnostics);
    const std::optional<scene::Timeline> timeline = player->timeline();
    if (!timeline) throw_diagnostic(core::DiagCode::invalid_scene, is_text ? "scene" : source, "the animation's length is unknown");
    return timeline->frame_count();
}

/// The spec of mmm.render() and mmm.trace(): the scene, then the keyword overrides and frame.
scene::SceneSpec overridden_spec(const std::string& source, bool is_text, const std::string& overrides,
                                 std::optional<int> width, std::optional<int> height, std::optional<std::int64_t> frame) {
    scene::SceneSpec spec = read_scene(source, is_text);
    apply_overrides(spec, overrides, width, height);
    require_mesh(spec, source, is_text);
    if (frame) {
        if (!has_display_frames(spec)) {
            throw_diagnostic(core::DiagCode::invalid_scene, "render()", "frame: needs keyframes, an md2 or a gltf model");
        }
        scene::set_frame(spec.source, *frame);
    }
    return spec;
}

py::object render(const std::string& source, bool is_text, const std::string& overrides, std::optional<int> width,
                  std::optional<int> height, std::optional<std::int64_t> frame, bool want_float, bool want_depth) {
    const scene::SceneSpec spec = overridden_spec(source, is_text, overrides, width, height, frame);
    scene::PreparedScene prepared;
    raster::Framebuffer fb;
    // Only the planes asked for: 8-bit RGBA (4 bytes a pixel) unless the floats are wanted.
    fb.keep = raster::Planes{!want_float, want_float, want_depth};
    run_interruptibly([&](const std::atomic<bool>& cancel) {
        prepared = scene::prepare_scene(spec);
        if (!prepared.ok()) return;
        raster::DrawOptions options;
        options.threads = spec.threads;
        options.cancel = &cancel;
        (void)raster::render(prepared.mesh(), prepared.scene, options, fb);
    });
    throw_if_errors(prepared.diagnostics);
    py::array color;
    if (want_float) {
        py::array_t<float> c({fb.height, fb.width, 4});
        if (!fb.color.empty()) std::memcpy(c.mutable_data(), fb.color.data(), fb.color.size() * sizeof(glm::vec4));
        color = c;
    } else {
        py::array_t<std::uint8_t> c({fb.height, fb.width, 4});
        if (!fb.rgba8.empty()) std::memcpy(c.mutable_data(), fb.rgba8.data(), fb.rgba8.size());
        color = c;
    }
    if (!want_depth) return color;
    py::array_t<float> depth({fb.height, fb.width});
    if (!fb.depth.empty()) std::memcpy(depth.mutable_data(), fb.depth.data(), fb.depth.size() * sizeof(float));
    return py::make_tuple(color, depth);
}

/// mmm.trace(): `mmm trace --json`'s object (tools/common/trace_json.hpp) as a dict.
py::object trace(const std::string& source, bool is_text, const std::string& overrides, std::optional<int> width,
                 std::optional<int> height, std::optional<std::int64_t> frame, int x, int y) {
    const scene::SceneSpec spec = overridden_spec(source, is_text, overrides, width, height, frame);
    if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) {
        throw py::value_error("trace(): pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                              std::to_string(spec.width) + "x" + std::to_string(spec.height) + " image");
    }
    scene::PreparedScene prepared;
    raster::PixelTrace traced;
    scene::Sources sources;
    run_interruptibly([&](const std::atomic<bool>&) {
        prepared = scene::prepare_scene(spec);
        if (!prepared.ok()) return;
        traced = raster::trace_pixel(prepared.mesh(), prepared.scene, x, y);
        sources = scene::find_sources(spec, cli::trace_format::winner_query(traced));
    });
    throw_if_errors(prepared.diagnostics);
    throw_if_errors(sources.diagnostics);
    return py::module_::import("json").attr("loads")(cli::trace_format::trace_json(traced, &sources).dump());
}

// ---- images ---------------------------------------------------------------------------------

py::object read_image(const std::string& path, bool as_float) {
    const core::Image image = read_image_file(path);
    if (as_float) return float_array(image);
    if (std::optional<py::array_t<std::uint8_t>> bytes = uint8_array(image)) return *bytes;
    throw py::value_error(path + " holds values that are not 8-bit (16-bit or float); read it with dtype=numpy.float32");
}

/// Any image (array or path) as H x W x 4 uint8; ValueError when a value is not 8-bit.
py::array_t<std::uint8_t> rgba8(const py::object& image) {
    if (std::optional<py::array_t<std::uint8_t>> bytes = uint8_array(image_from_object(image))) return *bytes;
    throw py::value_error("the image holds values that are not 8-bit (v / 255 for v in 0..255)");
}

/// imageio::write_image (temporary file + rename). EXR is written as float32.
void write_image(const std::string& path, const py::object& image, int png_compression) {
    const core::Image pixels = image_from_object(image);
    imageio::WriteImageOptions options;
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".exr" || ext == ".EXR") options.pixel_type = core::PixelType::float32;
    options.png_compression = png_compression;
    if (const std::string error = imageio::write_image(path, pixels, options); !error.empty()) {
        PyErr_SetString(PyExc_OSError, (path + ": " + error).c_str());
        throw py::error_already_set();
    }
}

void check_sizes(const core::Image& a, const core::Image& b, const char* a_name, const char* b_name) {
    if (const std::string m = imagediff::size_mismatch(a, a_name, b, b_name); !m.empty()) throw py::value_error(m);
}

/// The two images of a comparison and its optional mask, each of the expected image's size.
struct ComparedImages {
    core::Image expected, actual;
    std::optional<core::Image> mask;
    const core::Image* mask_or_null() const { return mask ? &*mask : nullptr; }
};

ComparedImages compared_images(const py::object& expected, const py::object& actual, const py::object& mask_object) {
    ComparedImages images{image_from_object(expected), image_from_object(actual), std::nullopt};
    check_sizes(images.expected, images.actual, "expected", "actual");
    if (!mask_object.is_none()) {
        images.mask = image_from_object(mask_object);
        check_sizes(*images.mask, images.expected, "mask", "expected");
    }
    return images;
}

imagediff::DiffStats diff(const py::object& expected, const py::object& actual, const imagediff::DiffOptions& options,
                          const py::object& mask_object) {
    const ComparedImages images = compared_images(expected, actual, mask_object);
    py::gil_scoped_release release;
    return imagediff::compare_images(images.expected, images.actual, options, images.mask_or_null());
}

py::array_t<float> difference_image(const py::object& expected, const py::object& actual, double scale, bool legend,
                                    const py::object& mask_object) {
    const ComparedImages images = compared_images(expected, actual, mask_object);
    imagediff::DiffImageOptions options;
    options.full_scale = scale;
    options.legend = legend;
    return float_array(imagediff::difference_image(images.expected, images.actual, options, images.mask_or_null()));
}

const char* severity_name(core::Severity s) { return s == core::Severity::error ? "error" : "warning"; }

// ---- bindings -------------------------------------------------------------------------------

void bind_diagnostic(py::module_& m) {
    py::class_<core::Diagnostic>(m, "Diagnostic", "One message of a reader: where, how bad, a stable code.")
        .def_property_readonly("file", [](const core::Diagnostic& d) { return d.where.file; })
        .def_property_readonly("line", [](const core::Diagnostic& d) { return d.where.line; }, "1-based; 0 = the whole file")
        .def_property_readonly("col", [](const core::Diagnostic& d) { return d.where.column; }, "1-based byte column; 0 = unknown")
        .def_property_readonly("severity", [](const core::Diagnostic& d) { return severity_name(d.severity); })
        .def_property_readonly("code", [](const core::Diagnostic& d) { return std::string(core::code_name(d.code)); })
        .def_property_readonly("message", [](const core::Diagnostic& d) { return d.message; })
        .def("__str__", &core::format_diagnostic)
        .def("__repr__", [](const core::Diagnostic& d) { return "<mmm.Diagnostic " + core::format_diagnostic(d) + ">"; });
}

void bind_mesh(py::module_& m) {
    py::class_<Mesh>(m, "Mesh", "A triangle mesh (N vertices, M triangles); its arrays are read-only views of it.")
        .def_property_readonly("positions", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(reinterpret_cast<const float*>(s.mesh.positions.data()), s.mesh.positions.size(), 3, self);
        }, "N x 3 float32")
        .def_property_readonly("normals", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(reinterpret_cast<const float*>(s.mesh.normals.data()), s.mesh.normals.size(), 3, self);
        }, "N x 3 float32 (generated when the file has none)")
        .def_property_readonly("texcoords", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(reinterpret_cast<const float*>(s.mesh.texcoords.data()), s.mesh.texcoords.size(), 2, self);
        }, "N x 2 float32 (u, v); 0 x 2 when no face has vt")
        .def_property_readonly("colors", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(reinterpret_cast<const float*>(s.mesh.colors.data()), s.mesh.colors.size(), 4, self);
        }, "N x 4 float32 RGBA; 0 x 4 unless some v line has r g b")
        .def_property_readonly("indices", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(s.mesh.indices.data(), s.mesh.indices.size() / 3, 3, self);
        }, "M x 3 uint32, counter-clockwise as in the file")
        .def_property_readonly("lines", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(s.mesh.line_indices.data(), s.mesh.line_indices.size() / 2, 2, self);
        }, "L x 2 uint32: the segments of `l` statements (drawn as GL_LINES, width 1)")
        .def_property_readonly("points", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            return view(s.mesh.point_indices.data(), s.mesh.point_indices.size(), 1, self);
        }, "P x 1 uint32: the vertices of `p` statements (drawn as GL_POINTS, size 1)")
        .def_property_readonly("triangle_material", [](py::object self) {
            const Mesh& s = self.cast<const Mesh&>();
            const std::vector<std::int32_t>& ids = s.mesh.triangle_material;
            if (ids.empty()) return read_only(py::array_t<std::int32_t>(0));
            return read_only(py::array_t<std::int32_t>(static_cast<py::ssize_t>(ids.size()), ids.data(), self));
        }, "M int32 indices into material_names; -1 = the default material")
        .def_property_readonly("material_names", [](const Mesh& s) {
            std::vector<std::string> names;
            for (const loaders::Material& mat : s.mesh.materials) names.push_back(mat.name);
            return names;
        })
        .def_property_readonly("diagnostics", [](const Mesh& s) { return s.diagnostics; }, "the reader's warnings")
        .def_property_readonly("name", [](const Mesh& s) { return s.name; })
        .def("__repr__", [](const Mesh& s) {
            return "<mmm.Mesh " + s.name + ": " + std::to_string(s.mesh.vertex_count()) + " vertices, " +
                   std::to_string(s.mesh.triangle_count()) + " triangles>";
        });
}

void bind_diff(py::module_& m) {
    py::class_<imagediff::DiffStats>(m, "DiffResult", "idiff-compatible comparison of two images")
        .def_property_readonly("verdict", [](const imagediff::DiffStats& s) { return imagediff::verdict_name(s.verdict); },
                               "'pass', 'warn' or 'fail', by idiff's rules")
        .def_property_readonly("passed", [](const imagediff::DiffStats& s) { return s.verdict != imagediff::DiffVerdict::fail; },
                               "True for pass and warn (idiff's exit code 0)")
        .def_readonly("width", &imagediff::DiffStats::width)
        .def_readonly("height", &imagediff::DiffStats::height)
        .def_readonly("pixels", &imagediff::DiffStats::pixels)
        .def_readonly("masked", &imagediff::DiffStats::masked)
        .def_readonly("over_fail", &imagediff::DiffStats::over_fail)
        .def_readonly("over_warn", &imagediff::DiffStats::over_warn)
        .def_property_readonly("over_fail_percent", &imagediff::DiffStats::over_fail_percent)
        .def_property_readonly("over_warn_percent", &imagediff::DiffStats::over_warn_percent)
        .def_readonly("max_diff", &imagediff::DiffStats::max_diff)
        .def_property_readonly("max_at", [](const imagediff::DiffStats& s) { return py::make_tuple(s.max_x, s.max_y, s.max_channel); },
                               "(x, y, channel) of the first largest difference")
        .def_property_readonly("max_values", [](const imagediff::DiffStats& s) { return py::make_tuple(s.max_a, s.max_b); })
        .def_readonly("mean", &imagediff::DiffStats::mean)
        .def_readonly("rms", &imagediff::DiffStats::rms)
        .def_readonly("psnr", &imagediff::DiffStats::psnr)
        .def_readonly("ssim", &imagediff::DiffStats::ssim)
        .def("to_json", &imagediff::stats_to_json, "the object `mmm diff --json` prints")
        // Every field as a tuple of numbers, so a result crosses processes (pickle, pytest-xdist).
        .def(py::pickle(
            [](const imagediff::DiffStats& s) {
                return py::make_tuple(s.width, s.height, s.pixels, s.masked, s.over_fail, s.over_warn, s.max_diff,
                                      s.max_x, s.max_y, s.max_channel, s.max_a, s.max_b, s.mean, s.rms, s.psnr,
                                      s.ssim, imagediff::verdict_name(s.verdict));
            },
            [](const py::tuple& t) {
                if (t.size() != 17) throw py::value_error("DiffResult state: expected 17 values, got " + std::to_string(t.size()));
                imagediff::DiffStats s;
                s.width = t[0].cast<int>();
                s.height = t[1].cast<int>();
                s.pixels = t[2].cast<std::uint64_t>();
                s.masked = t[3].cast<std::uint64_t>();
                s.over_fail = t[4].cast<std::uint64_t>();
                s.over_warn = t[5].cast<std::uint64_t>();
                s.max_diff = t[6].cast<double>();
                s.max_x = t[7].cast<int>();
                s.max_y = t[8].cast<int>();
                s.max_channel = t[9].cast<int>();
                s.max_a = t[10].cast<float>();
                s.max_b = t[11].cast<float>();
                s.mean = t[12].cast<double>();
                s.rms = t[13].cast<double>();
                s.psnr = t[14].cast<double>();
                s.ssim = t[15].cast<double>();
                const std::string verdict = t[16].cast<std::string>();
                if (verdict == "pass") s.verdict = imagediff::DiffVerdict::pass;
                else if (verdict == "warn") s.verdict = imagediff::DiffVerdict::warn;
                else if (verdict == "fail") s.verdict = imagediff::DiffVerdict::fail;
                else throw py::value_error("DiffResult state: unknown verdict '" + verdict + "'");
                return s;
            }))
        .def("__repr__", [](const imagediff::DiffStats& s) {
            return std::string("<mmm.DiffResult ") + imagediff::verdict_name(s.verdict) + ": " + std::to_string(s.over_fail) +
                   " of " + std::to_string(s.pixels) + " pixels over fail, max " + imagediff::format_number(s.max_diff) + ">";
        });
    m.def("diff", [](const py::object& expected, const py::object& actual, double fail, double fail_percent, double warn,
                     double warn_percent, double hard_fail, double hard_warn, const py::object& mask) {
        imagediff::DiffOptions o{fail, warn, fail_percent, warn_percent, hard_fail, hard_warn};
        return diff(expected, actual, o, mask);
    });
    m.def("difference_image", &difference_image);

    py::class_<imagediff::ReportEntry>(m, "ReportEntry")
        .def(py::init<>())
        .def_readwrite("scene", &imagediff::ReportEntry::scene)
        .def_readwrite("description", &imagediff::ReportEntry::description)
        .def_readwrite("expected_image", &imagediff::ReportEntry::expected_image)
        .def_readwrite("actual_image", &imagediff::ReportEntry::actual_image)
        .def_readwrite("diff_image", &imagediff::ReportEntry::diff_image)
        .def_readwrite("reference_name", &imagediff::ReportEntry::reference_name)
        .def_readwrite("compared", &imagediff::ReportEntry::compared)
        .def_readwrite("stats", &imagediff::ReportEntry::stats)
        .def_readwrite("problem", &imagediff::ReportEntry::problem)
        .def_readwrite("tolerance", &imagediff::ReportEntry::tolerance)
        .def_readwrite("why", &imagediff::ReportEntry::why)
        .def_readwrite("accept_command", &imagediff::ReportEntry::accept_command);
    py::class_<imagediff::ReportPage>(m, "ReportPage")
        .def(py::init<>())
        .def_readwrite("made_by", &imagediff::ReportPage::made_by)
        .def_readwrite("what", &imagediff::ReportPage::what)
        .def_readwrite("rule", &imagediff::ReportPage::rule)
        .def_readwrite("actual_label", &imagediff::ReportPage::actual_label)
        .def_readwrite("skipped", &imagediff::ReportPage::skipped);
    py::class_<imagediff::PassedEntry>(m, "PassedEntry")
        .def(py::init<>())
        .def_readwrite("scene", &imagediff::PassedEntry::scene)
        .def_readwrite("description", &imagediff::PassedEntry::description)
        .def_readwrite("image", &imagediff::PassedEntry::image);
    m.def("report_html", [](const std::vector<imagediff::ReportEntry>& failures, int total,
                            const std::vector<imagediff::PassedEntry>& passed, const imagediff::ReportPage& page) {
        return imagediff::report_html(page, failures, total, passed);
    }, py::arg("failures"), py::arg("total"), py::arg("passed") = std::vector<imagediff::PassedEntry>{},
       py::arg("page") = imagediff::ReportPage{});
}

/// `mmm selftest --json` as a dict: the same keys and values.
py::dict run_selftest(int threads) {
    if (threads < 0) throw py::value_error("selftest(): threads must be >= 0, got " + std::to_string(threads));
    const selftest::Report report = [&] {
        py::gil_scoped_release unlocked;
        return selftest::check(threads);
    }();
    const bool contract_matches = selftest::table_contract_version() == core::k_pixel_contract_version;
    py::list scenes;
    const auto infos = selftest::scenes();
    for (std::size_t i = 0; i < report.scenes.size(); ++i) {
        const selftest::SceneResult& s = report.scenes[i];
        py::dict scene;
        scene["name"] = std::string(s.name);
        scene["covers"] = std::string(infos[i].covers);
        scene["passed"] = s.passed();
        scene["expected"] = s.has_expected ? py::object(py::str(selftest::hex(s.expected))) : py::object(py::none());
        scene["actual"] = selftest::hex(s.actual);
        scenes.append(scene);
    }
    py::list stale;
    for (std::string_view name : report.stale) stale.append(std::string(name));
    py::dict result;
    result["passed"] = report.passed() && contract_matches;
    result["pixel_contract"] = core::k_pixel_contract_version;
    result["table_contract"] = selftest::table_contract_version();
    result["threads"] = threads;
    result["failures"] = report.failures() + (contract_matches ? 0 : 1);
    result["scenes"] = scenes;
    result["stale"] = stale;
    return result;
}

}  // namespace
}  // namespace mmm::python

PYBIND11_MODULE(_mmm, m) {
    using namespace mmm::python;
    m.doc() = "The compiled part of mmm; use the package `mmm`.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const DiagnosticError& e) {
            raise_python_error(e);
        }
    });
    m.attr("version") = mmm::core::k_version;
    m.attr("pixel_contract_version") = mmm::core::k_pixel_contract_version;
    bind_diagnostic(m);
    bind_mesh(m);
    bind_diff(m);
    m.def("load_obj", &load_obj);
    m.def("morph", &morph_meshes);
    m.def("render", &render);
    m.def("frame_count", &frame_count);
    m.def("read_image", &read_image);
    m.def("write_image", &write_image);
    m.def("rgba8", &rgba8);
    m.def("selftest", &run_selftest);
    m.def("trace", &trace);
}
