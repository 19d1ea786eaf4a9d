"""BSDFs, lights, samplers, MIS weights and image metrics: each vectorised call against the same
C++ object called one value at a time (lumis._reference), bit for bit."""
import numpy as np
import pytest

import lumis
from lumis import _reference as ref
from conftest import same_bits, unit_rows

N = 200


def sample_rows(results, fields, widths):
    """The reference's optional sample tuples as arrays, zero where there is no sample."""
    out = []
    for k, width in zip(fields, widths):
        out.append([r[k] if r is not None else ([0.0] * width if width > 1 else 0.0)
                    for r in results])
    return out


@pytest.mark.parametrize("name,params", [
    ("diffuse", {"reflectance": 0.7}),
    ("conductor", {"roughness": 0.2}),
    ("conductor", {"alpha": 0.1, "vndf": "bounded"}),
    ("dielectric", {"eta": 1.5, "roughness": 0.1}),
    ("dielectric", {}),
    ("phong", {"exponent": 40}),
    ("coateddiffuse", {"roughness": 0.1, "reflectance": (0.2, 0.5, 0.8)}),
])
def test_bsdf(name, params, rng):
    b = lumis.bsdf(name, **params)
    wo = unit_rows(rng, N)  # both sides: transmission and the back side are exercised too
    wi = unit_rows(rng, N)
    assert same_bits(b.eval(wo, wi), [ref.bsdf_eval(b, tuple(o), tuple(i)) for o, i in zip(wo, wi)])
    assert same_bits(b.pdf(wo, wi), [ref.bsdf_pdf(b, tuple(o), tuple(i)) for o, i in zip(wo, wi)])
    u_lobe = rng.random(N, dtype=np.float32)
    u = rng.random((N, 2), dtype=np.float32)
    s = b.sample(wo, u_lobe, u)
    want = [ref.bsdf_sample(b, tuple(o), float(l), tuple(x)) for o, l, x in zip(wo, u_lobe, u)]
    wi_r, f_r, pdf_r, eta_r = sample_rows(want, [0, 1, 2, 4], [3, 3, 1, 1])
    assert np.array_equal(s["valid"], [r is not None for r in want])
    assert same_bits(s["wi"], wi_r) and same_bits(s["f"], f_r) and same_bits(s["pdf"], pdf_r)
    valid = s["valid"]
    assert same_bits(s["eta"][valid], np.array(eta_r, np.float32)[valid])
    assert np.array_equal(s["flags"][valid], [r[3] for r in want if r is not None])


def test_bsdf_errors():
    with pytest.raises(ValueError, match="conductr"):
        lumis.bsdf("conductr")
    with pytest.raises(ValueError, match="roughnes"):
        lumis.bsdf("conductor", roughnes=0.1)


LIGHTS = [
    lambda s: lumis.sphere_light((0, 0, 3), 0.5, radiance=(2, 3, 4), sampling=s),
    lambda s: lumis.disk_light((0, 0, 3), (0, 0, -1), (1, 0, 0), 0.7, sampling=s),
    lambda s: lumis.rectangle_light((-0.5, -0.5, 2), (1, 0, 0), (0, 1, 0), sampling=s,
                                    two_sided=True),
    lambda s: lumis.triangle_light((-0.5, -0.5, 2), (0.7, -0.4, 2.2), (0, 0.6, 1.9),
                                   radiance=(1, 2, 3), sampling=s, two_sided=True),
]


