"""Read and validate a hull description file (TOML) for ``seakeep hydro compute``.

The format is documented in ``docs/hydro-compute.md``. Every error names the file, the key path,
the offending value and what was expected (:class:`seakeep_core.AnalysisFileError`). Lengths are
metres, frequencies rad/s, periods s, headings degrees (``*_deg`` keys) at this edge only.
"""

from __future__ import annotations

import difflib
import itertools
import math
import tomllib
from pathlib import Path

import attrs
import numpy as np

from seakeep_core import AnalysisFileError

KINDS = ("box", "wigley", "offsets")
_KEYS: dict[str, dict[str, tuple[str, ...]]] = {
    "hull": {"box": ("kind", "name", "length", "beam", "draft", "depth"),
             "wigley": ("kind", "name", "length", "beam", "draft", "depth", "a2", "a4", "alpha"),
             "offsets": ("kind", "name", "file", "scale", "draft", "lpp", "depth")},
    "mesh": {"": ("panel_size", "nx", "ny", "nz", "n_girth", "lid", "lid_z", "lid_panel_size", "symmetry", "band",
                  "band_tolerance")},
    "environment": {"": ("rho", "g", "water_depth")},
    "frequencies": {"": ("omega", "omega_min", "omega_max", "n", "period", "period_min", "period_max",
                         "ranges", "zero", "infinite")},
    "headings": {"": ("heading_deg", "step_deg", "range_deg")},
    "body": {"": ("reference_point", "cog", "mass", "radii_of_gyration")},
    "output": {"": ("file",)},
    "conditions": {"": ("draft", "trim")},
}


SYMMETRIES = ("auto", "port_starboard", "both")
_BAND_KEYS = ("omega_min", "panel_size", "nx", "ny", "nz", "n_girth", "lid_z", "lid_panel_size")


@attrs.frozen(kw_only=True)
class MeshBand:
    """``[[mesh.band]]``: a mesh of its own for the frequencies ω ≥ ``omega_min`` [rad/s] (lengths [m]).

    Keys not given are the ``[mesh]`` table's, except ``lid_z``, whose default follows the band's own
    panel size and highest frequency.
    """

    omega_min: float
    panel_size: float | None = None
    nx: int | None = None
    ny: int | None = None
    nz: int | None = None
    n_girth: int | None = None
    lid_z: float | None = None
    lid_panel_size: float | None = None


@attrs.frozen(kw_only=True)
class MeshOptions:
    """Panel sizes/counts, lid, symmetry and frequency bands (lengths [m]; ``None`` = derived default).

    ``symmetry``: ``"auto"`` (quarter mesh when the hull allows it), ``"port_starboard"`` (half mesh) or
    ``"both"`` (quarter mesh required). ``bands``: finer meshes for higher frequencies, increasing
    ``omega_min``; ``band_tolerance`` [-] is the relative change of A, B, |F| accepted at a band join.
    """

    panel_size: float | None = None
    nx: int | None = None
    ny: int | None = None
    nz: int | None = None
    n_girth: int | None = None
    lid: bool = True
    lid_z: float | None = None
    lid_panel_size: float | None = None
    symmetry: str = "auto"
    bands: tuple[MeshBand, ...] = ()
    band_tolerance: float = 0.05


