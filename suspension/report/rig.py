"""Reproduction rows and tables of the experiments chapter: paper Section V's generator-mode load resistor,
and the summary of the drum runs."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import paper
from ..drive.converter import TwoPhaseActuator
from ..rig.workbench import RigResult, generator_damping, lab_winding_resistance, load_for_damping, nearest_preferred
from .tables import Row


def workbench_rows() -> list[Row]:
    """Section V: the generator-mode load resistor (Ω) for the paper's 1350 N·s/m.

    The resistor is computed *from* the paper's damping (``basis`` *given*) and rounded to E12
    (``design``); the damping of that rounded resistor is therefore not a prediction. What is
    *predicted* (paper inputs and physics only, with the E12 resistor stated as the input) is the
    damping of that resistor with the winding at 20 °C, as in a short lab test (row
    ``equivalent_damping_20C``).
    """
    act = TwoPhaseActuator.from_design()
    target = paper.EXPERIMENT["equivalent_damping"]
    exact = load_for_damping(act.force_constant, act.resistance, target)
    RL = nearest_preferred(exact)
    c = generator_damping(act.force_constant, act.resistance, RL)
    c20 = generator_damping(act.force_constant, lab_winding_resistance(act.resistance, 20.0), RL)
    return [{"table": "experiment", "case": 1, "quantity": "load_resistance", "unit": "ohm", "paper": None,
             "computed": round(exact, 6), "deviation": None, "window": "generator", "basis": "given"},
            {"table": "experiment", "case": 1, "quantity": "load_resistance_e12", "unit": "ohm", "paper": None,
             "computed": RL, "deviation": None, "window": "generator", "basis": "design"},
            {"table": "experiment", "case": 1, "quantity": "equivalent_damping", "unit": "N s/m", "paper": target,
             "computed": round(c, 3), "deviation": round(c / target - 1, 6), "window": "generator",
             "basis": "design"},
            {"table": "experiment", "case": 1, "quantity": "equivalent_damping_20C", "unit": "N s/m", "paper": target,
             "computed": round(c20, 3), "deviation": round(c20 / target - 1, 6), "window": "generator, 0.39 ohm, winding 20 °C",
             "basis": "predicted"}]


def rig_summary(runs: dict[str, RigResult], settle: float = 2.0):
    """Peak and RMS acceleration and force, and the powers, of each run after ``settle`` s (a DataFrame)."""
    rows = {}
    for name, r in runs.items():
        s = r.steady(settle)
        rows[name] = {"peak |a_s| (m/s²)": np.abs(s.a_s).max(), "RMS a_s (m/s²)": np.sqrt(np.mean(s.a_s ** 2)),
                      "peak |F| (N)": np.abs(s.force).max(), "RMS F (N)": np.sqrt(np.mean(s.force ** 2)),
                      "mean power absorbed (W)": -np.mean(s.force * s.v_rel),
                      "mean power in resistors (W)": np.nan if s.load_power is None else s.load_power.mean(),
                      "mean copper loss (W)": np.nan if s.copper_power is None else s.copper_power.mean()}
    return pd.DataFrame(rows)
