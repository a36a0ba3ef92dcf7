"""Digital twin of the shipped monohull: which parameter to tune, and the joint estimate (seed 002, issue 14).

Synthetic "measurements" of P90 3-hour maxima (heave velocity at a crane tip, roll angle) are made
with a known true model, then the base model is tuned to them, following seed 002's logic:

1. one measurement cannot identify the true parameter — GMT, roll damping and XCG each reproduce it;
2. a second sea state excludes XCG (a loading-condition parameter must agree across sea states; roll damping,
   sea-state dependent, may not, so it stays a candidate);
3. a second response type (the roll angle beside the tip's heave velocity) in one sea state identifies
   GMT: only its two values agree;
4. the joint estimate (``seakeep_core.tuning.estimate``) with measurement noise from 3-hour records recovers
   GMT and the additional roll damping together, with uncertainty.

Run:  python examples/digital_twin/digital_twin.py [--quick] [--out FOLDER]
(about 15 min on a busy machine; ``--quick`` replaces Ikeda's roll damping by a linear one and uses fewer values:
about 2 min).
Figures: docs/figures/digital_twin_*.png by default.
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.factories import response
from seakeep_core.tuning import (
    PARAMETERS,
    Measurement,
    Prior,
    TuningModel,
    common_grid,
    estimate,
    identify,
    predict,
    with_grid,
)
from seakeep_core.tuning._run import plot_posterior

HERE = Path(__file__).resolve().parent
ANALYSIS = HERE.parent / "monohull" / "analysis.toml"
FIGURES = HERE.parents[1] / "docs" / "figures"
TIP = (58.0, -14.0, 25.0)         # m: a crane tip amidships, 5 m outboard of the starboard side, 25 m up
HEADING_DEG = 240.0               # ship heading; waves going to 0° meet it at β = 120° (seed 002's heading)
SPEED_KN = 10.0
BASE_GMT = 0.71                   # m, the analysis file's
TRUE_GMT = 0.80                   # m: the "real" ship is 0.09 m stiffer than the model
TRUE_DAMPING = 0.08               # additional roll damping of the truth in step 4 (fraction of critical)
RANGES = {"gmt": (0.45, 1.3), "damping_roll": (0.0, 0.3), "xcg": (52.0, 64.0)}
TOLERANCE = 0.02                  # identified values agree within 2 % of the range


def sea(hs: float, tp: float) -> sk.SeaState:
    """A long-crested JONSWAP sea (γ 3.3) going to 0° [m, s]."""
    return sk.SeaState.from_components([(sk.spectrum("jonswap", hs=hs, tp=tp), 0.0, None)])


SS1, SS2 = sea(3.0, 14.0), sea(3.0, 9.8)   # seed 002: Tz 10 s (Tp ≈ 14 s) and Tz 7 s (Tp ≈ 9.8 s)


def base_model(quick: bool = False) -> TuningModel:
    """The monohull of examples/monohull/analysis.toml with the heave velocity at the tip, at 10 kn, on the
    refined frequency grid of the study (:func:`study_grid`).

    ``quick``: Ikeda's roll damping replaced by 5 % of critical, linear (one solve for all sea states), and only
    the wave headings the measurements need.
    """
    model = TuningModel.from_analysis(ANALYSIS)  # refine = true (the analysis' default)
    tip = response("point_velocity", point=TIP, axis="z", label="vel_z@tip")
    model = model.evolve(responses=(*model.responses, tip), speeds=[sk.conventions.knots_to_ms(SPEED_KN)])
    if quick:
        model = model.evolve(damping=(sk.damping("linear", fraction={"heave": 0.02, "pitch": 0.02, "roll": 0.05}),),
                             linearise_in=None, headings=np.deg2rad([90.0, 120.0, 150.0]))
    return with_grid(model, study_grid(model))


def study_grid(model, n: int = 5) -> np.ndarray:
    """ONE refined ω grid [rad/s] for the whole study (truth, every identification, the joint estimate).

    Planned from the refined grids of the model at ``n`` values across each range of :data:`RANGES` and at the
    truths (``seakeep_core.tuning.common_grid``). Each identify/estimate would otherwise plan its own (one grid
    per call); sharing one makes the synthetic truth and the model agree exactly at the true parameters.
    """
    planned = [model, model.with_values({"gmt": TRUE_GMT, "damping_roll": TRUE_DAMPING})]
    planned += [model.with_values({name: v}) for name, (low, high) in RANGES.items() for v in np.linspace(low, high, n)]
    return common_grid(planned, model.speeds)


def measure(model, items, *, rng=None, duration: float = 10800.0) -> list[Measurement]:
    """Synthetic measurements of ``model``: (label, response, sea, heading_deg) → P90 3-h maxima.

    With ``rng`` each value gets the sampling noise of a ``duration`` record (the std is then known).
    """
    from seakeep_core.tuning import measurement_noise

    plain = [Measurement(r, s, value=1.0, ship_heading_deg=h, speed_kn=SPEED_KN, duration=duration, name=n)
             for n, r, s, h in items]
    values = predict(model, plain)
    std = measurement_noise(model, plain) if rng is not None else [None] * len(plain)
    if rng is not None:
        values = values + std * rng.standard_normal(values.size)
    return [Measurement(m.response, m.sea_state, value=v, ship_heading=m.ship_heading, speed=m.speed,
                        duration=duration, name=m.name, std=s) for m, v, s in zip(plain, values, std, strict=True)]


def roots(ident, name: str) -> list[list[float]]:
    """The values of ``name`` reproducing each measurement of an :class:`~seakeep_core.tuning.Identification`."""
    table = ident.table["roots"].sel(parameter=name).values
    return [[float(r) for r in row[np.isfinite(row)]] for row in table]


def joint_estimate(model, rng, quick: bool):
    """Step 4: noisy measurements of a truth with GMT and roll damping changed; three parameters estimated."""
    truth = model.with_values({"gmt": TRUE_GMT, "damping_roll": TRUE_DAMPING})
    seas = [(f"Tp {tp:g} s", sea(3.0, tp)) for tp in ((9.8, 14.0) if quick else (8.0, 9.8, 12.0, 14.0))]
    headings = (240.0, 270.0) if quick else (210.0, 240.0, 270.0)
    items = [(f"{r} {sn} β {np.mod(-h, 360):.0f}°", r, s, h) for sn, s in seas for h in headings
             for r in ("vel_z@tip", "roll")]
    measured = measure(truth, items, rng=rng)
    priors = [Prior("gmt", BASE_GMT, 0.2), Prior("damping_roll", 0.02, 1.0),
              Prior("xcg", model.value("xcg"), 1.0)]
    return estimate(model, measured, priors), measured


def run(quick: bool = False, out: Path | None = None, seed: int = 1) -> dict:
    """Steps 1–4; returns the identified values, verdicts and the posterior; writes the figures to ``out``."""
    n_scan = 7 if quick else 13
    model = base_model(quick)
    truth = model.with_values({"gmt": TRUE_GMT})
    v1, v2, r1 = measure(truth, [("V_P90 SS1", "vel_z@tip", SS1, HEADING_DEG),
                                 ("V_P90 SS2", "vel_z@tip", SS2, HEADING_DEG),
                                 ("roll P90 SS1", "roll", SS1, HEADING_DEG)])
    steps = {key: identify(model, ms, RANGES, n_scan=n_scan, tolerance=TOLERANCE, xtol=1e-4, rtol=1e-6)
             for key, ms in (("one_measurement", [v1]), ("two_sea_states", [v1, v2]), ("two_responses", [v1, r1]))}
    posterior, measured = joint_estimate(model, np.random.default_rng(seed), quick)
    result = {key: {n: ident.verdict(n) for n in RANGES} for key, ident in steps.items()}
    result.update(roots={n: roots(steps["two_sea_states"], n) + roots(steps["two_responses"], n)[1:]
                         for n in RANGES}, posterior=posterior, measured=measured, identification=steps)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        plot_identification(result, out / "digital_twin_identification.png")
        plot_posterior(posterior, out / "digital_twin_posterior.png",
                       truth={"gmt": TRUE_GMT, "damping_roll": TRUE_DAMPING, "xcg": model.value("xcg")},
                       title=f"Joint estimate from {posterior.observed.size} noisy P90 measurements (3-h records)")
    return result


LABELS = {"gmt": "GMT [m]", "damping_roll": "additional roll damping ζ [-]", "xcg": "XCG [m]"}


def plot_identification(result, path: Path) -> None:
    """Seed 002 Tables 5–8 as a figure: per candidate, the value each measurement asks for."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = ["V_P90 tip, SS1", "V_P90 tip, SS2", "roll P90, SS1"]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), constrained_layout=True)
    for ax, (name, roots) in zip(axes, result["roots"].items(), strict=True):
        for k, values in enumerate(roots):
            if values:
                ax.plot(values, [k] * len(values), "o", ms=8, color=f"C{k}")
            else:
                ax.text(np.mean(RANGES[name]), k, "no value in range", ha="center", va="center", color="0.4")
        if name == "gmt":
            ax.axvline(TRUE_GMT, color="k", ls="--", lw=1, label="true GMT")
            ax.legend(loc="lower right")
        ax.set_xlim(*RANGES[name])
        ax.set_yticks(range(3), names if name == "gmt" else [""] * 3)
        ax.set_ylim(-0.6, 2.6)
        ax.set_xlabel(LABELS[name])
        ax.grid(alpha=0.3)
        ax.set_title(f"{name}: value reproducing each measurement", fontsize=10)
    fig.suptitle("Which parameter explains the measurements? (monohull, 10 kn, β = 120°)")
    fig.savefig(path, dpi=130)
    plt.close(fig)


