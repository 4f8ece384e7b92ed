"""A chart of 10^8 cells written to Zarr by `dipte sweep --zarr` in a child process, with its
peak resident memory under 1 GB (the chart's arrays alone are 2.4 GiB), read back with zarr
and with dipte, and spot-checked against the engine's own one-call chart.

The choices, so that 10^8 cells take about 64 CPU-s (measured; under a minute on two free
cores, several under other jobs' load):
- the cells need not be the default model's: the check is of the chunked writing and its
  memory, which do not depend on the grid. The `fit` source (elliptic-basis fit: smooth
  coefficients, no profile breakpoints, so no steps forced at every profile node; 64 samples
  per orbit, which makes each task's fit cheap) with theta = 100 rad and min_steps = 4 gives
  5 steps per period and about 0.6 CPU-us per cell, against about 20 on the default fast
  path (3216 steps per period), where 10^8 cells would take 2,000 CPU-s. No error estimate
  (its two coarser tables would add work and nothing to check);
- axes C_ma [-10, 0] x sigma [-0.9, 0.9]: every Hill class but `boundary` occurs on this grid
  (stable about 2 %), so the class counts check something;
- chunks of 2^20 cells (97 tasks of 104 rows): each task pays a fixed cost per pass (the
  fit, the grid design: about 50 ms), 2 x 97 x 50 ms here against 2 x 385 x 50 ms with the
  default 2^18; the memory in flight is still one chunk of results (26 MiB) at a time.
Resuming an interrupted store without recomputing its complete chunks is checked on small
charts in test_distributed.py (test_zarr_chart_read_back_and_resumed, counted through the
API, and test_cli_interrupted_zarr_resumes, SIGINT/SIGTERM to this same command)."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from dipte import _core, distributed
from dipte.chart import CLASS_NAMES, FIELDS

import zarr  # noqa: E402  (in the test environment: missing, the run fails)

N = 10_000  # cells per axis: N x N = 10^8
CHUNK = 1 << 20
SETS = ['model.source="fit"', "model.fit_samples=64", "sweep.theta=100.0", "sweep.min_steps=4",
        "sweep.error_estimate=false",
        f'sweep.axes=[{{name="cma",start=-10,stop=0,num={N}}},{{name="sigma",start=-0.9,stop=0.9,num={N}}}]']
PEAK_LIMIT = 10 ** 9  # bytes: "under 1 GB"


def _config():
    config = _core.Config()
    for s in SETS:
        config = config.override(s)
    return config


@pytest.fixture
def store(tmp_path):
    """The store's path; the store (about 0.5 GB) is removed after the test, not left to
    pytest's kept temporary folders."""
    path = tmp_path / "big.zarr"
    yield path
    shutil.rmtree(path, ignore_errors=True)


def test_chart_of_1e8_cells_to_zarr_in_bounded_memory(tmp_path, store):
    cmd = [sys.executable, "-m", "dipte.cli", "sweep", "--quiet", "--json", "--zarr", str(store),
           "--chunk", str(CHUNK), *[a for s in SETS for a in ("--set", s)]]
    with open(tmp_path / "out.json", "w") as out, open(tmp_path / "err.txt", "w") as err:
        child = subprocess.Popen(cmd, stdout=out, stderr=err)
        # wait4: this child's own resource use (RUSAGE_CHILDREN would be the largest of every
        # child this pytest process has waited for, e.g. an earlier `dipte analyze`).
        _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    assert child.returncode == 0, (tmp_path / "err.txt").read_text()
    peak = usage.ru_maxrss * 1024  # Linux: kB
    cells = N * N
    assert peak < PEAK_LIMIT, f"peak resident memory {peak / 2**20:.0f} MiB for {cells} cells"
    summary = json.loads((tmp_path / "out.json").read_text())
    assert summary["cells"]["value"] == cells and summary["written"] == [str(store)]

    # zarr alone reads the store: shapes, chunks, every chunk recorded complete.
    group = zarr.open_group(str(store), mode="r")
    chunks = distributed.chunk_shape((N, N), CHUNK)
    for k in FIELDS:
        assert group[k].shape == (N, N) and group[k].chunks == chunks, k
    assert group["chunk_done"][...].all() and group.attrs["complete"] is True
    cma, sigma = group["axis_cma"][...], group["axis_sigma"][...]
    reference_axes = [np.array(a.values) for a in (_core.linear_axis("cma", -10, 0, N),
                                                   _core.linear_axis("sigma", -0.9, 0.9, N))]
    np.testing.assert_array_equal(cma, reference_axes[0])
    np.testing.assert_array_equal(sigma, reference_axes[1])

    # The class shares dipte reported (counted from the store chunk by chunk) are those of the
    # stored classes, counted here by zarr a row block at a time (the whole array would be
    # 100 MB; read in blocks to keep this process small too).
    counts = np.zeros(4, dtype=np.int64)
    for start in range(0, N, 1000):
        counts += np.bincount(group["hill_class"][start:start + 1000].ravel().astype(np.int64), minlength=4)[:4]
    assert counts.sum() == cells
    for k, name in enumerate(CLASS_NAMES):
        assert summary["fractions"][name]["value"] == counts[k] / cells, name
    assert 0 < counts[CLASS_NAMES.index("stable")] < cells  # the counts check something

    # Spot checks against one engine call on a small chart of some rows and columns, the axes'
    # ends among them. Bit for bit: a cell's result depends on its group's step grid, designed
    # from the largest |weight| over the group (here the whole chart, one orbit); the hill
    # weights are linear in C_ma and in sigma (aerodynamic stiffness, gravity gradient), so
    # their largest magnitudes over the chart lie at its corners, which the small chart holds.
    rows = np.array([0, 1, 2345, 5000, 7777, N - 2, N - 1])
    cols = np.array([0, 3, 1234, 4999, 8888, N - 1])
    spec = _core.chart_spec(_config())
    spec.axes = [_core.SweepAxis("cma", list(cma[rows])), _core.SweepAxis("sigma", list(sigma[cols]))]
    small = _core.sweep_dipte(spec)
    for k in FIELDS:
        np.testing.assert_array_equal(group[k].get_orthogonal_selection((rows, cols)), small[k], err_msg=k)

    # dipte reads the store back: a block of it as a Chart (load_zarr(block=): the chunks the
    # block touches, not the 2.4 GiB of the whole chart), the same cells.
    part = distributed.load_zarr(store, block=(rows, cols))
    np.testing.assert_array_equal(part.axes["cma"], cma[rows])
    np.testing.assert_array_equal(part.axes["sigma"], sigma[cols])
    for k in FIELDS:
        np.testing.assert_array_equal(getattr(part, k), small[k], err_msg=k)
    assert part.steps_per_period == small["steps_per_period"]
    print(f"{cells} cells to Zarr: peak resident memory {peak / 2**20:.0f} MiB, CPU "
          f"{usage.ru_utime + usage.ru_stime:.0f} s, {summary['seconds']['value']:.0f} s in the run")
