"""Introspection of the compiled module, as a Jupyter user meets it (docs/contributing.md,
"Signatures and reprs"): every public class of dipte._core and dipte._core.aero has a short
repr of its own (not '<... object at 0x...>'), and inspect.signature works for every function,
method, static method and __init__ that is not overloaded, with the parameter names, order,
kinds and defaults of the committed stubs (python/dipte/_core/*.pyi) for the same callable.
The instances are test_pickle.py's examples."""
from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pytest

from dipte import _core
from dipte._core import aero as _aero

from test_pickle import EXAMPLES, NO_INSTANCES, REFUSING, UNPICKLABLE, public_classes

ROOT = Path(__file__).resolve().parents[2]
STUBS = ROOT / "python" / "dipte" / "_core"
MODULES = {"dipte._core": (_core, STUBS / "__init__.pyi"), "dipte._core.aero": (_aero, STUBS / "aero.pyi")}
MAX_REPR = 300  # characters

# Classes with no instance to print: the abstract bases (no constructor, never returned bare).
ABSTRACT = {"dipte._core.PeriodicSystem", "dipte._core.AffineSystem", "dipte._core.CoefficientSource"}
# Reprs longer than MAX_REPR by design, and why.
LONG_REPRS = {"dipte._core.ModelSpec": "every registry parameter and option, the model's full input "
                                       "(test_repr.py checks them)"}


# --- the checks (each returns what is wrong, "" when nothing is) ---------------------------

def repr_problem(obj) -> str:
    text = repr(obj)
    if "object at 0x" in text:
        return f"the default repr {text!r}"
    if len(text) >= MAX_REPR:
        return f"a repr of {len(text)} characters (at most {MAX_REPR - 1}): {text[:80]!r}..."
    return ""


