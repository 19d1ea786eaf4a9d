"""Shared by the tests of the Python module: run by CTest (`ctest -R python`) with
PYTHONPATH=build/python and LUMIS_CLI set to the command line's path."""
import os

import numpy as np
import pytest


def same_bits(a, b):
    """True when two float32 arrays hold the same bits (NaNs included), shape for shape."""
    a = np.ascontiguousarray(a, dtype=np.float32)
    b = np.ascontiguousarray(b, dtype=np.float32)
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


@pytest.fixture
def rng():
    return np.random.default_rng(12)


@pytest.fixture
def cli():
    path = os.environ.get("LUMIS_CLI")
    if not path:
        pytest.skip("LUMIS_CLI (the lumis command line) is not set; run through CTest")
    return path


def unit_rows(rng, n, upper=False):
    """n random unit vectors (float32); in the upper hemisphere when asked."""
    v = rng.normal(size=(n, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    if upper:
        v[:, 2] = np.abs(v[:, 2])
    return v.astype(np.float32)
