"""The engine's choice tables (dipte/choice.hpp) are the one source of the option names: the
configuration accepts exactly them, every command-line option of a choice key offers exactly
them, the stubs type the parameters that take them as their Literal, and the bindings' defaults
are the engine structs' (a changed C++ default shows here, not a stale copy)."""
from __future__ import annotations

import argparse
import ast
from pathlib import Path

import pytest

import dipte
from dipte import _core, cli

ROOT = Path(__file__).resolve().parents[2]


def names(table: str) -> list[str]:
    return [n for n, _ in _core.choices()[table]]


def test_tables_have_names_and_descriptions():
    tables = _core.choices()
    assert names("forcing") == ["kepler", "paper", "none"]
    assert names("sampling_method") == ["sobol", "mc"]
    for key, entries in tables.items():
        assert len(entries) >= 2, key
        assert all(name and description for name, description in entries), key
        assert len({n for n, _ in entries}) == len(entries), key


def test_configuration_keys_take_the_tables_names():
    keys = {k for k, _ in _core.config_keys()}
    for key, table in _core.config_choices().items():
        assert key in keys or key.rsplit(".", 1)[0] in keys, key
        if key.count(".") > 1:  # inside an array of tables (sweep.axes.scale)
            continue
        for name in names(table):
            assert _core.Config().override(f"{key}={name}") is not None
        with pytest.raises(dipte.InputError, match=f"{key} = 'nonsense' is not one of {', '.join(names(table))}"):
            _core.Config().override(f"{key}=nonsense")


def _subparsers(parser: argparse.ArgumentParser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            yield from action.choices.items()


def test_every_choice_option_of_the_cli_offers_the_table():
    config_choices = _core.config_choices()
    seen = set()
    for command, p in _subparsers(cli.build_parser()):
        for action in p._actions:
            key = getattr(action, "key", None)
            if key in config_choices:
                assert list(action.choices) == names(config_choices[key]), (command, action.option_strings)
                seen.add(key)
    assert {"model.forcing", "model.source", "model.fit_sampling", "pitch.method", "sweep.path",
            "atmosphere.interpolation"} <= seen


def test_bad_choice_names_the_value_and_suggests():
    with pytest.raises(dipte.InputError, match=r"forcing must be 'kepler', 'paper' or 'none', got 'keplr'; "
                                               r"did you mean 'kepler'\?"):
        _core.ModelSpec(forcing="keplr")
    with pytest.raises(dipte.InputError, match=r"^where: coefficient source must be 'exact' or 'fit', got 'spline'"):
        _core.check_choice("source", "spline", "where")
    assert _core.check_choice("sweep_path", "cvode") == "cvode"


def test_stubs_type_choice_parameters_as_literals():
    text = (ROOT / "python" / "dipte" / "_core" / "__init__.pyi").read_text()
    tree = ast.parse(text)
    forcing = "typing.Literal[" + ", ".join(repr(n) for n in names("forcing")) + "]"
    assert f"forcing: {forcing} = 'kepler'" in text
    assert "method: typing.Literal['adams', 'bdf'] = 'adams'" in text
    assert "method: typing.Literal['sobol', 'mc'] = 'sobol'" in text
    assert "family: str = 'dipte'" in text  # a model family, not a basis family
    assert tree is not None


def test_binding_defaults_are_the_structs():
    spec = _core.ModelSpec()
    params = {p.name: p.default for p in _core.parameters()}
    assert spec.apogee_km == params["apogee_km"] and spec.perigee_km == params["perigee_km"]
    assert spec.density_scale == params["density_scale"]
    config = _core.Config()
    assert spec.fit_samples == config.fit_samples and spec.fit_sampling == config.fit_sampling
    assert spec.forcing == config.forcing and spec.source == config.source
    assert _core.IntegratorOptions().method == config.method
    assert _core.SweepOptions().path == config.path


def test_margin_spans_come_from_the_registry():
    spec = _core.ModelSpec()
    assert _core.default_margin_span("cma", spec) == _core.parameter("cma").margin_span == 1.0
    inertia = _core.parameter("inertia")
    assert inertia.margin_span_relative
    assert _core.default_margin_span("inertia", spec) == pytest.approx(inertia.margin_span * spec.vehicle.inertia)
    with pytest.raises(dipte.InputError, match="no default margin span for parameter 'reference_area'; give one "
                                               r"\(defaults exist for cma, damping_sum, inertia, sigma, apogee_km\)"):
        _core.default_margin_span("reference_area", spec)


def test_model_spec_is_checked_by_the_engine():
    with pytest.raises(dipte.InputError, match=r"ModelSpec: apogee_km = -1 is out of range"):
        _core.ModelSpec(apogee_km=-1.0)
    with pytest.raises(dipte.InputError, match="ModelSpec: coefficient source must be 'exact' or 'fit', got 'spline'"):
        _core.ModelSpec(source="spline")
    with pytest.raises(dipte.InputError, match=r"ModelSpec.with_values: sigma = 2 is out of range"):
        _core.ModelSpec().with_values(sigma=2.0)