@attrs.frozen(kw_only=True)
class HullSpec:
    """A validated hull description, SI units and radians (see ``docs/hydro-compute.md``).

    Attributes
    ----------
    path, output : Path
        The hull file and the netCDF file to write.
    name, kind : str
        Hull name; ``"box"``, ``"wigley"`` or ``"offsets"``.
    draft, length, beam, depth, lpp : float
        Main dimensions [m] (``length``/``beam`` for box and Wigley, ``lpp`` for offsets, optional).
    wigley : tuple of 3 floats
        Wigley shape coefficients a₂, a₄, α [-].
    offsets_file, stations, scale : Path, tuple, float
        Offsets CSV, its stations (x [m], z [m] array, y [m] array) already scaled, and the scale [-].
    mesh : MeshOptions
        Panel sizes/counts and lid.
    rho, g, water_depth : float
        Water density [kg/m³], gravity [m/s²], depth [m] (inf: deep water).
    omega, heading : ndarray
        Wave frequencies [rad/s] (increasing) and headings [rad] of the diffraction problems.
    zero_frequency, infinite_frequency : bool
        Whether to add the radiation problems at ω = 0 and ω = ∞.
    reference_point, cog : ndarray (3,) or None
        Reference point (rotation centre) and COG [m, ship axes]; None: the defaults.
    mass, radii_of_gyration : float [kg], ndarray (3,) [m] or None
        Optional rigid-body mass data for the stored mass matrix.
    """

    path: Path
    name: str
    kind: str
    draft: float
    length: float | None = None
    beam: float | None = None
    depth: float | None = None
    wigley: tuple[float, float, float] = (0.0, 0.0, 0.0)
    offsets_file: Path | None = None
    stations: tuple = ()
    scale: float = 1.0
    lpp: float | None = None
    mesh: MeshOptions = MeshOptions()
    rho: float = 1025.0
    g: float = 9.81
    water_depth: float = math.inf
    omega: np.ndarray = attrs.field(eq=False)
    zero_frequency: bool = True
    infinite_frequency: bool = True
    heading: np.ndarray = attrs.field(eq=False)
    reference_point: np.ndarray | None = attrs.field(default=None, eq=False)
    cog: np.ndarray | None = attrs.field(default=None, eq=False)
    mass: float | None = None
    radii_of_gyration: np.ndarray | None = attrs.field(default=None, eq=False)
    output: Path
    #: ``[conditions]``: drafts [m] × trims by the stern [m] to compute (empty: the one [hull] draft)
    condition_drafts: tuple = ()
    condition_trims: tuple = ()


class _Reader:
    """Typed access to one TOML table with errors that name file, key, value and expectation."""

    def __init__(self, path: Path, section: str, table: dict):
        self.path, self.section, self.table = path, section, table

    def fail(self, key: str, value, expected: str) -> AnalysisFileError:
        return AnalysisFileError(f"{self.path}: [{self.section}] {key} = {value!r}: expected {expected}")

    def number(self, key, default=None, *, minimum=None, exclusive=True, allow_inf=False, required=False):
        if key not in self.table:
            if required:
                raise AnalysisFileError(f"{self.path}: [{self.section}] {key} is missing: expected a number")
            return default
        value = self.table[key]
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(key, value, "a number")
        x = float(value)
        if math.isnan(x) or (math.isinf(x) and not (allow_inf and x > 0)):
            raise self.fail(key, value, "a finite number" + (" or inf" if allow_inf else ""))
        if minimum is not None and (x <= minimum if exclusive else x < minimum):
            raise self.fail(key, value, f"a number {'>' if exclusive else '>='} {minimum:g}")
        return x

    def integer(self, key, *, minimum=1):
        if key not in self.table:
            return None
        value = self.table[key]
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise self.fail(key, value, f"an integer >= {minimum}")
        return value

    def boolean(self, key, default):
        value = self.table.get(key, default)
        if not isinstance(value, bool):
            raise self.fail(key, value, "true or false")
        return value

    def vector(self, key, size=None, *, minimum=None):
        if key not in self.table:
            return None
        value = self.table[key]
        ok = isinstance(value, list) and value and all(
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in value)
        if not ok or (size is not None and len(value) != size):
            what = f"a list of {size} finite numbers" if size else "a non-empty list of finite numbers"
            raise self.fail(key, value, what)
        arr = np.asarray(value, dtype=float)
        if minimum is not None and np.any(arr <= minimum):
            raise self.fail(key, value, f"values > {minimum:g}")
        return arr


def _check_keys(path: Path, data: dict, kind: str) -> None:
    for section, value in data.items():
        if section not in _KEYS:
            hint = difflib.get_close_matches(section, list(_KEYS), n=1)
            raise AnalysisFileError(f"{path}: unknown section [{section}]"
                                    + (f" (did you mean [{hint[0]}]?)" if hint else "")
                                    + f"; expected one of {', '.join(f'[{s}]' for s in _KEYS)}")
        if not isinstance(value, dict):
            raise AnalysisFileError(f"{path}: {section} = {value!r}: expected a table [{section}]")
        allowed = _KEYS[section].get(kind if section == "hull" else "", ())
        for key in value:
            if key not in allowed:
                hint = difflib.get_close_matches(key, allowed, n=1)
                where = f" for kind = {kind!r}" if section == "hull" else ""
                raise AnalysisFileError(f"{path}: unknown key [{section}] {key}{where}"
                                        + (f" (did you mean {hint[0]!r}?)" if hint else "")
                                        + f"; expected one of {', '.join(allowed)}")


