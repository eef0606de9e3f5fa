"""The machine's rows of the reproduction report: paper Table V (case 1 axial, case 2 radial), each with its basis.

The quantities come from the FEA of :mod:`suspension.machine.fea.actuator` and the sizing of
:mod:`suspension.machine.sizing`; this module turns them into rows of :mod:`suspension.report.reproduce`.
"""

from __future__ import annotations

from .. import paper
from ..machine.fea.actuator import CONVERGED_H, table_v_model, table_v_quantities
from ..machine.fea.pitch import solve
from ..machine.sizing import TABLE_V_FITTED, table_v_design

AXIAL_NOTE = ("FEA of the pitch sized by eqs (12)-(20) (B_m = 0.68 T given from Table V, B_a = 1.36 T fitted to the "
              "13 mm gap), the paper's 1226 A·turns, N35 at 20 °C (our choice of grade and temperature)")
RADIAL_NOTE = ("FEA of our radial reading: the paper's 11 mm gap fed back and a 6 mm ring chosen freely; the force is "
               "steep in the ring (see radial_sensitivity)")


def table_v_rows(h: float = CONVERGED_H) -> list[dict]:
    """Rows of the reproduction report for Table V (case 1 axial, case 2 radial), each with its basis.

    * axial air gap — *fitted*: eqs (12)–(20) with ``B_a`` chosen so that the gap is 13 mm;
    * axial one-coil current and eq. (21) force — *fitted* (the sizing constants
      :data:`~suspension.machine.sizing.TABLE_V_CURRENT_DENSITY` and ``B_g = 0.50 T``): shown so the
      reader sees they are inputs, not results;
    * axial FEA quantities — *predicted* from that geometry with the paper's current (given) and N35 at 20 °C;
    * radial air gap — *given* (the paper's 11 mm fed back); radial FEA quantities — *design*: they rest on
      our free choice of a 6 mm ring.
    """
    rows = []
    design = table_v_design()

    def row(case, name, unit, paper_value, computed, window, basis, note, fitted=None):
        r = {"table": "V", "case": case, "quantity": name, "unit": unit, "paper": paper_value,
             "computed": round(computed, 6), "deviation": round(computed / paper_value - 1, 6),
             "window": window, "basis": basis, "note": note}
        if fitted is not None:
            r["fitted"] = fitted
        return r

    pub = paper.TABLE_V["axial"]
    rows.append(row(1, "air_gap", "mm", pub["air_gap"], 1e3 * design.air_gap, "sizing", "fitted",
                    "eqs (12)-(20)", TABLE_V_FITTED["armature_flux_density"]))
    rows.append(row(1, "ampere_turns", "A·turns", pub["ampere_turns"], design.ampere_turns, "sizing", "fitted",
                    "J k_f A_coil", TABLE_V_FITTED["current_density"]))
    rows.append(row(1, "force_per_pole_eq21", "N", pub["force_per_pole"], design.force_per_pole, "sizing", "fitted",
                    "eq. (21) with B_g = 0.50 T", TABLE_V_FITTED["gap_flux_density"]))
    for case, conf in ((1, "axial"), (2, "radial")):
        q = table_v_quantities(solve(table_v_model(conf), h))
        pub = paper.TABLE_V[conf]
        if conf == "radial":
            rows.append(row(case, "air_gap", "mm", pub["air_gap"], 1e3 * q["air_gap"], "given", "given",
                            "the paper's 11 mm fed back"))
        for name, unit, scale in (("flux_density_pole", "T", 1.0), ("flux_density_armature", "T", 1.0),
                                  ("one_pole_flux", "mWb", 1e3), ("force_per_pole", "N", 1.0)):
            rows.append(row(case, name, unit, pub[name], q[name] * scale, "FEA",
                            "predicted" if conf == "axial" else "design", AXIAL_NOTE if conf == "axial" else RADIAL_NOTE))
    return rows
