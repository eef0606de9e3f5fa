"""Magnetic-circuit sizing of the tubular axial-magnet actuator, eqs (9)–(23) of the paper.

Geometry (Fig. 9): a stack of axially magnetized NdFeB cylinders (diameter ``d1``,
length ``h_m``) with opposing polarity, separated by steel pole pieces (length ``h_p``);
a slotless laminated armature tube (bore ``d2``, outer diameter ``d3``, wall ``l_a``);
the coils fill the air gap between ``d1`` and ``d2``. All lengths in metres, flux
densities in tesla, currents in amperes.

Readings the book takes where the paper is ambiguous:

* eq. (13) is printed ``2V_p ≈ V_m`` but the text and eq. (14) need ``2V_g ≈ V_m``:
  the *gap* volume under a pole is half the magnet volume;
* "the magnet height was calculated from (12)": (12) gives the pole height
  ``h_p = d1/4``; the magnet height follows from the chosen ratio ``h_m = 2h_p`` of (15);
* ``B_m = 0.68 T`` is Table V's *gap* flux density "near the pole", used as the magnet's working
  flux density (the paper gives no magnet working point): basis *given*;
* if each pole carries the flux of the two magnets beside it through its wall ``π d1 h_p``, eq. (10)
  gives ``B_1 = 2 B_m`` at ``h_p = d1/4``, not ``B_m``; the paper's eq. (11) holds for the flux of one
  magnet. Our FEA puts 1.67 mWb through each magnet face against 2.11 mWb from eq. (9) (leakage,
  and a working point below 0.68 T), and the pole wall at a mean 1.03 T, 2.08 T at its peak;
* the force of a coil pair is written ``F = k_w N I π d_m B̂_1``: ``B̂_1`` is the peak of the
  fundamental of the radial flux density at mid-coil and ``k_w = sin(π/4)/(π/4) = 0.900`` the factor
  of a coil spanning half a pitch. ``gap_flux_density`` is the product ``B_g = k_w B̂_1`` (the
  coil-averaged field); its default 0.50 T is *fitted* to Table V's 148 N at 1226 A·turns, and the
  FEA independently gives ``k_w B̂_1 ≈ 0.49 T`` (0.548 T × 0.900) for the same design. With two
  phases in quadrature (Section IV-B) the force is then the same at every position;
* ``current_density`` is the *amplitude* (peak) current density of a phase, the one that sets the
  force; the RMS current density of each coil is ``J/√2`` (a sinusoidal phase current).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .._validate import finite, non_negative, positive
from .magnets import MagnetGrade, grade

WINDING_FACTOR = math.sin(math.pi / 4) / (math.pi / 4)
"""``k_w`` of a coil spanning half a pole pitch — its mean of ``cos(πz/τ)`` over ``|z| < τ/4``."""
MAX_POLES = 200
"""Largest number of poles a sizing returns (beyond, the inputs are not an actuator)."""
TABLE_IV_LENGTH = 0.600
"""Table IV's largest length, m — designs longer than this are flagged."""
TABLE_IV_DIAMETER = 0.150
"""Table IV's largest diameter, m."""

COPPER_RESISTIVITY_20C = 1.724e-8
"""Annealed copper at 20 °C, Ω·m (IEC 60028)."""
COPPER_TEMPERATURE_COEFFICIENT = 3.93e-3
"""1/K."""
COPPER_DENSITY = 8960.0
STEEL_DENSITY = 7850.0
LAMINATION_DENSITY = 7650.0


def copper_resistivity(temperature: float) -> float:
    """``ρ_Cu(T) = ρ20 (1 + α (T - 20))``, Ω·m; ``temperature`` in °C."""
    T = float(temperature)
    if not math.isfinite(T) or T < -200:
        raise ValueError(f"temperature must be a finite temperature above -200 °C, got {temperature!r}")
    return COPPER_RESISTIVITY_20C * (1.0 + COPPER_TEMPERATURE_COEFFICIENT * (T - 20.0))


