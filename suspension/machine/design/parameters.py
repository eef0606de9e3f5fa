"""The design problem's constants and the evaluated design (SI units, °C).

The duty and envelope are paper Table IV's (*given*); the rest are design choices stated where they are
defined. :data:`BOUNDS` are the design-vector bounds per topology, :class:`Design` one evaluated design and
:data:`CONSTRAINT_NAMES` the order of its constraints (``g ≤ 0`` holds).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from ..thermal_materials import winding_limit

FORCE = 1000.0
"""Continuous (RMS) force, N — paper Table IV's steady-state force (*given*)."""
STROKE = 0.160
"""m, paper Table IV (*given*)."""
MAX_DIAMETER = 0.150
MAX_LENGTH = 0.600
"""Envelope, m — paper Table IV (*given*)."""
PEAK_SPEED = 1.2
"""m/s, paper Table IV; bounds the iron loss (*given*)."""
AMBIENT = 40.0
"""°C around the actuator in the wheel arch (*design*)."""
INSULATION = "F"
"""Winding insulation class (IEC 60085), *design*."""
MAGNET = "N38UH"
"""Magnet grade of the new designs (180 °C rated, high coercivity for hot magnets), *design*; the prototype keeps N35."""
CLEARANCE = 0.001
LINER = 3e-4
END_LENGTH = 0.028
"""Mechanical clearance, slot liner and each end cap, m (*design*, as the prototype's sizing)."""
FILL_FACTOR = 0.6
ARMATURE_FLUX_DENSITY = 1.5
"""Laminated armature wall sized for this peak flux density, T (*design*)."""
STEEL_LIMIT = 1.8
"""Largest flux density allowed in solid steel poles or rods, T (*design*), with the magnets at the ambient (their
coldest, strongest state: a design sized at its hot-magnet point must not saturate when cool)."""
FEA_TOLERANCE = 0.05
"""Largest FEA/analytical force deviation accepted before a design is corrected."""
FEA_H = 0.004
"""Mesh size of the verification solves, m (the Lorentz force is converged to 0.1 % there, see chapter 2)."""

# x = [mover radius, winding build, pole pitch, poles, p1, p2]
BOUNDS = {
    "axial": ([0.012, 0.003, 0.02, 2, 0.35, 0.0], [0.060, 0.030, 0.09, 16, 0.85, 1.0]),
    "radial": ([0.012, 0.003, 0.02, 2, 0.10, 0.0], [0.060, 0.030, 0.09, 16, 0.60, 1.0]),
    "halbach": ([0.012, 0.003, 0.02, 2, 0.15, 0.3], [0.060, 0.030, 0.09, 16, 0.90, 0.85]),
}
"""Design-vector bounds per topology — ``p1`` is ``h_m/τ`` (axial) or ring thickness over mover radius (rings);
``p2`` the radial-segment fraction ``α`` of the pitch (quasi-Halbach; unused otherwise)."""


@dataclass(frozen=True)
class Design:
    """One evaluated design (m, kg, W, N, °C, A·turns). ``feasible`` when every constraint holds.

    ``runaway`` marks a design whose thermal network has no steady state at its duty
    (:class:`~suspension.machine.thermal.ThermalRunaway`): its winding, hot-spot and magnet temperatures and its
    copper loss are then ``math.inf``, its three thermal constraints ``math.inf`` (violated) and it is not feasible.
    """

    topology: str
    cooling: str
    x: tuple
    poles: int
    coils: int
    mover_radius: float
    rod_radius: float
    winding_inner: float
    winding_outer: float
    bore_radius: float
    armature_radius: float
    outer_diameter: float
    length: float
    pitch: float
    magnet_length: float
    pole_length: float
    alpha: float
    ampere_turns: float
    current_density_rms: float
    copper_loss: float
    iron_loss: float
    fixed_mass: float
    moving_mass: float
    total_mass: float
    force: float
    winding_temperature: float
    hot_spot: float
    magnet_temperature: float
    insulation_limit: float
    magnet_limit: float
    steel_flux_density: float
    force_per_ampere_turn: float
    constraints: tuple
    feasible: bool
    magnet: str = MAGNET
    fea_force: float | None = None
    fea_ratio: float | None = None
    corrected: bool = False
    demag_margin: float | None = None
    force_scale: float = 1.0
    armature_given: float | None = None
    copper_loss_20: float | None = None
    runaway: bool = False
    insulation: str = INSULATION

    @property
    def winding_limit(self) -> float:
        """Largest mean winding temperature by resistance of the design's insulation class, °C (IEC 60034-1)."""
        return winding_limit(self.insulation)

    def as_dict(self) -> dict:
        return asdict(self)


CONSTRAINT_NAMES = ("diameter", "length", "winding_mean", "hot_spot", "magnet_temperature", "steel", "geometry")

THERMAL_CONSTRAINTS = slice(2, 5)
"""Winding mean, hot spot and magnet temperature in :attr:`Design.constraints`."""

THERMAL_LIMITS = ("winding mean", "hot spot", "magnets")
"""Names of the thermal limits, in the order of :data:`THERMAL_CONSTRAINTS`."""


def binding_thermal_limit(d: Design) -> str:
    """The thermal limit (:data:`THERMAL_LIMITS`) a design is closest to, or furthest beyond."""
    g = d.constraints[THERMAL_CONSTRAINTS]
    return THERMAL_LIMITS[max(range(len(g)), key=lambda i: g[i])]


RUNAWAY_RANK_TEMPERATURE = 400.0
"""°C at which the optimiser and the rating's root finding rank the thermal limits of a runaway design
(:attr:`Design.runaway`, whose own temperatures are ``math.inf``): a finite violation, so that NSGA-II orders
such designs behind the hot designs that have a steady state and among themselves by their other constraints
(*design* choice of the search, not a temperature of the design)."""
RUNAWAY_LOSS_FACTOR = 10.0
"""The copper loss the optimiser charges a runaway design, in multiples of its loss at 20 °C (finite, as above)."""


def ranked_constraints(d: Design) -> tuple:
    """The constraints by which a search ranks ``d``: :attr:`Design.constraints`, with the thermal ones of a
    runaway design taken at :data:`RUNAWAY_RANK_TEMPERATURE` against its limits (``(T - limit)/100 K``)."""
    if not d.runaway:
        return d.constraints
    g = list(d.constraints)
    limits = (d.winding_limit, d.insulation_limit, d.magnet_limit)
    g[THERMAL_CONSTRAINTS] = [(RUNAWAY_RANK_TEMPERATURE - lim) / 100 for lim in limits]
    return tuple(g)
