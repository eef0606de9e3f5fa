"""Semiconductor losses of the H-bridges: conduction and switching, with stated device data (SI units).

The paper's converter (paper Fig. 14) is treated elsewhere as lossless. A real bridge always has
two semiconductors in the phase-current path: the two transistors of one diagonal when the bridge
delivers power (``u i > 0``), or the two anti-parallel diodes of the other diagonal when it
returns power (``u i < 0``). Each is modelled by the usual piecewise-linear on-state
characteristic (Mohan, Undeland and Robbins 2003, ch. 2 and 8)::

    v_T = v0 + r_on |i|      (transistor),        v_D = vf0 + rf |i|      (diode),

so the conduction loss of one bridge is ``2 (v0 |i| + r_on i²)`` through the transistors and
``2 (vf0 |i| + rf i²)`` through the diodes. A MOSFET bridge conducts the reverse current in its
channel (synchronous rectification), so its diode figures only count during dead time, which is
neglected here.

Switching: in the bipolar hysteresis bridge each switching period turns one diagonal pair on and
off once; each of the two devices dissipates ``E_on + E_off``. The datasheet gives that energy
``e_sw`` at a reference voltage and current; it is scaled linearly with both (the usual
first-order rule, Mohan et al. 2003, eq. (2-6), ``W = ½ V I (t_on + t_off)``)::

    P_sw = 2 e_sw (U / v_ref) (|i| / i_ref) f_sw .

Device data (typical values; the datasheets' own tables and curves, rounded):

* ``"igbt"`` — Infineon IKW50N60T, TRENCHSTOP 600 V / 50 A IGBT with anti-parallel emitter-
  controlled diode (datasheet "IKW50N60T, Low Loss DuoPack", Rev. 2.x, Infineon Technologies).
  Typical ``V_CE(sat)`` 1.9 V at 50 A, ``T_vj`` = 175 °C (1.5 V at 25 °C); the threshold
  ``v0`` ≈ 0.9 V is the knee of the output characteristic, giving ``r_on`` = (1.9 − 0.9)/50 =
  20 mΩ. Diode ``V_F`` 1.6 V at 50 A, 175 °C, knee ≈ 0.9 V: ``rf`` = 14 mΩ. Total switching energy
  ``E_ts`` ≈ 3.3 mJ at 400 V, 50 A, 175 °C (inductive load, ``R_G`` = 7 Ω). At 30 A this gives
  0.9 + 0.6 = 1.5 V per device, 3.0 V for the pair — about 6 % of the 50 V bus.
* ``"mosfet"`` — Infineon/International Rectifier IRFB4110, 100 V / 180 A HEXFET power MOSFET
  (datasheet "IRFB4110PbF", International Rectifier), suited to a 50 V bus with a 2× voltage margin.
  ``R_DS(on)`` typical 3.7 mΩ at 25 °C, times ≈ 1.7 at ``T_j`` = 125 °C (normalised on-resistance
  curve): ``r_on`` = 6.3 mΩ, ``v0`` = 0. Body diode ``V_SD`` ≤ 1.3 V at 75 A (knee ≈ 0.7 V:
  ``rf`` = 8 mΩ). Switching energy estimated from the datasheet's rise and fall times
  (``t_r`` = 67 ns, ``t_f`` = 88 ns at 65 V, 75 A) as ``½ V I (t_r + t_f)`` = 0.38 mJ per on+off cycle.

The figures are typical, not guaranteed: a design check uses the datasheets' maxima at the
hottest junction temperature expected.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import choice, non_negative, positive

KINDS = ("IGBT", "MOSFET")


@dataclass(frozen=True)
class Device:
    """On-state and switching data of one power semiconductor with its anti-parallel diode.

    Parameters
    ----------
    name : str
        Part number.
    kind : {"IGBT", "MOSFET"}
        A MOSFET conducts reverse current in its channel (synchronous rectification).
    voltage_rating, current_rating : float
        Blocking voltage (V) and continuous current (A) ratings.
    v0 : float
        Transistor on-state threshold voltage, V (0 for a MOSFET).
    r_on : float
        Transistor on-state slope resistance, Ω.
    vf0 : float
        Diode threshold voltage, V.
    rf : float
        Diode slope resistance, Ω.
    e_sw : float
        Switching energy ``E_on + E_off`` of one device per on/off cycle, J, at ``v_ref`` and ``i_ref``.
    v_ref, i_ref : float
        Test voltage (V) and current (A) of ``e_sw``.
    source : str
        Where the figures come from.
    """

    name: str
    kind: str
    voltage_rating: float
    current_rating: float
    v0: float
    r_on: float
    vf0: float
    rf: float
    e_sw: float
    v_ref: float
    i_ref: float
    source: str = ""

    def __post_init__(self) -> None:
        choice("kind", self.kind, KINDS)
        for name in ("voltage_rating", "current_rating", "v_ref", "i_ref"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        for name in ("v0", "r_on", "vf0", "rf", "e_sw"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))

    def on_voltage(self, current: np.ndarray) -> np.ndarray:
        """Transistor on-state voltage ``v0 + r_on |i|``, V, at ``current`` (A)."""
        return self.v0 + self.r_on * np.abs(np.asarray(current, dtype=float))

    def diode_voltage(self, current: np.ndarray) -> np.ndarray:
        """Diode forward voltage ``vf0 + rf |i|``, V, at ``current`` (A)."""
        return self.vf0 + self.rf * np.abs(np.asarray(current, dtype=float))


DEVICES: dict[str, Device] = {
    "igbt": Device("IKW50N60T", "IGBT", 600.0, 50.0, v0=0.9, r_on=0.020, vf0=0.9, rf=0.014, e_sw=3.3e-3,
                   v_ref=400.0, i_ref=50.0,
                   source="Infineon IKW50N60T datasheet (TRENCHSTOP DuoPack, Rev. 2.x): typical V_CE(sat) "
                          "1.9 V and V_F 1.6 V at 50 A, E_ts 3.3 mJ at 400 V, 50 A, 175 °C"),
    "mosfet": Device("IRFB4110", "MOSFET", 100.0, 180.0, v0=0.0, r_on=6.3e-3, vf0=0.7, rf=0.008, e_sw=0.38e-3,
                     v_ref=65.0, i_ref=75.0,
                     source="International Rectifier IRFB4110PbF datasheet: R_DS(on) 3.7 mΩ typ. at 25 °C × 1.7 "
                            "at 125 °C; t_r 67 ns, t_f 88 ns at 65 V, 75 A → ½VI(t_r+t_f) = 0.38 mJ"),
}
"""The two devices compared in the book — a 600 V IGBT (the paper's kind) and a 100 V MOSFET."""


def _array(name: str, value) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of them, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def conduction_loss(current: np.ndarray, device: Device, bridge_voltage: np.ndarray | None = None) -> np.ndarray:
    """Conduction loss of one H-bridge (two devices in the path), W.

    Parameters
    ----------
    current : array_like
        Phase current ``i``, A.
    device : Device
    bridge_voltage : array_like, optional
        Voltage the bridge applies, V (same shape as ``current``). Where ``u i < 0`` an IGBT bridge
        conducts through two diodes; elsewhere (and when omitted) through two transistors.
        A MOSFET bridge always conducts through the channels.
    """
    if not isinstance(device, Device):
        raise ValueError(f"device must be a Device, got {device!r}")
    i = _array("current", current)
    a = np.abs(i)
    p_t = 2.0 * (device.v0 * a + device.r_on * a * a)
    if bridge_voltage is None or device.kind == "MOSFET":
        return p_t
    u = _array("bridge_voltage", bridge_voltage)
    p_d = 2.0 * (device.vf0 * a + device.rf * a * a)
    return np.where(u * i < 0, p_d, p_t)


def switching_loss(current: np.ndarray, switching_frequency, bus_voltage: float, device: Device) -> np.ndarray:
    """Switching loss of one H-bridge, W: ``2 e_sw (U/v_ref)(|i|/i_ref) f_sw`` (two devices switch per cycle).

    ``switching_frequency`` is the device switching frequency, Hz (scalar or array), ``bus_voltage``
    the DC-link voltage ``U``, V.
    """
    if not isinstance(device, Device):
        raise ValueError(f"device must be a Device, got {device!r}")
    i = _array("current", current)
    f = _array("switching_frequency", switching_frequency)
    if np.any(f < 0):
        raise ValueError("switching_frequency must be non-negative")
    U = positive("bus_voltage", bus_voltage)
    if U > device.voltage_rating:
        raise ValueError(f"bus_voltage {U} V exceeds the {device.name}'s {device.voltage_rating:.0f} V rating")
    return 2.0 * device.e_sw * (U / device.v_ref) * (np.abs(i) / device.i_ref) * f


def bridge_loss(current: np.ndarray, switching_frequency, bus_voltage: float, device: Device,
                bridge_voltage: np.ndarray | None = None) -> np.ndarray:
    """Instantaneous conduction + switching loss of one H-bridge, W.

    Parameters
    ----------
    current : array_like
        Phase current ``i``, A.
    switching_frequency : float or array_like
        Device switching frequency ``f_sw``, Hz (e.g. eq. (25)'s 5 kHz, or the local frequency).
    bus_voltage : float
        DC-link voltage ``U``, V (must not exceed the device rating).
    device : Device
        e.g. ``DEVICES["igbt"]`` or ``DEVICES["mosfet"]``.
    bridge_voltage : array_like, optional
        Applied bridge voltage, V, to route reverse power through the diodes (see :func:`conduction_loss`).

    Returns
    -------
    ndarray
        ``2 (v0|i| + r_on i²)`` (or the diode pair) ``+ 2 e_sw (U/v_ref)(|i|/i_ref) f_sw``, W.
    """
    return conduction_loss(current, device, bridge_voltage) + switching_loss(current, switching_frequency,
                                                                             bus_voltage, device)


def voltage_drop(current: np.ndarray, device: Device) -> np.ndarray:
    """Voltage the bridge loses from the bus at phase current ``current`` (A): two transistor drops, V."""
    if not isinstance(device, Device):
        raise ValueError(f"device must be a Device, got {device!r}")
    return 2.0 * device.on_voltage(_array("current", current))
