"""The cause of the widget-cell stalls, reproduced deterministically at the socket level, and the fix of
the tools' nbclient (tools/nbval_exec.py::HardenedOutputWidget).

nbclient waits for a cell's ``execute_reply`` with ``await shell_socket.poll(timeout)`` (zmq.asyncio).
While it waits, its stand-in for the front end's Output widget sends ``comm_msg`` updates through
``Session.send``, which writes on a *synchronous shadow* of that same socket. The send makes libzmq
process the socket's pending commands, including the arrival of the reply, which resets the socket's
edge-triggered file descriptor; zmq.asyncio is not told, so the waiting poll wakes only at its timeout
(then a non-blocking poll finds the reply, and the build goes on as if the cell had been slow).
Upstream: jupyter/nbclient#312, jupyter/jupyter_client#1059 and #1010, voila-dashboards/voila#1428.
"""

from __future__ import annotations

import asyncio
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import zmq
import zmq.asyncio
from jupyter_client.channels import AsyncZMQSocketChannel
from jupyter_client.session import Session
from nbclient.output_widget import OutputWidget

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

from nbval_exec import HardenedOutputWidget  # noqa: E402

TIMEOUT = 1.5  # s, the poll's timeout (the cell timeout in nbclient)


async def wait_for_reply(widget_class: type[OutputWidget]) -> tuple[int, float]:
    """A kernel's reply arrives while nbclient waits; the Output stand-in then sends one update.
    Returns the poll's result and how long the poll took after the send (s)."""
    ctx = zmq.asyncio.Context()
    kernel = ctx.socket(zmq.ROUTER)
    port = kernel.bind_to_random_port("tcp://127.0.0.1")
    client = ctx.socket(zmq.DEALER)
    client.connect(f"tcp://127.0.0.1:{port}")
    session = Session(key=b"")
    try:
        request = session.send(client, "execute_request", content={"code": "view()"})
        ident, *_ = await kernel.recv_multipart()
        channel = AsyncZMQSocketChannel(client, session)
        poll = asyncio.ensure_future(client.poll(int(TIMEOUT * 1e3)))  # nbclient: waiting for execute_reply
        await asyncio.sleep(0.05)
        await kernel.send_multipart([ident, b"execute_reply"])  # the kernel has finished the cell
        time.sleep(0.2)  # the reply is delivered to the client's socket while the event loop is busy
        widget = widget_class("c0ffee", {"outputs": []}, SimpleNamespace(session=session, shell_channel=channel), None)
        widget.parent_header = request["header"]
        widget.sync_state()  # nbclient's Output stand-in sends its state to the kernel (shell socket)
        t0 = time.perf_counter()
        ready = await poll
        return ready, time.perf_counter() - t0
    finally:
        client.close(0)
        kernel.close(0)
        ctx.term()


def test_stock_output_widget_send_hides_the_reply_until_the_timeout():
    ready, waited = asyncio.run(wait_for_reply(OutputWidget))
    assert ready  # the reply was there all along ...
    # ... but the poll saw it only at its timeout. If this fails after an upgrade, upstream has fixed the
    # lost wake-up: HardenedOutputWidget and the kernel-side capture in views.controls.guarded can go.
    assert waited > 0.7 * TIMEOUT, f"reply seen after {waited:.3f} s: the upstream stall no longer reproduces"


def test_hardened_output_widget_delivers_the_reply_at_once():
    ready, waited = asyncio.run(wait_for_reply(HardenedOutputWidget))
    assert ready and waited < 0.2, f"reply seen after {waited:.3f} s"
