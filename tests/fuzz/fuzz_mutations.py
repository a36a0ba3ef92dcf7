"""Seeded mutations of solver files, for the engine fuzz test (``test_fuzz_engines.py``).

Two families, each a pure function of a :class:`random.Random` and the input:

* :func:`mutate_bytes` on the raw bytes of any file: truncate, flip bytes, replace a numeric token
  (or every copy of one) by ``nan``/``inf``/``1e308``/text, delete, duplicate or swap lines (empties
  or repeats frequency blocks, DOF rows, records), and rename labels (a word's case or letters);
* :func:`mutate_dataset` on an :class:`xarray.Dataset` (netCDF engines): replace values of a variable,
  a coordinate or an attribute by non-finite, huge, zero, negative or text values, empty or shorten a
  dimension, rename a variable, dimension or label, drop a variable, turn a variable into text or
  transpose it. The caller writes the mutant back to netCDF.

Every mutation returns a short description, printed when the fuzz test fails, so that a failure can
be reproduced from its seed.
"""

from __future__ import annotations

import random
import re

import numpy as np
import xarray as xr

#: Replacements for a numeric token in a text file.
TOKENS = ("nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e+999", "0", "0.0", "-1", "-1.0E+00",
          "100000000", "1e8", "1e-300", "abc", "***", "", "1.5", "2", "-0", "99999999999999999999")
#: Replacements for a numeric value in a dataset.
VALUES = (np.nan, np.inf, -np.inf, 1e308, -1e308, 0.0, -1.0, 1e-300, 1e8, 7.5)
#: Replacements for an attribute.
ATTRIBUTES = (np.nan, np.inf, -np.inf, 1e308, 0.0, -1.0, 1e-300, 1e8, "text", "", "1e308")

_NUMBER = re.compile(rb"(?<![A-Za-z_])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?")
_WORD = re.compile(rb"[A-Za-z][A-Za-z_]+")


def _lines(data: bytes) -> list[bytes]:
    return data.splitlines(keepends=True)


def mutate_bytes(rng: random.Random, data: bytes) -> tuple[bytes, str]:
    """One seeded mutation of a file's bytes; returns the mutant and what was done."""
    kind = rng.choice(("truncate", "flip", "token", "token", "token", "token_all", "delete_lines",
                       "duplicate_lines", "swap_lines", "rename"))
    if not data:
        return data, "empty file"
    if kind == "truncate":
        n = rng.randrange(len(data))
        return data[:n], f"truncate at byte {n}"
    if kind == "flip":
        out = bytearray(data)
        where = [rng.randrange(len(out)) for _ in range(rng.randint(1, 8))]
        for i in where:
            out[i] ^= rng.randint(1, 255)
        return bytes(out), f"flip bytes {where}"
    if kind in ("token", "token_all"):
        spans = [m.span() for m in _NUMBER.finditer(data)]
        if not spans:
            return data[:-1], "truncate last byte (no numbers)"
        start, end = rng.choice(spans)
        new = rng.choice(TOKENS).encode()
        if kind == "token_all":
            old = data[start:end]
            pattern = re.compile(rb"(?<![\w.+-])" + re.escape(old) + rb"(?![\w.])")
            return pattern.sub(new, data), f"every {old!r} -> {new!r}"
        return data[:start] + new + data[end:], f"token {data[start:end]!r} at byte {start} -> {new!r}"
    lines = _lines(data)
    if kind == "rename":
        spans = [m.span() for m in _WORD.finditer(data)]
        if not spans:
            return data, "no words"
        start, end = rng.choice(spans)
        word = data[start:end]
        new = rng.choice((word.swapcase(), word[::-1], word + b"X", word[:-1], b"Heavy", b"x" * len(word)))
        return data[:start] + new + data[end:], f"word {word!r} at byte {start} -> {new!r}"
    i = rng.randrange(len(lines))
    n = rng.choice((1, 1, 2, 5, 20, 200))
    if kind == "delete_lines":
        return b"".join(lines[:i] + lines[i + n:]), f"delete lines {i + 1}..{i + n}"
    if kind == "duplicate_lines":
        return b"".join(lines[:i + n] + lines[i:i + n] + lines[i + n:]), f"duplicate lines {i + 1}..{i + n}"
    j = rng.randrange(len(lines))
    lines[i], lines[j] = lines[j], lines[i]
    return b"".join(lines), f"swap lines {i + 1} and {j + 1}"


def _numeric(ds: xr.Dataset, names) -> list[str]:
    return [str(n) for n in names if np.issubdtype(ds[n].dtype, np.number) and ds[n].size > 0]


