"""The classroom app's kernel manager: Jupyter's kernel culling, minus the pre-heated pool.

Voilà pre-heats kernels (``--VoilaConfiguration.preheat_kernel=True``): each chapter keeps a pool of
kernels that have already run the chapter, so that a student's page is ready at once. Those kernels
have no connection and look idle, so the ordinary culler (``cull_connected=False``, a short
``cull_idle_timeout``) would shut the pool down. This manager culls as Jupyter does, but never a
kernel that is waiting in a pool.

With it, a kernel left with no open page (its tab closed) is culled after the idle timeout
(``make app``: 60 s, checked every 15 s, so within 75 s), and a kernel with an open page (a connected
websocket) is never culled, however long the student reads. Voilà's own ``beforeunload`` beacon
(``POST /voila/api/shutdown/<id>``) is refused here with "'_xsrf' argument missing" (the page cannot
read the cookie), so the culler is what frees closed tabs.
"""

from __future__ import annotations

import time

from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from traitlets import Float


class HandbookKernelManager(AsyncMappingKernelManager):
    """:class:`AsyncMappingKernelManager` whose culler skips kernels waiting in Voilà's pre-heated pools,
    and kernels handed to a page that has not connected yet (for up to :attr:`connect_grace` s)."""

    connect_grace = Float(600.0, config=True,
                          help="Seconds a started kernel that no page has connected to yet is kept from culling "
                               "(a pre-heated kernel is handed out when the page is requested, and the page "
                               "connects only once it has loaded: slow on a loaded machine).")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._started_at: dict[str, float] = {}
        self._seen_connected: set[str] = set()

    async def start_kernel(self, *args, **kwargs):
        kernel_id = await super().start_kernel(*args, **kwargs)
        self._started_at[kernel_id] = time.monotonic()
        return kernel_id

    def pooled_kernel_ids(self) -> set[str]:
        """Ids of the kernels ready in a pool (Voilà's ``_pools``: notebook → futures of started kernels)."""
        ids = set()
        for pool in getattr(self, "_pools", {}).values():
            for task in pool:
                if task.done() and not task.cancelled() and task.exception() is None:
                    kid = task.result().get("kernel_id")
                    if kid:
                        ids.add(kid)
        return ids

    def notify_connect(self, kernel_id: str) -> None:
        """A page's websocket connected: from now on the kernel is culled once it has no page left."""
        super().notify_connect(kernel_id)
        self._seen_connected.add(kernel_id)

    async def cull_kernel_if_idle(self, kernel_id: str) -> None:
        if kernel_id in self.pooled_kernel_ids():
            return
        if kernel_id not in self._seen_connected:
            started = self._started_at.get(kernel_id, 0.0)
            if time.monotonic() - started < self.connect_grace:
                return
        await super().cull_kernel_if_idle(kernel_id)
        if kernel_id not in self._kernels:
            self._started_at.pop(kernel_id, None)
            self._seen_connected.discard(kernel_id)