@pytest.mark.parametrize("make", LIGHTS)
@pytest.mark.parametrize("sampling", ["area", "solid-angle", "projected"])
def test_light(make, sampling, rng):
    light = make(sampling)
    p = (rng.random((N, 3)) * [2, 2, 1] - [1, 1, 0.5]).astype(np.float32)
    n = unit_rows(rng, N, upper=True)
    n[:5] = 0  # points in space
    u = rng.random((N, 2), dtype=np.float32)
    s = light.sample_li(p, n, u)
    want = [ref.light_sample_li(light, tuple(a), tuple(b), tuple(c)) for a, b, c in zip(p, n, u)]
    assert np.array_equal(s["valid"], [r is not None for r in want])
    for key, rows in zip(["wi", "li", "pdf", "point", "normal"],
                         sample_rows(want, range(5), [3, 3, 1, 3, 3])):
        assert same_bits(s[key], rows), key
    wi = unit_rows(rng, N)
    wi[: N // 2] = s["wi"][: N // 2]  # half toward the light
    assert same_bits(light.pdf_li(p, n, wi),
                     [ref.light_pdf_li(light, tuple(a), tuple(b), tuple(c))
                      for a, b, c in zip(p, n, wi)])


# A bent strip of four triangles of unequal areas above the receivers, facing down (-z).
MESH_P = np.array([[-1, -0.5, 2], [-0.2, -0.6, 2.3], [0.3, -0.4, 2.1], [1.2, -0.5, 2.6],
                   [-1, 0.5, 2], [-0.2, 0.7, 2.3], [0.3, 0.4, 2.1], [1.2, 0.9, 2.6]], np.float32)
MESH_I = np.array([[0, 4, 1], [1, 4, 5], [1, 5, 2], [2, 6, 3]], np.int32)


@pytest.mark.parametrize("sampling", ["area", "solid-angle", "projected"])
@pytest.mark.parametrize("two_sided", [False, True])
def test_mesh_light(sampling, two_sided, rng):
    light = lumis.mesh_light(MESH_P, MESH_I, radiance=(3, 2, 1), sampling=sampling,
                             two_sided=two_sided)
    assert light.triangles == 4
    p = (rng.random((N, 3)) * [2, 2, 1] - [1, 1, 0.5]).astype(np.float32)
    n = unit_rows(rng, N, upper=True)
    n[:5] = 0  # points in space
    u = rng.random((N, 3), dtype=np.float32)
    s = light.sample_li(p, n, u)
    want = [ref.mesh_light_sample_li(light, tuple(a), tuple(b), tuple(c))
            for a, b, c in zip(p, n, u)]
    assert np.array_equal(s["valid"], [r is not None for r in want])
    assert s["valid"].sum() > N // 2
    for key, rows in zip(["wi", "li", "pdf", "point", "normal", "pmf"],
                         sample_rows(want, [0, 1, 2, 3, 4, 6], [3, 3, 1, 3, 3, 1])):
        assert same_bits(s[key], rows), key
    valid = s["valid"]
    assert np.array_equal(s["triangle"][valid], [r[5] for r in want if r is not None])
    assert len(set(s["triangle"][valid])) == 4  # every triangle is drawn
    wi = unit_rows(rng, N)
    wi[: N // 2] = s["wi"][: N // 2]  # half toward the light
    pdf = light.pdf_li(p, n, wi)
    assert same_bits(pdf, [ref.mesh_light_pdf_li(light, tuple(a), tuple(b), tuple(c))
                           for a, b, c in zip(p, n, wi)])
    # Toward a sample, the density is the sample's own where one triangle lies that way.
    assert np.allclose(pdf[: N // 2][valid[: N // 2]], s["pdf"][: N // 2][valid[: N // 2]],
                       rtol=2e-3)


def test_mesh_light_estimates_its_irradiance(rng):
    # A unit square of radiance 1 at height h = 1, facing down, split into two triangles; at the
    # receiver below its centre E = π F = 4 s atan(s), s = a / sqrt(a² + h²), a = 1/2 (F the
    # point-to-rectangle form factor, summed over the four a × a rectangles with a corner above
    # the receiver). The estimate is within 4 standard errors (a false failure about once in
    # 16 000 seeds; the seed is fixed).
    square = np.array([[-0.5, -0.5, 1], [0.5, -0.5, 1], [0.5, 0.5, 1], [-0.5, 0.5, 1]],
                      np.float32)
    for sampling in ["area", "solid-angle"]:
        mesh = lumis.mesh_light(square, np.array([[0, 2, 1], [0, 3, 2]], np.int32),
                                sampling=sampling)
        m = 100000
        p = np.zeros((m, 3), np.float32)
        n = np.tile(np.array([0, 0, 1], np.float32), (m, 1))
        s = mesh.sample_li(p, n, rng.random((m, 3), dtype=np.float32))
        f = np.where(s["valid"], s["li"][:, 0] * s["wi"][:, 2] / np.maximum(s["pdf"], 1e-30), 0)
        a = np.sqrt(0.5**2 / (0.5**2 + 1))
        assert abs(f.mean() - 4 * a * np.arctan(a)) < 4 * f.std() / np.sqrt(m) + 1e-6, sampling


@pytest.mark.parametrize("name,randomize", [("independent", ""), ("stratified", ""),
                                            ("sobol", "owen"), ("padded-sobol", ""),
                                            ("halton", ""), ("pmj02", ""), ("bluenoise", "")])
@pytest.mark.parametrize("kind", ["1d", "2d"])
def test_sampler_values(name, randomize, kind):
    if name not in lumis.sampler_names():
        pytest.skip(f"no sampler {name}")
    s = lumis.sampler(name, randomize=randomize, seed=3, spp=16, resolution=(8, 8))
    pixels = np.array([[0, 0], [3, 5], [7, 7]], np.int32)
    got = s.values(pixels, first_index=2, count=6, dimensions=5, first_dimension=2, kind=kind)
    assert got.shape == ((3, 6, 5) if kind == "1d" else (3, 6, 5, 2))
    for p, (x, y) in enumerate(pixels):
        for i in range(6):
            want = ref.sampler_values(s, int(x), int(y), 2 + i, 2, 5, kind == "2d")
            assert same_bits(got[p, i].ravel(), want)


def test_mis_weights(rng):
    a = rng.random(N, dtype=np.float32) * 4
    b = rng.random(N, dtype=np.float32) * 4
    a[:3] = [0, 1, np.inf]
    b[:3] = [0, 0, 1]
    for h in ["balance", "power", "max", "cutoff"]:
        assert same_bits(lumis.mis_weight(h, a, b), [ref.mis_weight(h, float(x), float(y))
                                                     for x, y in zip(a, b)])
    balance = lumis.mis_weight("balance", a[3:], b[3:]) + lumis.mis_weight("balance", b[3:], a[3:])
    assert np.allclose(balance, 1, atol=1e-6)


def test_image_metrics(rng, tmp_path):
    test = rng.random((6, 5, 3), dtype=np.float32)
    reference = rng.random((6, 5, 3), dtype=np.float32) + 0.1
    lumis.write_image(str(tmp_path / "a.exr"), test)
    lumis.write_image(str(tmp_path / "b.exr"), reference)
    assert lumis.compare_images(test, reference) == ref.compare_image_files(
        str(tmp_path / "a.exr"), str(tmp_path / "b.exr"))
    assert same_bits(lumis.read_image(str(tmp_path / "a.exr"))["image"], test)
    small = lumis.box_downsample(np.ones((4, 6, 3), np.float32), 2)
    assert small.shape == (2, 3, 3) and np.all(small == 1)
