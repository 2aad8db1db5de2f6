#pragma once
// Internal to the glTF reader: the checked accessor decoder and the conversion of tinygltf's
// model into mmm's. tinygltf stays behind these files; the public header does not name it.
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "mmm/loaders/gltf.hpp"

namespace mmm::loaders::gltf_detail {

/// Collects diagnostics for one file and decodes accessors with every range checked first.
class Reader {
public:
    Reader(const tinygltf::Model& model, const std::string& file, const GltfOptions& options,
           std::vector<core::Diagnostic>& diagnostics);

    void error(const std::string& message, core::DiagCode code = core::DiagCode::index_out_of_range);
    void warning(const std::string& message, core::DiagCode code = core::DiagCode::unsupported_statement);
    bool failed() const { return failed_; }

    /// The accessor `index`, referenced from `where` (a JSON path, for the message), decoded to
    /// float: count × components floats, integers converted as the glTF spec says (normalized:
    /// c / (2^(bits−1) − 1) clamped to −1, or c / (2^bits − 1); otherwise the integer's value).
    /// `types` are the accepted accessor types (TINYGLTF_TYPE_*). False after an error.
    bool read_floats(int index, const std::string& where, std::initializer_list<int> types,
                     std::vector<float>& out, int& components);
    /// An index accessor: SCALAR of UNSIGNED_BYTE / SHORT / INT, each value < `bound`.
    bool read_indices(int index, const std::string& where, std::uint64_t bound, std::vector<std::uint32_t>& out);
    /// The element count of accessor `index` (0 when it does not exist).
    std::uint64_t count_of(int index) const;

    const tinygltf::Model& model;

private:
    struct Layout;
    bool check_accessor(int index, const std::string& where, Layout& layout);
    bool check_view(int view, const std::string& owner, std::uint64_t offset, std::uint64_t bytes);
    bool check_sparse(int index, const Layout& layout);
    bool charge(std::uint64_t floats, int index);

    std::string file_;
    const GltfOptions& options_;
    std::vector<core::Diagnostic>& diagnostics_;
    bool failed_ = false;
    std::uint64_t budget_ = 0;  ///< floats the decoded accessors may still take
};

/// Fills `out` from tinygltf's model: every part checked, errors through `reader`.
void convert_model(Reader& reader, const std::filesystem::path& base_dir, GltfModel& out);
void convert_meshes(Reader& reader, GltfModel& out);

/// gltf_lines.cpp: modes 0 to 3 (POINTS, LINES, LINE_LOOP, LINE_STRIP).
bool is_line_or_point_mode(int mode);
/// The vertex sequence of a points or lines primitive as Mesh::point_indices or line_indices
/// (a loop closed, a strip chained), with its primitive_order run; `what` names the sequence
/// in errors. False after an error (a count that makes no whole line).
bool read_lines_or_points(Reader& reader, std::vector<std::uint32_t> sequence, int mode, const std::string& what,
                          Mesh& mesh);
void convert_animations(Reader& reader, GltfModel& out);

}  // namespace mmm::loaders::gltf_detail
