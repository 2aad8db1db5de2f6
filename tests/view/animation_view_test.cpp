// The viewer's display frames of keyframes, MD2 models and glTF animations (view_animation.hpp):
// the slider's range, the clamp of a glTF frame to its animation, and the state's step.
#include <variant>

#include <gtest/gtest.h>

#include "view_animation.hpp"
#include "view_state.hpp"

namespace {

using mmm::view::AnimationLength;
using mmm::view::AnimationView;
using mmm::view::animation_view;
using mmm::view::set_display_frame;

mmm::scene::SceneSpec keyframes(mmm::morph::EndMode end) {
    mmm::scene::Keyframes k;
    k.meshes = {"k0.obj", "k1.obj", "k2.obj", "k3.obj"};
    k.source_fps = 10.0;
    k.display_fps = 60.0;
    k.frame = 10;
    k.end = end;
    mmm::scene::SceneSpec spec;
    spec.source = k;
    return spec;
}

mmm::scene::SceneSpec gltf(const std::string& animation) {
    mmm::scene::GltfScene g;
    g.path = "model.gltf";
    g.animation = animation;
    mmm::scene::SceneSpec spec;
    spec.source = g;
    return spec;
}

TEST(AnimationView, KeyframesSpanTheirKeys) {
    const auto clamp = animation_view(keyframes(mmm::morph::EndMode::clamp));
    ASSERT_TRUE(clamp);
    EXPECT_EQ(clamp->kind, AnimationView::Kind::keyframes);
    EXPECT_EQ(clamp->key, 1u);  // frame 10 at 6 frames a key: key 1 -> 2 at t = 4/6
    EXPECT_EQ(clamp->next, 2u);
    EXPECT_FLOAT_EQ(clamp->t, 4.0f / 6.0f);
    EXPECT_EQ(clamp->last_frame, 18);  // the last key's frame
    EXPECT_EQ(animation_view(keyframes(mmm::morph::EndMode::loop))->last_frame, 23);  // before key 0 comes again
}

TEST(AnimationView, Md2KeysAreKnownOnceRead) {
    mmm::scene::SceneSpec spec;
    mmm::scene::Md2Keyframes md2;
    md2.path = "model.md2";
    md2.animation = "run";
    md2.frame = 3;
    spec.source = md2;
    const auto unread = animation_view(spec);
    ASSERT_TRUE(unread);
    EXPECT_EQ(unread->kind, AnimationView::Kind::md2);
    EXPECT_EQ(unread->count, 0u);
    EXPECT_EQ(unread->last_frame, -1);
    AnimationLength length;
    length.md2_keys = 6;
    const auto read = animation_view(spec, length);
    EXPECT_EQ(read->count, 6u);
    EXPECT_EQ(read->key, 3u);
    EXPECT_EQ(read->next, 4u);
    EXPECT_EQ(read->last_frame, 5);
    EXPECT_EQ(read->animation, "run");
    set_display_frame(spec, 4000000000, length);
    EXPECT_EQ(std::get<mmm::scene::Md2Keyframes>(spec.source).frame, 1000000000);  // clamped only to ±10⁹
}

/// An MD3 plays its own frames as an MD2 does: given alone, or dropped on the window.
TEST(AnimationView, Md3ModelsPlayTheirFramesAsMd2s) {
    using mmm::view::drop_mesh;
    using mmm::view::is_model_file;
    EXPECT_TRUE(is_model_file("box.md3"));
    EXPECT_TRUE(is_model_file("BOX.MD3"));
    EXPECT_FALSE(is_model_file("box.obj"));
    mmm::scene::SceneSpec spec;
    drop_mesh(spec, "box.md3");
    const auto* md3 = std::get_if<mmm::scene::Md2Keyframes>(&spec.source);
    ASSERT_NE(md3, nullptr);
    EXPECT_EQ(md3->path, "box.md3");
}

/// A Quake I MDL likewise.
TEST(AnimationView, MdlModelsPlayTheirFramesAsMd2s) {
    using mmm::view::drop_mesh;
    using mmm::view::is_model_file;
    EXPECT_TRUE(is_model_file("flag.mdl"));
    EXPECT_TRUE(is_model_file("FLAG.MDL"));
    mmm::scene::SceneSpec spec;
    drop_mesh(spec, "flag.MDL");
    auto* mdl = std::get_if<mmm::scene::Md2Keyframes>(&spec.source);
    ASSERT_NE(mdl, nullptr);
    EXPECT_EQ(mdl->path, "flag.MDL");
    // Another MDL dropped over it keeps the palette; an MD2 does not take it.
    mdl->palette = "palette.lmp";
    drop_mesh(spec, "other.mdl");
    EXPECT_EQ(std::get<mmm::scene::Md2Keyframes>(spec.source).palette, "palette.lmp");
    drop_mesh(spec, "box.md2");
    EXPECT_EQ(std::get<mmm::scene::Md2Keyframes>(spec.source).palette, "");
}

TEST(AnimationView, GltfFramesStayInsideTheAnimation) {
    mmm::scene::SceneSpec spec = gltf("Sway");
    std::get<mmm::scene::GltfScene>(spec.source).time = 1.5;
    AnimationLength length;
    length.gltf_end = 2.0;
    length.gltf_known = true;
    const auto v = animation_view(spec, length);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->kind, AnimationView::Kind::gltf);
    EXPECT_EQ(v->frame, 90);
    EXPECT_EQ(v->seconds, 1.5);
    EXPECT_EQ(v->last_frame, 120);
    set_display_frame(spec, 500, length);
    const auto& g = std::get<mmm::scene::GltfScene>(spec.source);
    EXPECT_EQ(g.frame, 120);
    EXPECT_FALSE(g.time.has_value());  // the frame now says the moment
    set_display_frame(spec, -5, length);
    EXPECT_EQ(g.frame, 0);
    EXPECT_EQ(animation_view(gltf(""))->last_frame, 0);  // the rest pose: one frame
    EXPECT_EQ(animation_view(gltf("Sway"))->last_frame, -1);  // the length not read yet
}

TEST(AnimationView, StepStopsAtTheGltfEnd) {
    mmm::view::ViewState s;
    s.spec = gltf("Sway");
    s.length.gltf_end = 0.5;
    s.length.gltf_known = true;
    mmm::view::set_frame(s, 29);
    s.dirty = false;
    mmm::view::step(s, 1);
    EXPECT_EQ(std::get<mmm::scene::GltfScene>(s.spec.source).frame, 30);
    EXPECT_TRUE(s.dirty);
    s.dirty = false;
    mmm::view::step(s, 1);
    EXPECT_EQ(std::get<mmm::scene::GltfScene>(s.spec.source).frame, 30);
    EXPECT_FALSE(s.dirty);  // nothing changed, nothing to draw again
}

TEST(AnimationView, FirstAnimationOnlyWhenNoneIsGiven) {
    mmm::scene::SceneSpec named = gltf("Sway");
    EXPECT_EQ(mmm::view::pick_first_animation(named), "");
    EXPECT_EQ(std::get<mmm::scene::GltfScene>(named.source).animation, "Sway");
    mmm::scene::SceneSpec missing = gltf("");  // model.gltf does not exist: the load will say so
    EXPECT_EQ(mmm::view::pick_first_animation(missing), "");
    EXPECT_EQ(std::get<mmm::scene::GltfScene>(missing.source).animation, "");
}

}  // namespace
