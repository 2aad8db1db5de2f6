// The submission order of a mesh's triangles, lines and points (Mesh::primitive_order).
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {

void add_primitive_run(Mesh& mesh, PrimitiveKind kind, std::uint32_t count)
{
    if (count == 0) return;
    std::vector<PrimitiveRun>& order = mesh.primitive_order;
    // Triangles alone need no order; the first line or point starts it with the triangles so far.
    if (order.empty()) {
        if (kind == PrimitiveKind::triangles) return;
        const auto triangles = static_cast<std::uint32_t>(mesh.triangle_count());
        if (triangles > 0) order.push_back({PrimitiveKind::triangles, triangles});
    }
    if (!order.empty() && order.back().kind == kind) {
        order.back().count += count;
        return;
    }
    order.push_back({kind, count});
}

}  // namespace mmm::loaders
