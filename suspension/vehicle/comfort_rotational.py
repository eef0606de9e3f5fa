"""ISO 2631-1 rotational comfort: the weighting ``W_e`` and the seat's combined value (SI units: Hz, rad/s², m/s²).

ISO 2631-1:1997 weights rotational (roll, pitch, yaw) seat vibration with ``W_e``: the band limits of every
weighting (high pass 0.4 Hz, low pass 100 Hz, Butterworth, ``Q = 1/√2``) and an acceleration–velocity
transition with ``f_3 = f_4 = 1`` Hz, ``Q_4 = 0.63`` (the parameters of the standard's Annex A; BS 6841
uses the same). Above 1 Hz it weights angular *velocity*.

For comfort (§8.2) the axes at the seat surface are combined as a root sum of squares with
multiplying factors ``k``: ``k_z = 1`` for the vertical acceleration, ``0.63`` m/rad for roll (r_x),
``0.4`` m/rad for pitch (r_y), ``0.2`` m/rad for yaw (r_z):

.. math::

    a_v = \\sqrt{a_{wz}^2 + (0.63\\,a_{w,roll})^2 + (0.4\\,a_{w,pitch})^2}.

The lateral and fore-aft seat accelerations (``W_d``) are outside the 7-DOF model and left out.
"""

from __future__ import annotations

import math

import numpy as np

from .._validate import positive

WE = {"f1": 0.4, "f2": 100.0, "f3": 1.0, "f4": 1.0, "Q4": 0.63}
"""``W_e`` parameters, Hz (ISO 2631-1:1997, Annex A)."""
SEAT_FACTORS = {"vertical": 1.0, "roll": 0.63, "pitch": 0.40, "yaw": 0.20}
"""Multiplying factors ``k`` of the seat-surface axes for comfort (ISO 2631-1 §8.2); m/rad for the
rotations (applied to rad/s² to give m/s²)."""


def we_gain(frequency: np.ndarray) -> np.ndarray:
    """``|W_e(j2πf)|`` at ``frequency`` (Hz), from the analog definition (band limit × a–v transition)."""
    try:
        f = np.asarray(frequency, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("frequency must be finite and non-negative numbers") from None
    if np.any(~np.isfinite(f)) or np.any(f < 0):
        raise ValueError("frequency must be finite and non-negative")
    q = 1 / math.sqrt(2)
    r1, r2 = f / WE["f1"], f / WE["f2"]
    high = r1 ** 2 / np.sqrt((1 - r1 ** 2) ** 2 + (r1 / q) ** 2)
    low = 1 / np.sqrt((1 - r2 ** 2) ** 2 + (r2 / q) ** 2)
    r3, r4 = f / WE["f3"], f / WE["f4"]
    av = np.sqrt(1 + r3 ** 2) / np.sqrt((1 - r4 ** 2) ** 2 + (r4 / WE["Q4"]) ** 2)
    return high * low * av


def seat_value(vertical: float, roll: float, pitch: float) -> float:
    """``a_v`` (m/s²) from the weighted RMS vertical acceleration (m/s², ``W_k``) and roll and pitch angular
    accelerations (rad/s², ``W_e``), with :data:`SEAT_FACTORS`."""
    az, ar, ap = (positive(n, v) if v else 0.0 for n, v in (("vertical", vertical), ("roll", roll), ("pitch", pitch)))
    k = SEAT_FACTORS
    return math.sqrt((k["vertical"] * az) ** 2 + (k["roll"] * ar) ** 2 + (k["pitch"] * ap) ** 2)


def weighted_rms_samples(x: np.ndarray, fs: float, gain) -> float:
    """Frequency-weighted RMS of samples ``x`` at rate ``fs`` (Hz) by Parseval, ``gain(f)`` the weighting's
    magnitude (e.g. :func:`we_gain`, or ``comfort.weighting_gain`` with ``W_k``); mean removed."""
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 2 or not np.all(np.isfinite(x)):
        raise ValueError("x must be a 1-D array of at least 2 finite samples")
    fs = positive("fs", fs)
    X = np.fft.rfft(x - x.mean())
    f = np.fft.rfftfreq(x.size, 1.0 / fs)
    P = np.abs(X * gain(f)) ** 2
    P[1:-1 if x.size % 2 == 0 else None] *= 2
    return float(math.sqrt(P.sum()) / x.size)
