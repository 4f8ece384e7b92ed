"""The TOML schema: every key, with a wrong type, a value out of its range or a
misspelling, gives an error that names the key; checks that span keys name both keys.
The keys and their defaults come from the schema itself, so a new key is covered too."""
from __future__ import annotations

import re
import tomllib

import pytest

import dipte
from dipte import cli

DEFAULTS = tomllib.loads(dipte.config.default_config_toml())
KEYS = [k for k, _ in dipte.config.config_keys()
        if k not in ("sweep.axes", "uq.inputs", "mission.f107_table")]  # arrays (of tables; of pairs), no default
HELP = dict(dipte.config.config_keys())


def value_of(key):
    section, name = key.split(".")
    return DEFAULTS[section][name]


def toml_text(key, literal):
    section, name = key.split(".")
    return f"[{section}]\n{name} = {literal}\n"


def wrong_type(value):
    if isinstance(value, bool):
        return "1"
    if isinstance(value, (int, float)):
        return '"ten"'
    return "5"


def out_of_range(key):
    """Literals outside the range the key's help text states (none when it states none)."""
    text = HELP[key]
    value = value_of(key)
    if m := re.search(r"(\d+)\.\.(\d+)", text):
        return [str(int(m.group(1)) - 1), str(int(m.group(2)) + 1)]
    if "> 0" in text:
        return ["0", "-1"] if isinstance(value, int) else ["0.0", "-1.0"]
    if ">= 0" in text or "0 for all" in text:
        return ["-1"] if isinstance(value, int) else ["-1.0"]
    if isinstance(value, str) and " or " in text and key not in ("output.csv", "output.npz", "atmosphere.profile"):
        return ['"bogus"']
    return []


def message(text):
    with pytest.raises(dipte.InputError) as info:
        dipte.config.parse_config(text, "c.toml")
    return str(info.value)


def test_the_schema_lists_every_default_key():
    assert sorted(KEYS) == sorted(f"{s}.{k}" for s, t in DEFAULTS.items() if isinstance(t, dict) for k in t
                                  if s != "sweep" or k != "axes")


@pytest.mark.parametrize("key", KEYS)
def test_wrong_type_names_the_key(key):
    text = message(toml_text(key, wrong_type(value_of(key))))
    assert text.startswith("c.toml, line 2: " + key + " must be "), text


@pytest.mark.parametrize("key", [k for k in KEYS if out_of_range(k)])
def test_out_of_range_names_the_key(key):
    for literal in out_of_range(key):
        text = message(toml_text(key, literal))
        assert text.startswith("c.toml, line 2: " + key + " = "), text
        assert "out of range" in text or "is not one of" in text, text


@pytest.mark.parametrize("key", KEYS)
def test_misspelt_key_suggests_the_key(key):
    section, name = key.split(".")
    literal = repr(value_of(key)).lower().replace("'", '"')
    text = message(toml_text(f"{section}.{name}{name[-1]}", literal))  # the last letter doubled
    assert f"did you mean '{key}'?" in text, text


def test_checks_that_span_keys():
    with pytest.raises(dipte.InputError, match=r"orbit.apogee_km = 150 is below orbit.perigee_km = 200"):
        dipte.config.check_config(dipte.config.parse_config(toml_text("orbit.apogee_km", "150.0")))
    with pytest.raises(dipte.InputError, match=r"orbit.perigee_km = 50 lies outside the density profile 'mean' "
                                               r"\(altitudes 100 to 1000 km\)"):
        dipte.config.check_config(dipte.config.parse_config(toml_text("orbit.perigee_km", "50.0")))
    with pytest.raises(dipte.InputError, match=r"atmosphere.profile = 'nope.txt' is not an embedded profile "
                                               r"\(mean, low, high\) and not a readable profile file"):
        dipte.config.check_config(dipte.config.parse_config(toml_text("atmosphere.profile", '"nope.txt"')))
    # Overrides are applied one at a time; the cross-key check comes after all of them.
    config = dipte.Config().override("orbit.apogee_km=150").override("orbit.perigee_km=120")
    dipte.config.check_config(config)


def test_cross_key_errors_stop_analyze_before_any_file(tmp_path, capsys):
    f = tmp_path / "c.toml"
    f.write_text(toml_text("orbit.apogee_km", "150.0"))
    out = tmp_path / "never"
    assert cli.main(["analyze", str(f), "-o", str(out)]) == 1
    assert "orbit.apogee_km = 150 is below orbit.perigee_km = 200" in capsys.readouterr().err
    assert not out.exists()
    assert cli.main(["config", "--check", str(f)]) == 1


@pytest.mark.parametrize("key", [k for k in KEYS if isinstance(value_of(k), float)])
def test_non_finite_numbers_name_the_key(key):
    for literal in ("nan", "inf", "-inf"):
        text = message(toml_text(key, literal))
        assert text.startswith(f"c.toml, line 2: {key} = ") and "out of range" in text, text
