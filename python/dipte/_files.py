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
