"""dipte's exceptions and warnings (the engine's, raised from C++ and Python alike).

``Error`` is the base of every dipte error: ``InputError`` for bad input (the message names
the value, where it came from and what was expected), ``SolverError`` when an integration or
a root search fails, ``ConvergenceError`` when an iteration does not converge and
``Cancelled`` when a progress callback stopped a computation. ``UntrustedEstimateWarning``
is warned when the fast path's error estimate is not trusted.
"""
from ._core import Cancelled, ConvergenceError, Error, InputError, SolverError, UntrustedEstimateWarning

__all__ = ["Error", "InputError", "SolverError", "ConvergenceError", "Cancelled", "UntrustedEstimateWarning"]
