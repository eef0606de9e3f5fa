"""The reproduction report: the paper's numbers beside ours.

``python -m suspension reproduce`` prints a table; ``--json`` prints a list
of rows ``{"table", "case", "quantity", "unit", "paper", "computed",
"deviation", "window"}``. ``deviation`` is ``computed/paper - 1``.
"""

from __future__ import annotations

import json
from typing import Callable

from . import paper
from .requirements import WINDOWS, requirements_for
from .road import table_ii_road, table_iii_road

Row = dict[str, object]


def _rows(table: str, case: int, road, published: dict[str, float]) -> list[Row]:
    rows: list[Row] = []
    for window in WINDOWS:
        req = requirements_for(road, window).as_dict()
        for quantity, value in published.items():
            if quantity not in paper.UNITS:
                continue
            unit, scale = paper.UNITS[quantity]
            computed = req[quantity] * scale
            rows.append({"table": table, "case": case, "quantity": quantity, "unit": unit,
                         "paper": value, "computed": round(computed, 6),
                         "deviation": round(computed / value - 1.0, 6), "window": window})
    return rows


def requirements_rows() -> list[Row]:
    """Rows for Tables II and III (both windows)."""
    rows = _rows("II", 1, table_ii_road(), paper.TABLE_II)
    for case in (1, 2, 3):
        rows += _rows("III", case, table_iii_road(case), paper.TABLE_III[case])
    return rows


def magnetic_rows() -> list[Row]:
    """Rows for Table V (FEA of the converged mesh)."""
    from .actuator_fea import table_v_rows

    return table_v_rows()


def converter_rows() -> list[Row]:
    """Eq. (25): the largest device switching frequency of the event-driven simulation at the paper's values."""
    from .converter import HysteresisBridge, TwoPhaseActuator, simulate_drive

    p = paper.EQ25
    act = TwoPhaseActuator.from_design(inductance=p["inductance"])
    r = simulate_drive(act, HysteresisBridge(p["supply_voltage"], p["band"]), force_reference=0.0, speed=0.0, duration=0.01)
    f = r.max_device_frequency
    return [{"table": "eq25", "case": 1, "quantity": "switching_frequency", "unit": "Hz", "paper": p["switching_frequency"],
             "computed": round(f, 3), "deviation": round(f / p["switching_frequency"] - 1, 6), "window": "event-driven"}]


def experiment_rows() -> list[Row]:
    """Section V: equivalent damping of the generator mode with the chosen load resistance (nearest E12)."""
    from .converter import TwoPhaseActuator
    from .workbench import generator_damping, load_for_damping, nearest_preferred

    act = TwoPhaseActuator.from_design()
    target = paper.EXPERIMENT["equivalent_damping"]
    RL = nearest_preferred(load_for_damping(act.force_constant, act.resistance, target))
    c = generator_damping(act.force_constant, act.resistance, RL)
    return [{"table": "experiment", "case": 1, "quantity": "equivalent_damping", "unit": "N s/m", "paper": target,
             "computed": round(c, 3), "deviation": round(c / target - 1, 6), "window": "generator"},
            {"table": "experiment", "case": 1, "quantity": "load_resistance", "unit": "ohm", "paper": None,
             "computed": RL, "deviation": None, "window": "generator"}]


def comfort_rows() -> list[Row]:
    """Table III: reduced-comfort exposure time by our reading of ISO 2631 (1985), band by band."""
    from .ride import table_iii_exposures

    rows = []
    for case, (_, e) in table_iii_exposures().items():
        pub = paper.TABLE_III[case]["comfort_time_h"]
        rows.append({"table": "III", "case": case, "quantity": "comfort_time", "unit": "h", "paper": round(pub, 5),
                     "computed": round(e.hours, 6), "deviation": round(e.hours / pub - 1, 6),
                     "window": "steady-state, ISO 2631" + (" (extrapolated)" if e.extrapolated else "")})
    return rows


SECTIONS: list[Callable[[], list[Row]]] = [requirements_rows, magnetic_rows, converter_rows, experiment_rows, comfort_rows]
"""Row producers; later chapters append theirs."""


def report() -> list[Row]:
    """Every row of the reproduction report."""
    rows: list[Row] = []
    for section in SECTIONS:
        rows += section()
    return rows


def format_table(rows: list[Row]) -> str:
    """Rows as an aligned text table."""
    head = f"{'table':<6}{'case':>4}  {'quantity':<22}{'unit':<6}{'paper':>10}{'ours':>12}{'dev':>9}  window"
    lines = [head, "-" * len(head)]
    for r in rows:
        paper_v = "—" if r["paper"] is None else f"{r['paper']:.4g}"
        dev = "" if r.get("deviation") is None else f"{100 * r['deviation']:+.1f}%"
        lines.append(f"{r['table']:<6}{r['case']:>4}  {r['quantity']:<22}{r['unit']:<6}{paper_v:>10}"
                     f"{r['computed']:>12.4g}{dev:>9}  {r.get('window', '')}")
    return "\n".join(lines)


def main(as_json: bool = False) -> str:
    rows = report()
    return json.dumps(rows, indent=1) if as_json else format_table(rows)
