"""The outcome of :func:`identify`: roots per parameter and measurement, consistency and verdicts.

Consistency respects seed 002's categories (its Table 6: a sea-state-dependent parameter cannot be excluded by
measurements from other sea states). Measurements are grouped as the category demands agreement:

* ``permanent`` — one group: every measurement, all sea states and loading conditions;
* ``loading`` — one group per loading condition (``Measurement.condition``);
* ``sea_state`` — one group per loading condition and sea state (the same ``SeaState`` object).

Verdicts: ``"no solution"`` (some measurement has no root in the range: the parameter is excluded),
``"inconsistent"`` (a group's best choice of roots spreads more than the tolerance: excluded),
``"consistent"`` (every group of two or more agrees), ``"untested"`` (every group holds one measurement, so
nothing could contradict the parameter — seed 002's one-measurement case).
"""

from __future__ import annotations

from pathlib import Path

import attrs
import numpy as np
import xarray as xr


def _groups(category: str, measurements) -> list[list[int]]:
    keys = {}
    for i, m in enumerate(measurements):
        key = () if category == "permanent" else (m.condition,) if category == "loading" else \
            (m.condition, id(m.sea_state))
        keys.setdefault(key, []).append(i)
    return list(keys.values())


def verdicts(table: xr.Dataset, per_parameter, measurements, tolerance: float, choose) -> Identification:
    """Add the chosen values, spreads and verdicts to the roots ``table`` (see the module docstring)."""
    n_par, n_meas = len(per_parameter), len(measurements)
    chosen = np.full((n_par, n_meas), np.nan)
    spread = np.full(n_par, np.nan)
    value = np.full(n_par, np.nan)
    verdict, groups_of = [], []
    for a, rows in enumerate(per_parameter):
        category = str(table["category"].values[a])
        width = float(table["high"].values[a] - table["low"].values[a])
        groups = _groups(category, measurements)
        groups_of.append(len(groups))
        if any(not r for r in rows):
            verdict.append("no solution")
            continue
        worst = 0.0
        for g in groups:
            picked, s = choose([rows[i] for i in g])
            chosen[a, g] = picked
            worst = max(worst, s)
        spread[a] = worst
        if len(groups) == 1:
            value[a] = float(np.mean(chosen[a]))
        if worst > tolerance * width:
            verdict.append("inconsistent")
        elif all(len(g) == 1 for g in groups):
            verdict.append("untested")
        else:
            verdict.append("consistent")
    units = table["roots"].attrs["units"]
    table = table.assign(
        chosen=(("parameter", "measurement"), chosen, {"units": units, "long_name": "root chosen per measurement "
                                                       "(one per measurement, least spread within each group)"}),
        spread=("parameter", spread, {"units": units, "long_name": "largest spread (max − min) of the chosen "
                                      "values within a group that must agree"}),
        value=("parameter", value, {"units": units, "long_name": "identified value (mean of the chosen roots; "
                                    "NaN when the category lets groups differ)"}),
        groups=("parameter", np.array(groups_of), {"units": "1", "long_name": "groups that must agree within"}),
        verdict=("parameter", np.array(verdict, dtype=object)))
    table.attrs["tolerance"] = f"{tolerance} × (high − low)"
    return Identification(table)


@attrs.frozen(eq=False)
class Identification:
    """What :func:`identify` found; ``table`` holds everything (see :func:`identify` and :func:`verdicts`)."""

    table: xr.Dataset

    def verdict(self, name: str) -> str:
        """The verdict for parameter ``name``."""
        return str(self.table["verdict"].sel(parameter=name).values)

    def candidates(self) -> list[str]:
        """Parameters not excluded (verdict ``"consistent"`` or ``"untested"``)."""
        return [str(p) for p, v in zip(self.table.parameter.values, self.table["verdict"].values, strict=True)
                if v in ("consistent", "untested")]

    def summary(self) -> str:
        """A plain-text table: per parameter the verdict, spread and values per measurement."""
        t = self.table
        lines = []
        for a, name in enumerate(t.parameter.values):
            u = str(t.parameter_units.values[a])
            lines.append(f"{name} [{u}] ({t.category.values[a]}): {t['verdict'].values[a]}, spread "
                         f"{t['spread'].values[a]:.4g} {u}")
            for i, m in enumerate(t.measurement.values):
                roots = t["roots"].values[a, i]
                shown = ", ".join(f"{r:.6g}" for r in roots[np.isfinite(roots)]) or "no solution in range"
                lines.append(f"  {m}: {shown}")
        return "\n".join(lines)

    def to_csv(self, path) -> Path:
        """One row per parameter × measurement: ``parameter, category, measurement, status, n_roots``, the
        roots and the chosen value in the parameter's unit (column ``units``), and the verdict."""
        t = self.table
        path = Path(path)
        rows = ["parameter,category,units,measurement,status,n_roots,chosen,roots,verdict"]
        for a, name in enumerate(t.parameter.values):
            for i, m in enumerate(t.measurement.values):
                roots = t["roots"].values[a, i]
                rows.append(",".join([str(name), str(t.category.values[a]), str(t.parameter_units.values[a]),
                                      f'"{m}"', str(t["status"].values[a, i]), str(int(t["n_roots"].values[a, i])),
                                      f"{t['chosen'].values[a, i]:.10g}",
                                      '"' + " ".join(f"{r:.10g}" for r in roots[np.isfinite(roots)]) + '"',
                                      str(t["verdict"].values[a])]))
        path.write_text("\n".join(rows) + "\n", encoding="utf-8")
        return path