def magnet_flux(magnet_flux_density: float, d1: float) -> float:
    """Eq. (9): flux through one magnet face, ``Φ = B_m π d1²/4``, Wb."""
    return positive("magnet_flux_density", magnet_flux_density) * math.pi * positive("d1", d1) ** 2 / 4.0


def pole_wall_flux_density(magnet_flux_density: float, d1: float, hp: float) -> float:
    """Eq. (10): ``B_1 = Φ/(π h_p d1) = B_m d1/(4 h_p)``, T."""
    return positive("magnet_flux_density", magnet_flux_density) * positive("d1", d1) / (4.0 * positive("hp", hp))


def pole_height(d1: float) -> float:
    """Eq. (12): ``h_p = d1/4`` (equal flux density in magnet face and pole wall), m."""
    return positive("d1", d1) / 4.0


def bore_diameter(d1: float, hm: float, hp: float) -> float:
    """Eq. (14): ``d2 = d1 √(h_m/(2h_p) + 1)`` from the volume rule ``2V_g = V_m``, m."""
    return positive("d1", d1) * math.sqrt(positive("hm", hm) / (2.0 * positive("hp", hp)) + 1.0)


def armature_thickness(magnet_flux_density: float, armature_flux_density: float, d1: float, d2: float) -> float:
    """Eq. (17): ``l_a = B_m d1² / (4 B_a d2)``, m."""
    d1, d2 = positive("d1", d1), positive("d2", d2)
    if d1 >= d2:
        raise ValueError(f"d1 must be smaller than d2 (got d1={d1}, d2={d2})")
    return positive("magnet_flux_density", magnet_flux_density) * d1 ** 2 / (
        4.0 * positive("armature_flux_density", armature_flux_density) * d2)


def magnet_diameter(d3: float, magnet_flux_density: float, armature_flux_density: float,
                    magnet_to_pole: float = 2.0) -> float:
    """Eq. (20) (general ``h_m/h_p``): magnet diameter ``d1`` for an outer diameter ``d3``, m.

    Solves system (19): ``d3 = d2 + 2 l_a``, ``d2 = s d1``, ``l_a = B_m d1/(4 B_a s)`` with
    ``s = √(h_m/(2h_p) + 1)``; for ``h_m = 2h_p`` this is ``d1 = d3 / (√2 (1 + B_m/(4B_a)))``.
    """
    s = math.sqrt(positive("magnet_to_pole", magnet_to_pole) / 2.0 + 1.0)
    ratio = positive("magnet_flux_density", magnet_flux_density) / positive("armature_flux_density", armature_flux_density)
    return positive("d3", d3) / (s + ratio / (2.0 * s))


def winding_pair_force(ampere_turns: float, mean_diameter: float, gap_flux_density: float) -> float:
    """Eq. (21) for a pole with its two quadrature windings: ``F_2W = N I π d_m B_g``, N.

    ``ampere_turns`` is the peak ampere-turns of one coil, A; ``mean_diameter`` the mean
    turn diameter, m; ``gap_flux_density`` the peak radial flux density at the coils, T.
    """
    return (non_negative("ampere_turns", ampere_turns) * math.pi * positive("mean_diameter", mean_diameter)
            * positive("gap_flux_density", gap_flux_density))


def poles_needed(force: float, force_per_pole: float) -> int:
    """Eq. (22): the smallest ``n_W/2`` with ``n_W/2 ≥ F_A / F_2W``."""
    return max(1, math.ceil(positive("force", force) / positive("force_per_pole", force_per_pole) - 1e-12))


def force_constant(turns: int, mean_diameter: float, poles: int, gap_flux_density: float) -> float:
    """Eq. (23): ``KΦ = L_cu n_W B_g`` with ``L_cu = N π d_m`` and ``n_W/2`` poles, N/A.

    With two phases in quadrature the actuator force is ``F = KΦ I`` for a phase
    current amplitude ``I``; each phase's back-EMF amplitude is ``KΦ v``.
    """
    return (positive("turns", turns) * math.pi * positive("mean_diameter", mean_diameter) * positive("poles", poles)
            * positive("gap_flux_density", gap_flux_density))


