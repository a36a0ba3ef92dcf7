"""The :class:`MotionRAO` result: complex motion transfer functions per unit wave amplitude."""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np
import xarray as xr

from ..conventions import DOFS


@attrs.frozen(eq=False)
class MotionRAO:
    """Rigid-body motion RAOs.

    Attributes
    ----------
    data : xarray.DataArray
        Complex RAOs, dims ``(omega, heading, speed, dof)``: ω is the absolute wave frequency
        [rad/s], heading β [rad], speed U [m/s], dof ``surge … yaw``. Translations in m/m,
        rotations in rad/m, e^{+iωe t} with the phase relative to the wave crest at the
        reference point. ``data.attrs`` carries ``rho``, ``g``, ``water_depth`` and
        ``reference_point``.
    natural_periods : dict
        Undamped natural periods [s] of heave, roll and pitch (``nan`` where not oscillatory).
    damping : xarray.DataArray or None
        Additional (viscous) damping used [SI], dims ``(omega, heading, speed, influenced_dof,
        radiating_dof)`` or broadcastable; ``None`` when only radiation damping was used.
    info : dict
        Anything else a solver wants to report (loading condition, sea state, iterations).
    """

    data: xr.DataArray
    natural_periods: dict = attrs.field(factory=dict)
    damping: xr.DataArray | None = None
    info: dict[str, Any] = attrs.field(factory=dict)

    @property
    def omega(self) -> np.ndarray:
        """Wave frequencies [rad/s]."""
        return self.data["omega"].values

    @property
    def heading(self) -> np.ndarray:
        """Wave headings [rad]."""
        return self.data["heading"].values

    @property
    def speed(self) -> np.ndarray:
        """Forward speeds [m/s]."""
        return self.data["speed"].values

    @property
    def reference_point(self) -> np.ndarray:
        """Reference point (x, y, z) [m] in ship axes."""
        return np.asarray(self.data.attrs["reference_point"], dtype=float)

    @property
    def g(self) -> float:
        """Gravity [m/s²]."""
        return float(self.data.attrs["g"])

    @property
    def water_depth(self) -> float:
        """Water depth [m]."""
        return float(self.data.attrs["water_depth"])

    @property
    def encounter_omega(self) -> xr.DataArray:
        """Encounter frequency ωe(ω, β, U) [rad/s] (signed)."""
        from ..conventions import encounter_frequency

        we = encounter_frequency(self.omega[:, None, None], self.heading[None, :, None], self.speed[None, None, :],
                                 self.water_depth, self.g)
        coords = {d: self.data[d] for d in ("omega", "heading", "speed")}
        return xr.DataArray(we, dims=("omega", "heading", "speed"), coords=coords,
                            attrs={"units": "rad/s", "long_name": "encounter frequency"})

    def dof(self, name: str) -> xr.DataArray:
        """The RAO of one degree of freedom (``"heave"``, ``"roll"``, …), dims (omega, heading, speed)."""
        return self.data.sel(dof=name)

    @classmethod
    def from_array(cls, values, *, omega, heading, speed=(0.0,), reference_point=(0.0, 0.0, 0.0),
                   g=9.81, water_depth=np.inf, rho=1025.0, **kwargs) -> MotionRAO:
        """Build from a complex array of shape (n_omega, n_heading, n_speed, 6)."""
        data = xr.DataArray(
            np.asarray(values, dtype=complex), dims=("omega", "heading", "speed", "dof"),
            coords={"omega": ("omega", np.asarray(omega, float), {"units": "rad/s", "long_name": "wave frequency"}),
                    "heading": ("heading", np.asarray(heading, float),
                                {"units": "rad", "long_name": "wave heading (0 following, π head seas)"}),
                    "speed": ("speed", np.atleast_1d(np.asarray(speed, float)),
                              {"units": "m/s", "long_name": "ship speed"}),
                    "dof": ("dof", list(DOFS), {"long_name": "degree of freedom"})},
            attrs={"units": "m/m (translations), rad/m (rotations)", "long_name": "motion RAO",
                   "reference_point": np.asarray(reference_point, float), "g": float(g),
                   "water_depth": float(water_depth), "rho": float(rho)})
        return cls(data, **kwargs)
