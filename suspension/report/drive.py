"""Reproduction rows and summaries of the converter chapter: paper eq. (25), the hysteresis drive's switching
frequency, and the key numbers of one drive run."""

from __future__ import annotations

import math

import numpy as np

from .. import paper
from ..drive.converter import DriveResult, HysteresisBridge, TwoPhaseActuator, max_switching_frequency, simulate_drive
from .tables import Row


def converter_rows() -> list[Row]:
    """Eq. (25): the largest device switching frequency (Hz) of the event-driven simulation at the paper's
    values (U = 50 V, Δi = 0.5 A, L = 5 mH). ``basis`` *predicted*: only the paper's inputs."""
    p = paper.EQ25
    act = TwoPhaseActuator.from_design(inductance=p["inductance"])
    r = simulate_drive(act, HysteresisBridge(p["supply_voltage"], p["band"]), force_reference=0.0, speed=0.0,
                       duration=0.01)
    f = r.max_device_frequency
    return [{"table": "eq25", "case": 1, "quantity": "switching_frequency", "unit": "Hz",
             "paper": p["switching_frequency"], "computed": round(f, 3),
             "deviation": round(f / p["switching_frequency"] - 1, 6), "window": "event-driven",
             "basis": "predicted"}]


def drive_summary(result: DriveResult, actuator: TwoPhaseActuator, bridge: HysteresisBridge) -> dict[str, float]:
    """The key numbers of a :func:`suspension.drive.converter.simulate_drive` run, with their units in the keys: paper eq. (25)'s
    bound, the largest and mean simulated device frequency, the largest tracking error, the RMS
    ripple, the mean force and its peak-to-peak ripple (None when the mean force is zero)."""
    m = float(np.mean(result.force))
    return {"eq. (25) f_max (Hz)": max_switching_frequency(bridge.supply_voltage, bridge.band, actuator.inductance),
            "largest device frequency (Hz)": result.max_device_frequency,
            "mean device frequency (Hz)": result.mean_device_frequency,
            "largest |i* − i| (A)": result.tracking_error, "RMS current ripple (A)": result.current_ripple,
            "mean force (N)": m,
            "force ripple, peak to peak (%)": 100 * result.force_ripple if m else None,
            "back-EMF amplitude (V)": actuator.force_constant * abs(result.theta[-1] - result.theta[0])
            / max(result.t[-1] - result.t[0], 1e-300) * actuator.pole_pitch / math.pi}
