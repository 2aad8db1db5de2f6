#pragma once
// The data that flows between the pipeline stages, and the numeric constants they agree on.
//
//   transform.cpp        object → eye → clip → window space, snapping      (GL 1.5 §2.11)
//   vertex_lighting.cpp  lit colours per (vertex, material, side)           (GL 1.5 §2.14)
//   assemble.cpp         triangles from indices, facing, culling            (GL 1.5 §2.14.1, §3.5.1)
//   clip.cpp             homogeneous clipping: near, far and the guard band (GL 1.5 §2.12)
//   setup.cpp            orientation, bounding box, binning to tiles        (GL 1.5 §3.5.1)
//   rasterize.cpp        edge functions, top-left rule, depth test          (GL 1.5 §3.5.1, §4.1.6)
//   fragment.cpp         the shading pass: interpolation, textures, debug views (§3.5.1, §3.8, §3.9)
//   interpolate.hpp      perspective-correct attributes                     (GL 1.5 §3.5.1 eq. 3.6)
//   texture.cpp          sampling and the two-unit combine                  (GL 1.5 §3.8)
//   debug.cpp            the debug views made from whole buffers
//   render.cpp           the draw loop: vertex blocks, chunks of triangles, screen tiles, threads
//
// Precision budget (why the numbers below are what they are):
//  - Positions are snapped to 1/256 pixel (k_subpixel_bits = 8, the D3D11 rule).
//  - The guard band keeps every snapped window coordinate within ±k_guard_pixels + the
//    viewport, i.e. |x| < 2^16 pixels = 2^24 fixed-point units. An edge function is
//    dx * dy' - dy * dx' with |dx|, |dy| < 2^25, so it is below 2^51 in magnitude: int64 holds
//    it with 12 bits to spare, and it converts to double exactly (53-bit mantissa), which the
//    depth interpolation relies on.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <algorithm>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "lighting.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::raster::detail {

constexpr int k_subpixel_bits = 8;
constexpr std::int64_t k_subpixel_one = std::int64_t{1} << k_subpixel_bits;  // 1 pixel
constexpr std::int64_t k_subpixel_half = k_subpixel_one / 2;                 // pixel centre
/// Largest framebuffer side the fixed-point budget above allows.
constexpr int k_max_viewport_size = k_max_frame_side;
/// Vertices are clipped against x, y = ±(k_guard_pixels / half viewport) · w, i.e. window
/// coordinates stay within k_guard_pixels of the viewport centre. 2^15 pixels is far larger
/// than any real triangle needs, so the x/y planes almost never cut anything (clipping is slow
/// and every clip adds vertices), yet small enough for the int64 budget above.
constexpr double k_guard_pixels = 32768.0;
constexpr int k_tile_size = 64;  ///< screen tiles are 64×64 pixels (the thread work unit)

/// Large blocks for the frame's arrays: storage of at least a few huge pages is aligned to one
/// and the kernel is asked to back it with huge pages (Linux's transparent huge pages,
/// madvise(MADV_HUGEPAGE); elsewhere, or when THP is off, small pages serve as well). A page
/// fault per 4 KiB was most of the cost of a 1M-triangle frame's arrays; a huge page takes one
/// fault per 2 MiB. Never changes a value. `release_frame_block` frees what this made.
void* allocate_frame_block(std::size_t bytes);
void release_frame_block(void* block) noexcept;

/// A per-vertex array of the frame that a stage overwrites whole before any stage reads it: its
/// storage is kept between frames and never filled with default values first. Filling 40 MB of
/// vertices with defaults on one thread, only to overwrite them on every thread, was a tenth of a
/// 1M-triangle render (the page faults of the first touch included); left unfilled, the pages are
/// first touched by the threads that transform the vertices. resize() fills as std::vector does,
/// for callers that set only some members.
template <class T>
class FrameArray {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
    /// n elements with unspecified values; the storage grows only, so a reused array does not
    /// allocate again.
    void resize_for_overwrite(std::size_t n)
    {
        if (n > capacity_) {
            data_.reset();  // first: the old storage is not kept while the new one is made
            data_.reset(static_cast<T*>(allocate_frame_block(n * sizeof(T))));
            capacity_ = n;
        }
        size_ = n;
    }
    /// n value-initialised elements (T's member initialisers).
    void resize(std::size_t n)
    {
        resize_for_overwrite(n);
        std::uninitialized_value_construct_n(data_.get(), n);
    }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }

