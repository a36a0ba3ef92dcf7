"""The :class:`CriteriaPack`: a named, versioned set of criteria with options (read by :func:`load_pack`).

The TOML layout, the value forms and the options are documented in ``_loader.py`` and docs/criteria.md.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import attrs

from .._suggest import did_you_mean
from ..components import DataComponent
from ..errors import InputError
from ._criterion import Criterion
from ._spec import build_criterion
from ._values import INTERPOLATION_RULES, MissingOption, choices_of, resolve_value

SCHEMA_VERSION = 1
#: options every pack accepts
BUILTIN_OPTIONS: dict[str, str] = {
    "safety_margin": "fraction of the allowable response level allowed: a number, or a table id -> number",
    "responses": "table pack response label -> your response label",
    "exclude": "ids of criteria to leave out",
    "interpolation": "rule for interpolated values: 'linear' (default), 'geometric' or f(x, xp, fp)",
}


@attrs.frozen(eq=False)
class CriteriaPack(DataComponent):
    """A named, versioned set of criteria (built by :func:`load_pack`; configure with :meth:`configure`).

    Attributes
    ----------
    name, version, description, source : str
        Identity and provenance (``name`` matches ``^[a-z][a-z0-9_-]*$``).
    vessel_types : tuple of str
        Vessel types the pack is meant for.
    specs : tuple of dict
        The ``[[criterion]]`` tables (after ``extends`` merging), values in the file's units.
    kinds : mapping of str to type
        Criterion kind classes used by the specs.
    option_specs : mapping of str to dict
        Declared options (``description``, ``default`` in SI).
    options : mapping of str to object
        Options set by :meth:`configure` (SI).
    parameters_spec : mapping
        The ``[parameters]`` table (constants of the pack, e.g. a motion period).
    origin : str
        File the pack was read from.
    """

    kind: ClassVar[str] = "criteria_pack"
    name: str
    version: str
    description: str
    source: str
    vessel_types: tuple[str, ...]
    specs: tuple[Mapping[str, Any], ...]
    kinds: Mapping[str, type[Criterion]]
    option_specs: Mapping[str, Mapping[str, Any]] = attrs.field(factory=dict)
    options: Mapping[str, Any] = attrs.field(factory=dict)
    parameters_spec: Mapping[str, Any] = attrs.field(factory=dict)
    origin: str = "<memory>"
    schema_version: int = SCHEMA_VERSION

    def __repr__(self) -> str:
        return f"CriteriaPack({self.name!r}, version={self.version!r}, criteria={list(self.ids)})"

    # -- options ------------------------------------------------------------------------------
    @property
    def option_names(self) -> tuple[str, ...]:
        """Every option :meth:`configure` accepts."""
        return tuple(sorted(set(self.option_specs) | set(BUILTIN_OPTIONS)))

    def _effective_options(self) -> dict[str, Any]:
        out = {k: v.get("default") for k, v in self.option_specs.items()}
        out.update(self.options)
        return out

    def configure(self, **options) -> CriteriaPack:
        """A copy with options set (SI units), e.g. ``configure(length=150.0, safety_margin=0.75)``.

        Raises
        ------
        InputError
            For an unknown option (naming the allowed ones) or an impossible value.
        """
        choices: dict[str, set[str]] = {}
        for value in [v for spec in self.specs for v in spec.values()] + list(self.parameters_spec.values()):
            for k, v in choices_of(value).items():
                choices.setdefault(k, set()).update(v)
        for key, value in options.items():
            if key not in self.option_names:
                raise InputError(f"criteria pack {self.name!r}: unknown option {key!r}"
                                 f"{did_you_mean(key, self.option_names)}; options: {', '.join(self.option_names)}")
            self._check_option(key, value, choices)
        return attrs.evolve(self, options={**self.options, **options})

    def _check_option(self, key: str, value: Any, choices: Mapping[str, set[str]]) -> None:
        where = f"criteria pack {self.name!r}: option {key}"
        if key == "interpolation":
            if not (callable(value) or value in INTERPOLATION_RULES):
                raise InputError(f"{where}={value!r}; expected one of {INTERPOLATION_RULES} or a callable")
        elif key == "responses":
            labels = {s["response"] for s in self.specs}
            if not isinstance(value, Mapping) or not all(isinstance(v, str) for v in value.values()):
                raise InputError(f"{where}: expected a mapping pack label -> response label, got {value!r}")
            for label in value:
                if label not in labels:
                    raise InputError(f"{where}: the pack has no response {label!r}{did_you_mean(label, labels)};"
                                     f" its responses: {', '.join(sorted(labels))}")
        elif key == "exclude":
            ids = [value] if isinstance(value, str) else list(value)
            for i in ids:
                if i not in {s["id"] for s in self.specs}:
                    raise InputError(f"{where}: no criterion {i!r}{did_you_mean(i, self.all_ids)}")
        elif key == "safety_margin":
            items = value.items() if isinstance(value, Mapping) else [("*", value)]
            for i, v in items:
                if i != "*" and i not in self.all_ids:
                    raise InputError(f"{where}: no criterion {i!r}{did_you_mean(i, self.all_ids)}")
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < float("inf"):
                    raise InputError(f"{where}: expected a number > 0, got {v!r}")
        elif key in choices:
            if value not in choices[key]:
                raise InputError(f"{where}={value!r}; expected one of {sorted(choices[key])}"
                                 f"{did_you_mean(value, choices[key])}")
        elif isinstance(value, bool) or not isinstance(value, (int, float)) or value != value:
            raise InputError(f"{where}: expected a number (SI units), got {value!r}")

    # -- criteria -----------------------------------------------------------------------------
    @property
    def all_ids(self) -> tuple[str, ...]:
        """Ids of every criterion of the pack, excluded ones too."""
        return tuple(s["id"] for s in self.specs)

    @property
    def ids(self) -> tuple[str, ...]:
        """Ids of the criteria in use (not excluded)."""
        exclude = self.options.get("exclude") or ()
        exclude = {exclude} if isinstance(exclude, str) else set(exclude)
        return tuple(i for i in self.all_ids if i not in exclude)

    @property
    def criteria(self) -> tuple[Criterion, ...]:
        """The criteria in use, built with the configured options (SI).

        Raises
        ------
        InputError
            If a criterion needs an option that is not set (the message names the criterion, the
            option and how to set or exclude it).
        """
        options = self._effective_options()
        rename = options.get("responses") or {}
        margin = options.get("safety_margin")
        out, missing = [], {}
        for spec in self.specs:
            if spec["id"] not in self.ids:
                continue
            m = margin.get(spec["id"]) if isinstance(margin, Mapping) else margin
            where = f"criteria pack {self.name!r} ({self.origin}), criterion {spec['id']!r}"
            try:
                out.append(build_criterion(spec, self.kinds[spec["kind"]], options,
                                           response=rename.get(spec["response"], spec["response"]),
                                           safety_margin=m, where=where))
            except MissingOption as exc:
                missing.setdefault(exc.option, []).append(spec["id"])
        if missing:
            lines = [f"{opt!r} ({self.option_specs.get(opt, {}).get('description', 'no description')}) for "
                     f"{', '.join(map(repr, ids))}" for opt, ids in missing.items()]
            raise InputError(f"criteria pack {self.name!r} needs option(s): {'; '.join(lines)}. Set them with "
                             f"pack.configure(...) (SI units) or leave criteria out with configure(exclude=[...])")
        return tuple(out)

    def __iter__(self):
        return iter(self.criteria)

    def __len__(self) -> int:
        return len(self.ids)

    def __getitem__(self, criterion_id: str) -> Criterion:
        for c in self.criteria:
            if c.id == criterion_id:
                return c
        raise KeyError(f"criteria pack {self.name!r} has no criterion {criterion_id!r}"
                       f"{did_you_mean(criterion_id, self.ids)}")

    def parameter(self, name: str) -> float:
        """A constant of the pack's ``[parameters]`` table in SI (``<name>_units`` converted)."""
        if name not in self.parameters_spec:
            raise KeyError(f"criteria pack {self.name!r} has no parameter {name!r}"
                           f"{did_you_mean(name, self.parameters_spec)}")
        from ._units import parse_units

        where = f"criteria pack {self.name!r}, parameter {name!r}"
        number, from_option = resolve_value(self.parameters_spec[name], self._effective_options(), where)
        units = self.parameters_spec.get(f"{name}_units")
        return number if from_option or units is None else number * parse_units(units, where=where)[1]

    def describe(self) -> str:
        """A Markdown table of the criteria as written in the pack (edge units)."""
        rows = ["| id | kind | response | allowable | units |", "| --- | --- | --- | --- | --- |"]
        for spec in self.specs:
            rows.append(f"| {spec['id']} | {spec['kind']} | {spec['response']} | {_show(spec['allowable'])} | "
                        f"{spec.get('units', '-')} |")
        return f"**{self.name}** {self.version}: {self.description}\n\nSource: {self.source}\n\n" + "\n".join(rows)


def _show(value) -> str:
    if not isinstance(value, Mapping):
        return f"{value:g}"
    if "option" in value:
        return f"option `{value['option']}`"
    if "interpolate" in value:
        pairs = ", ".join(f"{y:g} at {x:g}" for x, y in zip(value["x"], value["y"], strict=True))
        return f"{pairs} ({value['interpolate']})"
    return ", ".join(f"{k}: {v:g}" for k, v in value["values"].items())
