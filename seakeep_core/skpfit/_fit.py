"""SKP's three-part curve fit of discrete frequency-response points (seed 001, Appendix 1).

With N points (x_i, y_i) in rising x, the first and last carrying the end ("asymptotic") values,
i_max the index of the largest y (1-based):

1. a cubic y = y_1 + c2 (x − x_1)² + c3 (x − x_1)³ — the first value and zero slope at the first
   point — least squares over points 1 … n1, n1 = ⌊2/3 · i_max⌋ but at least 5;
2. a quintic, free least squares over points n1 − 1 … i3 + 2, with i3 such that at least 40 % of the
   points lie in i3 … N;
3. a cubic y = y_N + d2 (x − x_N)² + d3 (x − x_N)³ — the last value and zero slope at the last point
   — least squares over points i3 … N;

joined by linear interpolation between the two neighbouring polynomials over matching zones
20 % of x(i_max) − x_1 and of x_N − x(i_max) wide (at least the local spacing of the points),
centred in the overlap of the two fits' point ranges (our reading: the figure that shows where is
not in the seed). Outside [x_1, x_N] the end values hold. Negative fitted values are set to 0
when the curve is evaluated for statistics. Goodness of fit (eq. 7.1): σ = (Σ (y_i − y_ci)² / N)^½.
"""

from __future__ import annotations

import math

import attrs
import numpy as np

from ..errors import InputError

#: fewest points the procedure works with (seed 001 §6 and §8)
MIN_POINTS = 11
#: width of the matching zones as a fraction of the rising and falling flank (Appendix 1)
BLEND_FRACTION = 0.2


def _end_cubic(x: np.ndarray, y: np.ndarray, x0: float, y0: float) -> np.ndarray:
    """(c2, c3) of y0 + c2 (x − x0)² + c3 (x − x0)³ by least squares."""
    d = x - x0
    coef, *_ = np.linalg.lstsq(np.column_stack([d**2, d**3]), y - y0, rcond=None)
    return coef


@attrs.frozen(eq=False)
class SkpCurve:
    """A fitted SKP curve y(x) of a non-dimensional response against x = ωe √(L/g).

    Attributes
    ----------
    x, y : ndarray
        The input points (first and last the end values).
    low, high : ndarray
        (c2, c3) of the first cubic about x_1 and (d2, d3) of the last about x_N.
    mid : ndarray
        Coefficients of the quintic in the scaled variable (x − centre)/half_width, highest first.
    mid_centre, mid_half_width : float
        Scaling of the quintic's variable.
    zones : ndarray, shape (2, 2)
        The two matching zones [x_start, x_end].
    n1, i3, imax : int
        The section indices (1-based, as in the seed).
    """

    x: np.ndarray
    y: np.ndarray
    low: np.ndarray
    high: np.ndarray
    mid: np.ndarray
    mid_centre: float
    mid_half_width: float
    zones: np.ndarray
    n1: int
    i3: int
    imax: int

    def raw(self, x) -> np.ndarray:
        """The fitted curve at x [-] before negative values are set to zero."""
        x = np.asarray(x, dtype=float)
        d_low, d_high = x - self.x[0], x - self.x[-1]
        first = self.y[0] + self.low[0] * d_low**2 + self.low[1] * d_low**3
        third = self.y[-1] + self.high[0] * d_high**2 + self.high[1] * d_high**3
        second = np.polyval(self.mid, (x - self.mid_centre) / self.mid_half_width)
        (a1, b1), (a2, b2) = self.zones
        w1 = np.clip((x - a1) / (b1 - a1), 0.0, 1.0)
        w2 = np.clip((x - a2) / (b2 - a2), 0.0, 1.0)
        out = np.where(x <= b1, first * (1 - w1) + second * w1, second * (1 - w2) + third * w2)
        return np.where(x < self.x[0], self.y[0], np.where(x > self.x[-1], self.y[-1], out))

    def __call__(self, x) -> np.ndarray:
        """The curve at x [-], negative values set to 0 (as SKP does for the RMS computation)."""
        return np.maximum(self.raw(x), 0.0)

    @property
    def goodness_of_fit(self) -> float:
        """σ = (Σ (y_i − y_ci)² / N)^½ over the input points (seed 001 eq. 7.1) [form units]."""
        return float(np.sqrt(np.mean((self.y - self.raw(self.x)) ** 2)))

    @property
    def negative_points(self) -> int:
        """How many input abscissae have a negative fitted value (SKP prints them)."""
        return int(np.sum(self.raw(self.x) < 0))