def report(result) -> str:
    """The four conclusions as text."""
    def show(key):
        return ", ".join(f"{n}: {v}" for n, v in result[key].items())

    lines = ["1. one measurement (V_P90 at the tip in SS1) — " + show("one_measurement") + "; values: "
             + ", ".join(f"{n} = {', '.join(f'{x:.4g}' for x in r[0]) or 'none'}" for n, r in result["roots"].items()),
             "2. V_P90 at the tip in SS1 and SS2 — " + show("two_sea_states"),
             "3. V_P90 at the tip and roll P90 in SS1 — " + show("two_responses")]
    post = result["posterior"]
    lines.append(f"4. joint estimate from {post.observed.size} noisy measurements:")
    for j, name in enumerate(post.names):
        lines.append(f"   {name}: {post.value[j]:.4g} {PARAMETERS[name].units} (95 % {post.lower[j]:.4g} – "
                     f"{post.upper[j]:.4g}), {post.identifiability.verdict[name]}")
    lines.append(f"   Fisher rank {post.identifiability.rank} of {len(post.names)}, condition "
                 f"{post.identifiability.condition:.3g}, correlated pairs {post.identifiability.correlated}")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="linear roll damping and fewer values (about 1 min)")
    parser.add_argument("--out", type=Path, default=FIGURES, help="folder for the figures")
    args = parser.parse_args()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        print(report(run(args.quick, args.out)))


if __name__ == "__main__":
    main()
