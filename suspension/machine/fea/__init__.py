"""Axisymmetric non-linear magnetostatics by finite elements (scikit-fem; SI units).

One solver (:mod:`.core`: per-element materials, damped Newton, :class:`ConvergenceError`), its weak forms
written with scikit-fem (:mod:`.forms`), and the geometries built on it: a general list of rectangular
regions (:mod:`.geometry`), one pole pitch of the paper's actuator (:mod:`.pitch`), the quasi-Halbach pitch
(:mod:`.halbach`), the finite mover (:mod:`.mover`) and the iron-free checks (:mod:`.iron_free`); the studies
of Table V and beyond (:mod:`.actuator`, :mod:`.studies`) and the demagnetization check (:mod:`.demag`).
"""

from . import studies
from .actuator import (
                    COARSE_H,
                    CONVERGED_H,
                    RADIAL_AIR_GAP,
                    RADIAL_RING_THICKNESS,
                    TABLE_V_AMPERE_TURNS,
                    custom_model,
                    force_vs_current,
                    force_vs_position,
                    mesh_study,
                    prototype_force_curve,
                    radial_design,
                    table_v_model,
                    table_v_quantities,
)
from .core import AxisymmetricField, ConvergenceError, FieldProblem, MagnetGroup, magnet_group, newton
from .demag import Demagnetization, demagnetization, onset_field
from .discrete import MAX_DOFS, TensorP2
from .geometry import BOUNDARIES, Geometry, GeometrySolution, Region, solve_geometry
from .halbach import HalbachPitch, HalbachSolution, commutated_force, solve_halbach
from .iron_free import cylinder_axial_field, isolated_magnet
from .materials import LAMINATION, NU0, SOLID_STEEL, Linear, Magnet, SteelCurve
from .mover import MoverModel, detent_curve, mover_force
from .pitch import (
                    AIR,
                    ARMATURE,
                    COIL_A,
                    COIL_B,
                    GAP_LAYER,
                    MAGNET,
                    POLE,
                    ROD,
                    PolePitchModel,
                    Solution,
                    build_mesh,
                    clear_cache,
                    coil_current_density,
                    laplace_lu_seconds,
                    pitch_problem,
                    solve,
)

__all__ = [
    "AxisymmetricField", "ConvergenceError", "FieldProblem", "MagnetGroup", "magnet_group", "newton",
    "MAX_DOFS", "TensorP2",
    "LAMINATION", "NU0", "SOLID_STEEL", "Linear", "Magnet", "SteelCurve",
    "BOUNDARIES", "Geometry", "GeometrySolution", "Region", "solve_geometry",
    "AIR", "ARMATURE", "COIL_A", "COIL_B", "GAP_LAYER", "MAGNET", "POLE", "ROD", "PolePitchModel", "Solution",
    "build_mesh", "clear_cache", "coil_current_density", "laplace_lu_seconds", "pitch_problem", "solve",
    "Demagnetization", "demagnetization", "onset_field",
    "cylinder_axial_field", "isolated_magnet",
    "HalbachPitch", "HalbachSolution", "commutated_force", "solve_halbach",
    "MoverModel", "detent_curve", "mover_force",
    "COARSE_H", "CONVERGED_H", "RADIAL_AIR_GAP", "RADIAL_RING_THICKNESS", "TABLE_V_AMPERE_TURNS",
    "custom_model", "force_vs_current", "force_vs_position", "mesh_study", "prototype_force_curve",
    "radial_design", "table_v_model", "table_v_quantities",
    "studies",
]