@dataclass(frozen=True)
class ActuatorDesign:
    """A sized tubular actuator (SI units: m, kg, T, A, Ω, N/A)."""

    d1: float
    d2: float
    d3: float
    hp: float
    hm: float
    armature_wall: float
    air_gap: float
    pole_pitch: float
    flux_per_magnet: float
    flux_per_pole: float
    coil_radial: float
    coil_axial: float
    mean_turn_diameter: float
    ampere_turns: float
    force_per_pole: float
    poles: int
    coils: int
    phases: int
    turns: int
    rated_current: float
    current_density: float
    force_constant: float
    phase_resistance: float
    fixed_length: float
    moving_length: float
    moving_mass: float
    fixed_mass: float
    copper_mass: float
    magnet: str
    rated_force: float
    stroke: float
    peak_speed: float
    supply_voltage: float
    warnings: tuple[str, ...] = ()

    @property
    def current_density_rms(self) -> float:
        """RMS current density of each coil at rated force (sinusoidal phase current), A/m²."""
        return self.current_density / math.sqrt(2.0)

    @property
    def active_stroke(self) -> float:
        """Travel (m) over which every pole stays under the winding — ``coils·τ/2 - poles·τ``."""
        return self.coils * self.coil_axial - self.poles * self.pole_pitch

    @property
    def feasible(self) -> bool:
        """Whether the design meets its own voltage condition and Table IV's envelope (no warnings)."""
        return not self.warnings

    def voltage_at(self, speed: float, current: float) -> float:
        """Phase voltage amplitude needed at a speed (m/s) and current amplitude (A): ``KΦ v + R I``, V."""
        return self.force_constant * abs(speed) + self.phase_resistance * abs(current)


