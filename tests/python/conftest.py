"""Shared fixtures: golden values read from tests/golden/values.txt (also read by GoogleTest)."""
from __future__ import annotations

import signal
from pathlib import Path

import pytest

# A run started as a background job of a non-interactive shell (`bash .ci/run &`) inherits SIGINT
# ignored (POSIX), and Python then leaves it ignored, so a raised SIGINT does nothing. The
# interruption tests raise SIGINT and expect what a terminal's Ctrl-C gives (Python's
# KeyboardInterrupt, and the default disposition in the programs they start), so the tests run
# with Python's default handler whatever started them. (dipte itself leaves an ignored SIGINT
# ignored: that is its parent's choice.)
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

ROOT = Path(__file__).resolve().parents[2]


def _read_golden() -> dict[str, tuple[float, float]]:
    table = {}
    for line in (ROOT / "tests" / "golden" / "values.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name, value, tol = line.split()[:3]
        table[name] = (float(value), float(tol))
    return table


GOLDEN = _read_golden()


@pytest.fixture
def golden():
    """golden(name) -> (value, absolute tolerance)."""
    return GOLDEN.__getitem__


@pytest.fixture
def dipte_orbit():
    import dipte
    return dipte.Orbit.from_altitudes_km(700, 200)


@pytest.fixture(scope="session")
def default_quick_results():
    """report.compute(Config(), quick=True): the default quick report's numbers and figure data,
    computed once per test process (about 15 s of CPU), for the tests that only read them or
    render them again (an interrupted render). Read-only."""
    import dipte
    return dipte.report.compute(dipte.Config(), quick=True)


@pytest.fixture(scope="session")
def default_quick_report(tmp_path_factory, default_quick_results):
    """(Report, folder) of `dipte.analyze(Config(), quick=True)`, once per test process, for the
    test files that only read it (test_report.py, test_margin.py). analyze's compute stage is
    `default_quick_results` (the same call analyze makes, not repeated); its render and publish
    stages run here. Read-only: a test that changes or reruns a report makes its own."""
    import dipte
    out = tmp_path_factory.mktemp("default-quick-report")
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(dipte.report, "compute", lambda config, quick, quiet: default_quick_results)
        return dipte.analyze(dipte.Config(), out, quick=True), out
