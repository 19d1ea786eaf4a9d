"""lumis.render against `lumis render` with the same options (bit for bit), the zero-copy
images, the released GIL, and Ctrl-C returning the samples finished so far."""
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import lumis
from conftest import same_bits

SCENE_FILE = """
LookAt 0 0.5 5  0 0 0  0 1 0
Camera "perspective" "float fov" 40
Film "rgb" "integer xresolution" 24 "integer yresolution" 16
Sampler "independent" "integer pixelsamples" 6
WorldBegin
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [4 4 4]
  Translate 0 2 0
  Shape "sphere" "float radius" 0.5
AttributeEnd
Material "conductor" "float roughness" 0.3
Shape "sphere" "float radius" 0.6
Material "diffuse" "rgb reflectance" [0.5 0.4 0.3]
Shape "trianglemesh" "point3 P" [-3 -1 -3  3 -1 -3  3 -1 3  -3 -1 3]
      "integer indices" [0 1 2 0 2 3]
"""


def cli_render(cli, tmp_path, scene, args):
    out = tmp_path / "cli.exr"
    subprocess.run([cli, "render", scene, "-o", str(out), "-q", "--technique-layers", *args],
                   check=True)
    return lumis.read_image(str(out))


def assert_same_film(mine, cli_film):
    assert same_bits(mine["image"], cli_film["image"])
    assert same_bits(mine["variance"], cli_film["variance"])
    assert mine["layers"], "the technique layers are returned"
    for name, layer in mine["layers"].items():
        assert same_bits(layer, cli_film[name]), name


@pytest.mark.parametrize("options,args", [
    (dict(spp=np.int64(4), resolution=(40, 30), max_depth=3, seed=7, clamp=np.float32(20)),
     ["--spp", "4", "--resolution", "40x30", "--max-depth", "3", "--seed", "7", "--clamp",
      "20"]),
    (dict(spp=3, resolution="32x24", integrator="direct", strategy="light", sampler="sobol",
          randomize="owen", light_sampling="area", filter="gaussian", threads=1),
     ["--spp", "3", "--resolution", "32x24", "--integrator", "direct", "--strategy", "light",
      "--sampler", "sobol", "--randomize", "owen", "--light-sampling", "area", "--filter",
      "gaussian", "--threads", "1"]),
])
def test_builtin_scene_equals_the_command_line(cli, tmp_path, options, args):
    mine = lumis.render("cornell-box", **options)
    assert not mine["interrupted"]
    assert_same_film(mine, cli_render(cli, tmp_path, "builtin:cornell-box", args))


def test_scene_file_equals_the_command_line(cli, tmp_path):
    """The file's own settings (6 spp, 24x16) apply where no option is given, as on the CLI."""
    scene = tmp_path / "scene.pbrt"
    scene.write_text(SCENE_FILE)
    mine = lumis.render(str(scene), heuristic="balance", aov=["albedo", "normal"])
    assert mine["image"].shape == (16, 24, 3)
    assert mine["camera_samples"] == 16 * 24 * 6
    film = cli_render(cli, tmp_path, str(scene), ["--heuristic", "balance", "--aov",
                                                  "albedo,normal"])
    assert_same_film(mine, film)
    assert {"albedo", "normal"} <= set(mine["layers"])


def test_images_view_the_renders_memory():
    r = lumis.render("cornell-box", spp=1, resolution=(8, 6))
    image = r["image"]
    assert image.shape == (6, 8, 3) and image.dtype == np.float32
    assert not image.flags.owndata and image.base is not None  # a view; its base owns the pixels
    del r
    assert np.isfinite(image).all() and image.sum() > 0


LONG = dict(spp=4096, resolution=(128, 128), max_depth=8, threads=1)


def test_the_gil_is_released_while_rendering():
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    lumis.render("cornell-box", spp=16, resolution=(96, 96), threads=1)
    done.set()
    counter.join()
    assert ticks > 20


def test_ctrl_c_returns_the_samples_so_far():
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    r = lumis.render("cornell-box", **LONG)
    elapsed = time.monotonic() - start
    timer.join()
    assert r["interrupted"]
    assert 0 < r["camera_samples"] < 128 * 128 * 4096
    assert elapsed < 20
    assert np.isfinite(r["image"]).all() and r["image"].sum() > 0
    # The interrupt is spent: the next render runs to the end.
    assert not lumis.render("cornell-box", spp=1, resolution=(8, 8))["interrupted"]
