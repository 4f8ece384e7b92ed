"""Output files and the .npz reader (docs/charts.md, "Output files").

Outputs are written under a temporary name in the target's folder, then renamed into
place, so a reader never sees a half-written file (and an interrupted write leaves none).
Only a regular file is ever replaced: an existing target that is a device, a FIFO, a socket
or a folder is refused before anything is written, naming the path. Every failure to
write names the path and what failed."""
from __future__ import annotations

import contextlib
import errno
import math
import os
import stat
import tempfile
from pathlib import Path

from ._core import InputError

#: What a non-regular file is, by its stat type, for the messages.
_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket"))


def _error(text: str):
    return InputError(text)


def os_reason(exc: OSError) -> str:
    """'No space left on device (ENOSPC)': the reason of an OSError, with its errno name."""
    name = errno.errorcode.get(exc.errno or 0)
    reason = exc.strerror or str(exc)
    return f"{reason} ({name})" if name else reason


def non_regular_kind(path) -> str | None:
    """What `path` is when it exists (symbolic links followed) and is not a regular file:
    'a character device', 'a FIFO (named pipe)', ...; None for a regular file or no file."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return None
    if stat.S_ISREG(mode):
        return None
    return next((kind for test, kind in _KINDS if test(mode)), "not a regular file")


def check_output(path, option: str | None = None) -> None:
    """InputError unless `path` may be replaced by an output: no file there, or a regular
    file (a symbolic link to one is replaced by the file). A device (/dev/null, /dev/stdout),
    a FIFO, a socket or a folder is refused: dipte never writes into one nor replaces it."""
    kind = non_regular_kind(path)
    if kind is not None:
        what = f"{option} '{path}'" if option else f"output '{path}'"
        raise _error(f"{what} is {kind}, not a regular file: dipte writes outputs only as regular files "
                     "(it never replaces nor writes into a device, FIFO, socket or folder); name a file")


def make_folder(folder, what: str) -> None:
    """Creates `folder` and its parents; InputError naming the folder and `what` it is for
    (a file in the way, a dangling symbolic link, a read-only file system)."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        blocker = next((p for p in [folder, *folder.parents] if os.path.lexists(p) and not p.is_dir()), None)
        why = os_reason(exc)
        if blocker is not None:
            why = (f"'{blocker}' is a symbolic link to a missing target" if os.path.islink(blocker)
                   else f"'{blocker}' is not a folder")
        raise _error(f"cannot create folder '{folder}' for {what}: {why}") from None


@contextlib.contextmanager
def atomic_target(path):
    """Yields a temporary path beside `path`; on success it becomes `path` (mode 0644,
    like the C++ writer, since mkstemp makes 0600), on any exception it is removed. An
    OSError on the way (no space, file too large, read-only) becomes an InputError naming
    `path`; a non-regular `path` is refused first (check_output)."""
    path = Path(path)
    check_output(path)
    make_folder(path.parent, f"output '{path}'")
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix or ".tmp")
        os.close(fd)
    except OSError as exc:
        raise _error(f"cannot write '{path}': cannot create a temporary file in '{path.parent}': "
                     f"{os_reason(exc)}") from None
    try:
        try:
            yield Path(tmp)
            os.chmod(tmp, 0o644)
            check_output(path)  # it may have appeared meanwhile: still never replace a device
            os.replace(tmp, path)
        except OSError as exc:
            raise _error(f"cannot write '{path}': {os_reason(exc)}") from None
    except BaseException:
        with contextlib.suppress(OSError):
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


#: Decompressed bytes an .npz may hold: NPZ_FLOOR_BYTES plus NPZ_MAX_RATIO times its size on
#: disk, from the zip headers, before any array is read. dipte's writers store arrays
#: uncompressed (a file decompresses to its own size); numpy.savez_compressed shrinks a
#: chart a few times at most (its float arrays barely compress); a "zip bomb" (a few MiB
#: that inflate to GiB) is refused instead of filling memory.
NPZ_MAX_RATIO = 16
NPZ_FLOOR_BYTES = 64 << 20

