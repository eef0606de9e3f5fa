"""The electrical energy bill of a suspension controller: from the actuator force to the battery
(SI units: N, m/s, A, V, W, Hz).

Given one period of the actuator force ``F(t)``, its relative speed ``v(t) = ż_s - ż_u`` and the
deflection ``z_s - z_u`` (from :mod:`suspension.system.control`), the drive of paper Figs 5, 14 and 15
carries:

* phase currents ``i_A = I sin θ``, ``i_B = I cos θ`` with ``I = F/KΦ`` (the ``K = 1/KΦ`` of paper
  Fig. 5) and ``θ = π (z_s - z_u)/τ + π/2`` (paper eq. (27));
* phase voltages, averaged over a switching period, ``u = R i + e + L di/dt`` with back-EMFs
  ``e_A = KΦ v sin θ``, ``e_B = KΦ v cos θ``;
* the power the bridges deliver to the phases ``u_A i_A + u_B i_B = R I² + F v + d/dt(½ L Σ i²)``:
  copper loss plus mechanical power (the inductor's share averages to zero over a period);
* semiconductor losses of each bridge from :func:`suspension.drive.losses.bridge_loss` at the
  local hysteresis switching frequency of :func:`suspension.drive.converter.switching_frequency`,
  ``f = (U² - u²)/(4 Δi L U)`` (at ``u = 0`` it is paper eq. (25));
* the battery power ``P_b = u_A i_A + u_B i_B + P_conv``: positive drawn, negative returned
  (regeneration). With ``regeneration=False`` the returned power is burnt in a brake resistor
  and the bill is the mean of ``max(P_b, 0)``.

The drive's voltage limit is checked sample by sample: ``|u| ≤ U`` minus the two device drops.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validate import choice, positive
from ..drive.budget import current_loop_bandwidth_rad_s
from ..drive.converter import TwoPhaseActuator, max_switching_frequency, switching_frequency
from ..drive.losses import DEVICES, bridge_loss, voltage_drop
from ..machine.sizing import prototype


@dataclass(frozen=True)
class Drive:
    """The actuator, its converter and their limits (SI units).

    Parameters
    ----------
    force_constant : float
        ``KΦ``, N/A (paper eq. (23)).
    resistance : float
        Phase resistance, Ω.
    inductance : float
        Phase inductance with the external inductor, H (paper: 5 mH).
    pole_pitch : float
        ``τ``, m.
    bus_voltage : float
        ``U``, V (paper: 50 V).
    band : float
        Hysteresis band ``Δi``, A (paper: 0.5 A).
    rated_force : float
        Continuous (RMS) force the cooling allows, N (Table IV: 1000 N).
    stroke : float
        Peak-to-peak travel the actuator allows, m (Table VI: 180 mm).
    device : str
        Key of :data:`suspension.drive.losses.DEVICES` (``"igbt"`` or ``"mosfet"``).
    """

    force_constant: float
    resistance: float
    inductance: float
    pole_pitch: float
    bus_voltage: float = 50.0
    band: float = 0.5
    rated_force: float = 1000.0
    stroke: float = 0.18
    device: str = "igbt"

    def __post_init__(self) -> None:
        for name in ("force_constant", "resistance", "inductance", "pole_pitch", "bus_voltage", "band",
                     "rated_force", "stroke"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        choice("device", self.device, ("igbt", "mosfet"))

    @classmethod
    def from_design(cls, design=None, device: str = "igbt", inductance: float = 5e-3, band: float = 0.5) -> Drive:
        """From a sized actuator (default :func:`suspension.machine.sizing.prototype`): ``KΦ`` and ``R`` via
        :meth:`suspension.drive.converter.TwoPhaseActuator.from_design`, the rated force, stroke and bus."""
        design = prototype() if design is None else design
        act = TwoPhaseActuator.from_design(design, inductance=inductance)
        return cls(force_constant=act.force_constant, resistance=act.resistance, inductance=act.inductance,
                   pole_pitch=act.pole_pitch, bus_voltage=design.supply_voltage, band=band,
                   rated_force=design.rated_force, stroke=design.stroke, device=device)

    def with_device(self, device: str) -> Drive:
        """The same drive with another semiconductor (``"igbt"`` or ``"mosfet"``)."""
        from dataclasses import replace

        return replace(self, device=device)

    @property
    def bandwidth(self) -> float:
        """Current-loop bandwidth at the rated current ``F_r/KΦ``, rad/s
        (:func:`suspension.drive.budget.current_loop_bandwidth_rad_s`, no opposing voltage)."""
        return current_loop_bandwidth_rad_s(self.inductance, self.bus_voltage, self.rated_force / self.force_constant)

    @property
    def max_switching_frequency(self) -> float:
        """Paper eq. (25), ``U/(4 Δi L)``, Hz (:func:`suspension.drive.converter.max_switching_frequency`)."""
        return max_switching_frequency(self.bus_voltage, self.band, self.inductance)


def hysteresis_frequency(voltage: float | np.ndarray, drive: Drive) -> float | np.ndarray:
    """Local device switching frequency of ``drive``'s hysteresis bridges, Hz, at the mean phase voltage
    ``voltage`` (V): :func:`suspension.drive.converter.switching_frequency` with ``e' = u`` (paper eq. (25)
    at ``u = 0``; zero where ``|u| ≥ U``, the bridge saturates and stops switching)."""
    if not isinstance(drive, Drive):
        raise ValueError("drive must be a Drive")
    u = np.asarray(voltage, dtype=float)
    if not np.all(np.isfinite(u)):
        raise ValueError("voltage must be finite")
    f = np.asarray(switching_frequency(drive.bus_voltage, drive.band, drive.inductance, np.atleast_1d(u)))
    return f.reshape(u.shape) if u.ndim else float(f[0])


def _periodic_derivative(y: np.ndarray, dt: float) -> np.ndarray:
    return (np.roll(y, -1) - np.roll(y, 1)) / (2 * dt)


def drive_power(drive: Drive, t: np.ndarray, force: np.ndarray, v_rel: np.ndarray, deflection: np.ndarray,
                regeneration: bool = True) -> dict[str, float]:
    """Mean powers (W) of the drive over one period sampled uniformly at ``t`` (s).

    Parameters
    ----------
    drive : Drive
    t : ndarray
        Uniform sample times covering exactly one period (the last sample one step before it ends), s.
    force, v_rel, deflection : ndarray
        Actuator force (N), relative speed ``ż_s - ż_u`` (m/s), deflection ``z_s - z_u`` (m).
    regeneration : bool
        Whether the battery accepts returned power (otherwise it is burnt).

    Returns
    -------
    dict
        ``mechanical`` (mean ``F v``, positive = actuator drives the masses), ``copper``,
        ``conduction``, ``switching``, ``bridge_output`` (mean ``Σ u i``), ``battery`` (the bill),
        ``drawn`` and ``returned`` (means of the positive and negative parts of ``P_b``),
        ``peak_battery`` (max ``|P_b|``), ``voltage_ratio`` (max ``|u|`` over the usable bus),
        ``mean_switching_frequency`` (Hz), all floats.
    """
    if not isinstance(drive, Drive):
        raise ValueError("drive must be a Drive")
    t = np.asarray(t, dtype=float)
    F, v, x = (np.asarray(a, dtype=float) for a in (force, v_rel, deflection))
    if t.ndim != 1 or t.size < 8 or not (F.shape == v.shape == x.shape == t.shape):
        raise ValueError("t, force, v_rel and deflection must be 1-D arrays of one length (at least 8 samples)")
    for name, a in (("t", t), ("force", F), ("v_rel", v), ("deflection", x)):
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name} must be finite")
    dt = float(t[1] - t[0])
    if dt <= 0 or not np.allclose(np.diff(t), dt, rtol=1e-6):
        raise ValueError("t must be uniformly spaced and increasing")
    dev = DEVICES[drive.device]
    kphi, R, L, U = drive.force_constant, drive.resistance, drive.inductance, drive.bus_voltage
    theta = math.pi * x / drive.pole_pitch + math.pi / 2
    I = F / kphi
    mech = F * v
    copper = R * I * I
    conduction = switching = np.zeros_like(t)
    out_power = np.zeros_like(t)
    ratio = 0.0
    freqs = []
    for trig in (np.sin, np.cos):
        i = I * trig(theta)
        e = kphi * v * trig(theta)
        u = R * i + e + L * _periodic_derivative(i, dt)
        usable = U - voltage_drop(i, dev)
        ratio = max(ratio, float(np.max(np.abs(u) / usable)))
        f = np.asarray(hysteresis_frequency(u, drive))
        freqs.append(f.mean())
        loss = bridge_loss(i, f, U, dev, bridge_voltage=u)
        sw = loss - bridge_loss(i, 0.0, U, dev, bridge_voltage=u)
        conduction = conduction + (loss - sw)
        switching = switching + sw
        out_power = out_power + u * i
    battery = out_power + conduction + switching
    bill = battery if regeneration else np.maximum(battery, 0.0)
    return {"mechanical": float(mech.mean()), "copper": float(copper.mean()), "conduction": float(conduction.mean()),
            "switching": float(switching.mean()), "bridge_output": float(out_power.mean()),
            "battery": float(bill.mean()), "drawn": float(np.maximum(battery, 0).mean()),
            "returned": float(np.minimum(battery, 0).mean()), "peak_battery": float(np.abs(battery).max()),
            "voltage_ratio": ratio, "mean_switching_frequency": float(np.mean(freqs))}
