"""Reproduction rows of the converter chapter: paper eq. (25), the hysteresis drive's switching frequency."""

from __future__ import annotations

from .. import paper
from ..drive.converter import HysteresisBridge, TwoPhaseActuator, simulate_drive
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
