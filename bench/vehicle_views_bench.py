"""Update latency of the quarter-car live views in a real IPython kernel, measured as a user meets it.

A kernel (the venv's ipykernel, inline matplotlib backend) builds the view; this process then plays the
browser: it sends the slider's ``comm_msg`` update over ZMQ, exactly as the widget front end does when a
slider is released, and times until the kernel reports idle for that message — by then the view's callback
has run and its new PNG (and table) have been sent on the iopub channel. Median and 95th percentile over
the swept values. "before" is the previous implementation (a new matplotlib figure per update, shown by
the inline backend's ``plt.show``), loaded from git into the same kernel.

    .venv/bin/python bench/vehicle_views_bench.py
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from jupyter_client.manager import start_new_kernel

ROOT = Path(__file__).resolve().parents[1]
OLD_COMMIT = "e14ca9d"   # the views before this work

SETUP = r'''
%matplotlib inline
import importlib.util, json, sys, types
import ipywidgets as w
from IPython.display import display
from suspension.views.controls import find_sliders
def _load_old(src):
    name = "suspension.views._old_vehicle_widgets"
    mod = types.ModuleType(name); mod.__package__ = "suspension.views"
    exec(compile(src, name, "exec"), mod.__dict__); sys.modules[name] = mod
    return mod
'''


def _run(kc, code: str, timeout: float = 120.0) -> list[dict]:
    msg_id = kc.execute(code)
    out = []
    while True:
        msg = kc.get_iopub_msg(timeout=timeout)
        if msg["parent_header"].get("msg_id") != msg_id:
            continue
        out.append(msg)
        if msg["msg_type"] == "status" and msg["content"]["execution_state"] == "idle":
            return out


def _stdout(msgs) -> str:
    return "".join(m["content"].get("text", "") for m in msgs if m["msg_type"] == "stream")


def measure(kc, make: str, label: str, values) -> np.ndarray:
    msgs = _run(kc, f'''
view = {make}
display(view)
s = next(x for x in find_sliders(view) if x.description == {label!r})
print(json.dumps({{"slider": s.model_id}}))
''')
    errors = [m for m in msgs if m["msg_type"] == "error"]
    if errors:
        raise RuntimeError(errors[0]["content"]["evalue"])
    comm = json.loads(_stdout(msgs).strip().splitlines()[-1])["slider"]
    times = []
    for v in values:
        content = {"comm_id": comm, "data": {"method": "update", "state": {"value": float(v)}, "buffer_paths": []}}
        msg = kc.session.msg("comm_msg", content)
        t0 = time.perf_counter()
        kc.shell_channel.send(msg)
        while True:
            m = kc.get_iopub_msg(timeout=120)
            if (m["parent_header"].get("msg_id") == msg["header"]["msg_id"] and m["msg_type"] == "status"
                    and m["content"]["execution_state"] == "idle"):
                break
        times.append(time.perf_counter() - t0)
    return np.array(times)


def main() -> None:
    old_src = subprocess.run(["git", "show", f"{OLD_COMMIT}:suspension/views/vehicle_widgets.py"], cwd=ROOT,
                             capture_output=True, text=True).stdout
    km, kc = start_new_kernel(kernel_name="python3", cwd=str(ROOT))
    try:
        _run(kc, SETUP)
        if old_src:
            _run(kc, f"old = _load_old({old_src!r})")
        cases = [("transmissibility (b_s)", "transmissibility_explorer()", "damping bₛ (N·s/m)", np.linspace(500, 2000, 16)),
                 ("requirements (C)", "requirements_explorer()", "skyhook C (N·s/m)", np.linspace(2000, 4000, 16)),
                 ("ride (speed)", "ride_explorer()", "speed (km/h)", np.linspace(20, 140, 13))]
        print(f"live views, real kernel (inline backend), comm update -> idle; load {open('/proc/loadavg').read().split()[0]}")
        for name, make, label, values in cases:
            row = []
            for which, prefix in (("now", "__import__('suspension.views.vehicle_widgets', fromlist=['x'])."),
                                  ("before", "old.")):
                if which == "before" and not old_src:
                    continue
                try:
                    t = measure(kc, prefix + make, label, values)
                    row.append(f"{which}: median {1e3 * np.median(t):6.0f} ms, p95 {1e3 * np.percentile(t, 95):6.0f} ms")
                except Exception as err:  # noqa: BLE001 - the old view may not build any more
                    row.append(f"{which}: not measured ({type(err).__name__}: {err})")
            print(f"  {name:<24}" + "   |   ".join(row))
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


if __name__ == "__main__":
    sys.exit(main())
