"""Figures of the corner chapter: where a corner's power goes, how close it runs to each limit, and the
mass–energy–comfort front. Every function draws numbers computed by :mod:`suspension.system.corner` and
:mod:`suspension.system.codesign`."""

from __future__ import annotations

import matplotlib.pyplot as plt

from . import style

POWER_LABELS = ("from the road", "copper", "bridges", "battery")


def plot_power_and_limits(result, axes=None):
    """Left: the corner's mean powers (W): what the suspension absorbs from the road, copper and bridge losses, and the
    battery (negative = regenerated). Right: each limit's utilisation (value over limit; 1 = at the limit)."""
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.2), layout="constrained")
    a, b = axes
    vals = (result.suspension_absorbed, result.copper_loss, result.drive_loss, result.battery_power)
    a.barh(POWER_LABELS, vals, color=[style.PALETTE[i] for i in range(4)])
    a.axvline(0, color="k", lw=0.8)
    a.invert_yaxis()
    a.set_xlabel("mean power (W)")
    names = list(result.utilisation)
    use = [min(result.utilisation[n], 3.0) for n in names]
    b.barh(names, use, color=["#b00" if u > 1 else "#777" for u in use])
    b.axvline(1.0, color="k", lw=0.8, ls="--")
    b.invert_yaxis()
    b.set_xlabel("utilisation (value / limit, capped at 3)")
    b.set_xlim(0, 3.05)
    return axes


def plot_front(rows, ax=None):
    """Actuator mass (kg) against the energy per 100 km (Wh) of every design × controller, coloured by
    comfort ``a_w`` (m/s²); circled: on the front; crosses: breaking a limit on some road of the mix. The energy
    axis is linear within ±100 Wh and logarithmic beyond."""
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    ok = [r for r in rows if r["within_limits"]]
    bad = [r for r in rows if not r["within_limits"]]
    sc = ax.scatter([r["actuator_mass_kg"] for r in ok], [r["energy_Wh_per_100km"] for r in ok],
                    c=[r["a_w"] for r in ok], cmap="viridis", s=40, label="within limits")
    ax.scatter([r["actuator_mass_kg"] for r in bad], [r["energy_Wh_per_100km"] for r in bad], marker="x",
               color="#b00", label="breaks a limit")
    front = [r for r in rows if r["on_front"]]
    ax.scatter([r["actuator_mass_kg"] for r in front], [r["energy_Wh_per_100km"] for r in front], s=140,
               facecolors="none", edgecolors="k", label="on the front")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_yscale("symlog", linthresh=100.0)   # linear within ±100 Wh, logarithmic beyond
    ax.set_xlabel("actuator mass (kg)")
    ax.set_ylabel("battery energy (Wh per 100 km, one corner)")
    ax.figure.colorbar(sc, ax=ax, label="$a_w$ over the mix (m/s²)")
    ax.legend(loc="best", fontsize=8)
    return ax
