#pragma once
// The one spelling of every enum value that a scene file, a command-line flag or the viewer
// names: "nearest" is raster::Filter::nearest in `"filter": "nearest"`, in `--filter nearest`,
// in the viewer's `set filter nearest` and in its filter menu alike. The scene reader, the
// scene writer, tools/common's flags and the viewer all look names up here, so a new value
// is added in one table and every one of them knows it.
//
// Header-only (constexpr tables), so the scene reader's fuzz target, which compiles the reader
// alone, needs no other file.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/md2.hpp"
#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"
#include "mmm/raster/trace.hpp"

namespace mmm::scene {

/// One value and its name. The name is a string literal, so `name` is NUL-terminated (the
/// viewer hands it to Dear ImGui as it is).
template <typename Enum>
struct EnumName {
    const char* name;
    Enum value;
};

/// The table of an enum: `Names<Enum>::table`, every value once, in the order messages list
/// them. Only the enums below have one.
template <typename Enum>
struct Names;

template <>
struct Names<raster::Filter> {
    static constexpr std::array<EnumName<raster::Filter>, 3> table{{
        {"nearest", raster::Filter::nearest},
        {"bilinear", raster::Filter::bilinear},
        {"trilinear", raster::Filter::trilinear},
    }};
};

template <>
struct Names<raster::Wrap> {
    static constexpr std::array<EnumName<raster::Wrap>, 3> table{{
        {"repeat", raster::Wrap::repeat},
        {"clamp_to_edge", raster::Wrap::clamp_to_edge},
        {"mirrored_repeat", raster::Wrap::mirrored_repeat},
    }};
};

template <>
struct Names<raster::DebugView> {
    static constexpr std::array<EnumName<raster::DebugView>, 8> table{{
        {"none", raster::DebugView::none},
        {"depth", raster::DebugView::depth},
        {"normals", raster::DebugView::normals},
        {"uv", raster::DebugView::uv},
        {"coverage", raster::DebugView::coverage},
        {"overdraw", raster::DebugView::overdraw},
        {"wireframe", raster::DebugView::wireframe},
        {"triangle_id", raster::DebugView::triangle_id},
    }};
};

template <>
struct Names<raster::ColorControl> {
    static constexpr std::array<EnumName<raster::ColorControl>, 2> table{{
        {"single_color", raster::ColorControl::single_color},
        {"separate_specular", raster::ColorControl::separate_specular},
    }};
};

/// A traced candidate's kind (`mmm trace --json`'s "kind").
template <>
struct Names<raster::TracePrimitive> {
    static constexpr std::array<EnumName<raster::TracePrimitive>, 3> table{{
        {"triangle", raster::TracePrimitive::triangle},
        {"line", raster::TracePrimitive::line},
        {"point", raster::TracePrimitive::point},
    }};
};
/// "float" rather than "float32": the word a user types (`--pixel-type float`).
template <>
struct Names<core::PixelType> {
    static constexpr std::array<EnumName<core::PixelType>, 3> table{{
        {"uint8", core::PixelType::uint8},
        {"half", core::PixelType::half},
        {"float", core::PixelType::float32},
    }};
};

/// Keyframes' and an MD2 model's "end"; clamp first, as it is the default.
template <>
struct Names<morph::EndMode> {
    static constexpr std::array<EnumName<morph::EndMode>, 2> table{{
        {"clamp", morph::EndMode::clamp},
        {"loop", morph::EndMode::loop},
    }};
};

template <>
struct Names<loaders::Md2Normals> {
    static constexpr std::array<EnumName<loaders::Md2Normals>, 2> table{{
        {"table", loaders::Md2Normals::table},
        {"area_weighted", loaders::Md2Normals::area_weighted},
    }};
};

/// The value named `name` (exactly, case matters), or nullopt.
template <typename Enum>
[[nodiscard]] constexpr std::optional<Enum> value_of(std::string_view name) {
    for (const EnumName<Enum>& entry : Names<Enum>::table) {
        if (name == entry.name) return entry.value;
    }
    return std::nullopt;
}

/// The name of `value`; every value of a named enum is in its table (a test checks it), so
/// the empty string comes only from a value cast from outside the enum's range.
template <typename Enum>
[[nodiscard]] constexpr const char* name_of(Enum value) {
    for (const EnumName<Enum>& entry : Names<Enum>::table) {
        if (entry.value == value) return entry.name;
    }
    return "";
}

/// Where `value` is in the table (a menu's item index); the table's size when it is not.
template <typename Enum>
[[nodiscard]] constexpr std::size_t index_of(Enum value) {
    std::size_t i = 0;
    while (i < Names<Enum>::table.size() && Names<Enum>::table[i].value != value) ++i;
    return i;
}

/// Every name, for messages: "nearest, bilinear, trilinear", or with `last_separator` " or "
/// "nearest, bilinear or trilinear".
template <typename Enum>
[[nodiscard]] std::string name_list(std::string_view last_separator = ", ") {
    std::string list;
    const auto& table = Names<Enum>::table;
    for (std::size_t i = 0; i < table.size(); ++i) {
        if (i > 0) list += i + 1 == table.size() ? last_separator : std::string_view(", ");
        list += table[i].name;
    }
    return list;
}

}  // namespace mmm::scene
