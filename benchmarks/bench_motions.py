"""Benchmark: motion RAOs for 100 ω × 36 headings × 6 speeds, and the shipped example's motions step.

1. The whole `solve_motions` call on a synthetic database's own grid (``refine=False``) and its ratio to the
   batched `numpy.linalg.solve` of the same (21 600 × 6 × 6) systems. Goal: whole call < 0.2 s on 2 cores.
2. The shipped monohull's motions step (Ikeda roll damping stochastically linearised in the
   short-crested design sea, 60 ω × 48 headings × 3 speeds) and its ratio to one linear solve of the
   same grid (the damping without its amplitude-dependent model), on the grid refined around the
   resonances (the default) and on the database's grid. Goal: < 1 s.
"""

from __future__ import annotations

import time

import numpy as np

import seakeep_core as sk


def _database(n_omega=100, n_heading=37):  # the database keeps 0–360° inclusive; the solve takes 36
    omega = np.linspace(0.1, 3.0, n_omega)
    heading = np.linspace(0.0, np.pi, (n_heading + 1) // 2)  # 0–180°, expanded to 360° by symmetry
    rng = np.random.default_rng(1)
    a = np.diag([1e6, 2e6, 3e6, 4e7, 5e9, 5e9]) * (1 + 0.1 * np.sin(omega))[:, None, None]
    b = np.diag([1e4, 2e4, 5e5, 1e5, 1e8, 1e8]) * np.exp(-((omega - 1.0) ** 2))[:, None, None]
    f = (rng.normal(size=(n_omega, heading.size, 6)) + 1j * rng.normal(size=(n_omega, heading.size, 6))) * 1e6
    f[:, 0, [1, 3, 5]] = 0.0
    f[:, -1, [1, 3, 5]] = 0.0
    c = np.diag([0, 0, 2e7, 0, 0, 0])
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=a, radiation_damping=b, excitation=f,
                          hydrostatic_stiffness=c, displacement_volume=1e4, lpp=120.0, beam=20.0, draft=6.0)
    return sk.HydroDB(ds)


def _best(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    db = _database()
    lc = sk.LoadingCondition(mass=1.025e7, cog=(60.0, 0.0, 7.0), radii_of_gyration=(7.0, 30.0, 30.0), gmt=1.5,
                             gml=150.0)
    speeds = np.linspace(0.0, 7.5, 6)
    headings = np.deg2rad(np.arange(0, 360, 10.0))  # 36: 360° is 0° (a repeat is refused)
    damping = sk.damping("linear", fraction={"roll": 0.05})
    # refine=False: part 1 times the solver on the database grid; the refinement is timed in part 2
    rao = sk.solve_motions(db, lc, damping=damping, speeds=speeds, headings=headings, checks=None, refine=False)
    n = rao.data.shape[0] * rao.data.shape[1] * rao.data.shape[2]
    z = np.random.default_rng(0).normal(size=(n, 6, 6)) + 1j * np.eye(6) * 10
    rhs = np.ones((n, 6, 1), complex)
    t_solve = _best(lambda: np.linalg.solve(z, rhs))
    t_call = _best(lambda: sk.solve_motions(db, lc, damping=damping, speeds=speeds, headings=headings, refine=False))
    print(f"systems: {n} (omega {rao.data.shape[0]} x headings {rao.data.shape[1]} x speeds {rao.data.shape[2]})")
    print(f"batched numpy.linalg.solve alone: {1e3 * t_solve:8.1f} ms")
    print(f"solve_motions (whole call):       {1e3 * t_call:8.1f} ms   ratio {t_call / t_solve:5.1f}x"
          f"   goal < 200 ms: {'met' if t_call < 0.2 else 'NOT met'}")
    example()


def example():
    """The shipped example's motions step against one linear solve of the same grid."""
    import warnings
    from pathlib import Path

    from seakeep_core.analysis import load_analysis

    warnings.simplefilter("ignore", sk.SeakeepWarning)
    a = load_analysis(Path(__file__).resolve().parents[1] / "examples" / "monohull" / "analysis.toml")
    sea = a.sea_states[a.linearise_in]
    common = {"speeds": a.speeds, "headings": a.headings, "speed_method": a.speed_method}
    linear = [d for d in a.damping if not d.amplitude_dependent]
    for refine in (True, False):
        rao = sk.solve_motions(a.hydrodb, a.loading, damping=a.damping, sea_state=sea, refine=refine, **common)
        t_sl = _best(lambda r=refine: sk.solve_motions(a.hydrodb, a.loading, damping=a.damping, sea_state=sea,
                                                       refine=r, **common), repeat=3)
        t_lin = _best(lambda o=rao.omega: sk.solve_motions(a.hydrodb, a.loading, damping=linear, omegas=o,
                                                           refine=False, **common), repeat=3)
        shape = " x ".join(str(n) for n in rao.data.shape[:3])
        grid = "refined around resonances" if refine else "database grid, refine=False"
        print(f"example motions step ({shape}, {grid}; stochastic linearisation, {rao.info['iterations']} "
              "iterations):")
        print(f"  one linear solve of the same grid: {1e3 * t_lin:8.1f} ms")
        print(f"  with stochastic linearisation:     {1e3 * t_sl:8.1f} ms   ratio {t_sl / t_lin:5.1f}x"
              f"   goal < 1 s: {'met' if t_sl < 1.0 else 'NOT met'}")


if __name__ == "__main__":
    main()
