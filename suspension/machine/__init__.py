"""The machine: magnet grades and demagnetization, analytical sizing of the tubular actuator (paper
eqs 9-23, Table VI) and its axisymmetric nonlinear finite-element analysis (Table V and beyond)."""

from .fea import (
                      ConvergenceError,
                      Demagnetization,
                      Geometry,
                      Linear,
                      Magnet,
                      PolePitchModel,
                      Region,
                      Solution,
                      SteelCurve,
                      demagnetization,
                      force_vs_current,
                      force_vs_position,
                      mesh_study,
                      solve,
                      solve_geometry,
                      table_v_model,
                      table_v_quantities,
)
from .magnets import (
                      MU0,
                      MagnetGrade,
                      WorkingPoint,
                      catalogue,
                      grade,
                      intrinsic_polarization,
                      max_safe_temperature,
                      working_point,
)
from .sizing import ActuatorDesign, prototype, size_actuator, table_v_design

__all__ = [
    "MU0", "MagnetGrade", "WorkingPoint", "catalogue", "grade", "intrinsic_polarization", "max_safe_temperature",
    "working_point",
    "ActuatorDesign", "prototype", "size_actuator", "table_v_design",
    "ConvergenceError", "Demagnetization", "Geometry", "Linear", "Magnet", "PolePitchModel", "Region", "Solution",
    "SteelCurve", "demagnetization", "force_vs_current", "force_vs_position", "mesh_study", "solve", "solve_geometry",
    "table_v_model", "table_v_quantities",
]