def size_actuator(outer_diameter: float = 0.110, force: float = 1000.0, stroke: float = 0.180,
                  peak_speed: float = 1.2, supply_voltage: float = 50.0,
                  magnet: str | MagnetGrade = "N35", magnet_flux_density: float = 0.68,
                  armature_flux_density: float = 1.36, gap_flux_density: float = 0.50,
                  magnet_to_pole: float = 2.0, clearance: float = 0.001, fill_factor: float = 0.6,
                  current_density: float = 6.0e6, temperature: float = 75.0, end_length: float = 0.028,
                  turns: int | None = None, coils: int | None = None) -> ActuatorDesign:
    """Size the whole actuator from a force, stroke and outer diameter (Table IV → Table VI).

    Parameters
    ----------
    outer_diameter : float
        ``d3``, m.
    force : float
        Steady (RMS) force to produce with the coils at ``current_density``, N.
    stroke : float
        Mechanical stroke, m: every pole stays under coils over it.
    peak_speed : float
        Relative speed at which the rated force must still be produced, m/s.
    supply_voltage : float
        DC bus of each H-bridge, V: ``KΦ v + R I ≤ U`` fixes the turns per coil.
    magnet : str or MagnetGrade
        Grade (for its density and as a label; the working flux density is ``magnet_flux_density``).
    magnet_flux_density, armature_flux_density : float
        ``B_m`` and ``B_a`` of eqs (9)–(20), T.
    gap_flux_density : float
        Coil-averaged radial flux density ``B_g = k_w B̂_1`` of eqs (21)–(23), T. The default 0.50 T is
        *fitted* to Table V's 148 N per pole at 1226 A·turns; the FEA of the Table V design gives
        ``k_w B̂_1 = 0.49 T`` independently.
    magnet_to_pole : float
        ``h_m/h_p`` (2 in the paper).
    clearance : float
        Mechanical gap between magnets and coils, m.
    fill_factor : float
        Copper area over coil window area, 0–1.
    current_density : float
        Allowed *amplitude* (peak) current density of a phase in the copper, A/m² (set by the cooling;
        the RMS current density of a coil is this over √2).
    temperature : float
        Winding temperature for the resistance, °C.
    end_length : float
        Axial length added at each end of the fixed part (caps, bearings), m.
    turns : int, optional
        Turns per coil (a whole number >= 1); by default the largest that meets the voltage condition.
    coils : int, optional
        Number of coils (even, at least ``2·poles``); by default the fewest that keep every pole under
        copper over the whole ``stroke``. With fewer, :attr:`ActuatorDesign.active_stroke` is shorter than
        ``stroke`` (the end poles leave the winding near the ends of travel).

    Returns
    -------
    ActuatorDesign
        ``warnings`` lists what the design breaks (the voltage condition with the chosen turns,
        Table IV's 600 mm length or 150 mm diameter). A bus too low for even one turn per coil, or
        more than :data:`MAX_POLES` poles, raises ``ValueError``.
    """
    m = grade(magnet)
    d3 = positive("outer_diameter", outer_diameter)
    force = positive("force", force)
    stroke = non_negative("stroke", stroke)
    peak_speed = non_negative("peak_speed", peak_speed)
    U = positive("supply_voltage", supply_voltage)
    kf = positive("fill_factor", fill_factor)
    if kf > 1:
        raise ValueError(f"fill_factor must be at most 1, got {fill_factor!r}")
    J = positive("current_density", current_density)
    c = non_negative("clearance", clearance)
    end = non_negative("end_length", end_length)
    ratio = positive("magnet_to_pole", magnet_to_pole)
    bg = positive("gap_flux_density", gap_flux_density)
    if turns is not None:
        if isinstance(turns, bool) or not math.isfinite(finite("turns", turns)) or float(turns) != int(turns) or turns < 1:
            raise ValueError(f"turns must be a whole number of at least 1, got {turns!r}")
        if turns > 100_000:
            raise ValueError(f"turns must be at most 100000, got {turns!r}")
    bm, ba = positive("magnet_flux_density", magnet_flux_density), positive("armature_flux_density", armature_flux_density)

    d1 = magnet_diameter(d3, bm, ba, ratio)
    hp = pole_height(d1)
    hm = ratio * hp
    d2 = bore_diameter(d1, hm, hp)
    la = armature_thickness(bm, ba, d1, d2)
    gap = (d2 - d1) / 2.0
    coil_radial = gap - c
    if coil_radial <= 0:
        raise ValueError(f"clearance ({c} m) leaves no room for the coils in a {gap:.4f} m gap")
    tau = hm + hp
    coil_axial = tau / 2.0  # two phases: two coils per pole pitch
    window = coil_radial * coil_axial
    dm = d1 + 2 * c + coil_radial
    NI = J * kf * window
    f_pole = winding_pair_force(NI, dm, bg)
    if force / f_pole > MAX_POLES:
        raise ValueError(f"force {force:g} N needs {force / f_pole:.0f} poles of {f_pole:.1f} N at outer_diameter "
                         f"{1e3 * d3:g} mm and current_density {J / 1e6:g} A/mm² (limit {MAX_POLES}); "
                         f"raise the diameter or the current density")
    poles = poles_needed(force, f_pole)
    if coils is None:
        coils = math.ceil((poles * tau + stroke) / coil_axial - 1e-9)
        coils += coils % 2  # equal numbers per phase
    else:
        if isinstance(coils, bool) or float(finite("coils", coils)) != int(coils) or coils < 2 * poles or coils % 2:
            raise ValueError(f"coils must be an even whole number of at least 2·poles = {2 * poles}, got {coils!r}")
        coils = int(coils)
    rho = copper_resistivity(temperature)
    coils_per_phase = coils // 2
    k1 = force_constant(1, dm, poles, bg)                               # N/A per turn
    r1 = rho * coils_per_phase * math.pi * dm / (kf * window)           # Ω per turn²
    per_turn = k1 * peak_speed + r1 * force / k1                        # V per turn at rated point
    if turns is None:
        # N (k1 v + r1 F / k1) <= U
        turns = math.floor(U / per_turn)
        if turns < 1:
            raise ValueError(f"supply_voltage {U:g} V is too low: even one turn per coil needs {per_turn:.1f} V at "
                             f"{force:g} N and {peak_speed:g} m/s; raise the bus or lower force or peak_speed")
    turns = int(turns)
    kphi = k1 * turns
    R = r1 * turns ** 2
    current = force / kphi
    moving_length = poles * tau  # n poles and n magnets, alternating
    magnets_mass = poles * math.pi / 4 * d1 ** 2 * hm * m.density
    poles_mass = poles * math.pi / 4 * d1 ** 2 * hp * STEEL_DENSITY
    arm_length = coils * coil_axial
    copper = kf * window * math.pi * dm * coils * COPPER_DENSITY
    armature = math.pi / 4 * (d3 ** 2 - d2 ** 2) * arm_length * LAMINATION_DENSITY
    notes = []
    needed = turns * per_turn
    if needed > U * (1 + 1e-12):
        notes.append(f"needs {needed:.1f} V at rated force and peak speed, above the {U:g} V bus ({turns} turns per coil)")
    length = arm_length + 2 * end
    if length > TABLE_IV_LENGTH + 1e-9:
        notes.append(f"fixed length {1e3 * length:.0f} mm exceeds Table IV's {1e3 * TABLE_IV_LENGTH:.0f} mm")
    if d3 > TABLE_IV_DIAMETER + 1e-9:
        notes.append(f"outer diameter {1e3 * d3:.0f} mm exceeds Table IV's {1e3 * TABLE_IV_DIAMETER:.0f} mm")
    return ActuatorDesign(
        d1=d1, d2=d2, d3=d3, hp=hp, hm=hm, armature_wall=la, air_gap=gap, pole_pitch=tau,
        flux_per_magnet=magnet_flux(bm, d1), flux_per_pole=2 * magnet_flux(bm, d1),
        coil_radial=coil_radial, coil_axial=coil_axial, mean_turn_diameter=dm, ampere_turns=NI,
        force_per_pole=f_pole, poles=poles, coils=coils, phases=2, turns=turns, rated_current=current,
        current_density=turns * current / (kf * window), force_constant=kphi, phase_resistance=R,
        fixed_length=length, moving_length=moving_length,
        moving_mass=magnets_mass + poles_mass, fixed_mass=armature + copper, copper_mass=copper,
        magnet=m.name, rated_force=force, stroke=stroke, peak_speed=peak_speed, supply_voltage=U, warnings=tuple(notes))


