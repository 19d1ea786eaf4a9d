"""Arrays of the wrong shape or dtype, and bad names, raise a clear ValueError, never crash."""
import numpy as np
import pytest

import lumis

U = np.zeros((4, 2), np.float32)
W = np.tile(np.float32([0, 0, 1]), (4, 1))


@pytest.mark.parametrize("bad,message", [
    (np.zeros((4, 2), np.float64), "float32.*got dtype float64"),
    (np.zeros((4, 3), np.float32), r"shape \(N, 2\), got shape \(4, 3\)"),
    (np.zeros(8, np.float32), r"got shape \(8,\)"),
    (np.zeros((2, 2, 2), np.float32), r"got shape \(2, 2, 2\)"),
    ([[0.1, 0.2]], "got list"),
    (None, "got NoneType"),
])
def test_warp_input(bad, message):
    with pytest.raises(ValueError, match=message):
        lumis.warp.sample_cosine_hemisphere(bad)


def test_lengths_must_agree():
    b = lumis.bsdf("diffuse")
    with pytest.raises(ValueError, match=r"wi: expected .*shape \(4, 3\), got shape \(3, 3\)"):
        b.eval(W, W[:3])
    with pytest.raises(ValueError, match="u_lobe"):
        b.sample(W, np.zeros(3, np.float32), U)
    with pytest.raises(ValueError, match="u:"):
        b.sample(W, np.zeros(4, np.float32), U.astype(np.float16))
    light = lumis.sphere_light((0, 0, 2), 0.5)
    with pytest.raises(ValueError, match="n:"):
        light.sample_li(W, W[:2], U)
    with pytest.raises(ValueError, match="p_other"):
        lumis.mis_weight("power", np.ones(4, np.float32), np.ones(5, np.float32))


def test_bad_names_and_images():
    with pytest.raises(ValueError, match="powr"):
        lumis.mis_weight("powr", np.ones(4, np.float32), np.ones(4, np.float32))
    with pytest.raises(ValueError, match="sobl"):
        lumis.sampler("sobl")
    with pytest.raises(ValueError, match="int32"):
        lumis.sampler().values(np.zeros((2, 2), np.int64))
    with pytest.raises(ValueError, match=r"\(H, W, 3\)"):
        lumis.compare_images(np.zeros((4, 4), np.float32), np.zeros((4, 4), np.float32))
    with pytest.raises(ValueError, match="sampling"):
        lumis.sphere_light((0, 0, 2), 0.5, sampling="cone")
    with pytest.raises(ValueError, match="radius"):
        lumis.sphere_light((0, 0, 2), -1.0)


def test_bad_meshes():
    p = np.zeros((3, 3), np.float32)
    p[1, 0] = p[2, 1] = 1
    with pytest.raises(ValueError, match=r"index 3 out of range \(it has 3 vertices\)"):
        lumis.mesh_light(p, np.array([[0, 1, 3]], np.int32))
    with pytest.raises(ValueError, match="indices: expected indices >= 0"):
        lumis.mesh_light(p, np.array([[0, 1, -1]], np.int32))
    with pytest.raises(ValueError, match="indices: expected an int32 array"):
        lumis.mesh_light(p, np.array([[0, 1, 2]], np.int64))
    with pytest.raises(ValueError, match="positions: expected a float32 array"):
        lumis.mesh_light(p.astype(np.float64), np.array([[0, 1, 2]], np.int32))
    with pytest.raises(ValueError, match="no triangles"):
        lumis.mesh_light(p, np.zeros((0, 3), np.int32))
    light = lumis.mesh_light(p, np.array([[0, 1, 2]], np.int32))
    with pytest.raises(ValueError, match=r"u: expected .*shape \(4, 3\), got shape \(4, 2\)"):
        light.sample_li(W, W, U)


def test_bad_render_options():
    with pytest.raises(TypeError, match="unknown option 'maxdepth'"):
        lumis.render("cornell-box", maxdepth=2)
    with pytest.raises(TypeError, match="spp expects an int, got float"):
        lumis.render("cornell-box", spp=2.5)
    with pytest.raises(ValueError, match="--spp must be >= 1"):
        lumis.render("cornell-box", spp=0)
    with pytest.raises(ValueError, match="seed = -1 is out of range"):
        lumis.render("cornell-box", seed=-1)
    with pytest.raises(TypeError, match="quiet expects a bool, got int"):
        lumis.render("cornell-box", quiet=1)
    with pytest.raises(ValueError, match="strategy"):
        lumis.render("cornell-box", strategy="bdpt", spp=1, resolution=(4, 4))
    with pytest.raises(ValueError, match="no-such-scene"):
        lumis.render("builtin:no-such-scene")
