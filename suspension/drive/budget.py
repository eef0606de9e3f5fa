"""What the bus voltage must cover, how fast the current loop can follow, and what the switching
ripple does to the body (SI units).

* :func:`voltage_budget` — the phase voltage needed at a current amplitude ``I`` (A) and relative
  speed ``v`` (m/s): back-EMF ``KΦ v``, resistive ``R I``, the semiconductors' drop
  ``2 v_T(I)`` (two devices in the path, :mod:`suspension.drive.losses`), and, for a reference that
  moves, the inductive ``L dI/dt``; against the bus ``U``.
* :func:`current_loop_bandwidth_rad_s` — the one bandwidth formula of a hysteresis current loop,
  ``ω = √(U² − e'²)/(L I)`` at current amplitude ``I`` against an in-phase opposing voltage ``e'``
  (the control laws' actuator lag uses it at the rated current with ``e' = 0``: ``ω_a = U KΦ/(L F_r)``);
* :func:`current_bandwidth_hz` — the large-signal bandwidth of a hysteresis current loop: the highest
  frequency ``f`` of a sinusoidal current reference of amplitude ``I`` that the bridge can still
  follow. The phase voltage is the phasor ``u = (R + jωL) I + E + 2v_T``, with the back-EMF
  ``E = KΦ v`` and the device drop in phase with the current (commutation makes them so), and its
  peak must stay within ``U``: ``ω_max = √(U² − (R I + E + 2v_T)²) / (L I)``. At the prototype's
  rated 31.7 A and 5 mH this is ≈ 49 Hz at standstill, less with speed. (Small errors inside the
  band are corrected at the ramp rate ``(U − e)/L``; this is the slew-rate limit that matters for
  the force law.)
* :func:`ripple_force_amplitude` — the force ripple of the band: ``±KΦ Δi √2`` at most (both
  phases at their band edges), at frequencies up to eq. (25)'s ``U/(4ΔiL)``.
* :func:`ripple_body_acceleration` — that ripple's body acceleration through the quarter car's
  force-to-``a_s`` frequency response (the rigid-body model; a real body's panels and mounts add
  their own resonances: this is an NVH source, audible at 5 kHz).
"""

from __future__ import annotations

import math

from .._validate import finite, positive
from ..vehicle.quarter_car import TABLE_I, state_space
from ..vehicle.response import frequency_response
from .converter import HysteresisBridge, TwoPhaseActuator, max_switching_frequency
from .losses import Device, voltage_drop


def _check(actuator, bridge=None):
    if not isinstance(actuator, TwoPhaseActuator):
        raise ValueError(f"actuator must be a TwoPhaseActuator, got {actuator!r}")
    if bridge is not None and not isinstance(bridge, HysteresisBridge):
        raise ValueError(f"bridge must be a HysteresisBridge, got {bridge!r}")


def voltage_budget(actuator: TwoPhaseActuator, current: float, speed: float, supply_voltage: float = 50.0,
                   device: Device | None = None, current_rate: float = 0.0) -> dict[str, float]:
    """Phase-voltage budget at current amplitude ``current`` (A) and relative speed ``speed`` (m/s), V.

    ``current_rate`` is ``dI/dt`` of the reference (A/s); ``device`` adds the two on-state drops.
    Returns the terms, their sum ``needed`` and the ``margin`` ``U − needed`` (negative: the bridge
    cannot hold the current there).
    """
    _check(actuator)
    I = abs(finite("current", current))
    v = abs(finite("speed", speed))
    U = positive("supply_voltage", supply_voltage)
    rate = abs(finite("current_rate", current_rate))
    if device is not None and not isinstance(device, Device):
        raise ValueError(f"device must be None or a Device, got {device!r}")
    out = {"back_emf": actuator.force_constant * v, "resistive": actuator.resistance * I,
           "inductive": actuator.inductance * rate,
           "semiconductors": 0.0 if device is None else float(voltage_drop(I, device))}
    out["needed"] = sum(out.values())
    out["supply"] = U
    out["margin"] = U - out["needed"]
    return out


