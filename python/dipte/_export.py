"""The results as xarray Datasets and pandas DataFrames, and as small tables in a notebook
(docs/usage.md, "Exporting to xarray and pandas").

A result describes its arrays once, as `Variable`s (name, dimensions, values, unit); `dataset`
and `dataframe` build the Dataset and the DataFrame from that description, so both carry the
same names, units and inputs. Names carry their unit (`apogee_km`, `inertia_kg_m2`,
`time_s`) unless the unit is '-' or no short suffix says it (then attrs["units"] alone does,
e.g. "half-turns per period"). xarray and pandas are optional (``pip install 'dipte[xarray]'``)."""
from __future__ import annotations

import html
import json
import math
from dataclasses import dataclass

import numpy as np

#: Name suffixes of the units that have a short one; other units are named in attrs only.
UNIT_SUFFIXES = {"km": "km", "m": "m", "s": "s", "deg": "deg", "rad": "rad", "kg": "kg", "K": "K", "sfu": "sfu",
                 "kg m^2": "kg_m2", "m^2": "m2", "m/s": "m_s", "deg/s": "deg_s", "rad/s": "rad_s",
                 "kg/m^3": "kg_m3", "1/s": "per_s", "1/rad": "per_rad"}

#: What the message of a missing optional package says.
EXTRA_HINT = "install the optional extra with pip install 'dipte[xarray]' (xarray and pandas)"


def xarray():
    """The xarray module, or an ImportError naming the extra that installs it."""
    try:
        import xarray as xr
    except ImportError as exc:
        raise ImportError(f"to_xarray() needs xarray: {EXTRA_HINT}") from exc
    return xr


def pandas():
    """The pandas module, or an ImportError naming the extra that installs it."""
    try:
        import pandas as pd
    except ImportError as exc:
        raise ImportError(f"to_dataframe() needs pandas: {EXTRA_HINT}") from exc
    return pd


def unit_name(name: str, unit: str) -> str:
    """`name` with its unit's suffix (inertia, "kg m^2" -> inertia_kg_m2); unchanged where it
    already ends with it (apogee_km), the unit is '-' or it has no short suffix."""
    suffix = UNIT_SUFFIXES.get(unit)
    if suffix is None or name.endswith("_" + suffix):
        return name
    return f"{name}_{suffix}"


@dataclass
class Variable:
    """One array of a result: `base` and `unit` give its name (unit_name), `dims` the names of
    its dimensions (the coordinates' names); `components` name the entries of a last
    dimension that is no coordinate (a vector's x, y, z): the DataFrame gets one column each."""

    base: str
    dims: tuple
    values: object
    unit: str = "-"
    description: str = ""
    #: A coordinate's registry parameter, an integer code's meanings (flag_values / flag_meanings).
    attrs: dict | None = None
    components: tuple = ()
    component_dim: str = ""

    @property
    def name(self) -> str:
        return unit_name(self.base, self.unit)

    def xarray_attrs(self) -> dict:
        out = {"units": self.unit}
        if self.description:
            out["long_name"] = self.description
        out.update(self.attrs or {})
        return out

    def column_names(self) -> list:
        """The DataFrame's column names: the name, or one per component."""
        if not self.components:
            return [self.name]
        return [unit_name(f"{self.base}_{c}", self.unit) for c in self.components]


def attrs(mapping: dict) -> dict:
    """A result's inputs as attrs a netCDF file can hold: numbers and text as they are,
    switches as "true"/"false" (as the chart CSVs write them), None as "none", anything else
    (lists, dicts) as JSON text."""
    out = {}
    for k, v in mapping.items():
        if isinstance(v, (bool, np.bool_)):
            out[k] = "true" if v else "false"
        elif v is None:
            out[k] = "none"
        elif isinstance(v, (int, float, str, np.integer, np.floating)):
            out[k] = v.item() if isinstance(v, np.generic) else v
        else:
            out[k] = json.dumps(v, default=_plain)
    return out


def _plain(v):
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    return str(v)


def dataset(coords: list, variables: list, inputs: dict):
    """An xarray Dataset: `coords` (Variables; a dimension coordinate has dims (its own name,)),
    `variables` (Variables over those dims), attrs from `inputs` (attrs())."""
    xr = xarray()
    c = {v.name: (v.dims, np.asarray(v.values), v.xarray_attrs()) for v in coords}
    d = {}
    for v in variables:
        dims = v.dims + ((v.component_dim,) if v.components else ())
        d[v.name] = (dims, np.asarray(v.values), v.xarray_attrs())
        if v.components and v.component_dim not in c:
            c[v.component_dim] = ((v.component_dim,), np.array(v.components), {"units": "-"})
    return xr.Dataset(d, coords=c, attrs=attrs(inputs))


def dataframe(index: list, variables: list, inputs: dict, columns: list = ()):
    """A pandas DataFrame, one row per point of the grid of the `index` coordinates (one
    level each, their product in C order when several: the last fastest), one column per
    variable (per component of one with components) and per extra 1-D coordinate in
    `columns`; attrs: the inputs (attrs()) and "units" {column: unit}."""
    pd = pandas()
    if len(index) == 1:
        rows = pd.Index(np.asarray(index[0].values), name=index[0].name)
    else:
        rows = pd.MultiIndex.from_product([np.asarray(v.values) for v in index], names=[v.name for v in index])
    data, units = {}, {v.name: v.unit for v in index}
    for v in list(columns) + list(variables):
        values = np.asarray(v.values)
        if v.components:
            flat = values.reshape(len(rows), len(v.components))
            for k, name in enumerate(v.column_names()):
                data[name], units[name] = flat[:, k], v.unit
        else:
            data[v.name], units[v.name] = values.reshape(len(rows)), v.unit
    frame = pd.DataFrame(data, index=rows)
    frame.attrs.update(attrs(inputs))
    frame.attrs["units"] = units
    return frame


def html_table(title: str, rows) -> str:
    """A small HTML table for _repr_html_: the title, then one (quantity, value) row each."""
    e = html.escape
    body = "".join(f"<tr><th style='text-align:left'>{e(str(k))}</th><td style='text-align:left'>{e(str(v))}</td>"
                   "</tr>" for k, v in rows)
    return f"<table><caption style='text-align:left'><b>{e(title)}</b></caption>{body}</table>"


def number(value, unit: str = "", digits: int = 6) -> str:
    """`value` in `digits` significant digits with its unit ('-' left out): for the tables."""
    if value is None:
        return "none"
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        text = f"{int(value):,}"
    else:
        text = f"{float(value):.{digits}g}" if math.isfinite(float(value)) else str(float(value))
    return f"{text} {unit}" if unit and unit != "-" else text


def span(values, unit: str = "") -> str:
    """'first .. last unit (n values)' of an array, for the tables."""
    values = np.asarray(values)
    if not values.size:
        return "none"
    return f"{values.flat[0]:.6g} .. {values.flat[-1]:.6g}{' ' + unit if unit and unit != '-' else ''} " \
           f"({values.size} values)"