private:
    struct Release {
        void operator()(T* p) const { release_frame_block(p); }
    };
    std::unique_ptr<T[], Release> data_;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
};

/// One vertex after the transform and lighting stage; every attribute the rasterizer may
/// interpolate. Clipping creates more of these by linear interpolation in clip space. For a
/// mesh vertex, primary and secondary are its own lit colours (see RelitColor).
struct ShadedVertex {
    glm::vec4 clip{0.0f};       ///< projection · view · position
    glm::vec4 primary{1.0f};    ///< GL primary colour (lit or vertex colour), 0..1
    glm::vec4 secondary{0.0f};  ///< GL secondary colour (separate specular), 0..1
    glm::vec2 uv{0.0f};         ///< texcoord set 0
    glm::vec2 uv1{0.0f};        ///< texcoord set 1 (DrawMesh::texcoords1)
    glm::vec3 normal_eye{0.0f, 0.0f, 1.0f};  ///< for the normals debug view only
};

/// The same vertex in window space, ready for the rasterizer. Coverage and depth use the
/// snapped position; attributes are weighted with the unsnapped one, x + x_offset (GL 1.5
/// §3.5.1 eq. 3.6 weights them by the window coordinates), so snapping moves no colour or uv.
struct ScreenVertex {
    std::int32_t x = 0;  ///< 24.8 fixed point, image space (x right)
    std::int32_t y = 0;  ///< 24.8 fixed point, image space (y *down*, row 0 = top)
    float z = 0.0f;      ///< window z, 0..1
    float inv_w = 1.0f;  ///< 1 / clip w, for perspective correction
    float x_offset = 0.0f;  ///< unsnapped − snapped x, in pixels (|·| ≤ 1/512)
    float y_offset = 0.0f;  ///< unsnapped − snapped y (image space), in pixels
};

/// Which clip planes a vertex is outside of (Cohen–Sutherland style outcode).
enum OutcodeBits : std::uint8_t {
    k_out_near = 1,
    k_out_far = 2,
    k_out_left = 4,
    k_out_right = 8,
    k_out_bottom = 16,
    k_out_top = 32,
    k_out_invalid = 64,  ///< NaN or infinite coordinate: the triangle is dropped
};

/// The clip planes as distances d(v) ≥ 0 inside; one expression per plane, used both for the
/// outcodes and for the intersection parameter so the two can never disagree.
struct ClipPlanes {
    float guard_x = 1.0f;  ///< |x| ≤ guard_x · w
    float guard_y = 1.0f;
};
std::uint8_t outcode(const glm::vec4& clip, const ClipPlanes& planes);

/// A colour the lighting stage computed for a mesh vertex with a (material, side) other than the
/// vertex's own: its own is the material of the first triangle that uses it, front side, and
/// lives in FrameContext::shaded. A vertex shared by triangles of two materials, or a vertex of
/// a back face under two-sided lighting, needs more; each such combination is lit exactly once.
struct RelitColor {
    std::uint32_t vertex;
    std::int32_t material;
    bool back;           ///< lit with the negated normal (two-sided lighting, a back face)
    std::uint32_t next;  ///< the vertex's next combination in FrameContext::relit, or k_no_relit
    glm::vec4 primary;
    glm::vec4 secondary;
};
constexpr std::uint32_t k_no_relit = 0xFFFFFFFFu;

/// A triangle ready to rasterize. Vertices are ordered so the edge functions are positive
/// inside (see setup.cpp). A vertex reference with k_extra_vertex set points into the chunk's
/// own vertex list (vertices made by clipping, and mesh vertices with relit colours), otherwise
/// into the mesh.
struct SetupTriangle {
    std::int32_t x[3];
    std::int32_t y[3];
    std::uint32_t vertex[3];
    std::int32_t min_px, min_py, max_px, max_py;  ///< pixels whose centres may be covered
    std::uint32_t triangle_id;                   ///< index of the input triangle
    std::int32_t material;                       ///< -1 = GL's default material
};
constexpr std::uint32_t k_extra_vertex = 0x80000000u;