def fit_skp_curve(x, y) -> SkpCurve:
    """Fit SKP's cubic–quintic–cubic curve to points whose first and last carry the end values.

    Parameters
    ----------
    x : array_like
        Non-dimensional frequencies ωe √(L/g) [-], strictly increasing, at least 11 points.
    y : array_like
        Non-dimensional responses (a Table 6.1 form) [-], first and last the end values.

    Returns
    -------
    SkpCurve

    Raises
    ------
    InputError
        Fewer than 11 points, non-finite or non-increasing x, or the largest y in the third section.
    """
    x, y = np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()
    if x.shape != y.shape:
        raise InputError(f"x and y must have the same length, got {x.size} and {y.size}")
    if x.size < MIN_POINTS:
        raise InputError(f"the SKP curve fit needs at least {MIN_POINTS} points (end values included), got {x.size}")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise InputError("the points must be finite")
    if np.any(np.diff(x) <= 0):
        i = int(np.nonzero(np.diff(x) <= 0)[0][0])
        raise InputError(f"x must be strictly increasing (SKP input in rising order): x[{i + 1}] = {x[i + 1]:.6g} "
                         f"follows {x[i]:.6g}")
    n = x.size
    imax = int(np.argmax(y)) + 1
    n1 = max(5, (2 * imax) // 3)
    i3 = n + 1 - math.ceil(0.4 * n)
    if imax >= i3:
        raise InputError(f"the largest value (point {imax} of {n}, x = {x[imax - 1]:.4g}) lies in the third "
                         f"section of the curve (points {i3}-{n}); SKP's fit cannot represent it: add points "
                         "beyond the peak or (phase angles) shift the data")
    low = _end_cubic(x[:n1], y[:n1], x[0], y[0])
    high = _end_cubic(x[i3 - 1:], y[i3 - 1:], x[-1], y[-1])
    xs, ys = x[n1 - 2:i3 + 2], y[n1 - 2:i3 + 2]
    centre, half = 0.5 * (xs[0] + xs[-1]), 0.5 * (xs[-1] - xs[0])
    mid = np.polyfit((xs - centre) / half, ys, 5)
    xp = x[imax - 1]
    spacing1 = x[n1 - 1] - x[n1 - 2]
    spacing2 = x[min(i3 + 1, n - 1)] - x[i3 - 1]
    w1 = max(BLEND_FRACTION * (xp - x[0]), spacing1)
    w2 = max(BLEND_FRACTION * (x[-1] - xp), 0.5 * spacing2)
    c1 = 0.5 * (x[n1 - 2] + x[n1 - 1])
    c2 = x[min(i3, n - 1)]
    zone1 = [max(c1 - w1 / 2, x[0]), min(c1 + w1 / 2, x[-1])]
    zone2 = [max(c2 - w2 / 2, x[0]), min(c2 + w2 / 2, x[-1])]
    if zone2[0] < zone1[1]:  # the zones would overlap: they meet half-way
        meet = 0.5 * (zone2[0] + zone1[1])
        zone1[1], zone2[0] = meet, meet
    tiny = 1e-9 * (x[-1] - x[0])
    zone1[1], zone2[1] = max(zone1[1], zone1[0] + tiny), max(zone2[1], zone2[0] + tiny)
    return SkpCurve(x=x, y=y, low=low, high=high, mid=mid, mid_centre=centre, mid_half_width=half,
                    zones=np.array([zone1, zone2]), n1=n1, i3=i3, imax=imax)
