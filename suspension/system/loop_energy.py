"""Energy of the drive on the paper's roads with device losses and the DC link (SI units).

:func:`drive_energy` runs the closed loop (:func:`suspension.system.closed_loop.simulate_loop`) twice on
a road from rest: once with lossless switches and once with the IGBTs' on-state drops acting in the
circuit (:data:`suspension.drive.losses.DEVICES`), and returns mean powers over the run. The
MOSFET figures are computed from the lossless run's current integrals (their drops are a fraction of
a volt and barely change the currents).
"""

from __future__ import annotations

from .._validate import positive
from ..drive.losses import DEVICES
from .closed_loop import DCLink, simulate_loop


def drive_energy(road, duration: float = 1.5, dc_link: DCLink = DCLink(), **loop_kwargs) -> dict[str, float]:
    """Mean powers (W) of the drive over ``duration`` s from rest on ``road``, and the DC link's RMS currents (A).

    Keys: ``mechanical absorbed`` (−∫F v dt / T), ``copper``, ``IGBT conduction``, ``IGBT switching``,
    ``MOSFET conduction``, ``MOSFET switching``, ``DC side net, lossless``, ``DC side net, IGBT``
    (conduction in the circuit plus switching), ``exchange per interval`` (what the bridges swap with
    the bus each period: the per-interval energy drawn), ``battery drawn``, ``battery charged`` (behind
    the DC-link capacitor, IGBT run), ``capacitor RMS``, ``battery RMS`` (A).
    """
    T = positive("duration", duration)
    lossless = simulate_loop(road=road, duration=T, dc_link=dc_link, **loop_kwargs)
    igbt = simulate_loop(road=road, duration=T, dc_link=dc_link, device=DEVICES["igbt"], **loop_kwargs)
    e0, e1 = lossless.energy(), igbt.energy()
    li = igbt.semiconductor_losses(DEVICES["igbt"])
    lm = lossless.semiconductor_losses(DEVICES["mosfet"])
    rms = igbt.dc_link_rms()
    return {"mechanical absorbed (W)": -e0["mechanical"] / T, "copper (W)": e0["copper_loss"] / T,
            "IGBT conduction (W)": li["conduction"] / T, "IGBT switching (W)": li["switching"] / T,
            "MOSFET conduction (W)": lm["conduction"] / T, "MOSFET switching (W)": lm["switching"] / T,
            "DC side net, lossless (W)": e0["battery_net"] / T,
            "DC side net, IGBT (W)": (e1["battery_net"] + li["switching"]) / T,
            "exchange per interval (W)": e1["battery_drawn"] / T,
            "battery drawn (W)": e1["battery_cell_drawn"] / T, "battery charged (W)": e1["battery_cell_regenerated"] / T,
            "capacitor RMS (A)": rms["capacitor"], "battery RMS (A)": rms["battery"]}