def current_loop_bandwidth_rad_s(inductance: float, supply_voltage: float, current: float,
                                 opposing_voltage: float = 0.0) -> float:
    """Large-signal bandwidth of a hysteresis current loop, rad/s: ``ω = √(U² − e'²) / (L I)``.

    The phase voltage of a sinusoidal current of amplitude ``I`` (A) at ``ω`` is the phasor
    ``u = jωL I + e'`` with the in-phase opposing voltage ``e'`` (V: resistive, back-EMF, device drops);
    its peak must stay within the supply ``U`` (V); ``L`` in H. 0 when ``|e'| ≥ U``. At ``e' = 0`` and the
    rated current ``I_r = F_r/KΦ`` it is ``U KΦ/(L F_r)``: the slope ``ω I_r`` of a first-order lag asked
    for a step to ``I_r`` equals the bridge's largest ramp ``U/L`` (paper eq. (24) at zero back-EMF).
    """
    U = positive("supply_voltage", supply_voltage)
    L = positive("inductance", inductance)
    I = positive("current", abs(finite("current", current)))
    e = abs(finite("opposing_voltage", opposing_voltage))
    if e >= U:
        return 0.0
    return math.sqrt(U * U - e * e) / (L * I)


def current_bandwidth_hz(actuator: TwoPhaseActuator, bridge: HysteresisBridge, current: float, speed: float = 0.0,
                         device: Device | None = None) -> float:
    """Large-signal current-loop bandwidth, Hz: the highest frequency at which a sinusoidal current
    reference of amplitude ``current`` (A) can be followed at relative speed ``speed`` (m/s).

    :func:`current_loop_bandwidth_rad_s` with ``e' = R I + KΦ|v| + 2v_T(I)``, over 2π; 0 when the bus
    cannot even hold the amplitude.
    At a constant speed the commutated reference is itself a sinusoid of ``v/(2τ)`` Hz: the bridge
    tracks it exactly while this bandwidth exceeds that frequency (see the tests).
    """
    _check(actuator, bridge)
    I = positive("current", abs(finite("current", current)))
    b = voltage_budget(actuator, I, speed, bridge.supply_voltage, device)
    inphase = b["resistive"] + b["back_emf"] + b["semiconductors"]
    return current_loop_bandwidth_rad_s(actuator.inductance, bridge.supply_voltage, I, inphase) / (2 * math.pi)


def ripple_force_amplitude(actuator: TwoPhaseActuator, bridge: HysteresisBridge) -> float:
    """Largest force error of the band, N: ``KΦ Δi √2`` (both phase errors at ``±Δi``)."""
    _check(actuator, bridge)
    return actuator.force_constant * bridge.band * math.sqrt(2.0)


def ripple_body_acceleration(actuator: TwoPhaseActuator, bridge: HysteresisBridge, params=None,
                             frequency: float | None = None) -> dict[str, float]:
    """Body acceleration of the switching ripple: amplitude (m/s²) at ``frequency`` (Hz; default eq. (25)).

    Uses the quarter car's force-to-``a_s`` response (``params``: default Table I); far above the
    wheel hop it tends to ``1/m_s``.
    """
    _check(actuator, bridge)
    p = TABLE_I if params is None else params
    f = max_switching_frequency(bridge.supply_voltage, bridge.band, actuator.inductance) if frequency is None \
        else positive("frequency", frequency)
    F = ripple_force_amplitude(actuator, bridge)
    H = frequency_response(state_space(p, "plant"), [f], "a_s", input="F")[0]
    return {"frequency": f, "force": F, "acceleration": float(abs(H) * F), "per_newton": float(abs(H)),
            "rigid_body_limit": F / p.sprung_mass}


__all__ = ["voltage_budget", "current_loop_bandwidth_rad_s", "current_bandwidth_hz", "ripple_force_amplitude",
           "ripple_body_acceleration"]