/// A chunk's set-up triangles, in order. They are written into room the frame gives each chunk
/// (one triangle per input triangle: a slice of one array of huge pages for the whole frame,
/// instead of a small-page block per chunk, each page of which faulted on its own) and move to
/// storage of their own only when clipping makes more.
class SetupTriangles {
public:
    /// Empty, writing into `room` (may be null) until `capacity` triangles are there.
    void reset(SetupTriangle* room, std::size_t capacity)
    {
        data_ = room;
        capacity_ = room != nullptr ? capacity : 0;
        size_ = 0;
    }
    void push_back(const SetupTriangle& t)
    {
        if (size_ == capacity_) grow();
        data_[size_++] = t;
    }
    std::size_t size() const { return size_; }
    const SetupTriangle& operator[](std::size_t i) const { return data_[i]; }
    const SetupTriangle* data() const { return data_; }
    const SetupTriangle* begin() const { return data_; }
    const SetupTriangle* end() const { return data_ + size_; }

private:
    void grow()
    {
        std::vector<SetupTriangle> bigger;
        bigger.reserve(std::max<std::size_t>(64, 2 * capacity_));
        bigger.assign(data_, data_ + size_);
        own_.swap(bigger);
        data_ = own_.data();
        capacity_ = own_.capacity();
    }
    SetupTriangle* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
    std::vector<SetupTriangle> own_;  // once the room is full
};

/// The vertices and triangles made from one fixed-size chunk of the input triangles, plus their
/// tile bins (compressed rows: tile t's triangles are bin_items[bin_offsets[t] .. [t+1]]).
struct Chunk {
    SetupTriangles triangles;
    std::vector<ShadedVertex> extra_shaded;
    std::vector<ScreenVertex> extra_screen;
    std::vector<std::uint32_t> bin_offsets;
    std::vector<std::uint32_t> bin_items;
    std::uint64_t culled = 0;
    std::uint64_t clipped = 0;
};

/// Everything the stages share for one render() call.
struct FrameContext {
    const DrawMesh* mesh = nullptr;
    const Scene* scene = nullptr;
    int width = 0;
    int height = 0;
    int tiles_x = 0;
    int tiles_y = 0;
    ClipPlanes planes;
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat3 normal_matrix{1.0f};            ///< inverse transpose of the view's upper 3×3
    std::vector<EyeLight> lights;
    FrameArray<ShadedVertex> shaded;          ///< one per mesh vertex, lit with its own material, front
    FrameArray<ScreenVertex> screen;          ///< one per mesh vertex (valid where outcode 0)
    FrameArray<std::uint8_t> outcodes;        ///< one per mesh vertex
    FrameArray<glm::vec3> eye_positions;      ///< one per mesh vertex, for the lighting stage
    std::vector<std::int32_t> vertex_material;///< each vertex's own material (if not uniform)
    bool uniform_material = true;             ///< every triangle has the same material ...
    std::int32_t the_material = -1;           ///< ... this one
    std::int32_t material_of_vertex(std::uint32_t v) const { return uniform_material ? the_material : vertex_material[v]; }
    /// The other (vertex, material, side) combinations the triangles use, in the order the
    /// triangles first use them; first_relit[v] heads vertex v's list (empty when none needs one).
    std::vector<RelitColor> relit;
    std::vector<std::uint32_t> first_relit;
    bool any_two_sided = false;               ///< some triangle may be lit two-sided (face_state)
    std::vector<const Texture*> textures;     ///< scene textures, with mip levels when needed
    std::vector<Texture> prepared_textures;   ///< copies that got mip levels here
};

/// The rasterizer's vertex behind a reference of SetupTriangle::vertex.
inline const ShadedVertex& shaded_of(const FrameContext& frame, const Chunk& chunk, std::uint32_t ref)
{
    return (ref & k_extra_vertex) ? chunk.extra_shaded[ref & ~k_extra_vertex] : frame.shaded[ref];
}
inline const ScreenVertex& screen_of(const FrameContext& frame, const Chunk& chunk, std::uint32_t ref)
{
    return (ref & k_extra_vertex) ? chunk.extra_screen[ref & ~k_extra_vertex] : frame.screen[ref];
}

}  // namespace mmm::raster::detail
