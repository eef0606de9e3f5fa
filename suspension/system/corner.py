"""One corner of the car as a whole: from the road to the battery, at the temperatures the duty reaches
(SI units inside; :meth:`CornerResult.row` gives mm, N, W, °C, km/h as the field names say).

A :class:`Corner` is a quarter car (:class:`~suspension.vehicle.quarter_car.QuarterCar`), an actuator
(:mod:`.corner_actuator`: the prototype or a chapter-6 design, wound for the bus), its cooling, a drive
(IGBT or MOSFET H-bridges on a bus, :class:`~suspension.system.control_energy.Drive`), optionally a physical
damper in parallel, and a controller (:func:`suspension.system.control.controller`). :func:`evaluate`
drives it over an ISO 8608 road at a speed:

* the loop is linear (phasors of every output over the road's lines, RMS by Parseval, one period by
  inverse FFT for peaks and for the drive's power; :func:`suspension.system.control.evaluate`'s method);
* the actuator's force constant and resistance depend on the magnet and winding temperatures, which depend
  on the copper loss, which depends on them: with two phases in quadrature the mean copper loss is
  ``R (F_rms/K_Φ)²``; it is fed to the design's thermal network
  (:func:`suspension.machine.thermal.steady_state`, which iterates the winding resistance with its
  temperature) with the armature's iron-loss bound at the RMS relative speed, ``K_Φ`` follows the magnets'
  remanence at their temperature, and the loop is re-evaluated with the hot ``K_Φ`` and ``R`` until the
  winding temperature moves by less than :data:`TEMPERATURE_TOLERANCE` (a fixed point);
* the energy bill: mechanical power ``⟨F v⟩`` (negative when the actuator absorbs), copper ``⟨R i²⟩``,
  semiconductor conduction and switching losses; battery = bridge output + device losses, and the bridge
  output is mechanical + copper over a period (the inductor's energy averages out);
* what the suspension absorbs, ``−⟨F v⟩ + b_p ⟨v²⟩`` (actuator and parallel damper ``b_p``): on a
  white-velocity road this is the road power ``π² k_t G_d(n₀) n₀² V`` whatever the car and the law
  (:func:`suspension.system.control.road_power`);
* the limits: stroke (peak-to-peak travel), peak force (twice the force whose demagnetisation margin the
  FEA verified), the bus voltage (``K_Φ v + R i + L di/dt`` against the bus minus the device drops), the
  winding's mean and hot-spot temperatures (insulation class), the magnet temperature (grade) and the
  demagnetisation margin at that temperature, and the static sag under a payload (at most half the stroke).
  ``within_limits`` and ``binding`` (the limit with the largest utilisation) follow. Temperatures are used
  as rises over the ambient against the limit's rise; the demagnetisation as the fraction of the knee field
  ``|H_k(T)|`` the most exposed 99 % of the magnet volume reaches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np

from .._validate import choice, finite, non_negative, positive
from ..machine.design import AMBIENT, ARMATURE_FLUX_DENSITY, FORCE, thermal_geometry
from ..machine.magnets import grade
from ..machine.sizing import LAMINATION_DENSITY
from ..machine.thermal import COOLINGS, ThermalRunaway, iron_loss_bound, steady_state
from ..vehicle.comfort import weighting_gain
from ..vehicle.quarter_car import TABLE_I, QuarterCar
from ..vehicle.ride import synthesize
from ..vehicle.road import ISO8608_CLASSES, RandomRoad, iso8608_road
from .control import CONTROLLERS, controller, road_power
from .control_energy import Drive, drive_power
from .control_laws import Controller, closed_loop, frequency_responses, is_stable
from .control_lqr import levelled_lqr
from .corner_actuator import DESIGNS, Actuator, actuator
from .corner_static import PAYLOAD, static_state

DEVICES = ("igbt", "mosfet")
TEMPERATURE_TOLERANCE = 0.05
"""Tolerance, K — the fixed point stops when the winding temperature moves by less."""
MAX_ITERATIONS = 30
RUNAWAY = 400.0
"""°C — the temperatures reported for a duty whose thermal network has no steady state (flagged ``runaway``)."""
LIMITS = ("stroke", "force", "bus voltage", "winding temperature", "hot spot", "magnet temperature",
          "demagnetisation", "sag")
"""The limits :func:`evaluate` checks, in the order of :attr:`CornerResult.utilisation`."""


@dataclass(frozen=True)
class Corner:
    """A corner of the car (SI units, °C).

    Parameters
    ----------
    car : QuarterCar
        kg, N/m, N·s/m (``damping`` is the ``b_s`` of the force laws).
    design : str
        Actuator, one of :data:`~suspension.system.corner_actuator.DESIGNS`.
    controller : str
        One of :data:`~suspension.system.control.CONTROLLERS` (lqr is levelled).
    device : str
        ``"igbt"`` or ``"mosfet"`` H-bridges.
    bus_voltage : float
        V (paper: 50 V).
    cooling : str or None
        The actuator's cooling (:data:`~suspension.machine.thermal.COOLINGS`); ``None``: the design's own.
    damper : float
        Physical damper in parallel with the actuator, N·s/m (0: the paper's electromagnetic suspension).
    ambient : float
        °C around the actuator.
    payload : float
        kg on the body for the static sag.
    """

    car: QuarterCar = TABLE_I
    design: str = "prototype"
    controller: str = "skyhook"
    device: str = "igbt"
    bus_voltage: float = 50.0
    cooling: str | None = None
    damper: float = 0.0
    ambient: float = AMBIENT
    payload: float = PAYLOAD

    def __post_init__(self) -> None:
        if not isinstance(self.car, QuarterCar):
            raise ValueError("car must be a QuarterCar")
        choice("design", self.design, DESIGNS)
        choice("controller", self.controller, CONTROLLERS)
        choice("device", self.device, DEVICES)
        U = positive("bus_voltage", self.bus_voltage)
        if U > 1000:
            raise ValueError(f"bus_voltage must be at most 1000 V, got {self.bus_voltage!r}")
        object.__setattr__(self, "bus_voltage", U)
        if self.cooling is not None:
            choice("cooling", self.cooling, COOLINGS)
        object.__setattr__(self, "damper", non_negative("damper", self.damper))
        t = finite("ambient", self.ambient)
        if not -40.0 <= t <= 80.0:
            raise ValueError(f"ambient must lie in [-40, 80] °C, got {self.ambient!r}")
        object.__setattr__(self, "ambient", t)
        object.__setattr__(self, "payload", non_negative("payload", self.payload))

    @property
    def actuator(self) -> Actuator:
        """The wound actuator (:func:`~suspension.system.corner_actuator.actuator`)."""
        return actuator(self.design, self.bus_voltage, self.cooling)

    def with_(self, **changes) -> Corner:
        """A copy with some fields changed (validated again)."""
        known = {f.name for f in fields(self)}
        bad = set(changes) - known
        if bad:
            raise ValueError(f"unknown corner field {sorted(bad)[0]!r}; known: {', '.join(sorted(known))}")
        args = {f.name: getattr(self, f.name) for f in fields(self)}
        args.update(changes)
        return Corner(**args)


@dataclass(frozen=True)
class CornerResult:
    """What :func:`evaluate` returns (SI units, °C; powers are means over the road's period, W).

    ``battery_power`` is drawn from the battery (negative: regenerated); ``mechanical_power`` is what the
    actuator delivers to the masses (negative when it absorbs); ``suspension_absorbed`` is what the actuator
    and the parallel damper take from the road together. ``utilisation`` maps each of :data:`LIMITS` to its
    value over its limit (≤ 1 keeps it); ``binding`` names the largest.
    """

    corner: Corner
    road: str
    speed_kmh: float
    a_w: float
    tyre_load_rms: float
    travel_rms: float
    travel_peak: float
    stroke_used: float
    force_rms: float
    force_peak: float
    current_peak: float
    velocity_rms: float
    copper_loss: float
    drive_loss: float
    mechanical_power: float
    damper_power: float
    suspension_absorbed: float
    battery_power: float
    winding_temperature: float
    hot_spot: float
    magnet_temperature: float
    insulation_limit: float
    winding_limit: float
    magnet_limit: float
    demag_margin: float
    static_sag: float
    holding_force: float
    force_constant: float
    resistance: float
    voltage_ratio: float
    iterations: int
    utilisation: dict
    within_limits: bool
    binding: str

    def row(self) -> dict:
        """The report row (:data:`ROW_FIELDS`), rounded for print."""
        return {"design": self.corner.design, "controller": self.corner.controller, "road": self.road,
                "speed_kmh": round(self.speed_kmh, 3), "actuator_mass_kg": round(self.corner.actuator.mass, 2),
                "a_w": round(self.a_w, 4), "tyre_load_rms_N": round(self.tyre_load_rms, 1),
                "travel_rms_mm": round(1e3 * self.travel_rms, 2), "force_rms_N": round(self.force_rms, 1),
                "copper_loss_W": round(self.copper_loss, 2), "drive_loss_W": round(self.drive_loss, 2),
                "mechanical_power_W": round(self.mechanical_power, 2),
                "suspension_absorbed_W": round(self.suspension_absorbed, 2),
                "battery_power_W": round(self.battery_power, 2),
                "winding_temperature_C": round(self.winding_temperature, 1),
                "magnet_temperature_C": round(self.magnet_temperature, 1),
                "insulation_limit_C": round(self.insulation_limit, 1), "static_sag_mm": round(1e3 * self.static_sag, 1),
                "within_limits": bool(self.within_limits)}


ROW_FIELDS = ("design", "controller", "road", "speed_kmh", "actuator_mass_kg", "a_w", "tyre_load_rms_N",
              "travel_rms_mm", "force_rms_N", "copper_loss_W", "drive_loss_W", "mechanical_power_W",
              "suspension_absorbed_W", "battery_power_W", "winding_temperature_C", "magnet_temperature_C",
              "insulation_limit_C", "static_sag_mm", "within_limits")
"""Fields of a ``python -m suspension system`` row, in order."""


def _rms(Y: np.ndarray) -> float:
    return float(math.sqrt(np.sum(np.abs(Y) ** 2) / 2))


@dataclass(frozen=True)
class _Duty:
    """The actuator's state at a duty: temperatures (°C), force per ampere-turn (N/A-turn), losses (W)."""

    winding: float
    hot_spot: float
    magnet: float
    force_per_ampere_turn: float
    copper_loss: float
    runaway: bool


def _drive(act: Actuator, st: _Duty, corner: Corner) -> Drive:
    """The drive with the actuator's ``K_Φ`` and ``R`` at the duty's magnet and winding temperatures; its
    current-loop bandwidth is taken at Table IV's 1000 N for every design."""
    d = act.design
    return Drive(force_constant=act.turns * d.poles * st.force_per_ampere_turn,
                 resistance=act.resistance(st.winding), inductance=act.inductance, pole_pitch=d.pitch,
                 bus_voltage=corner.bus_voltage, rated_force=FORCE, stroke=act.stroke, device=corner.device)


def _rated(act: Actuator) -> _Duty:
    d = act.design
    return _Duty(d.winding_temperature, d.hot_spot, d.magnet_temperature, d.force_per_ampere_turn, d.copper_loss,
                 d.runaway)


def _thermal(act: Actuator, corner: Corner, force_rms: float, speed_rms: float, prev: _Duty) -> _Duty:
    """Steady temperatures at the duty: copper loss at 20 °C from the RMS force with ``K_Φ`` at the previous
    magnet temperature, the thermal network (which iterates the resistance with the winding temperature,
    :func:`~suspension.machine.thermal.steady_state`), the iron-loss bound at the RMS relative speed."""
    d = act.design
    g = grade(d.magnet)
    k1 = d.poles * prev.force_per_ampere_turn
    p20 = act.per_turn_resistance(20.0) * (force_rms / k1) ** 2
    arm = math.pi * (d.armature_radius ** 2 - d.bore_radius ** 2) * d.coils * d.pitch / 2 * LAMINATION_DENSITY
    pfe = iron_loss_bound(arm, max(speed_rms, 1e-6), d.pitch, ARMATURE_FLUX_DENSITY)
    try:
        st = steady_state(thermal_geometry(d), d.cooling, p20, corner.ambient, 20.0, pfe)
    except ThermalRunaway:
        return _Duty(RUNAWAY, RUNAWAY, RUNAWAY, prev.force_per_ampere_turn, math.inf, True)
    br = lambda T: g.remanence_at(min(max(T, g.valid_min), g.valid_max))  # noqa: E731
    fpa = d.force_per_ampere_turn * br(st.magnet) / br(d.magnet_temperature)
    return _Duty(st.winding, st.temperatures["hot spot"], st.magnet, fpa, st.copper_loss, False)


@lru_cache(maxsize=128)
def law(corner: Corner) -> Controller:
    """The corner's controller, designed on its car (the H∞ law once, at the prototype drive's current-loop
    bandwidth, whatever the actuator: the plant's bandwidth then follows the actuator and the duty); the LQR is
    levelled for the corner's payload and half the actuator's stroke
    (:func:`~suspension.system.control_lqr.levelled_lqr`)."""
    act = corner.actuator
    if corner.controller == "lqr":
        return levelled_lqr(corner.car, payload=corner.payload, max_sag=act.stroke / 2)
    if corner.controller == "hinf":
        return controller("hinf", corner.car)
    return controller(corner.controller, corner.car, _drive(act, _rated(act), corner))


def evaluate(corner: Corner, road: str | RandomRoad = "C", speed_kmh: float = 72.0, count: int = 400,
             seed: int = 8608, regeneration: bool = True) -> CornerResult:
    """The corner on an ISO 8608 road of class ``road`` at ``speed_kmh`` (km/h), at the duty's temperatures.

    Parameters
    ----------
    corner : Corner
    road : str or RandomRoad
        An ISO 8608 class (``"A"``–``"H"``), or a :class:`~suspension.vehicle.road.RandomRoad` already at its
        speed (then ``speed_kmh`` must be its speed in km/h).
    speed_kmh : float
        km/h, at most 300.
    count, seed : int
        Lines and phase seed of the synthesised road (:func:`~suspension.vehicle.road.iso8608_road`). The lines
        are Δn = 2.83/``count`` cycles/m apart: 400 resolve the book's cars (body-mode damping ratio ≥ 0.2) to
        0.1 % in the road power; a lightly damped car (ζ ≈ 0.06) needs about 4 000 (400 miss up to 6 %).
    regeneration : bool
        Whether returned power charges the battery.

    Returns
    -------
    CornerResult
    """
    if not isinstance(corner, Corner):
        raise ValueError("corner must be a Corner")
    v = positive("speed_kmh", speed_kmh)
    if v > 300:
        raise ValueError(f"speed_kmh must be at most 300 km/h, got {speed_kmh!r}")
    if isinstance(road, RandomRoad):
        rd, road_class = road, "custom"
    else:
        road_class = choice("road", road, tuple(ISO8608_CLASSES))
        rd = iso8608_road(road_class, v / 3.6, count=count, seed=seed)
    act = corner.actuator
    ctrl = law(corner)
    plant = corner.car.with_(damping=corner.damper)
    kind = "passive" if corner.damper > 0 else "plant"
    f = rd.frequencies
    base = rd.amplitude * np.exp(1j * rd.phase)
    Wk = weighting_gain(f, "Wk")
    duty = _rated(act)
    t_prev = math.inf
    for it in range(1, MAX_ITERATIONS + 1):  # noqa: B007 -- the count is reported after the loop
        drive = _drive(act, duty, corner)
        ss = closed_loop(plant, ctrl, drive.bandwidth, kind)
        if not is_stable(ss):
            raise ValueError(f"the {corner.controller} loop is unstable on this car with the {corner.design} actuator")
        H = frequency_responses(ss, f, ("a_s", "deflection", "tyre_load", "force", "v_rel"))
        Y = {k: base * h for k, h in H.items()}
        force_rms, v_rms = _rms(Y["force"]), _rms(Y["v_rel"])
        duty = _thermal(act, corner, force_rms, v_rms, duty)
        if duty.runaway or abs(duty.winding - t_prev) < TEMPERATURE_TOLERANCE:
            break
        t_prev = duty.winding
    drive = _drive(act, duty, corner)
    t, F = synthesize(rd, Y["force"])
    _, vr = synthesize(rd, Y["v_rel"])
    _, x = synthesize(rd, Y["deflection"])
    p = drive_power(drive, t, F, vr, x, regeneration)
    damper_power = corner.damper * float(np.mean(vr * vr))
    st = static_state(corner.car, ctrl, corner.payload)
    runaway = duty.runaway
    rated = act.design
    g = rated.constraints
    # the limits of the rated design (its constraints are (T - limit)/100 K)
    winding_limit = rated.winding_temperature - 100 * g[2]
    hot_limit = rated.hot_spot - 100 * g[3]
    magnet_limit = rated.magnet_temperature - 100 * g[4]
    margin = act.demag_margin_at(duty.magnet)
    knee = abs(grade(rated.magnet).knee_field_at(min(duty.magnet, 200.0)))
    rise = lambda T, lim: (T - corner.ambient) / max(lim - corner.ambient, 1e-9)  # noqa: E731
    use = {"stroke": float(np.ptp(x)) / act.stroke, "force": float(np.abs(F).max()) / act.peak_force,
           "bus voltage": p["voltage_ratio"],
           "winding temperature": math.inf if runaway else rise(duty.winding, winding_limit),
           "hot spot": math.inf if runaway else rise(duty.hot_spot, hot_limit),
           "magnet temperature": math.inf if runaway else rise(duty.magnet, magnet_limit),
           "demagnetisation": (knee - margin) / knee if math.isfinite(margin) and knee > 0 else math.inf,
           "sag": st["sag"] / (act.stroke / 2)}
    binding = max(use, key=lambda name: use[name])
    return CornerResult(
        corner=corner, road=road_class, speed_kmh=float(v), a_w=_rms(Y["a_s"] * Wk),
        tyre_load_rms=_rms(Y["tyre_load"]), travel_rms=_rms(Y["deflection"]), travel_peak=float(np.abs(x).max()),
        stroke_used=float(np.ptp(x)), force_rms=force_rms, force_peak=float(np.abs(F).max()),
        current_peak=float(np.abs(F).max()) / drive.force_constant, velocity_rms=v_rms,
        copper_loss=p["copper"], drive_loss=p["conduction"] + p["switching"], mechanical_power=p["mechanical"],
        damper_power=damper_power, suspension_absorbed=damper_power - p["mechanical"], battery_power=p["battery"],
        winding_temperature=duty.winding, hot_spot=duty.hot_spot,
        magnet_temperature=duty.magnet, insulation_limit=rated.insulation_limit,
        winding_limit=winding_limit, magnet_limit=magnet_limit, demag_margin=margin, static_sag=st["sag"],
        holding_force=st["holding_force"], force_constant=drive.force_constant, resistance=drive.resistance,
        voltage_ratio=p["voltage_ratio"], iterations=it, utilisation=use,
        within_limits=bool(max(use.values()) <= 1.0), binding=binding)


@lru_cache(maxsize=512)
def evaluate_cached(corner: Corner, road: str = "C", speed_kmh: float = 72.0) -> CornerResult:
    """:func:`evaluate` remembered for an ISO 8608 class and speed (a corner is immutable)."""
    return evaluate(corner, road, float(speed_kmh))


def evaluate_many(corners, roads=(("B", 50.0), ("C", 72.0), ("D", 100.0))) -> list[CornerResult]:
    """:func:`evaluate` for every corner on every ``(class, km/h)`` road (at most 2000 evaluations)."""
    corners, roads = list(corners), list(roads)
    if not 1 <= len(corners) * len(roads) <= 2000:
        raise ValueError(f"1 to 2000 evaluations, got {len(corners) * len(roads)}")
    return [evaluate_cached(c, k, s) for k, s in roads for c in corners]


def road_power_of(result: CornerResult) -> float:
    """The road power (W) the corner's suspension must absorb on its road (:func:`~suspension.system.control.road_power`)."""
    return road_power(result.road, result.speed_kmh, result.corner.car)