def stub_parameters(node: ast.FunctionDef) -> list[tuple[str, str, object]]:
    """(name, kind, default) of a stub's def: kind as inspect.Parameter's, default the literal,
    ... for `= ...`, inspect.Parameter.empty without one."""
    a = node.args
    positional = a.posonlyargs + a.args
    defaults = [inspect.Parameter.empty] * (len(positional) - len(a.defaults)) + list(a.defaults)
    out = [(p.arg, "POSITIONAL_ONLY" if i < len(a.posonlyargs) else "POSITIONAL_OR_KEYWORD", d)
           for i, (p, d) in enumerate(zip(positional, defaults))]
    if a.vararg:
        out.append((a.vararg.arg, "VAR_POSITIONAL", inspect.Parameter.empty))
    out += [(p.arg, "KEYWORD_ONLY", inspect.Parameter.empty if d is None else d)
            for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        out.append((a.kwarg.arg, "VAR_KEYWORD", inspect.Parameter.empty))
    return [(n, k, d if d is inspect.Parameter.empty else ast.literal_eval(d)) for n, k, d in out]


def signature_problem(function, stub: list[tuple[str, str, object]]) -> str:
    try:
        signature = inspect.signature(function)
    except (ValueError, TypeError) as e:
        return f"no signature ({e})"
    got = [(p.name, p.kind.name, p.default) for p in signature.parameters.values()]
    # pybind11-stubgen writes pybind11's `(self, /)` (__getstate__) as `(self)`: positional-only
    # counts as positional here.
    def kinds(params):
        return [(n, "POSITIONAL_OR_KEYWORD" if k == "POSITIONAL_ONLY" else k) for n, k, _ in params]
    if kinds(got) != kinds(stub):
        return f"parameters {got} where the stub has {stub}"
    for (name, _, default), (_, _, expected) in zip(got, stub):
        if not (default == expected or (default is expected)):
            return f"{name}: default {default!r} where the stub has {expected!r}"
    return ""


# --- the stubs and the module's functions --------------------------------------------------

def stub_functions() -> dict[str, ast.FunctionDef | None]:
    """{qualified name: the stub's def}, None for an overloaded one (@typing.overload)."""
    out: dict[str, ast.FunctionDef | None] = {}

    def walk(body, prefix):
        for node in body:
            if isinstance(node, ast.ClassDef):
                walk(node.body, f"{prefix}{node.name}.")
            elif isinstance(node, ast.FunctionDef):
                decorators = {ast.unparse(d) for d in node.decorator_list}
                if decorators & {"property"} or any(d.endswith((".setter", ".deleter")) for d in decorators):
                    continue  # a property's getter or setter
                key = prefix + node.name
                out[key] = None if ("typing.overload" in decorators or key in out) else node
    for module, (_, path) in MODULES.items():
        walk(ast.parse(path.read_text()).body, module + ".")
    return out


def module_functions() -> dict[str, object]:
    """{qualified name: callable} of every pybind11 function of both modules and their classes
    (methods as their classes give them, static methods included, properties not)."""
    out = {}

    def walk(scope, prefix, module):
        for name, value in vars(scope).items():
            if inspect.isclass(value) and value.__module__ == module and value.__name__ == name:
                walk(value, f"{prefix}{name}.", module)
                continue
            if name.startswith("_") and not name.endswith("__"):
                continue  # private (pybind11's _pybind11_conduit_v1_): not in the stubs
            function = value.__func__ if isinstance(value, staticmethod) else getattr(scope, name, None)
            if type(function).__name__ in {"builtin_function_or_method", "instancemethod"}:
                out[prefix + name] = function
    for module, (obj, _) in MODULES.items():
        walk(obj, module + ".", module)
    return out


STUB_FUNCTIONS = stub_functions()
FUNCTIONS = module_functions()
SINGLE = sorted(name for name in FUNCTIONS if STUB_FUNCTIONS.get(name) is not None)


# --- reprs ---------------------------------------------------------------------------------

def core_classes() -> list[str]:
    return sorted(name for name in public_classes() if name.startswith("dipte._core."))


def instance(name: str):
    return (EXAMPLES.get(name) or REFUSING[name])()


def test_every_core_class_has_an_instance_to_print():
    without = set(core_classes()) - set(EXAMPLES) - set(REFUSING) - set(NO_INSTANCES) - ABSTRACT
    assert without == set(), "add an instance builder to test_pickle.py's EXAMPLES (or REFUSING)"
    assert ABSTRACT <= set(UNPICKLABLE)


@pytest.mark.parametrize("name", [n for n in core_classes() if n in EXAMPLES or n in REFUSING])
def test_repr_is_short_and_not_the_default(name):
    problem = repr_problem(instance(name))
    if name in LONG_REPRS:
        assert problem.startswith("a repr of"), "a listed long repr is short now: drop it from LONG_REPRS"
    else:
        assert problem == ""


# --- signatures ----------------------------------------------------------------------------

def test_every_function_has_a_stub():
    assert set(FUNCTIONS) - set(STUB_FUNCTIONS) == set()
    assert len(SINGLE) > 300  # most are not overloaded


@pytest.mark.parametrize("name", SINGLE)
def test_signature_matches_the_stub(name):
    assert signature_problem(FUNCTIONS[name], stub_parameters(STUB_FUNCTIONS[name])) == ""


def test_signatures_have_no_generated_names():
    generated = [n for n in SINGLE if any(p.startswith("arg") and p[3:].isdigit()
                                          for p in inspect.signature(FUNCTIONS[n]).parameters)]
    assert generated == []


def test_examples_read_as_documented():
    """The forms docs/contributing.md describes: literal defaults as themselves, an object default
    (a struct, a list of them) as ..., keyword-only marks kept, bound methods without self,
    overloads as (*args, **kwargs), the typed docstring unchanged."""
    assert str(inspect.signature(_core.ModelSpec.__init__)).startswith("(self, apogee_km=700.0")
    assert "options=Ellipsis" in str(inspect.signature(_core.floquet_cvode))
    assert "boundary_tolerance=1e-08" in str(inspect.signature(_core.floquet_cvode))
    assert str(inspect.signature(_core.Orbit.from_altitudes_km(700, 200).state)) == "(t)"
    assert str(inspect.signature(_core.ModelSpec.with_values)) == "(self, **kwargs)"
    assert _core.Orbit.state.__doc__.startswith("state(self: dipte._core.Orbit, t: ")
    overloaded = [n for n, stub in STUB_FUNCTIONS.items() if stub is None and n in FUNCTIONS]
    for name in overloaded:
        assert str(inspect.signature(FUNCTIONS[name])) == "(*args, **kwargs)", name
        assert FUNCTIONS[name].__doc__.splitlines()[1] == "Overloaded function.", name


# --- each check can fail ---------------------------------------------------------------------

def test_the_checks_catch_what_they_are_for():
    class Plain:
        pass

    class Long:
        def __repr__(self):
            return "Long(" + "x" * MAX_REPR + ")"
    assert "default repr" in repr_problem(Plain())
    assert "characters" in repr_problem(Long())
    assert repr_problem(_core.Orbit.from_altitudes_km(700, 200)) == ""

    stub = stub_parameters(ast.parse("def f(self, t: float, n: int = 3, *, tol: float = ...) -> None: ...").body[0])
    assert stub == [("self", "POSITIONAL_OR_KEYWORD", inspect.Parameter.empty),
                    ("t", "POSITIONAL_OR_KEYWORD", inspect.Parameter.empty),
                    ("n", "POSITIONAL_OR_KEYWORD", 3), ("tol", "KEYWORD_ONLY", ...)]
    assert signature_problem(lambda self, t, n=3, *, tol=...: None, stub) == ""
    assert "parameters" in signature_problem(lambda self, time, n=3, *, tol=...: None, stub)  # a name
    assert "parameters" in signature_problem(lambda self, t, n=3, tol=...: None, stub)  # a kind
    assert "default 4" in signature_problem(lambda self, t, n=4, *, tol=...: None, stub)
    assert "no signature" in signature_problem(getattr, stub)  # a builtin without a text signature
