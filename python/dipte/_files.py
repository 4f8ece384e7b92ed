"""Atomic output files: written under a temporary name in the target's folder, then
renamed into place, so a reader never sees a half-written file (and an interrupted
write leaves none)."""
from __future__ import annotations

import contextlib
import math
import os
import tempfile
from pathlib import Path


@contextlib.contextmanager
def atomic_target(path):
    """Yields a temporary path beside `path`; on success it becomes `path` (mode 0644,
    like the C++ writer, since mkstemp makes 0600), on any exception it is removed."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix or ".tmp")
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def atomic_write_bytes(path, data: bytes) -> Path:
    """Writes `data` to `path` atomically (atomic_target); returns the path."""
    with atomic_target(path) as tmp:
        tmp.write_bytes(data)
    return Path(path)


def finite_or_none(node):
    """NaN and infinities as None (JSON null) through dicts, lists and tuples: JSON written
    by dipte (results.json, --json) is standard JSON, which has no NaN."""
    if isinstance(node, float):
        return node if math.isfinite(node) else None
    if isinstance(node, dict):
        return {k: finite_or_none(v) for k, v in node.items()}
    if isinstance(node, (list, tuple)):
        return [finite_or_none(v) for v in node]
    return node


def write_npz(path, arrays: dict) -> Path:
    """NumPy .npz of `arrays` into `path`, atomically."""
    import io

    import numpy as np
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return atomic_write_bytes(path, buffer.getvalue())


class NpzReader:
    """A .npz file that a dipte writer made, read back with every failure an InputError that
    names the file and the array: a file that is not an npz, a truncated or corrupted one, a
    missing array, one of the wrong kind or shape, JSON that does not parse. Never unpickles.
    Use as a context manager; `source` is a path or a binary file object."""

    def __init__(self, source, what: str):
        self.name = str(getattr(source, "name", source))
        self.what = what
        self._source = source

    def __enter__(self):
        import numpy as np
        try:
            self._z = np.load(self._source, allow_pickle=False)
        except Exception as exc:  # whatever np.load raises on a bad file: OSError, ValueError, EOFError, ...
            raise self._error(f"cannot be read as a .npz file ({type(exc).__name__}: {exc})") from None
        if not hasattr(self._z, "files"):
            self._z = None
            raise self._error("holds one array, not the arrays of a .npz file")
        return self

    def __exit__(self, *exc):
        if self._z is not None:
            self._z.close()
        return False

    def _error(self, text: str):
        from . import _core
        return _core.InputError(f"{self.what} file '{self.name}' {text}")

    def array(self, key: str, kinds: str, ndim: int | None = None, shape: tuple | None = None,
              missing: str | None = None):
        """The array `key`, of a dtype kind in `kinds` (NumPy's: 'f' float, 'i' signed,
        'u' unsigned, 'b' bool, 'U' text), with `ndim` dimensions or exactly `shape`;
        `missing`: why the array may be absent, said when it is."""
        if key not in self._z.files:
            raise self._error(f"has no array '{key}' ({missing or 'not a file dipte wrote?'})")
        try:
            a = self._z[key]
        except Exception as exc:  # a corrupted member: zlib, zipfile, format errors
            raise self._error(f"has an unreadable array '{key}' ({type(exc).__name__}: {exc})") from None
        if not hasattr(a, "dtype"):  # a member that is not a .npy array comes back as bytes
            raise self._error(f"has a member '{key}' that is not an array")
        if a.dtype.kind not in kinds:
            raise self._error(f"has array '{key}' of dtype {a.dtype}, expected kind {kinds!r}")
        if ndim is not None and a.ndim != ndim:
            raise self._error(f"has array '{key}' of {a.ndim} dimensions, expected {ndim}")
        if shape is not None and a.shape != tuple(shape):
            raise self._error(f"has array '{key}' of shape {a.shape}, expected {tuple(shape)}")
        return a

    def text(self, key: str) -> str:
        return str(self.array(key, "U", ndim=0))

    def json(self, key: str, kind=dict):
        """The JSON text array `key`, parsed; it must be a `kind` (dict or list)."""
        import json
        try:
            value = json.loads(self.text(key))
        except ValueError as exc:
            raise self._error(f"has array '{key}' that is not JSON ({exc})") from None
        if not isinstance(value, kind):
            raise self._error(f"has array '{key}' holding a {type(value).__name__}, expected a {kind.__name__}")
        return value
