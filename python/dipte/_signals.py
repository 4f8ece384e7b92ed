"""SIGINT and SIGTERM while the `dipte` console script is still importing dipte (numpy, the
engine, matplotlib: a second or more on a loaded machine), before cli.main installs its own
handlers: the process ends with 130 or 143 and one line, as a signal later does (docs/cli.md,
"Exit codes"), instead of a KeyboardInterrupt traceback or a silent death by SIGTERM. Nothing
has been computed or written then, so nothing needs cleaning up.

Installed by dipte/__init__.py first thing, and only when the process is the console script
(its __main__ is the `dipte` launcher) on the main thread: `import dipte` in a program or a
test leaves its handlers alone. cli.main takes the handlers back (end_of_import)."""
from __future__ import annotations

import os
import signal
import sys
import threading

_WORDS = {signal.SIGINT: (130, "interrupted"), signal.SIGTERM: (143, "terminated")}


def _stop(signum, frame):  # noqa: ARG001 (a signal handler's signature)
    code, word = _WORDS[signum]
    try:
        os.write(2, f"dipte: {word} while starting; nothing written\n".encode())
    finally:
        os._exit(code)  # mid-import: no interpreter state worth unwinding, no file to remove


def _is_console_script() -> bool:
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None) or ""
    return os.path.basename(path) == "dipte" and threading.current_thread() is threading.main_thread()


def install_while_importing() -> bool:
    """Installs _stop for SIGINT and SIGTERM if the process is the console script and they are
    still the interpreter's defaults; whether it did."""
    if not _is_console_script():
        return False
    if signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        return False
    if signal.getsignal(signal.SIGTERM) not in (signal.SIG_DFL, None):
        return False
    signal.signal(signal.SIGINT, _stop)
    signal.signal(signal.SIGTERM, _stop)
    return True


def end_of_import() -> None:
    """The interpreter's SIGINT handler (KeyboardInterrupt) and SIGTERM's default back, where
    install_while_importing set them; cli.main then installs its own for SIGTERM."""
    if threading.current_thread() is not threading.main_thread():
        return
    if signal.getsignal(signal.SIGINT) is _stop:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if signal.getsignal(signal.SIGTERM) is _stop:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
