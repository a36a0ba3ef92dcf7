"""RAO plots mark the resonances: where the encounter frequency equals a natural frequency."""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.conventions import encounter_frequency
from seakeep_core.plotting import plot_rao, resonance_omegas


def _rao(speeds):
    omega = np.linspace(0.2, 2.0, 60)
    heading = np.deg2rad(np.arange(0, 360, 45.0))
    a = np.broadcast_to(np.diag([1e4, 1e4, 1e5, 4e6, 1e8, 1e8]), (omega.size, 6, 6))
    b = np.broadcast_to(np.diag([1e3, 1e3, 1e5, 1e5, 1e7, 1e7]), (omega.size, 6, 6))
    f = np.zeros((omega.size, heading.size, 6), complex)
    f[..., 2:5] = [5e5, 1e6, 1e6]
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=a, radiation_damping=b, excitation=f,
                          hydrostatic_stiffness=np.diag([0, 0, 1e6, 0, 0, 0]), rho=1025.0, g=9.81,
                          displacement_volume=1e5 / 1025, source={"engine": "test"})
    lc = sk.LoadingCondition(mass=1e5, cog=(0, 0, 0), inertia=np.diag([2e7, 1e8, 1e8]), gmt=3e7 / (9.81 * 1e5),
                             gml=100.0)
    with pytest.warns(sk.SeakeepWarning) if max(speeds) > 0 else _nothing():
        return sk.solve_motions(sk.HydroDB(ds), lc, speeds=speeds)


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_resonance_at_zero_speed_is_the_natural_frequency():
    """Source: the definition ωn = 2π/Tn (zero speed: ωe = ω); the root found on the grid equals it to 1e-9."""
    rao = _rao([0.0])
    w = resonance_omegas(rao, "roll", 2, 0)
    assert w.size == 1 and w[0] == pytest.approx(2 * np.pi / rao.natural_periods["roll"], rel=1e-9)


def test_resonances_at_forward_speed_satisfy_the_encounter_relation(tmp_path):
    """Source: ωe = ω − ω²U cos β / g (deep water). Every root returned satisfies |ωe| = ωn to the
    grid's linear interpolation (1e-3 relative); in beam seas ωe = ω, so the root is ωn; the plot is written."""
    rao = _rao([0.0, 6.0])
    wn = 2 * np.pi / rao.natural_periods["roll"]
    found = 0
    for j in range(rao.heading.size):
        for w in resonance_omegas(rao, "roll", j, 1):
            we = encounter_frequency(w, rao.heading[j], 6.0, np.inf, 9.81)
            assert abs(we) == pytest.approx(wn, rel=1e-3)
            found += 1
    assert found >= 3
    beam = resonance_omegas(rao, "roll", 2, 1)  # β = 90°: ωe = ω
    assert beam.size == 1 and beam[0] == pytest.approx(wn, rel=1e-6)
    assert plot_rao(rao, tmp_path / "rao.png", speed_index=1).stat().st_size > 0


def test_figures_of_several_speeds_equal_one_figure_per_speed(tmp_path):
    """plot_rao_speeds reuses one figure's axes for every speed: each PNG must have the same pixels as
    plot_rao drawing that speed alone in a new figure (exact; so nothing of a previous speed — curves,
    markers, amplitude scale, title — is left behind)."""
    import matplotlib.image as mpimg

    from seakeep_core.plotting import plot_rao_speeds

    rao = _rao([0.0, 6.0])
    together = plot_rao_speeds(rao, {0: tmp_path / "a0.png", 1: tmp_path / "a1.png"},
                               titles={0: "at rest", 1: "6 m/s"})
    for s, title in enumerate(("at rest", "6 m/s")):
        alone = plot_rao(rao, tmp_path / f"b{s}.png", speed_index=s, title=title)
        np.testing.assert_array_equal(mpimg.imread(together[s]), mpimg.imread(alone))
