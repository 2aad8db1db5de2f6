// read_obj over the real files copied into tests/data/loaders (tinyobjloader's and assimp's
// edge-case corpora, the Khronos morph cube, Spot, the SMPL bodies): counts, codes and lines,
// then a cross-check of the counts against tinyobjloader on every file both accept.
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/obj.hpp"

#ifdef MMM_HAVE_TINYOBJLOADER
#include <tiny_obj_loader.h>
#endif

namespace mmm::loaders {
namespace {

const std::filesystem::path k_data = MMM_LOADERS_TEST_DATA;

struct Expected {
    const char* file;  ///< under tests/data/loaders
    bool ok;
    std::size_t v, vt, vn;  ///< statement counts
    std::size_t vertices, triangles, materials, groups;
    bool colors;
    std::size_t diagnostic_count;
    std::vector<std::string> first_diagnostics;  ///< "file:line:col code", at most 6
    std::size_t lines = 0, points = 0;  ///< segments of `l`, points of `p`
};

// What mmm says about every copied file. Notable rejections, all deliberate (errors mmm's reader
// promises), which tinyobjloader silently accepts:
//   box_UTF16BE.obj                 UTF-16 text
//   box_mat_with_spaces.obj, regr01 Latin-1 byte in a material name ("Terraind\xe6k") is not UTF-8
//   number_formats.obj              "3.1+e2" is not a number (tinyobjloader reads 3.1 and drops "+e2")
//   catmark_torus_creases0.obj,
//   smoothing-group-two-squares.obj faces name normals the file never defines
//   invalid-*, issue-140, test-nan  what their names say
const std::vector<Expected> k_expected = {
    {"assimp-obj/box.obj", true, 8, 0, 0, 8, 12, 0, 1, false, 3,
     {"box.obj:0:0 normals-generated", "box.obj:22:8 material-unknown", "box.obj:23:1 polygon-triangulated"}},
    {"assimp-obj/box_UTF16BE.obj", false, 0, 0, 0, 0, 0, 0, 0, false, 1,
     {"box_UTF16BE.obj:1:1 not-text"}},
    {"assimp-obj/box_longline.obj", true, 8, 0, 0, 8, 944, 0, 1, false, 4,
     {"box_longline.obj:0:0 normals-generated", "box_longline.obj:22:8 material-unknown", "box_longline.obj:24:1 polygon-triangulated", "box_longline.obj:24:1 degenerate-polygon"}},
    {"assimp-obj/box_mat_with_spaces.obj", false, 8, 0, 0, 0, 0, 0, 0, false, 4,
     {"box_spaces.mtl:67:16 not-text", "box_mat_with_spaces.obj:0:0 normals-generated", "box_mat_with_spaces.obj:22:8 material-unknown", "box_mat_with_spaces.obj:23:1 polygon-triangulated"}},
    {"assimp-obj/box_without_lineending.obj", true, 8, 0, 0, 8, 12, 0, 1, false, 3,
     {"box_without_lineending.obj:0:0 normals-generated", "box_without_lineending.obj:22:8 material-unknown", "box_without_lineending.obj:23:1 polygon-triangulated"}},
    {"assimp-obj/concave_polygon.obj", true, 64, 0, 1, 64, 64, 1, 1, false, 2,
     {"concave_polygon.mtl:9:1 unsupported-statement", "concave_polygon.obj:77:1 polygon-triangulated"}},
    {"assimp-obj/cube_mtllib_after_g.obj", true, 8, 0, 6, 24, 12, 0, 1, false, 2,
     {"cube_mtllib_after_g.obj:2:8 mtl-missing", "cube_mtllib_after_g.obj:3:8 material-unknown"}},
    {"assimp-obj/cube_usemtl.obj", true, 8, 0, 6, 24, 12, 2, 1, false, 1,
     {"cube_usemtl.obj:21:8 material-unknown"}},
    {"assimp-obj/cube_with_vertexcolors.obj", true, 8, 0, 6, 24, 12, 0, 1, true, 0,
     {}},
    {"assimp-obj/cube_with_vertexcolors_uni.obj", true, 8, 0, 6, 24, 12, 0, 1, true, 0,
     {}},
    {"assimp-obj/empty_mat.obj", true, 130, 0, 98, 450, 256, 1, 1, false, 0,
     {}},
    {"assimp-obj/mtl_different_folder.obj", true, 8, 0, 0, 8, 12, 1, 1, false, 4,
     {"mtl_different_folder.mtl:12:8 texture-missing", "mtl_different_folder.mtl:10:1 unsupported-statement", "mtl_different_folder.obj:0:0 normals-generated", "mtl_different_folder.obj:24:1 polygon-triangulated"}},
    {"assimp-obj/multiple_spaces.obj", true, 4, 4, 0, 3, 1, 0, 1, false, 1,
     {"multiple_spaces.obj:0:0 normals-generated"}},
    {"assimp-obj/number_formats.obj", false, 15, 0, 0, 0, 0, 0, 0, false, 6,
     {"number_formats.obj:11:14 malformed-number", "number_formats.obj:12:16 malformed-number", "number_formats.obj:13:16 malformed-number", "number_formats.obj:15:14 malformed-number", "number_formats.obj:16:16 malformed-number", "number_formats.obj:17:16 malformed-number"}},
    {"assimp-obj/only_a_part_of_vertexcolors.obj", true, 5, 0, 0, 5, 3, 0, 1, true, 2,
     {"only_a_part_of_vertexcolors.obj:0:0 normals-generated", "only_a_part_of_vertexcolors.obj:4:1 vertex-colors-partial"}},
    {"assimp-obj/point_cloud.obj", true, 3, 0, 3, 0, 0, 0, 0, false, 0,
     {}},
    {"assimp-obj/regr01.obj", false, 0, 0, 0, 0, 0, 0, 0, false, 1,
     {"regr01.obj:4841:16 not-text"}},
    {"assimp-obj/regr_3429812.obj", true, 4, 0, 0, 4, 4, 1, 3, false, 3,
     {"regr_3429812.mtl:8:1 unsupported-statement", "regr_3429812.obj:0:0 normals-generated", "regr_3429812.obj:8:1 polygon-triangulated"}},
    {"assimp-obj/space_in_material_name.obj", true, 64, 0, 1, 64, 64, 1, 1, false, 2,
     {"space_in_material_name.mtl:10:1 unsupported-statement", "space_in_material_name.obj:77:1 polygon-triangulated"}},
    {"assimp-obj/spider.obj", true, 762, 302, 747, 974, 1368, 5, 19, false, 0,
     {}},
    {"assimp-obj/testline.obj", true, 8, 0, 0, 8, 0, 0, 0, false, 1,
     {"testline.obj:14:8 material-unknown"}, 18, 0},
    {"assimp-obj/testmixed.obj", true, 8, 0, 0, 8, 12, 0, 1, false, 3,
     {"testmixed.obj:0:0 normals-generated", "testmixed.obj:14:8 material-unknown", "testmixed.obj:25:1 polygon-triangulated"}, 18, 24},
    {"assimp-obj/testpoints.obj", true, 8, 0, 0, 8, 0, 0, 0, false, 1,
     {"testpoints.obj:14:8 material-unknown"}, 0, 24},
    {"khronos/AnimatedMorphCube/AnimatedMorphCube_suv_base.obj", true, 24, 24, 24, 24, 12, 1, 1, false, 0,
     {}},
    {"khronos/AnimatedMorphCube/AnimatedMorphCube_suv_target0.obj", true, 24, 24, 24, 24, 12, 1, 1, false, 0,
     {}},
    {"khronos/AnimatedMorphCube/AnimatedMorphCube_suv_target1.obj", true, 24, 24, 24, 24, 12, 1, 1, false, 0,
     {}},
    {"smpl/human_man.obj", true, 6890, 0, 0, 6890, 13776, 0, 1, false, 1,
     {"human_man.obj:0:0 normals-generated"}},
    {"smpl/human_woman.obj", true, 6890, 0, 0, 6890, 13776, 0, 1, false, 1,
     {"human_woman.obj:0:0 normals-generated"}},
    {"spot/spot_quadrangulated.obj", true, 2930, 3225, 0, 3225, 5856, 0, 1, false, 2,
     {"spot_quadrangulated.obj:0:0 normals-generated", "spot_quadrangulated.obj:6156:1 polygon-triangulated"}},
    {"tinyobjloader/models/catmark_torus_creases0.obj", false, 32, 4, 0, 0, 0, 0, 0, false, 52,
     {"catmark_torus_creases0.obj:62:7 index-out-of-range", "catmark_torus_creases0.obj:62:13 index-out-of-range", "catmark_torus_creases0.obj:62:19 index-out-of-range", "catmark_torus_creases0.obj:62:25 index-out-of-range", "catmark_torus_creases0.obj:63:7 index-out-of-range", "catmark_torus_creases0.obj:63:13 index-out-of-range"}},
    {"tinyobjloader/models/colorspace-issue-184.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 5,
     {"colorspace-issue-184.mtl:6:32 texture-missing", "colorspace-issue-184.mtl:7:19 texture-missing", "colorspace-issue-184.mtl:8:35 texture-missing", "colorspace-issue-184.mtl:5:1 unsupported-statement", "colorspace-issue-184.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/cornell_box.obj", true, 76, 0, 0, 72, 36, 5, 8, false, 2,
     {"cornell_box.obj:0:0 normals-generated", "cornell_box.obj:27:1 polygon-triangulated"}},
    {"tinyobjloader/models/cornell_box_multimaterial.obj", true, 76, 0, 0, 72, 36, 5, 8, false, 2,
     {"cornell_box_multimaterial.obj:0:0 normals-generated", "cornell_box_multimaterial.obj:27:1 polygon-triangulated"}},
    {"tinyobjloader/models/cube-vertex-w-component.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 3,
     {"cube-vertex-w-component.obj:0:0 normals-generated", "cube-vertex-w-component.obj:15:1 polygon-triangulated", "cube-vertex-w-component.obj:3:1 ignored-value"}},
    {"tinyobjloader/models/cube-vertexcol.obj", true, 8, 0, 0, 8, 12, 5, 6, true, 2,
     {"cube-vertexcol.obj:0:0 normals-generated", "cube-vertexcol.obj:15:1 polygon-triangulated"}},
    {"tinyobjloader/models/cube.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 2,
     {"cube.obj:0:0 normals-generated", "cube.obj:15:1 polygon-triangulated"}},
    {"tinyobjloader/models/invalid-face-definition.obj", false, 8, 0, 0, 0, 0, 0, 0, false, 2,
     {"invalid-face-definition.obj:15:1 face-too-few-vertices", "invalid-face-definition.obj:18:1 face-too-few-vertices"}},
    {"tinyobjloader/models/invalid-relative-texture-index.obj", false, 0, 1, 0, 0, 0, 0, 0, false, 4,
     {"invalid-relative-texture-index.obj:2:3 index-out-of-range", "invalid-relative-texture-index.obj:2:8 index-out-of-range", "invalid-relative-texture-index.obj:2:13 index-out-of-range", "invalid-relative-texture-index.obj:2:15 index-out-of-range"}},
    {"tinyobjloader/models/invalid-relative-vertex-index.obj", false, 0, 0, 0, 0, 0, 0, 0, false, 3,
     {"invalid-relative-vertex-index.obj:1:3 index-out-of-range", "invalid-relative-vertex-index.obj:1:6 index-out-of-range", "invalid-relative-vertex-index.obj:1:9 index-out-of-range"}},
    {"tinyobjloader/models/issue-138.obj", true, 8, 4, 6, 24, 12, 2, 2, false, 1,
     {"issue-138.mtl:6:3 unsupported-statement"}},
    {"tinyobjloader/models/issue-140-zero-face-idx.obj", false, 4, 4, 1, 0, 0, 0, 0, false, 8,
     {"issue-140-zero-face-idx.obj:16:3 index-zero", "issue-140-zero-face-idx.obj:16:5 index-zero", "issue-140-zero-face-idx.obj:16:7 index-zero", "issue-140-zero-face-idx.obj:16:13 index-zero", "issue-140-zero-face-idx.obj:16:19 index-zero", "issue-140-zero-face-idx.obj:17:7 index-zero"}},
    {"tinyobjloader/models/issue-161-inconsistent-f.obj", true, 8, 4, 0, 26, 12, 5, 1, false, 3,
     {"issue-161-inconsistent-f.obj:0:0 normals-generated", "issue-161-inconsistent-f.obj:19:8 material-unknown", "issue-161-inconsistent-f.obj:37:1 mixed-face-forms"}},
    {"tinyobjloader/models/issue-162-smoothing-group.obj", true, 8, 4, 6, 24, 12, 2, 2, false, 1,
     {"issue-162-smoothing-group.mtl:6:3 unsupported-statement"}},
    {"tinyobjloader/models/issue-235-usemtl-then-o.obj", true, 8, 0, 2, 6, 2, 2, 2, false, 0,
     {}},
    {"tinyobjloader/models/issue-244-mtl-searchpaths.obj", true, 8, 0, 2, 6, 2, 0, 2, false, 3,
     {"issue-244-mtl-searchpaths.obj:2:8 mtl-missing", "issue-244-mtl-searchpaths.obj:15:8 material-unknown", "issue-244-mtl-searchpaths.obj:20:8 material-unknown"}},
    {"tinyobjloader/models/issue-246-usemtl-whitespace.obj", true, 8, 0, 2, 3, 1, 1, 1, false, 0,
     {}},
    {"tinyobjloader/models/issue-248-texres-texopt.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 3,
     {"issue-248-texres-texopt.mtl:5:20 texture-missing", "issue-248-texres-texopt.obj:0:0 normals-generated", "issue-248-texres-texopt.obj:15:1 polygon-triangulated"}},
    {"tinyobjloader/models/issue-295-trianguation-failure.obj", true, 16, 4, 0, 44, 28, 0, 1, false, 2,
     {"issue-295-trianguation-failure.obj:0:0 normals-generated", "issue-295-trianguation-failure.obj:25:1 polygon-triangulated"}},
    {"tinyobjloader/models/issue-319-002.obj", true, 20, 0, 0, 20, 14, 0, 1, false, 2,
     {"issue-319-002.obj:0:0 normals-generated", "issue-319-002.obj:34:1 polygon-triangulated"}},
    {"tinyobjloader/models/issue-319-003.obj", true, 10, 0, 0, 10, 8, 0, 1, false, 2,
     {"issue-319-003.obj:0:0 normals-generated", "issue-319-003.obj:24:1 polygon-triangulated"}},
    {"tinyobjloader/models/issue-330.obj", true, 7, 0, 0, 5, 3, 0, 1, false, 2,
     {"issue-330.obj:0:0 normals-generated", "issue-330.obj:10:1 polygon-triangulated"}},
    {"tinyobjloader/models/issue-356-leading-spaces-newmtl.obj", true, 0, 0, 0, 0, 0, 1, 0, false, 0,
     {}},
    {"tinyobjloader/models/issue-92.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 2,
     {"issue-92.mtl:5:8 texture-missing", "issue-92.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/issue-95-2.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 2,
     {"issue-95-2.mtl:5:1 unsupported-statement", "issue-95-2.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/issue-95.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 2,
     {"issue-95.mtl:5:1 unsupported-statement", "issue-95.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/leading-decimal-dot-issue-201.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 2,
     {"leading-decimal-dot-issue-201.mtl:5:1 unsupported-statement", "leading-decimal-dot-issue-201.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/leading-zero-in-exponent-notation-issue-210.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 2,
     {"leading-zero-in-exponent-notation-issue-210.mtl:5:1 unsupported-statement", "leading-zero-in-exponent-notation-issue-210.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/line-prim.obj", true, 8, 0, 0, 8, 0, 5, 0, false, 0, {}, 6, 0},
    {"tinyobjloader/models/map-bump.obj", true, 218, 109, 82, 676, 400, 2, 1, false, 1,
     {"map-bump.mtl:5:10 texture-missing"}},
    {"tinyobjloader/models/missing_material_file.obj", true, 76, 0, 0, 72, 36, 0, 8, false, 7,
     {"missing_material_file.obj:0:0 normals-generated", "missing_material_file.obj:11:8 material-unknown", "missing_material_file.obj:32:8 material-unknown", "missing_material_file.obj:56:8 material-unknown", "missing_material_file.obj:64:8 material-unknown", "missing_material_file.obj:72:8 material-unknown"}},
    {"tinyobjloader/models/mtl filename with whitespace issue46.obj", true, 8, 0, 0, 8, 12, 1, 6, false, 4,
     {"mtl filename with whitespace issue46.obj:1:8 mtl-missing", "mtl filename with whitespace issue46.obj:1:40 mtl-missing", "mtl filename with whitespace issue46.obj:0:0 normals-generated", "mtl filename with whitespace issue46.obj:15:1 polygon-triangulated"}},
    {"tinyobjloader/models/mtllib-multiple-files-issue-112.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 4,
     {"mtllib-multiple-files-issue-112.obj:1:8 mtl-missing", "mtllib-multiple-files-issue-112.obj:1:29 mtl-missing", "mtllib-multiple-files-issue-112.mtl:5:8 texture-missing", "mtllib-multiple-files-issue-112.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/no_material.obj", true, 76, 0, 0, 72, 36, 0, 8, false, 2,
     {"no_material.obj:0:0 normals-generated", "no_material.obj:24:1 polygon-triangulated"}},
    {"tinyobjloader/models/norm-texopt.obj", true, 3, 0, 0, 3, 1, 1, 1, false, 3,
     {"norm-texopt.mtl:5:1 unsupported-statement", "norm-texopt.mtl:6:1 unsupported-statement", "norm-texopt.obj:0:0 normals-generated"}},
    {"tinyobjloader/models/pbr-mat-ext.obj", true, 4, 0, 0, 4, 2, 1, 1, false, 14,
     {"pbr-mat-ext.mtl:7:1 unsupported-statement", "pbr-mat-ext.mtl:8:1 unsupported-statement", "pbr-mat-ext.mtl:9:1 unsupported-statement", "pbr-mat-ext.mtl:10:1 unsupported-statement", "pbr-mat-ext.mtl:11:1 unsupported-statement", "pbr-mat-ext.mtl:12:1 unsupported-statement"}},
    {"tinyobjloader/models/points-prim.obj", true, 8, 0, 0, 8, 0, 5, 0, false, 0, {}, 0, 8},
    {"tinyobjloader/models/refl.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 3,
     {"refl.mtl:5:1 unsupported-statement", "refl.obj:0:0 normals-generated", "refl.obj:16:1 polygon-triangulated"}},
    {"tinyobjloader/models/skin-weight.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 3,
     {"skin-weight.obj:0:0 normals-generated", "skin-weight.obj:26:1 polygon-triangulated", "skin-weight.obj:13:1 unsupported-statement"}},
    {"tinyobjloader/models/smoothing-group-two-squares.obj", false, 6, 0, 0, 0, 0, 0, 0, false, 7,
     {"smoothing-group-two-squares.obj:21:6 index-out-of-range", "smoothing-group-two-squares.obj:21:11 index-out-of-range", "smoothing-group-two-squares.obj:21:16 index-out-of-range", "smoothing-group-two-squares.obj:21:21 index-out-of-range", "smoothing-group-two-squares.obj:22:6 index-out-of-range", "smoothing-group-two-squares.obj:22:11 index-out-of-range"}},
    {"tinyobjloader/models/smoothing-normal.obj", true, 8, 0, 0, 10, 6, 5, 2, false, 2,
     {"smoothing-normal.obj:0:0 normals-generated", "smoothing-normal.obj:16:1 polygon-triangulated"}},
    {"tinyobjloader/models/test-nan.obj", false, 76, 0, 0, 0, 0, 0, 0, false, 4,
     {"test-nan.obj:12:3 non-finite-number", "test-nan.obj:13:3 non-finite-number", "test-nan.obj:14:3 malformed-number", "test-nan.obj:15:3 malformed-number"}},
    {"tinyobjloader/models/texture-filename-with-whitespace.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 4,
     {"texture-filename-with-whitespace.mtl:6:8 texture-missing", "texture-filename-with-whitespace.mtl:13:12 texture-missing", "texture-filename-with-whitespace.obj:0:0 normals-generated", "texture-filename-with-whitespace.obj:15:1 polygon-triangulated"}},
    {"tinyobjloader/models/texture-options-issue-85.obj", true, 3, 0, 0, 3, 1, 3, 1, false, 18,
     {"texture-options-issue-85.mtl:6:18 texture-missing", "texture-options-issue-85.mtl:7:15 texture-missing", "texture-options-issue-85.mtl:8:19 texture-missing", "texture-options-issue-85.mtl:9:23 texture-missing", "texture-options-issue-85.mtl:10:16 texture-missing", "texture-options-issue-85.mtl:18:19 texture-missing"}},
    {"tinyobjloader/models/tr-and-d-issue-43.obj", true, 218, 109, 82, 676, 400, 2, 1, false, 0,
     {}},
    {"tinyobjloader/models/usemtl-issue-104.obj", true, 12, 0, 0, 12, 6, 5, 1, false, 2,
     {"usemtl-issue-104.obj:0:0 normals-generated", "usemtl-issue-104.obj:26:1 polygon-triangulated"}},
    {"tinyobjloader/models/usemtl-issue-68.obj", true, 218, 109, 82, 676, 400, 2, 1, false, 0,
     {}},
    {"tinyobjloader/tests/issue-177.obj", true, 8, 0, 0, 8, 12, 5, 6, false, 2,
     {"issue-177.obj:0:0 normals-generated", "issue-177.obj:15:1 polygon-triangulated"}},
};

void PrintTo(const Expected& e, std::ostream* os) { *os << e.file; }

std::string describe(const core::Diagnostic& d) {
    return std::filesystem::path(d.where.file).filename().string() + ":" + std::to_string(d.where.line) + ":" +
           std::to_string(d.where.column) + " " + std::string(core::code_name(d.code));
}

class RealFile : public ::testing::TestWithParam<Expected> {};

TEST_P(RealFile, CountsCodesAndLines) {
    const Expected& e = GetParam();
    const ObjResult r = read_obj(k_data / e.file);
    EXPECT_EQ(r.ok(), e.ok);
    EXPECT_EQ(r.mesh.position_count, e.v);
    EXPECT_EQ(r.mesh.texcoord_count, e.vt);
    EXPECT_EQ(r.mesh.normal_count, e.vn);
    EXPECT_EQ(r.mesh.vertex_count(), e.vertices);
    EXPECT_EQ(r.mesh.triangle_count(), e.triangles);
    EXPECT_EQ(r.mesh.line_count(), e.lines);
    EXPECT_EQ(r.mesh.point_count(), e.points);
    EXPECT_EQ(r.mesh.materials.size(), e.materials);
    EXPECT_EQ(r.mesh.groups.size(), e.groups);
    EXPECT_EQ(!r.mesh.colors.empty(), e.colors);
    ASSERT_EQ(r.diagnostics.size(), e.diagnostic_count);
    for (std::size_t i = 0; i < e.first_diagnostics.size(); ++i) EXPECT_EQ(describe(r.diagnostics[i]), e.first_diagnostics[i]);
    // The unified arrays are all the same length (or empty), and every index is in range.
    const std::size_t n = r.mesh.positions.size();
    EXPECT_TRUE(r.mesh.normals.empty() || r.mesh.normals.size() == n);
    EXPECT_TRUE(r.mesh.texcoords.empty() || r.mesh.texcoords.size() == n);
    EXPECT_TRUE(r.mesh.colors.empty() || r.mesh.colors.size() == n);
    EXPECT_EQ(r.mesh.triangle_material.size(), r.mesh.triangle_count());
    for (std::uint32_t i : r.mesh.indices) ASSERT_LT(i, n);
    for (std::uint32_t i : r.mesh.line_indices) ASSERT_LT(i, n);
    for (std::uint32_t i : r.mesh.point_indices) ASSERT_LT(i, n);
}

std::string test_name(const ::testing::TestParamInfo<Expected>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, RealFile, ::testing::ValuesIn(k_expected), test_name);

TEST(RealFiles, TableCoversEveryCopiedObj) {
    std::set<std::string> listed;
    for (const Expected& e : k_expected) listed.insert(e.file);
    std::size_t found = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(k_data)) {
        if (entry.path().extension() != ".obj") continue;
        ++found;
        EXPECT_TRUE(listed.count(entry.path().lexically_relative(k_data).generic_string())) << entry.path();
    }
    EXPECT_EQ(found, k_expected.size());
}

TEST(RealFiles, SmplBodiesAreAMorphPairWithOneToOneVertices) {
    // Identical face lines in both files, so the unified vertices correspond one to one.
    const ObjResult man = read_obj(k_data / "smpl/human_man.obj");
    const ObjResult woman = read_obj(k_data / "smpl/human_woman.obj");
    ASSERT_TRUE(man.ok() && woman.ok());
    EXPECT_EQ(man.mesh.indices, woman.mesh.indices);
    EXPECT_NE(man.mesh.positions, woman.mesh.positions);
    EXPECT_TRUE(man.mesh.normals_generated);
    ASSERT_EQ(man.mesh.normals.size(), 6890u);
    for (const glm::vec3& n : man.mesh.normals) EXPECT_NEAR(n.x * n.x + n.y * n.y + n.z * n.z, 1.0f, 1e-6f);
}

TEST(RealFiles, QuadSpotHasTwoTrianglesPerQuadAndItsTexture) {
    const ObjResult spot = read_obj(k_data / "spot/spot_quadrangulated.obj");
    ASSERT_TRUE(spot.ok());
    EXPECT_EQ(spot.mesh.triangle_count(), 2u * 2928u);
    const imageio::ImageResult texture = imageio::read_image(k_data / "spot/spot_texture.png");
    ASSERT_TRUE(texture.ok());
    EXPECT_EQ(texture.image.width, 1024);
    EXPECT_EQ(texture.image.height, 1024);
    // 8-bit values become v / 255 exactly: every channel is a multiple of 1/255.
    for (std::size_t i = 0; i < texture.image.rgba.size(); i += 4099) {
        const float scaled = texture.image.rgba[i] * 255.0f;
        EXPECT_EQ(scaled, std::floor(scaled + 0.5f));
    }
}

TEST(RealFiles, VertexColorsAreReadAsRgbaWithAlphaOne) {
    const ObjResult r = read_obj(k_data / "tinyobjloader/models/cube-vertexcol.obj");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.mesh.colors.size(), r.mesh.positions.size());
    for (const glm::vec4& c : r.mesh.colors) EXPECT_EQ(c.a, 1.0f);
    EXPECT_EQ(r.mesh.colors[0], glm::vec4(0, 0, 0, 1));  // the first face starts at v 1, colour "0 0 0"
}

TEST(RealFiles, SpiderTexturesDecode) {
    const ObjResult r = read_obj(k_data / "assimp-obj/spider.obj");
    ASSERT_TRUE(r.ok());
    for (const Material& m : r.mesh.materials) {
        const imageio::ImageResult image = imageio::read_image(m.map_Kd.path);
        EXPECT_TRUE(image.ok()) << m.map_Kd.path;
        EXPECT_GT(image.image.width, 0);
    }
}

#ifdef MMM_HAVE_TINYOBJLOADER
/// Where tinyobjloader and mmm disagree on a file both accept, and why. Every other accepted
/// file must give the same v / vt / vn / triangle / material counts.
struct TinyobjDifference {
    const char* file;
    std::size_t tinyobj_triangles;
    const char* why;
};
const std::vector<TinyobjDifference> k_tinyobj_differences = {
    {"assimp-obj/box_longline.obj", 244,
     "a 936-corner face that goes round the same 4 corners: tinyobjloader's ear clipping gives up part way; "
     "mmm reports degenerate-polygon and fans it, n - 2 = 934 triangles"},
    {"assimp-obj/concave_polygon.obj", 44,
     "a 66-corner concave polygon: tinyobjloader emits fewer than n - 2 triangles (area lost); mmm's ear clipping "
     "gives 64 and covers the polygon exactly (EarClipping.RealConcavePolygonsKeepTheirArea)"},
    {"assimp-obj/space_in_material_name.obj", 44, "the same polygon as concave_polygon.obj"},
    {"tinyobjloader/models/issue-319-002.obj", 8,
     "tinyobjloader's own issue 319: concave 7-, 8- and 5-gons lose triangles; mmm gives 5 + 6 + 3"},
};

std::size_t g_corner_checked_files = 0;

/// Triangle by triangle, corner by corner: the same positions and texcoords as tinyobjloader.
/// Only for files of triangles: tinyobjloader cuts a quad along its other diagonal (1-3), mmm's
/// ear clipping makes the fan from corner 0 for convex polygons.
void expect_same_corners(const std::filesystem::path& path, const tinyobj::attrib_t& attrib,
                         const std::vector<tinyobj::shape_t>& shapes) {
    const ObjResult r = read_obj(path);
    for (const core::Diagnostic& d : r.diagnostics)
        if (d.code == core::DiagCode::polygon_triangulated) return;
    std::size_t corner = 0, mismatches = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        for (const tinyobj::index_t& index : shape.mesh.indices) {
            const std::uint32_t u = r.mesh.indices[corner++];
            const auto v = static_cast<std::size_t>(index.vertex_index);
            const glm::vec3 p(float(attrib.vertices[3 * v]), float(attrib.vertices[3 * v + 1]), float(attrib.vertices[3 * v + 2]));
            bool same = p == r.mesh.positions[u];
            if (index.texcoord_index >= 0) {
                const auto t = static_cast<std::size_t>(index.texcoord_index);
                same = same && glm::vec2(float(attrib.texcoords[2 * t]), float(attrib.texcoords[2 * t + 1])) == r.mesh.texcoords[u];
            }
            mismatches += !same;
        }
    }
    EXPECT_EQ(mismatches, 0u) << "of " << corner << " corners";
    ++g_corner_checked_files;
}

TEST(RealFiles, CountsAgreeWithTinyobjloader) {
    std::size_t compared = 0;
    for (const Expected& e : k_expected) {
        if (!e.ok) continue;
        const std::filesystem::path path = k_data / e.file;
        tinyobj::attrib_t attrib;
        std::vector<tinyobj::shape_t> shapes;
        std::vector<tinyobj::material_t> materials;
        std::string warn, err;
        const std::string base = path.parent_path().string() + "/";
        if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(), base.c_str(), true)) continue;
        ++compared;
        std::size_t triangles = 0;
        for (const tinyobj::shape_t& shape : shapes) triangles += shape.mesh.num_face_vertices.size();
        std::size_t expected_triangles = e.triangles;
        for (const TinyobjDifference& d : k_tinyobj_differences)
            if (std::string(d.file) == e.file) expected_triangles = d.tinyobj_triangles;
        SCOPED_TRACE(e.file);
        EXPECT_EQ(attrib.vertices.size() / 3, e.v);
        EXPECT_EQ(attrib.texcoords.size() / 2, e.vt);
        EXPECT_EQ(attrib.normals.size() / 3, e.vn);
        EXPECT_EQ(triangles, expected_triangles);
        EXPECT_EQ(materials.size(), e.materials);
        if (triangles == e.triangles) expect_same_corners(path, attrib, shapes);
    }
    EXPECT_EQ(compared, 66u);  // every file mmm accepts; tinyobjloader accepts them all too
    EXPECT_EQ(g_corner_checked_files, 37u);  // the accepted files made only of triangles
}
#endif

}  // namespace
}  // namespace mmm::loaders
