"""lumis.study against `lumis study` with the same options (study.json equal in every field but
the timings), its arrays against the files, bad options (the command line's message, as a
ValueError), the released GIL, and Ctrl-C leaving a partial study that the same call resumes."""
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import lumis
from conftest import same_bits

TIMINGS = {"time_s", "samples_per_s", "efficiency"}

# A small study: two variants crossed with two samplers (zsobol renders every count on its
# own), 2 seeds, 1..8 spp against a 128-spp reference.
OPTIONS = dict(variants=["light: --strategy light", "mis: --strategy mis"],
               vary={"sampler": ["independent", "zsobol"]}, spp=(1, 8), seeds=2,
               reference_spp=128, resolution=(24, 16), threads=1)
ARGS = ["--variant", "light: --strategy light", "--variant", "mis: --strategy mis",
        "--vary", "sampler=independent,zsobol", "--spp", "1..8", "--seeds", "2",
        "--reference-spp", "128", "--resolution", "24x16", "--threads", "1"]


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def cli_study(cli, out, args):
    subprocess.run([cli, "study", "builtin:veach-mis", "-o", str(out), "-q", *args], check=True)
    return json.loads((out / "study.json").read_text())


def cli_error(cli, tmp_path, args):
    r = subprocess.run([cli, "study", "builtin:veach-mis", "-o", str(tmp_path / "cli"), "-q",
                        *args], capture_output=True, text=True)
    assert r.returncode == 2
    first = r.stderr.splitlines()[0]
    assert first.startswith("lumis: error: ")
    return first[len("lumis: error: "):]


def test_study_equals_the_command_line(cli, tmp_path):
    mine = lumis.study("veach-mis", output=tmp_path / "py", **OPTIONS)
    arrays = mine.pop("arrays")
    theirs = cli_study(cli, tmp_path / "cli", ARGS)
    assert not mine["partial"]
    assert [e["id"] for e in mine["estimators"]] == [e["id"] for e in theirs["estimators"]]
    assert without_timings(mine) == without_timings(theirs)
    assert json.loads((tmp_path / "py" / "study.json").read_text()) == mine
    # The arrays are the study's own files.
    assert set(arrays) == {"reference"} | {e["id"] for e in mine["estimators"]}
    assert same_bits(arrays["reference"],
                     lumis.read_image(str(tmp_path / "py" / mine["reference"]["exr"]))["image"])
    for e in mine["estimators"]:
        assert arrays[e["id"]].shape == (16, 24, 3)
        assert same_bits(arrays[e["id"]],
                         lumis.read_image(str(tmp_path / "py" / e["images"]["exr"]))["image"])


def test_study_arguments_as_the_command_line_spells_them(cli, tmp_path):
    mine = lumis.study("builtin:veach-mis", output=str(tmp_path / "py"), spp="4", seeds=1,
                       reference_spp=64, resolution="16x8", threads=1,
                       variants={"bsdf": "--strategy bsdf"}, vary=["max-depth=1,2"])
    theirs = cli_study(cli, tmp_path / "cli",
                       ["--spp", "4", "--seeds", "1", "--reference-spp", "64", "--resolution",
                        "16x8", "--threads", "1", "--variant", "bsdf: --strategy bsdf",
                        "--vary", "max-depth=1,2"])
    mine.pop("arrays")
    assert without_timings(mine) == without_timings(theirs)


@pytest.mark.parametrize("options,args", [
    (dict(spp=(3, 8)), ["--spp", "3..8"]),
    (dict(seeds=0), ["--seeds", "0"]),
    (dict(variants=["bsdf --strategy bsdf"]), ["--variant", "bsdf --strategy bsdf"]),
    (dict(variants=["x: --strategy nope"]), ["--variant", "x: --strategy nope"]),
    (dict(variants=["x: --spp 4"]), ["--variant", "x: --spp 4"]),
    (dict(vary={"no-such-option": [1, 2]}), ["--vary", "no-such-option=1,2"]),
    (dict(reference_spp=-1), ["--reference-spp", "-1"]),
])
def test_bad_options_raise_the_command_lines_message(cli, tmp_path, options, args):
    message = cli_error(cli, tmp_path, args)
    with pytest.raises(ValueError) as e:
        lumis.study("veach-mis", output=tmp_path / "py", **options)
    assert str(e.value) == message
    assert not (tmp_path / "py").exists()


def test_a_reference_of_the_wrong_size_is_a_value_error(tmp_path):
    lumis.write_image(str(tmp_path / "ref.exr"), np.zeros((4, 4, 3), np.float32))
    with pytest.raises(ValueError, match="ref.exr"):
        lumis.study("veach-mis", output=tmp_path / "py", reference=tmp_path / "ref.exr",
                    resolution=(8, 8), spp=1, seeds=1)


def test_the_gil_is_released_while_studying(tmp_path):
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    lumis.study("veach-mis", output=tmp_path, spp=4, seeds=1, reference_spp=256,
                resolution=(64, 32), threads=1)
    done.set()
    counter.join()
    assert ticks > 20


def test_ctrl_c_leaves_a_partial_study_that_resumes(tmp_path):
    options = dict(output=tmp_path, spp=(1, 64), seeds=4, reference_spp=64, resolution=(48, 32),
                   threads=1)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    partial = lumis.study("veach-mis", **options)
    timer.join()
    assert time.monotonic() - start < 30
    assert partial["partial"]
    assert json.loads((tmp_path / "study.json").read_text())["partial"]
    # Python's own handler is back: the next Ctrl-C is a KeyboardInterrupt.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)
    done = lumis.study("veach-mis", **options)
    assert not done["partial"]
    runs = {e["id"]: len(e["runs"]) for e in done["estimators"]}
    assert runs == {e["id"]: 4 * 7 for e in done["estimators"]}
