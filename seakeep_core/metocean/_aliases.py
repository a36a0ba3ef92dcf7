"""Which variable of which provider is which canonical sea-state parameter.

Canonical names are ``<quantity>`` for the total sea and ``<quantity>_<part>`` for a partition, with
quantities ``hs`` (significant wave height Hm0 [m]), ``tp`` (peak period [s]), ``t01`` (mean period
Tm01 [s]), ``t02`` (zero-crossing period Tm02 [s]), ``tm10`` (energy period Tm−1,0 [s]), ``dir``
(mean propagation direction, see :mod:`._directions`) and ``spread`` (directional spread [rad]); parts
are ``wind`` (wind sea), ``swell`` (total swell) and ``swell1``, ``swell2``, ``swell3`` (partitions).

Sources and their names (reference: decision-layer notes §2.1–2.4, from the providers' parameter
tables). Two entries are documented defaults rather than verified facts, and can be overridden with
:func:`open_metocean`'s ``aliases``: ERA5's mean periods (``mwp``, ``mpww``, ``mpts``, ``mwp1``…) are
taken as Tm−1,0 (ECMWF's definition of its "mean wave period"; the partition periods are assumed to
follow it), and WW3's partition ``ptp<k>`` as peak periods.
"""

from __future__ import annotations

import attrs

QUANTITIES = ("hs", "tp", "t01", "t02", "tm10", "dir", "spread")
PARTS = ("", "wind", "swell", "swell1", "swell2", "swell3")
PERIODS = ("tp", "t01", "t02", "tm10")


@attrs.frozen
class Alias:
    """One provider variable: its name, the canonical name it becomes, and how to read it.

    Parameters
    ----------
    name : str
        The variable's name in the file.
    canonical : str
        The canonical name (module docstring).
    frequency : bool
        The variable is a frequency [Hz] whose inverse is the canonical period (WW3 ``fp``).
    direction : {"from", "to", None}
        For directions: the convention the provider documents, used when the variable carries no CF
        ``standard_name`` saying otherwise.
    """

    name: str
    canonical: str
    frequency: bool = False
    direction: str | None = None


def _table() -> tuple[Alias, ...]:
    rows: list[Alias] = []

    def add(canonical, *names, **kw):
        rows.extend(Alias(n, canonical, **kw) for n in names)

    # ERA5 (ECMWF WAM), short names and CDS "p<paramId>" names
    add("hs", "swh", "p140229")
    add("dir", "mwd", "p140230", direction="from")
    add("tp", "pp1d", "p140231")
    add("tm10", "mwp", "p140232")
    add("t01", "mp1", "p140220")
    add("t02", "mp2", "p140221")
    add("hs_wind", "shww", "p140234")
    add("dir_wind", "mdww", "p140235", direction="from")
    add("tm10_wind", "mpww", "p140236")
    add("hs_swell", "shts", "p140237")
    add("dir_swell", "mdts", "p140238", direction="from")
    add("tm10_swell", "mpts", "p140239")
    for k, base in ((1, 140121), (2, 140124), (3, 140127)):
        add(f"hs_swell{k}", f"swh{k}", f"p{base}")
        add(f"dir_swell{k}", f"mwd{k}", f"p{base + 1}", direction="from")
        add(f"tm10_swell{k}", f"mwp{k}", f"p{base + 2}")
    # CMEMS (Météo-France MFWAM and regional products)
    add("hs", "VHM0")
    add("tp", "VTPK")
    add("tm10", "VTM10")
    add("t02", "VTM02")
    add("dir", "VMDR", direction="from")
    add("hs_wind", "VHM0_WW")
    add("t01_wind", "VTM01_WW")
    add("dir_wind", "VMDR_WW", direction="from")
    for k in (1, 2):
        add(f"hs_swell{k}", f"VHM0_SW{k}")
        add(f"t01_swell{k}", f"VTM01_SW{k}")
        add(f"dir_swell{k}", f"VMDR_SW{k}", direction="from")
    # WAVEWATCH III (ww3_ounf): partition 0 is the wind sea, 1… the swells
    add("hs", "hs")
    add("tp", "fp", frequency=True)
    add("t02", "t02")
    add("t01", "t01")
    add("tm10", "t0m1")
    add("dir", "dir", direction="from")
    add("spread", "spr")
    for k, part in ((0, "wind"), (1, "swell1"), (2, "swell2"), (3, "swell3")):
        add(f"hs_{part}", f"phs{k}")
        add(f"tp_{part}", f"ptp{k}")
        add(f"dir_{part}", f"pdir{k}", direction="from")
        add(f"spread_{part}", f"pspr{k}")
    return tuple(rows)


#: every built-in alias, ERA5 then CMEMS then WW3
BUILTIN_ALIASES: tuple[Alias, ...] = _table()


def canonical_names() -> tuple[str, ...]:
    """All canonical variable names."""
    return tuple(q if not p else f"{q}_{p}" for p in PARTS for q in QUANTITIES)


def split(canonical: str) -> tuple[str, str]:
    """``"hs_swell1"`` → ``("hs", "swell1")``; ``"tp"`` → ``("tp", "")``."""
    quantity, _, part = canonical.partition("_")
    return quantity, part