def mutate_dataset(rng: random.Random, ds: xr.Dataset) -> tuple[xr.Dataset, str]:
    """One seeded mutation of a netCDF dataset (a copy); returns the mutant and what was done."""
    ds = ds.copy(deep=True)
    kind = rng.choice(("value", "value", "value_all", "coord", "attr", "attr", "var_attr", "empty_dim",
                       "shorten_dim", "rename_var", "rename_dim", "rename_label", "drop", "text",
                       "transpose"))
    data_vars = _numeric(ds, ds.data_vars)
    coords = _numeric(ds, ds.coords)
    if kind in ("value", "value_all") and data_vars:
        name = rng.choice(data_vars)
        values = ds[name].values.copy()
        new = rng.choice(VALUES)
        if np.issubdtype(values.dtype, np.integer):
            new = int(np.clip(np.nan_to_num(new, posinf=2**31 - 1, neginf=-(2**31)), -(2**31), 2**31 - 1))
        if kind == "value_all":
            values[...] = new
            where = "every entry"
        else:
            k = rng.randrange(values.size)
            values.flat[k] = new
            where = f"flat index {k}"
        ds[name] = ds[name].copy(data=values)
        return ds, f"{name} {where} -> {new!r}"
    if kind == "coord" and coords:
        name = rng.choice(coords)
        values = ds[name].values.astype(float)
        k = rng.randrange(values.size)
        new = rng.choice((*VALUES, values.flat[max(k - 1, 0)]))
        values.flat[k] = new
        return ds.assign_coords({name: (ds[name].dims, values, ds[name].attrs)}), f"coord {name}[{k}] -> {new!r}"
    if kind == "attr" and ds.attrs:
        key = rng.choice(sorted(ds.attrs))
        new = rng.choice((*ATTRIBUTES, None))
        if new is None:
            del ds.attrs[key]
            return ds, f"delete attribute {key!r}"
        ds.attrs[key] = new
        return ds, f"attribute {key!r} -> {new!r}"
    if kind == "var_attr":
        name = rng.choice(sorted(map(str, ds.variables)))
        if ds[name].attrs:
            key = rng.choice(sorted(ds[name].attrs))
            ds[name].attrs[key] = rng.choice(ATTRIBUTES)
            return ds, f"{name}.attrs[{key!r}] -> {ds[name].attrs[key]!r}"
    if kind in ("empty_dim", "shorten_dim") and ds.sizes:
        dim = rng.choice(sorted(map(str, ds.sizes)))
        keep = 0 if kind == "empty_dim" else rng.randint(1, max(1, ds.sizes[dim] - 1))
        return ds.isel({dim: slice(0, keep)}), f"keep {keep} of dim {dim!r}"
    if kind == "rename_var" and ds.data_vars:
        name = rng.choice(sorted(map(str, ds.data_vars)))
        return ds.rename({name: name + "_x"}), f"rename variable {name!r}"
    if kind == "rename_dim" and ds.sizes:
        dim = rng.choice(sorted(map(str, ds.sizes)))
        return ds.rename({dim: dim + "_x"}), f"rename dim {dim!r}"
    if kind == "rename_label":
        labels = [str(n) for n in ds.variables if ds[n].dtype.kind in "US" and ds[n].size > 0]
        if labels:
            name = rng.choice(labels)
            values = ds[name].values.astype(str)
            k = rng.randrange(values.size)
            new = rng.choice(("Heavy", values.flat[k].upper(), values.flat[max(k - 1, 0)], "", "1e308"))
            values = values.astype(object)
            values.flat[k] = new
            return (ds.assign_coords({name: (ds[name].dims, values.astype(str), ds[name].attrs)})
                    if name in ds.coords else ds.assign({name: (ds[name].dims, values.astype(str))}),
                    f"label {name}[{k}] -> {new!r}")
    if kind == "drop" and ds.variables:
        name = rng.choice(sorted(map(str, ds.variables)))
        return ds.drop_vars(name), f"drop {name!r}"
    if kind == "text" and data_vars:
        name = rng.choice(data_vars)
        return ds.assign({name: ds[name].astype(str)}), f"{name} as text"
    if kind == "transpose":
        multi = [str(n) for n in ds.data_vars if ds[n].ndim > 1]
        if multi:
            name = rng.choice(multi)
            return ds.assign({name: ds[name].transpose(*ds[name].dims[::-1])}), f"transpose {name}"
    name = rng.choice(data_vars) if data_vars else None
    if name is None:
        return ds, "no change"
    values = ds[name].values.copy()
    values.flat[0] = np.nan if values.dtype.kind in "fc" else values.flat[0]
    ds[name] = ds[name].copy(data=values)
    return ds, f"{name}[0] -> nan (fallback)"
