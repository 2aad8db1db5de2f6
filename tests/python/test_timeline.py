"""mmm.frame_count() and render(frame=...): the frames `mmm sequence` writes, counted and drawn
the same (scene::Timeline and scene::Player under all three)."""
import subprocess

import pytest

import mmm


def _cases(repo):
    assets = repo / "golden" / "assets" / "generated"
    cube, twisted = str(assets / "cube.obj"), str(assets / "cube_twisted.obj")
    gltf = str(repo / "tests" / "data" / "cli" / "gltf" / "two_nodes.gltf")
    view = {"camera": {"eye": [3, 2.5, 4], "target": [0, 0, 0]}, "size": [64, 48]}
    return [
        # 3 keys at 3 -> 10 FPS end on the first frame at key 2 (frame 7, key time 2.1).
        ("clamp 3 -> 10", [cube, twisted, cube, "--source-fps", "3", "--display-fps", "10"],
         dict(view, keyframes={"meshes": [cube, twisted, cube], "source_fps": 3, "display_fps": 10}), 8),
        ("loop 4 -> 10", [cube, twisted, cube, "--source-fps", "4", "--display-fps", "10", "--loop"],
         dict(view, keyframes={"meshes": [cube, twisted, cube], "source_fps": 4, "display_fps": 10, "end": "loop"}), 8),
        # A 1 s animation at 2.5 FPS: frame 3 (1.2 s) is the first at or after its end.
        ("gltf 2.5 FPS", [gltf, "--animation", "rise", "--display-fps", "2.5"],
         {"size": [64, 48], "gltf": {"file": gltf, "animation": "rise", "display_fps": 2.5}}, 4),
    ]


@pytest.mark.parametrize("index", range(3))
def test_frame_count_and_frames_are_mmm_sequences(repo, tmp_path, mmm_exe, index):
    name, args, scene, frames = _cases(repo)[index]
    command = [mmm_exe, "sequence"] + args + ["--size", "64x48", "-q", "-o", str(tmp_path / "seq")]
    if "camera" in scene:
        command += ["--eye", "3,2.5,4", "--target", "0,0,0"]
    subprocess.run(command, check=True)
    written = sorted((tmp_path / "seq").iterdir())
    assert len(written) == frames, name
    assert mmm.frame_count(scene) == frames, name
    hashes = [mmm.pixel_hash(mmm.render(scene, frame=k, threads=1)) for k in range(frames)]
    assert hashes == [mmm.pixel_hash(path) for path in written], name
    assert len(set(hashes)) > 1, name  # the pass moves


def test_a_still_scene_has_one_frame_and_no_frame_to_pick(repo):
    cube = str(repo / "golden" / "assets" / "generated" / "cube.obj")
    assert mmm.frame_count({"mesh_a": cube}) == 1
    with pytest.raises(mmm.Error, match="frame: needs keyframes"):
        mmm.render({"mesh_a": cube, "size": [8, 8]}, frame=2)
    with pytest.raises(ValueError, match="frame must be an integer"):
        mmm.render({"mesh_a": cube}, frame=1.5)


def test_an_mdl_with_its_palette_plays_as_mmm_sequence_does(repo, tmp_path, mmm_exe):
    # The fuzz corpus's flag: 3 frames at 10 FPS shown at 60, clamped: 13 frames.
    model = str(repo / "tests" / "fuzz" / "corpus" / "mdl" / "seed-flag_frames.mdl")
    palette = tmp_path / "test.lmp"
    palette.write_bytes(bytes(c for i in range(256) for c in ((8 * i) % 256, 255 - i, (37 * i) % 256)))
    scene = {"size": [48, 48], "camera": {"eye": [0.25, 0.6, 2.6], "target": [0.25, 0.6, 0]},
             "md2": {"file": model, "palette": str(palette), "source_fps": 10, "display_fps": 60}}
    subprocess.run([mmm_exe, "sequence", model, "--palette", str(palette), "--source-fps", "10", "--display-fps", "60",
                    "--size", "48x48", "--eye", "0.25,0.6,2.6", "--target", "0.25,0.6,0", "-q", "-o", str(tmp_path / "seq")],
                   check=True)
    written = sorted((tmp_path / "seq").iterdir())
    assert len(written) == 13
    assert mmm.frame_count(scene) == 13
    hashes = [mmm.pixel_hash(mmm.render(scene, frame=k, threads=1)) for k in range(13)]
    assert hashes == [mmm.pixel_hash(path) for path in written]
    assert len(set(hashes)) == 13  # every in-between moves
