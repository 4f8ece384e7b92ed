"""libFuzzer target (atheris) for the Python readers of dipte's .npz files: Chart.load_npz
(also the files dipte_sweep writes), AeroDatabase.load_npz and UqResult.load_npz. Any bytes
must give a result or a dipte.InputError: never another exception, a crash or a hang.
Seeds: tests/fuzz/corpus/npz (a chart, a database and a probability run). Run by
scripts/test_sanitizers.sh for a bounded time; longer runs: README, "Sanitizers and fuzzing"."""
import io
import sys
import warnings

import atheris

with atheris.instrument_imports(include=["dipte", "numpy.lib", "zipfile", "json"]):
    import dipte
    from dipte import aero, uq

READERS = (dipte.Chart.load_npz, aero.AeroDatabase.load_npz, uq.UqResult.load_npz)


def test_one_input(data: bytes) -> None:
    for read in READERS:
        try:
            read(io.BytesIO(data))
        except dipte.InputError:
            pass


if __name__ == "__main__":
    warnings.simplefilter("error")  # a warning (e.g. a lossy cast) is a finding too
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
