"""``seakeep tune``: run a checked tune file (estimate / identify / sweep) and write tables, netCDF and figures."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._outdir import output_directory, relative_path
from ..analysis._output import write_csv
from ..plotting import _pyplot


def run_tune(tf, out_dir, *, progress=None, overwrite: bool = False) -> list[str]:
    """Run a checked tune file (:func:`~seakeep_core.tuning._file.load_tune`) and write into ``out_dir``.

    Returns the names of the files written. The folder follows the rules of ``seakeep run``: written
    atomically, replacing only a folder seakeep wrote unless ``overwrite`` (docs/analysis-file.md).
    """
    report = progress or (lambda *a: None)
    result = {"estimate": _estimate, "identify": _identify, "sweep": _sweep}[tf.mode](tf, report)
    out_dir = Path(out_dir)
    command = f"seakeep tune {relative_path(tf.file, out_dir.resolve().parent)}"
    with output_directory(out_dir, overwrite=overwrite, command=command) as tmp:
        lines = result(tmp)
        files = sorted(p.name for p in tmp.iterdir())
        header = [f"# {tf.title}", "", f"mode: {tf.mode}; {len(tf.measurements)} measurements; parameters: "
                  + ", ".join(p.name if hasattr(p, "name") else p[0] for p in tf.parameters), ""]
        (tmp / "summary.md").write_text("\n".join([*header, *lines, "", "files: " + ", ".join([*files, "summary.md"])])
                                        + "\n", encoding="utf-8")
        files = sorted(p.name for p in tmp.iterdir())
    return files


def _estimate(tf, report):
    from ._estimate import estimate

    o = tf.options
    post = estimate(tf.model, tf.measurements, tf.parameters, method=o["method"], mcmc=o["mcmc"],
                    mcmc_steps=o["mcmc_steps"], max_iterations=o["max_iterations"], progress=report)
    units = [tf.model.response(m.response).units for m in tf.measurements]

    def write(tmp: Path) -> list[str]:
        rows = [(n, u, float(post.value[j]), float(post.std[j]), float(post.lower[j]), float(post.upper[j]),
                 p.kind, float(p.mean), float(p.std), post.identifiability.verdict[n],
                 post.identifiability.shrinkage[n])
                for j, (n, u, p) in enumerate(zip(post.names, post.units, post.priors, strict=True))]
        write_csv(tmp / "posterior.csv", ["parameter", "units", "value", "std", "lower_95", "upper_95", "prior_kind",
                                          "prior_mean", "prior_std", "verdict", "shrinkage"], rows)
        write_csv(tmp / "correlation.csv", ["parameter", *post.names],
                  [(n, *(float(c) for c in post.correlation[j])) for j, n in enumerate(post.names)])
        write_csv(tmp / "measurements.csv", ["measurement", "response", "statistic", "units", "observed", "std",
                                             "predicted", "normalised_residual"],
                  [(m.name, m.response, m.statistic, u, float(post.observed[i]), float(post.sigma[i]),
                    float(post.predicted[i]), float((post.observed[i] - post.predicted[i]) / post.sigma[i]))
                   for i, (m, u) in enumerate(zip(tf.measurements, units, strict=True))])
        post.to_dataset().to_netcdf(tmp / "posterior.nc", engine="h5netcdf")
        plot_posterior(post, tmp / "posterior.png")
        plot_fit(post, units, tmp / "fit.png")
        ident = post.identifiability
        lines = ["| parameter | estimate | 95 % interval | verdict |", "|---|---|---|---|"]
        lines += [f"| {n} | {post.value[j]:.4g} {u} | {post.lower[j]:.4g} – {post.upper[j]:.4g} {u} | "
                  f"{ident.verdict[n]} |" for j, (n, u) in enumerate(zip(post.names, post.units, strict=True))]
        lines += ["", f"χ² of the data {post.chi2:.3g} for {post.observed.size} measurements; "
                  f"{post.iterations} iterations", f"Fisher information (prior-scaled): rank {ident.rank} of "
                  f"{len(post.names)}, condition number {ident.condition:.3g}"]
        lines += [f"correlated pair: {a} – {b}, ρ = {r:.3f}" for a, b, r in ident.correlated]
        lines += ["uninformative direction: " + ", ".join(f"{k} {v:+.2f}" for k, v in d.items())
                  for d in ident.null_directions]
        if post.samples is not None:
            lines += ["", "MCMC (emcee) check: " + ", ".join(
                f"{n} mean {post.samples[:, j].mean():.4g}, std {post.samples[:, j].std():.3g}"
                for j, n in enumerate(post.names))]
        return lines

    return write


def _identify(tf, report):
    from ._identify import identify

    o = tf.options
    ident = identify(tf.model, tf.measurements, dict(tf.parameters), n_scan=o["n_scan"], tolerance=o["tolerance"],
                     progress=report)

    def write(tmp: Path) -> list[str]:
        ident.to_csv(tmp / "identification.csv")
        table = ident.table.drop_vars([v for v in ident.table.data_vars if ident.table[v].dtype == object])
        table.to_netcdf(tmp / "identification.nc", engine="h5netcdf")
        return ["```", ident.summary(), "```", "", "candidates not excluded: " + (", ".join(ident.candidates())
                                                                                 or "none")]

    return write


def _sweep(tf, report):
    from ._output import plot_sensitivity, plot_sweep, write_rankings
    from ._sweep import sweep

    o = tf.options
    seas = o["sea_states"] or sorted({_name(tf, m.sea_state) for m in tf.measurements}) or list(tf.sea_states)
    responses = o["responses"] or sorted({m.response for m in tf.measurements}) or None
    headings = None if o["ship_heading_deg"] is None else np.asarray(o["ship_heading_deg"], float)
    result = sweep(tf.model, dict(tf.parameters), {n: tf.sea_states[n] for n in seas}, responses=responses,
                   ship_headings_deg=headings, speed_kn=o["speed_kn"], statistic=o["statistic"],
                   duration=o["duration_s"], progress=report)

    def write(tmp: Path) -> list[str]:
        result.to_netcdf(tmp / "sweep.nc", engine="h5netcdf")
        write_rankings(result, tmp)
        plot_sensitivity(result, tmp / "sensitivity.png")
        plot_sweep(result, tmp / "sweep.png")
        return [f"sea states: {', '.join(seas)}; responses: {', '.join(map(str, result.response.values))}; "
                f"statistic {o['statistic']}", "rankings (Diff = max − min over the values): ranking_*.csv"]

    return write


def _name(tf, sea_state) -> str:
    return next(n for n, s in tf.sea_states.items() if s is sea_state)


LABELS = {"gmt": "GMT [m]", "gml": "GML [m]", "xcg": "XCG [m]", "ycg": "YCG [m]", "zcg": "ZCG [m]"}


def _label(name: str, units: str) -> str:
    if name in LABELS:
        return LABELS[name]
    if name.startswith("damping_"):
        return f"additional {name[8:]} damping ζ [-]"
    return f"{name} [{units if units != '1' else '-'}]"


def plot_posterior(posterior, path, *, truth: dict | None = None, title: str | None = None) -> Path:
    """Prior and Laplace posterior density of each parameter, its 95 % interval and (optionally) the truth."""
    plt = _pyplot()
    n = len(posterior.names)
    fig, axes = plt.subplots(1, n, figsize=(4 * n, 3.8), constrained_layout=True, squeeze=False)
    for j, (ax, prior) in enumerate(zip(axes[0], posterior.priors, strict=True)):
        s_u = np.sqrt(posterior.working_covariance[j, j])
        if prior.log:
            lo = min(np.log(prior.mean) - 3 * prior.std, np.log(posterior.value[j]) - 4 * s_u)
            hi = max(np.log(prior.mean) + 3 * prior.std, np.log(posterior.value[j]) + 4 * s_u)
            x = np.exp(np.linspace(lo, hi, 600))
            u, centre, jac = np.log(x), np.log(posterior.value[j]), 1 / x
        else:
            lo = min(prior.mean - 3 * prior.std, posterior.value[j] - 4 * s_u)
            hi = max(prior.mean + 3 * prior.std, posterior.value[j] + 4 * s_u)
            x = np.linspace(lo, hi, 600)
            u, centre, jac = x, posterior.value[j], np.ones_like(x)
        density = 1 / np.sqrt(2 * np.pi)
        ax.plot(x, density / prior.std * np.exp(-0.5 * ((u - prior.centre) / prior.std) ** 2) * jac, color="0.5",
                label="prior")
        ax.plot(x, density / s_u * np.exp(-0.5 * ((u - centre) / s_u) ** 2) * jac, color="C0",
                label="posterior (Laplace)")
        ax.axvspan(posterior.lower[j], posterior.upper[j], color="C0", alpha=0.15, label="95 % interval")
        if truth is not None and prior.name in truth:
            ax.axvline(truth[prior.name], color="k", ls="--", lw=1, label="truth")
        ax.set_xlabel(_label(prior.name, posterior.units[j] if posterior.units else ""))
        ax.set_ylabel("probability density [1/unit]")
        ax.set_title(f"{prior.name} = {posterior.value[j]:.4g} ({posterior.identifiability.verdict[prior.name]})",
                     fontsize=10)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(title or f"Joint estimate from {posterior.observed.size} measurements")
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return Path(path)


def plot_fit(posterior, units, path) -> Path:
    """Measured values (± 2σ) against the model at the estimate, normalised by the measured value."""
    plt = _pyplot()
    n = posterior.observed.size
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * n + 2), 4.2), constrained_layout=True)
    k = np.arange(n)
    scale = np.where(posterior.observed > 0, posterior.observed, 1.0)
    ax.errorbar(k, posterior.observed / scale, yerr=2 * posterior.sigma / scale, fmt="o", color="k",
                label="measured ± 2σ")
    ax.plot(k, posterior.predicted / scale, "s", color="C1", label="model at the estimate")
    labels = posterior.labels or [str(i) for i in k]
    ax.set_xticks(k, [f"{lab} [{u}]" for lab, u in zip(labels, units, strict=True)], rotation=60, ha="right",
                  fontsize=7)
    ax.set_ylabel("value / measured value [-]")
    ax.set_title("Measurements and the fitted model")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return Path(path)