_COLUMNS = {"x": ("x_from_ap_m", "x"), "z": ("z_above_base_m", "z"), "y": ("half_breadth_m", "y")}


def read_offsets(path: Path, *, scale: float = 1.0) -> tuple[tuple[float, np.ndarray, np.ndarray], ...]:
    """Read a body-plan offsets CSV (one row per point: station x, height z, half-breadth y).

    Parameters
    ----------
    path : Path
        CSV file; ``#`` lines are comments; the header names the columns ``x_from_AP_m`` (or ``x``),
        ``z_above_base_m`` (or ``z``) and ``half_breadth_m`` (or ``y``) [m]; other columns are ignored.
    scale : float
        Geometric scale factor applied to all three coordinates [-].

    Returns
    -------
    tuple of (x, z, y)
        One entry per station in increasing x [m]: the station position and its points from the
        keel upwards (z non-decreasing [m], y ≥ 0 [m]), scaled.
    """
    rows: list[tuple[int, list[str]]] = []
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise AnalysisFileError(f"{path}: cannot read offsets file: {exc}") from None
    for number, line in enumerate(lines, start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            rows.append((number, [c.strip() for c in line.split(",")]))
    if not rows:
        raise AnalysisFileError(f"{path}: offsets file has no header line and no data")
    header_line, header = rows[0]
    lower = [h.lower() for h in header]
    index = {}
    for axis, names in _COLUMNS.items():
        found = [lower.index(n) for n in names if n in lower]
        if not found:
            raise AnalysisFileError(f"{path}:{header_line}: header {header} has no column {names[0]!r} "
                                    f"(or {names[1]!r}) [m]")
        index[axis] = found[0]
    points = []
    for number, cells in rows[1:]:
        if len(cells) != len(header):
            raise AnalysisFileError(f"{path}:{number}: {len(cells)} columns, expected {len(header)} "
                                    f"like the header {header}")
        try:
            x, z, y = (float(cells[index[a]]) for a in ("x", "z", "y"))
        except ValueError:
            raise AnalysisFileError(f"{path}:{number}: non-numeric offset in {cells}") from None
        if not all(map(math.isfinite, (x, z, y))) or y < 0:
            raise AnalysisFileError(f"{path}:{number}: offsets must be finite with half-breadth >= 0 m, "
                                    f"got x={x}, z={z}, y={y}")
        points.append((number, x, z, y))
    stations = []
    for x in sorted({p[1] for p in points}):
        station = [p for p in points if p[1] == x]
        z = np.array([p[2] for p in station]) * scale
        if station and np.any(np.diff(z) < 0):
            bad = station[int(np.argmax(np.diff(z) < 0)) + 1][0]
            raise AnalysisFileError(f"{path}:{bad}: heights z of station x = {x} must not decrease "
                                    "(points are listed from the keel upwards)")
        if len(station) < 2:
            raise AnalysisFileError(f"{path}:{station[0][0]}: station x = {x} has a single point; "
                                    "expected at least 2 (keel to deck)")
        stations.append((x * scale, z, np.array([p[3] for p in station]) * scale))
    if len(stations) < 2:
        raise AnalysisFileError(f"{path}: offsets file has {len(stations)} station(s); expected at least 2")
    return tuple(stations)


def _ranges(path: Path, value) -> np.ndarray:
    """The union of several evenly spaced ω ranges ``[{omega_min, omega_max, n}, ...]`` [rad/s]."""
    if not isinstance(value, list) or not value or not all(isinstance(v, dict) for v in value):
        raise AnalysisFileError(f"{path}: [frequencies] ranges = {value!r}: expected a non-empty list of tables "
                                "{ omega_min = ..., omega_max = ..., n = ... }")
    parts = []
    for i, table in enumerate(value):
        r = _Reader(path, f"frequencies] ranges[{i}", table)
        unknown = sorted(set(table) - {"omega_min", "omega_max", "n"})
        if unknown:
            raise r.fail(unknown[0], table[unknown[0]], "only omega_min, omega_max and n in a range")
        low = r.number("omega_min", minimum=0.0, required=True)
        high = r.number("omega_max", minimum=low, required=True)
        n = r.integer("n", minimum=2)
        if n is None:
            raise AnalysisFileError(f"{path}: [frequencies] ranges[{i}] n is missing: expected an integer >= 2")
        parts.append(np.linspace(low, high, n))
    omega = np.sort(np.concatenate(parts))
    # ranges sharing an end point give it once (ends equal to within 1e-9 rad/s)
    return omega[np.concatenate([[True], np.diff(omega) > 1e-9])]


def _frequencies(path: Path, table: dict) -> np.ndarray:
    r = _Reader(path, "frequencies", table)
    given = [k for k in ("omega", "omega_min", "period", "period_min", "ranges") if k in table]
    if len(given) != 1:
        raise AnalysisFileError(
            f"{path}: [frequencies] needs exactly one of omega = [...], omega_min/omega_max/n, "
            f"period = [...], period_min/period_max/n or ranges = [{{omega_min, omega_max, n}}, ...]; "
            f"got {sorted(table) or 'none'}")
    key = given[0]
    form = {key} if key in ("omega", "period", "ranges") else {key, f"{key[:-4]}_max", "n"}
    extra = sorted(set(table) - form - {"zero", "infinite"})
    if extra:
        raise AnalysisFileError(f"{path}: [frequencies] {', '.join(extra)} cannot be combined with {key}; "
                                f"expected only {', '.join(sorted(form))} (and zero, infinite)")
    if key == "ranges":
        return _ranges(path, table[key])
    if key in ("omega", "period"):
        values = r.vector(key, minimum=0.0)
        if values is None:
            raise r.fail(key, table[key], "a non-empty list of numbers > 0")
        if len(np.unique(values)) != values.size:
            raise r.fail(key, table[key], "distinct values")
    else:
        base = key[:-4]
        low = r.number(f"{base}_min", minimum=0.0, required=True)
        high = r.number(f"{base}_max", minimum=low, required=True)
        n = r.integer("n", minimum=2)
        if n is None:
            raise AnalysisFileError(f"{path}: [frequencies] n is missing: expected an integer >= 2 "
                                    f"with {base}_min/{base}_max")
        values = np.linspace(low, high, n)
    omega = 2.0 * np.pi / values if key.startswith("period") else values
    return np.sort(omega)


def _headings(path: Path, table: dict) -> np.ndarray:
    r = _Reader(path, "headings", table)
    if "heading_deg" in table and ("step_deg" in table or "range_deg" in table):
        raise AnalysisFileError(f"{path}: [headings] give either heading_deg = [...] or step_deg "
                                f"(with optional range_deg), not both")
    if "heading_deg" in table:
        deg = r.vector("heading_deg")
        if np.any(deg < 0) or np.any(deg >= 360):
            raise r.fail("heading_deg", table["heading_deg"], "angles in [0, 360) degrees")
        if len(np.unique(deg)) != deg.size:
            raise r.fail("heading_deg", table["heading_deg"], "distinct angles")
        return np.deg2rad(np.sort(deg))
    step = r.number("step_deg", 15.0, minimum=0.0)
    lo, hi = r.vector("range_deg", 2) if "range_deg" in table else (0.0, 180.0)
    if not (0 <= lo <= hi < 360):
        raise r.fail("range_deg", table["range_deg"], "[start, stop] with 0 <= start <= stop < 360 degrees")
    n = int(np.floor((hi - lo) / step + 1e-9)) + 1
    return np.deg2rad(lo + step * np.arange(n))


def load_hull_file(path: str | Path) -> HullSpec:
    """Read, validate and normalise a hull TOML file.

    Parameters
    ----------
    path : str or Path
        The hull description file (TOML); relative paths inside it are relative to its folder.

    Returns
    -------
    HullSpec
        Validated description in SI units and radians.

    Raises
    ------
    AnalysisFileError
        For a missing or malformed file, unknown keys, wrong types or impossible values.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise AnalysisFileError(f"{path}: hull file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise AnalysisFileError(f"{path}: cannot read hull file: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise AnalysisFileError(f"{path}: invalid TOML: {exc}") from None
    hull = data.get("hull")
    if not isinstance(hull, dict):
        raise AnalysisFileError(f"{path}: missing table [hull] (with kind = one of {', '.join(KINDS)})")
    kind = hull.get("kind")
    if kind not in KINDS:
        raise AnalysisFileError(f"{path}: [hull] kind = {kind!r}: expected one of {', '.join(map(repr, KINDS))}")
    _check_keys(path, data, kind)
    folder = path.parent
    h = _Reader(path, "hull", hull)
    name = hull.get("name", path.stem)
    if not isinstance(name, str) or not name.strip():
        raise h.fail("name", name, "a non-empty string")
    geometry: dict = {"draft": h.number("draft", minimum=0.0, required=True)}
    if kind in ("box", "wigley"):
        for key in ("length", "beam"):
            geometry[key] = h.number(key, minimum=0.0, required=True)
        geometry["depth"] = h.number("depth", minimum=0.0)
        if kind == "wigley":
            geometry["wigley"] = tuple(h.number(k, 0.0) for k in ("a2", "a4", "alpha"))
    else:
        file = hull.get("file")
        if not isinstance(file, str) or not file:
            raise h.fail("file", file, "the path of an offsets CSV file (relative to the hull file)")
        geometry["offsets_file"] = (folder / file).resolve()
        if not geometry["offsets_file"].is_file():
            raise h.fail("file", file, f"an existing file (looked for {geometry['offsets_file']})")
        geometry["scale"] = h.number("scale", 1.0, minimum=0.0)
        geometry["stations"] = read_offsets(geometry["offsets_file"], scale=geometry["scale"])
        geometry["lpp"] = h.number("lpp", minimum=0.0)
        geometry["depth"] = h.number("depth", minimum=0.0)
    if geometry.get("depth") is not None and geometry["depth"] < geometry["draft"]:
        raise h.fail("depth", hull["depth"], f"a hull depth >= draft = {geometry['draft']:g} m")

    mesh_table = data.get("mesh", {})
    m = _Reader(path, "mesh", mesh_table)
    symmetry = mesh_table.get("symmetry", "auto")
    if symmetry not in SYMMETRIES:
        raise m.fail("symmetry", symmetry, f"one of {', '.join(map(repr, SYMMETRIES))}")
    mesh = MeshOptions(**_mesh_sizes(m, geometry["draft"]), lid=m.boolean("lid", True), symmetry=symmetry,
                       band_tolerance=m.number("band_tolerance", 0.05, minimum=0.0))

    e = _Reader(path, "environment", data.get("environment", {}))
    rho = e.number("rho", 1025.0, minimum=0.0)
    g = e.number("g", 9.81, minimum=0.0)
    water_depth = e.number("water_depth", math.inf, minimum=geometry["draft"], allow_inf=True)

    freq = data.get("frequencies")
    if freq is None:
        raise AnalysisFileError(f"{path}: missing table [frequencies] (omega_min, omega_max, n in rad/s)")
    omega = _frequencies(path, freq)
    f = _Reader(path, "frequencies", freq)
    heading = _headings(path, data.get("headings", {}))

    b = _Reader(path, "body", data.get("body", {}))
    reference_point = b.vector("reference_point", 3)
    if reference_point is not None and abs(reference_point[1]) > 1e-9:
        raise b.fail("reference_point", data["body"]["reference_point"],
                     "a point on the centre plane (y = 0): the hull is meshed port/starboard symmetric")
    mass = b.number("mass", minimum=0.0)
    radii = b.vector("radii_of_gyration", 3, minimum=0.0)
    if (mass is None) != (radii is None):
        raise AnalysisFileError(f"{path}: [body] mass and radii_of_gyration go together (they define the "
                                "mass matrix stored with the database); give both or neither")

    out = _Reader(path, "output", data.get("output", {}))
    out_file = data.get("output", {}).get("file", f"{name}.nc")
    if not isinstance(out_file, str) or not out_file.endswith(".nc"):
        raise out.fail("file", out_file, "a netCDF file name ending in .nc")

    conditions = _conditions(path, data.get("conditions"), kind, geometry, water_depth)
    if "band" in mesh_table:
        mesh = attrs.evolve(mesh, bands=_bands(path, mesh_table["band"], omega, geometry["draft"]))
        if conditions:
            raise AnalysisFileError(f"{path}: [[mesh.band]] cannot be combined with [conditions] (give one mesh "
                                    "for a draft × trim set)")
    return HullSpec(path=path, name=name, kind=kind, mesh=mesh, rho=rho, g=g, water_depth=water_depth, **conditions,
                    omega=omega, zero_frequency=f.boolean("zero", True),
                    infinite_frequency=f.boolean("infinite", True), heading=heading,
                    reference_point=reference_point, cog=b.vector("cog", 3), mass=mass,
                    radii_of_gyration=radii, output=(folder / out_file), **geometry)


def _mesh_sizes(r: _Reader, draft: float) -> dict:
    """Panel size/counts and lid position of ``[mesh]`` or one ``[[mesh.band]]``."""
    sizes = {"panel_size": r.number("panel_size", minimum=0.0), "nx": r.integer("nx"), "ny": r.integer("ny"),
             "nz": r.integer("nz"), "n_girth": r.integer("n_girth"), "lid_z": r.number("lid_z"),
             "lid_panel_size": r.number("lid_panel_size", minimum=0.0)}
    if sizes["lid_z"] is not None and not -draft < sizes["lid_z"] <= 0:
        raise r.fail("lid_z", sizes["lid_z"], f"a lid elevation in (-draft, 0] = (-{draft:g}, 0] m relative to "
                     "the waterline")
    return sizes


def _bands(path: Path, value, omega: np.ndarray, draft: float) -> tuple[MeshBand, ...]:
    """``[[mesh.band]]`` tables → bands of increasing ``omega_min``, each holding at least one frequency."""
    if not isinstance(value, list) or not value or not all(isinstance(v, dict) for v in value):
        raise AnalysisFileError(f"{path}: [mesh] band = {value!r}: expected [[mesh.band]] tables "
                                "(omega_min = ..., panel_size = ...)")
    bands = []
    for i, table in enumerate(value):
        r = _Reader(path, f"mesh.band] [{i}", table)
        unknown = sorted(set(table) - set(_BAND_KEYS))
        if unknown:
            hint = difflib.get_close_matches(unknown[0], _BAND_KEYS, n=1)
            raise AnalysisFileError(f"{path}: unknown key [[mesh.band]] {unknown[0]} (band {i})"
                                    + (f" (did you mean {hint[0]!r}?)" if hint else "")
                                    + f"; expected one of {', '.join(_BAND_KEYS)}")
        low = r.number("omega_min", minimum=float(omega[0]), required=True)
        if bands and low <= bands[-1].omega_min:
            raise r.fail("omega_min", low, f"a frequency above the previous band's {bands[-1].omega_min:g} rad/s "
                         "(bands in increasing omega_min)")
        if not np.any(omega >= low):
            raise r.fail("omega_min", low, f"a frequency <= the highest of [frequencies], {omega[-1]:g} rad/s")
        bands.append(MeshBand(omega_min=low, **_mesh_sizes(r, draft)))
    for lower, upper in itertools.pairwise([*bands, None]):
        if upper is not None and not np.any((omega >= lower.omega_min) & (omega < upper.omega_min)):
            raise AnalysisFileError(f"{path}: [[mesh.band]] omega_min = {lower.omega_min:g} rad/s holds no frequency "
                                    f"of [frequencies] below the next band's {upper.omega_min:g} rad/s")
    return tuple(bands)


def _conditions(path: Path, table, kind: str, geometry: dict, water_depth: float) -> dict:
    """``[conditions] draft = [...], trim = [...]`` → the draft × trim set (empty without the table)."""
    if table is None:
        return {}
    c = _Reader(path, "conditions", table)
    drafts = c.vector("draft", minimum=0.0)
    trims = c.vector("trim")
    drafts = np.array([geometry["draft"]]) if drafts is None else drafts
    trims = np.zeros(1) if trims is None else trims
    for key, values in (("draft", drafts), ("trim", trims)):
        if np.unique(values).size != values.size:
            raise c.fail(key, table[key], "distinct values [m]")
    if kind == "wigley" and np.any(trims != 0):
        raise c.fail("trim", table["trim"], "all 0 for a Wigley hull (its shape is defined relative to its draft, "
                                            "so it cannot be meshed above the waterline and trimmed); use box or "
                                            "offsets")
    deepest = float(np.max(drafts) + np.max(np.abs(trims)) / 2)
    if geometry.get("depth") is not None and deepest > geometry["depth"]:
        raise c.fail("draft", table.get("draft", geometry["draft"]),
                     f"drafts whose deepest end (draft + |trim|/2 = {deepest:g} m) stays within the hull depth "
                     f"{geometry['depth']:g} m")
    if not deepest < water_depth:
        raise c.fail("draft", table.get("draft", geometry["draft"]),
                     f"conditions whose deepest end ({deepest:g} m) is above the sea bed "
                     f"(water_depth {water_depth:g} m)")
    return {"condition_drafts": tuple(float(d) for d in np.sort(drafts)),
            "condition_trims": tuple(float(t) for t in np.sort(trims))}
