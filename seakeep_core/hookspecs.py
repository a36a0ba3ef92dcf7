"""Hook specifications: one hook per kind of extension (DESIGN.md §3).

A plugin is a module of functions decorated with :data:`seakeep_core.hookimpl`, named in the
entry-point group ``seakeep`` of its distribution::

    [project.entry-points.seakeep]
    my_plugin = "my_package.plugin"

Each hook takes no arguments and returns a list of *component classes* (or, for criteria packs,
pack files). The registry keys components by their ``name`` class attribute; two components of
one kind with one name are an error naming both sources. Hooks are called with keyword arguments
only, so new opt-in arguments can be added later without breaking plugins.
"""

from __future__ import annotations

import pluggy

PROJECT_NAME = "seakeep"
hookspec = pluggy.HookspecMarker(PROJECT_NAME)
hookimpl = pluggy.HookimplMarker(PROJECT_NAME)


@hookspec
def seakeep_hydrodb_engines():
    """Return hydrodynamic-database engine classes.

    Returns
    -------
    list of type[seakeep_core.HydroDBEngine]
        Classes with ClassVars ``name`` (what users pass as ``engine=``), ``description`` and
        ``suffixes``; a cheap ``guess_can_open(path) -> bool`` that never raises; and
        ``open(path, **options) -> HydroDB`` returning a database in the seakeep schema
        (SI units: ω in rad/s, headings in rad, speeds in m/s, forces per unit wave amplitude).
        The core validates what ``open`` returns and stamps the engine name and version.

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_damping_models():
    """Return damping-model classes (additional, possibly amplitude-dependent, damping).

    Returns
    -------
    list of type[seakeep_core.DampingModel]
        Frozen attrs classes with ClassVars ``name`` and ``description`` implementing
        ``_damping(context) -> ndarray`` of additional damping [N·s/m, N·m·s/rad] with shape
        ``(..., 6, 6)`` over the context's encounter frequencies. Amplitude-dependent models
        set ``amplitude_dependent = True`` and read ``context.roll_velocity_std`` [rad/s].

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_responses():
    """Return response classes (transfer functions built from a motion RAO).

    Returns
    -------
    list of type[seakeep_core.Response]
        Frozen attrs classes with ClassVars ``name``, ``description``, ``units`` (SI) and
        ``statistic`` (``"amplitude"`` or ``"probability"``), implementing
        ``_transfer(motions) -> xarray.DataArray`` with dims ``omega, heading, speed``
        (complex, per unit wave amplitude).

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_spectra():
    """Return wave-spectrum classes.

    Returns
    -------
    list of type[seakeep_core.Spectrum]
        Frozen attrs classes with ClassVars ``name`` and ``description`` implementing
        ``_density(omega) -> ndarray``: the one-sided spectral density S(ω) [m²·s/rad] at
        circular frequencies ω [rad/s].

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_spreading_functions():
    """Return directional-spreading classes.

    Returns
    -------
    list of type[seakeep_core.Spreading]
        Frozen attrs classes with ClassVars ``name`` and ``description`` implementing
        ``_density(relative_direction) -> ndarray``: D(θ − θ_mean) [1/rad], normalised so that
        its integral over a full circle is 1.

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_criteria_packs():
    """Return criteria packs for vessel types.

    Returns
    -------
    list of seakeep_core.CriteriaPack
        Packs built with ``seakeep_core.load_pack(path, kinds=...)`` from TOML pack files
        (``schema_version``, ``name``, ``version``, ``vessel_types``, ``source`` and
        ``[[criterion]]`` tables naming a criterion ``kind``; pass the plugin's own kinds as
        ``kinds``). Packs are data: a new pack needs no code, only a file and this call. A
        path is refused: the registry does not parse packs (it does not depend on
        ``seakeep_core.criteria``).

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_criterion_kinds():
    """Return criterion-kind classes (how a statistic is compared with an allowable value).

    Returns
    -------
    list of type[seakeep_core.Criterion]
        Frozen attrs classes with ClassVars ``name`` and ``description``; the ``kind`` key of a
        ``[[criterion]]`` table in a pack selects one by name.

    .. versionadded:: 0.1
    """


@hookspec
def seakeep_commands():
    """Return command classes (``seakeep <name>`` subcommands).

    Returns
    -------
    list of type[seakeep_core.commands.Command]
        Classes with ClassVars ``name`` (the subcommand) and ``description`` (its help line) implementing
        the classmethods ``add_arguments(parser)`` and ``run(args, progress) -> int``. A name the core CLI
        already uses is an error.

    .. versionadded:: 0.1
    """