TABLE_V_CURRENT_DENSITY = 7.2e6
"""A/m², amplitude — *fitted* so that, with a 0.6 fill factor, the 100 mm design carries Table V's
1226 A·turns per coil (the paper gives the current, not the density). Not a result."""
TABLE_V_FITTED = {
    "current_density": {"parameter": "TABLE_V_CURRENT_DENSITY", "value": 7.2, "unit": "A/mm²",
                        "rows": "Table V axial one-coil current (1226 A·turns)"},
    "gap_flux_density": {"parameter": "gap_flux_density B_g = k_w B̂1", "value": 0.50, "unit": "T",
                         "rows": "Table V axial force (148 N/pole at 1226 A·turns)"},
    "armature_flux_density": {"parameter": "armature_flux_density B_a (with B_m = 0.68 T given)", "value": 1.36,
                              "unit": "T", "rows": "Table V axial air gap (13 mm)"},
}
"""What the sizing constants were fitted to (the ``fitted`` entry of the report rows)."""


def table_v_design(magnet_flux_density: float = 0.68, armature_flux_density: float = 1.36) -> ActuatorDesign:
    """The 100 mm axial-magnet design of Table V (one pole pitch is what the FEA models)."""
    return size_actuator(outer_diameter=0.100, magnet_flux_density=magnet_flux_density,
                         armature_flux_density=armature_flux_density, current_density=TABLE_V_CURRENT_DENSITY)


def prototype() -> ActuatorDesign:
    """The Table VI prototype re-sized from Table IV: 110 mm, 1000 N, 180 mm stroke, 1.2 m/s, 50 V."""
    return size_actuator()
