"""The Python module's overhead, measured in one run (issue 12, "Speed"):
  - a warp and a BSDF sample over 10^6 inputs from Python against the same C++ loop
    (lumis._reference.time_*: the loop over a std::vector, its output allocated inside);
  - a render from Python against `lumis render` with the same options (the render time each
    reports, and the wall time of the whole call or process).
Each figure is the best of REPEATS runs, alternated, so that load on the machine hits both.
Usage: PYTHONPATH=build/python /usr/bin/python3 python/bench_python.py build/lumis"""
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

import lumis
from lumis import _reference

N = 1_000_000
REPEATS = 5


def best(f, repeats=REPEATS):
    return min(f() for _ in range(repeats))


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def kernels():
    rng = np.random.default_rng(1)
    u = rng.random((N, 2), dtype=np.float32)
    python = best(lambda: timed(lambda: lumis.warp.sample_cosine_hemisphere(u)))
    cpp = best(lambda: _reference.time_cosine_hemisphere(u))
    print(f"sample_cosine_hemisphere x 1e6: Python {python * 1e3:.1f} ms, C++ loop "
          f"{cpp * 1e3:.1f} ms, ratio {python / cpp:.2f}")
    bsdf = lumis.bsdf("conductor", roughness=0.2)
    wo = rng.normal(size=(N, 3))
    wo[:, 2] = np.abs(wo[:, 2])
    wo = (wo / np.linalg.norm(wo, axis=1, keepdims=True)).astype(np.float32)
    u_lobe = rng.random(N, dtype=np.float32)
    python = best(lambda: timed(lambda: bsdf.sample(wo, u_lobe, u)))
    cpp = best(lambda: _reference.time_bsdf_sample(bsdf, wo, u_lobe, u))
    print(f"conductor(roughness 0.2).sample x 1e6: Python {python * 1e3:.1f} ms, C++ loop "
          f"{cpp * 1e3:.1f} ms, ratio {python / cpp:.2f}")


OPTIONS = dict(spp=64, resolution=(128, 128), max_depth=5, threads=1)
ARGS = ["--spp", "64", "--resolution", "128x128", "--max-depth", "5", "--threads", "1"]


def render(cli):
    out = tempfile.NamedTemporaryFile(suffix=".exr").name
    py_render, py_wall, cli_render, cli_wall = [], [], [], []
    for _ in range(REPEATS):
        start = time.perf_counter()
        r = lumis.render("cornell-box", **OPTIONS)
        py_wall.append(time.perf_counter() - start)
        py_render.append(r["seconds"])
        start = time.perf_counter()
        p = subprocess.run([cli, "render", "builtin:cornell-box", "-o", out, "--technique-layers",
                            *ARGS], check=True, capture_output=True, text=True)
        cli_wall.append(time.perf_counter() - start)
        cli_render.append(float(re.search(r"^([0-9.]+) s,", p.stderr, re.M).group(1)))
    print(f"render cornell-box 128x128, 64 spp, depth 5, 1 thread: render time Python "
          f"{min(py_render):.2f} s, CLI {min(cli_render):.2f} s, ratio "
          f"{min(py_render) / min(cli_render):.3f}; wall time (the CLI's with start-up and its "
          f"EXR) Python {min(py_wall):.2f} s, CLI {min(cli_wall):.2f} s, ratio "
          f"{min(py_wall) / min(cli_wall):.3f}")


if __name__ == "__main__":
    kernels()
    render(sys.argv[1] if len(sys.argv) > 1 else "build/lumis")
