"""The Python module against the command line, NumPy's conventions and closed forms."""

import _thread
import os
import subprocess
import tempfile
import time

import numpy as np
import pytest

import glint

SOURCE = os.environ.get("GLINT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXECUTABLE = os.environ.get("GLINT_EXECUTABLE", "glint")
SCENE = os.path.join(SOURCE, "scenes", "materials.json")


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        width, height = map(int, f.readline().split())
        assert float(f.readline()) < 0
        data = np.frombuffer(f.read(), dtype="<f4").reshape(height, width, 3)
    return data[::-1]  # PFM rows go up


def quad_below_the_horizon():
    """A white floor quad seen from above its edge: the image's lower rows see it, the top none."""
    s = glint.Scene()
    m = s.add_material(base_color=(1.0, 1.0, 1.0))
    positions = np.array([[-50, 0, -50], [50, 0, -50], [50, 0, 50], [-50, 0, 50]], np.float32)
    s.add_mesh(positions, np.array([[0, 2, 1], [0, 3, 2]], np.uint32), m)
    s.camera.look_at((0, 1, 0), (0, 1, -10))
    return s


def test_render_returns_float32_rows_from_the_top_without_a_copy():
    img = glint.render(quad_below_the_horizon(), integrator="normals", width=40, height=30)
    assert img.shape == (30, 40, 3)
    assert img.dtype == np.float32
    assert img.flags["C_CONTIGUOUS"] and not img.flags["OWNDATA"]  # glint's own buffer
    assert np.all(img[0] == 0.0)  # the sky above the horizon
    np.testing.assert_allclose(img[-1], np.tile([0.0, 1.0, 0.0], (40, 1)), atol=1e-6)


def test_python_render_equals_the_command_line_bit_for_bit(tmp_path):
    s = glint.load(SCENE)
    s.camera.look_at((0.3, 1.2, 4.0), (0, 0.5, 0))
    img = glint.render(s, integrator="path", spp=2, width=64, height=48, seed=3)
    out = tmp_path / "cli.pfm"
    subprocess.run([EXECUTABLE, "render", SCENE, "--integrator", "path", "--spp", "2",
                    "--width", "64", "--height", "48", "--seed", "3", "--eye", "0.3,1.2,4",
                    "--look-at", "0,0.5,0", "--up", "0,1,0", "-q", "-o", str(out)], check=True)
    assert np.array_equal(img, read_pfm(out))


def test_aovs_come_as_named_arrays():
    layers = glint.render(quad_below_the_horizon(), integrator="path", spp=2, width=20,
                          height=10, aov=["albedo", "normal", "depth", "object_id", "variance"])
    assert set(layers) == {"color", "albedo", "normal", "depth", "object_id", "variance"}
    assert layers["depth"].shape == (10, 20)
    assert layers["albedo"].shape == (10, 20, 3)
    np.testing.assert_allclose(layers["albedo"][-1], 1.0, atol=1e-6)
    assert np.all(layers["object_id"][0] == -1) and np.all(layers["object_id"][-1] == 0)
    # The floor at the bottom row is hit at 1 / sin(angle below the horizon) along the ray.
    assert np.all(layers["depth"][-1] > 1.0)


def test_scenes_built_from_numpy_are_checked():
    s = glint.Scene()
    with pytest.raises(glint.Error, match="beyond"):
        s.add_mesh(np.zeros((3, 3), np.float32), np.array([[0, 1, 3]], np.uint32))
    with pytest.raises(ValueError):
        s.add_mesh(np.zeros((3, 2), np.float32), np.array([[0, 1, 2]], np.uint32))
    with pytest.raises(glint.Error, match="unknown integrator"):
        glint.render(s, integrator="nope")
    with pytest.raises(glint.Error):
        glint.load("/nonexistent.gltf")


def test_progress_is_reported_and_an_exception_in_it_cancels():
    s = glint.load(SCENE)
    seen = []
    glint.render(s, integrator="path", spp=4, width=32, height=24, progress=seen.append)
    assert seen and seen[-1] == 1.0 and seen == sorted(seen)

    def stop(done):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        glint.render(s, integrator="path", spp=4, width=32, height=24, progress=stop)


def test_ctrl_c_cancels_the_render_cleanly():
    s = glint.load(SCENE)
    start = time.monotonic()

    def interrupt(done):
        if done > 0:
            _thread.interrupt_main()  # what Ctrl-C does

    with pytest.raises(KeyboardInterrupt):
        glint.render(s, integrator="path", spp=100000, width=64, height=48, progress=interrupt)
    assert time.monotonic() - start < 60
    # The module is usable afterwards.
    assert glint.render(s, integrator="normals", width=8, height=6).shape == (6, 8, 3)


def test_write_and_version(tmp_path):
    img = np.zeros((4, 5, 3), np.float32)
    img[0, 0] = (1.0, 0.5, 0.25)
    glint.write(tmp_path / "x.pfm", img)
    assert np.array_equal(read_pfm(tmp_path / "x.pfm"), img)
    assert glint.version.count(".") == 2
