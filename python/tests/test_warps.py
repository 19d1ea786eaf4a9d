"""lumis.warp against the same C++ calls one value at a time (lumis._reference), bit for bit."""
import numpy as np
import pytest

import lumis
from lumis import _reference as ref
from conftest import same_bits, unit_rows

N = 300


@pytest.fixture
def u(rng):
    u = rng.random((N, 2), dtype=np.float32)
    u[:4] = [[0, 0], [0.5, 0.5], [0.99999994, 0], [0, 0.99999994]]  # edges of the square
    return u


@pytest.mark.parametrize("name", ["sample_concentric_disk", "sample_uniform_hemisphere",
                                  "sample_uniform_sphere", "sample_cosine_hemisphere",
                                  "sample_uniform_triangle"])
def test_warps_of_the_square(name, u):
    got = getattr(lumis.warp, name)(u)
    want = [getattr(ref, name)(tuple(row)) for row in u]
    assert got.dtype == np.float32 and same_bits(got, want)


def test_warps_with_a_parameter(u, rng):
    assert same_bits(lumis.warp.sample_uniform_cone(u, 0.1),
                     [ref.sample_uniform_cone(tuple(r), 0.1) for r in u])
    assert same_bits(lumis.warp.sample_power_cosine(u, 80.0),
                     [ref.sample_power_cosine(tuple(r), 80.0) for r in u])
    w = unit_rows(rng, N)
    assert same_bits(lumis.warp.power_cosine_pdf(w, 80.0),
                     [ref.power_cosine_pdf(tuple(r), 80.0) for r in w])
    cos = w[:, 2].copy()
    assert same_bits(lumis.warp.cosine_hemisphere_pdf(cos),
                     [ref.cosine_hemisphere_pdf(float(c)) for c in cos])


def test_triangle_inverse(u):
    b = lumis.warp.sample_uniform_triangle(u)
    assert same_bits(lumis.warp.invert_uniform_triangle(b),
                     [ref.invert_uniform_triangle(tuple(r)) for r in b])


def optional_rows(rows, width, index=None):
    """The reference's optional results as rows, NaN (inverses) or 0 (samples) where None."""
    fill = np.nan if index is None else 0.0
    out = []
    for r in rows:
        if r is None:
            out.append([fill] * width if width > 1 else fill)
        else:
            out.append(r if index is None else r[index])
    return out


TRIANGLE = ((0.2, -0.3, 1.0), (1.0, 0.1, 1.2), (-0.4, 0.8, 0.9))
RECTANGLE = ((-0.5, -0.5, 1.0), (1.0, 0.0, 0.0), (0.0, 0.7, 0.2))


def test_spherical_triangle(u, rng):
    w, pdf = lumis.warp.sample_spherical_triangle(*TRIANGLE, u)
    want = [ref.sample_spherical_triangle(*TRIANGLE, tuple(r)) for r in u]
    assert same_bits(w, optional_rows(want, 3, 0)) and same_bits(pdf, optional_rows(want, 1, 1))
    assert same_bits(lumis.warp.spherical_triangle_pdf(*TRIANGLE, w),
                     [ref.spherical_triangle_pdf(*TRIANGLE, tuple(r)) for r in w])
    assert same_bits(lumis.warp.invert_spherical_triangle(*TRIANGLE, w),
                     optional_rows([ref.invert_spherical_triangle(*TRIANGLE, tuple(r))
                                    for r in w], 2))
    outside = unit_rows(rng, 20)  # mostly outside the triangle: pdf 0, inverse NaN or a u
    assert same_bits(lumis.warp.invert_spherical_triangle(*TRIANGLE, outside),
                     optional_rows([ref.invert_spherical_triangle(*TRIANGLE, tuple(r))
                                    for r in outside], 2))
    assert lumis.warp.spherical_triangle_solid_angle(*TRIANGLE) > 0


def test_spherical_rectangle(u):
    w, p, pdf = lumis.warp.sample_spherical_rectangle(*RECTANGLE, u)
    want = [ref.sample_spherical_rectangle(*RECTANGLE, tuple(r)) for r in u]
    assert same_bits(w, optional_rows(want, 3, 0)) and same_bits(p, optional_rows(want, 3, 1))
    assert same_bits(pdf, optional_rows(want, 1, 2))
    assert same_bits(lumis.warp.spherical_rectangle_pdf(*RECTANGLE, w),
                     [ref.spherical_rectangle_pdf(*RECTANGLE, tuple(r)) for r in w])
    assert same_bits(lumis.warp.invert_spherical_rectangle(*RECTANGLE, w),
                     optional_rows([ref.invert_spherical_rectangle(*RECTANGLE, tuple(r))
                                    for r in w], 2))


def test_cosine_hemisphere_mean_is_two_thirds(rng):
    """A statistical check that the warp is wired as documented: E[cos θ] = 2/3 under
    p = cos θ / π; the bound is 5 standard errors (two-sided α ≈ 6e-7), seed fixed."""
    w = lumis.warp.sample_cosine_hemisphere(rng.random((100000, 2), dtype=np.float32))
    z = w[:, 2].astype(np.float64)
    assert abs(z.mean() - 2 / 3) < 5 * z.std() / np.sqrt(z.size)


def test_non_contiguous_input_is_read_row_by_row(u):
    wide = np.zeros((N, 4), np.float32)
    wide[:, 1:3] = u
    assert same_bits(lumis.warp.sample_cosine_hemisphere(wide[:, 1:3]),
                     lumis.warp.sample_cosine_hemisphere(u))
