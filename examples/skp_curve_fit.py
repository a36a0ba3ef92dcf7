"""SKP curve fitting of model-test points, used as a transfer function (seed 001 Appendix 1).

Run from the repository root: ``python examples/skp_curve_fit.py [OUTPUT_DIR]`` (default: a new
temporary folder, printed). Synthetic "model-test" heave points against encounter frequency (head seas,
5 m/s) from a known 1-DOF RAO are fitted in SKP's z/A form; the fitted amplitude transfer gives the
RMS heave in a JONSWAP sea, compared with the known RAO's. Writes ``skp_fit.png``.
"""

import sys
import tempfile
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.skpfit import fit_skp, plot_skp_fit, skp_transfer

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="seakeep-skpfit-"))
out.mkdir(exist_ok=True)
L, G, SPEED, BETA = 120.0, 9.81, 5.0, np.pi
scale = np.sqrt(L / G)


def heave_rao(omega_e, zeta):
    r = omega_e / 0.9
    return 1.0 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


omega_e = np.linspace(0.15, 2.6, 18)  # 18 measured points, as the seed recommends 15-20
fits = [fit_skp(omega_e, heave_rao(omega_e, z), form="heave", length=L, heading=BETA, speed=SPEED,
                end_x=(0.1 * scale, 4.0 * scale)) for z in (0.4, 0.2)]
plot_skp_fit(fits, out / "skp_fit.png", reference=[lambda x, z=z: heave_rao(x / scale, z) for z in (0.4, 0.2)],
             title="SKP fit of 18 heave points, head seas at 5 m/s: ζ = 0.4 (left) and a sharp peak, ζ = 0.2 (right)")
omega = np.linspace(0.05, 4.0, 400)
sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=9.0), 0.0, None)])
for fit, zeta in zip(fits, (0.4, 0.2), strict=True):
    transfer = skp_transfer([fit], omega, label="heave")
    we = np.abs(omega - omega**2 * SPEED * np.cos(BETA) / G)
    exact = transfer.copy(data=heave_rao(we, zeta)[:, None, None])
    fitted = sk.short_term(transfer, sea, ship_heading=np.pi, speed=SPEED).rms
    true = sk.short_term(exact, sea, ship_heading=np.pi, speed=SPEED).rms
    print(f"zeta = {zeta}: goodness of fit (eq. 7.1) {fit.goodness_of_fit:.4f}; RMS heave {fitted:.4f} m "
          f"(fit) vs {true:.4f} m (known RAO), {100 * (fitted / true - 1):+.2f} %")
print(f"written to {out}")