#: Deepest nesting of lists and objects in a JSON text of an .npz (the inputs and summaries
#: dipte writes nest 3 deep); deeper is refused, never a RecursionError.
JSON_MAX_DEPTH = 32


def json_depth(text: str) -> int:
    """The deepest nesting of [ and { in JSON `text`, outside strings (without recursion)."""
    depth = deepest = 0
    in_string = escaped = False
    for c in text:
        if in_string:
            if escaped:
                escaped = False
            elif c == "\\":
                escaped = True
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
        elif c in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif c in "]}":
            depth -= 1
    return deepest


class NpzReader:
    """A .npz file that a dipte writer made, read back with every failure an InputError that
    names the file and the array: a file that is not an npz, a truncated or corrupted one, one
    that decompresses to more than NPZ_FLOOR_BYTES + NPZ_MAX_RATIO times its size, a missing
    array, one of the wrong kind or shape or whose header disagrees with its bytes, JSON that
    does not parse or nests too deep. Never unpickles. Use as a context manager; `source` is a
    path or a binary file object."""

    def __init__(self, source, what: str):
        self.name = str(getattr(source, "name", source))
        self.what = what
        self._source = source
        self._z = None

    def __enter__(self):
        import numpy as np
        self._check_size()
        try:
            self._z = np.load(self._source, allow_pickle=False)
        except Exception as exc:  # whatever np.load raises on a bad file: OSError, ValueError, EOFError, ...
            raise self.error(f"cannot be read as a .npz file ({type(exc).__name__}: {exc})") from None
        if not hasattr(self._z, "files"):
            self._z = None
            raise self.error("holds one array, not the arrays of a .npz file")
        return self

    def _check_size(self) -> None:
        """The decompressed size from the zip headers against the limit (nothing inflated)."""
        try:
            size, inflated = self._sizes()
        except Exception as exc:  # an unreadable file or zip directory
            raise self.error(f"cannot be read as a .npz file ({type(exc).__name__}: {exc})") from None
        limit = NPZ_FLOOR_BYTES + NPZ_MAX_RATIO * size
        if inflated > limit:
            raise self.error(f"would decompress to {inflated} bytes from {size}, more than the {limit} allowed "
                              f"({NPZ_FLOOR_BYTES >> 20} MiB + {NPZ_MAX_RATIO} x its size; docs/charts.md): "
                              "refused before reading")

    def _sizes(self) -> tuple:
        """(bytes on disk, bytes the zip headers say its members decompress to); a file that is
        no zip archive counts as its own size (np.load then says what it is)."""
        import zipfile
        source = self._source
        if hasattr(source, "seek"):
            start = source.tell()
            size = source.seek(0, os.SEEK_END) - start
            source.seek(start)
        else:
            size = os.stat(source).st_size
        try:
            if not zipfile.is_zipfile(source):
                return size, size
            if hasattr(source, "seek"):
                source.seek(start)
            with zipfile.ZipFile(source) as z:
                return size, sum(info.file_size for info in z.infolist())
        finally:
            if hasattr(source, "seek"):
                source.seek(start)

    def __exit__(self, *exc):
        if self._z is not None:
            self._z.close()
        return False

    def error(self, text: str):
        """An InputError naming this file (what it is and its name) and `text`."""
        return _error(f"{self.what} file '{self.name}' {text}")

    def _check_header(self, key: str) -> None:
        """The .npy header of member `key` against the member's size: a header that declares
        more (or fewer) bytes than the member holds is refused before anything is allocated."""
        import numpy as np
        zf = self._z.zip
        info = zf.getinfo(f"{key}.npy")
        try:
            with zf.open(info) as f:
                version = np.lib.format.read_magic(f)
                reader = {(1, 0): np.lib.format.read_array_header_1_0,
                          (2, 0): np.lib.format.read_array_header_2_0}.get(version)
                if reader is None:
                    raise ValueError(f"unsupported .npy format version {version}")
                shape, _, dtype = reader(f)
                header = f.tell()
        except Exception as exc:  # a bad magic, header or member
            raise self.error(f"has an unreadable array '{key}' ({type(exc).__name__}: {exc})") from None
        if dtype.hasobject:
            raise self.error(f"has array '{key}' of Python objects (dtype {dtype}); dipte never writes those")
        nbytes = math.prod(shape) * dtype.itemsize
        if header + nbytes != info.file_size:
            raise self.error(f"has array '{key}' whose header declares shape {shape} of {dtype} ({nbytes} bytes) "
                              f"but holds {info.file_size - header} bytes")

    def has(self, key: str) -> bool:
        """Whether the file holds a member `key` (an optional array)."""
        return key in self._z.files

    def array(self, key: str, kinds: str, ndim: int | None = None, shape: tuple | None = None,
              missing: str | None = None, itemsize: int | None = None):
        """The array `key`, of a dtype kind in `kinds` (NumPy's: 'f' float, 'i' signed,
        'u' unsigned, 'b' bool, 'U' text) and, when given, `itemsize` bytes per item, with
        `ndim` dimensions or exactly `shape`; `missing`: why the array may be absent, said
        when it is."""
        if key not in self._z.files:
            raise self.error(f"has no array '{key}' ({missing or 'not a file dipte wrote?'})")
        if f"{key}.npy" not in self._z.zip.namelist():  # np.load hands such a member back as bytes
            raise self.error(f"has a member '{key}' that is not an array")
        self._check_header(key)
        try:
            a = self._z[key]
        except Exception as exc:  # a corrupted member: zlib, zipfile, format errors
            raise self.error(f"has an unreadable array '{key}' ({type(exc).__name__}: {exc})") from None
        if a.dtype.kind not in kinds or (itemsize is not None and a.dtype.itemsize != itemsize):
            expected = f"kind {kinds!r}" + (f" of {itemsize} bytes" if itemsize is not None else "")
            raise self.error(f"has array '{key}' of dtype {a.dtype}, expected {expected}")
        if ndim is not None and a.ndim != ndim:
            raise self.error(f"has array '{key}' of {a.ndim} dimensions, expected {ndim}")
        if shape is not None and a.shape != tuple(shape):
            raise self.error(f"has array '{key}' of shape {a.shape}, expected {tuple(shape)}")
        return a

    def values(self, key: str, a, allowed) -> None:
        """InputError unless every value of array `a` (read as `key`) is one of `allowed`."""
        import numpy as np
        bad = a[~np.isin(a, list(allowed))]
        if bad.size:
            raise self.error(f"has array '{key}' holding {bad.ravel()[0].item()!r}, expected one of "
                              f"{', '.join(map(str, allowed))} (docs/charts.md)")

    def finite(self, key: str, a) -> None:
        """InputError unless every value of array `a` (read as `key`) is finite."""
        import numpy as np
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            raise self.error(f"has array '{key}' holding {a.ravel()[bad[0]].item()!r} at index {bad[0]}, expected "
                              "finite numbers")

    def text(self, key: str) -> str:
        return str(self.array(key, "U", ndim=0))

    def json(self, key: str, kind=dict):
        """The JSON text array `key`, parsed; it must be a `kind` (dict or list) nested at most
        JSON_MAX_DEPTH deep."""
        import json
        text = self.text(key)
        depth = json_depth(text)
        if depth > JSON_MAX_DEPTH:
            raise self.error(f"has array '{key}' whose JSON nests {depth} deep, more than the "
                              f"{JSON_MAX_DEPTH} allowed")
        try:
            value = json.loads(text)
        except (ValueError, RecursionError) as exc:
            raise self.error(f"has array '{key}' that is not JSON ({exc})") from None
        if not isinstance(value, kind):
            raise self.error(f"has array '{key}' holding a {type(value).__name__}, expected a {kind.__name__}")
        return value
