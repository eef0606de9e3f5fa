"""The design table, as a report: ``python -m suspension design [--json]``.

One row per cooling (the lightest FEA-verified design of the stored study, :func:`suspension.machine.design.load_study`)
and the prototype re-analysed with the same models, rated at its natural-convection continuous force. The fields
are :data:`ROW_FIELDS` (mm, kg, N, °C and kA/m as their names say), rounded for print.
"""

from __future__ import annotations

import pandas as pd

from ..machine.design import Design, load_study
from ..machine.thermal import COOLINGS
from . import tables

ROW_FIELDS = ("cooling", "topology", "outer_diameter_mm", "length_mm", "fixed_mass_kg", "moving_mass_kg", "total_mass_kg",
              "rms_force_N", "fea_force_N", "winding_temperature_C", "magnet_temperature_C", "insulation_limit_C",
              "demag_margin_kA_m")


def _rounded(v: float | None, n: int = 1) -> float | None:
    return None if v is None else round(float(v), n)


def row(d: Design, cooling_label: str | None = None) -> dict:
    """One row of the design table with exactly :data:`ROW_FIELDS` (rounded for print)."""
    r2 = _rounded
    return {"cooling": cooling_label or d.cooling, "topology": d.topology,
            "outer_diameter_mm": r2(1e3 * d.outer_diameter), "length_mm": r2(1e3 * d.length),
            "fixed_mass_kg": r2(d.fixed_mass, 2), "moving_mass_kg": r2(d.moving_mass, 2),
            "total_mass_kg": r2(d.total_mass, 2), "rms_force_N": r2(d.force), "fea_force_N": r2(d.fea_force),
            "winding_temperature_C": r2(d.winding_temperature), "magnet_temperature_C": r2(d.magnet_temperature),
            "insulation_limit_C": r2(d.insulation_limit), "demag_margin_kA_m": r2(d.demag_margin)}


def design_rows(study: dict | None = None) -> list[dict]:
    """The table: the lightest design per cooling, then the prototype re-analysed (natural convection)."""
    s = load_study() if study is None else study
    rows = [row(s["best"][c]) for c in COOLINGS if c in s["best"]]
    rows.append(row(s["prototype"], "prototype"))
    return rows


def main(as_json: bool = False) -> str:
    """The ``python -m suspension design`` report: one row per cooling and the prototype."""
    rows = design_rows()
    if as_json:
        return tables.as_json(rows)
    return pd.DataFrame(rows).set_index("cooling").to_string(na_rep="n/a")


REFINEMENT_FIELDS = ("cooling", "topology", "total_mass_kg", "binding", "rounds", "fea_force_N", "force_scale",
                     "demag_margin_kA_m", "passed")


def refinement_rows(study: dict | None = None) -> list[dict]:
    """How each (cooling, topology) was refined and FEA-corrected (:func:`~suspension.machine.design.refine_cooling`).

    Per row (:data:`REFINEMENT_FIELDS`): the final total mass (kg), binding constraint, the refine-and-correct rounds
    it took, its last FEA force (N), correction and demagnetisation margin at twice its current (kA/m), and whether
    it kept every limit and that margin.
    """
    s = load_study() if study is None else study
    return [{"cooling": c, "topology": r["topology"], "total_mass_kg": _rounded(r["total_mass"], 2),
             "binding": r["binding"], "rounds": len(r["rounds"]), "fea_force_N": _rounded(r["rounds"][-1]["fea_force"]),
             "force_scale": _rounded(r["rounds"][-1]["force_scale"], 4),
             "demag_margin_kA_m": _rounded(r.get("demag_margin")), "passed": bool(r["passed"])}
            for c in COOLINGS for r in s.get("refined", {}).get(c, [])]
