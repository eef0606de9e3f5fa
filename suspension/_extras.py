"""Optional dependencies: import one, or say which extra of the package installs it.

The core of the package (``pip install suspension``) needs only numpy, scipy, pandas, scikit-fem, numba
and tqdm. The rest comes with an extra (``pip install "suspension[control]"``):

===========  =====================================================================================
 extra       what it installs, and what needs it
===========  =====================================================================================
 control     python-control and slycot: LQR and H-infinity synthesis (:mod:`suspension.system.control`)
 design      pymoo, dask, distributed, magpylib: Pareto design, the FEA sweep on a cluster, the iron-free check
 views       matplotlib, pillow, ipywidgets, IPython, schemdraw: every module of :mod:`suspension.views`
 book        the views, myst-nb and Jupyter Book: the chapters and :mod:`suspension.views.prose`
 app         the book and Voilà, JupyterLab: ``make app`` and ``make lab``
 dev         the tests, ruff and mypy
 all         every extra above
===========  =====================================================================================

A module that needs an extra calls :func:`ensure` at its top (it imports nothing), or :func:`require` where it
uses the module (in the function that alone needs it), so that a missing extra is reported before any work.
"""

from __future__ import annotations

import importlib
import importlib.util
from types import ModuleType

# distribution name on PyPI of each importable name that differs from it (for the message)
_DISTRIBUTION = {"PIL": "pillow", "IPython": "ipython", "myst_nb": "myst-nb", "skfem": "scikit-fem"}


def require(*modules: str, extra: str) -> ModuleType:
    """Import ``modules`` and return the last one, or raise ``ImportError`` naming ``extra``.

    Parameters
    ----------
    *modules : str
        Importable names (``"control"``, ``"pymoo.optimize"``), at least one.
    extra : str
        The package's extra that installs them (``"control"``, ``"design"``...).

    Returns
    -------
    types.ModuleType
        The last module imported.

    Raises
    ------
    ImportError
        When one of ``modules`` cannot be imported; the message says ``pip install "suspension[<extra>]"``.
    ValueError
        When no module is given or ``extra`` is empty.
    """
    if not modules:
        raise ValueError("modules must name at least one module to import")
    if not extra:
        raise ValueError("extra must name the package extra that installs the modules")
    return [_import(name, extra) for name in modules][-1]


def ensure(*modules: str, extra: str) -> None:
    """Raise ``ImportError`` naming ``extra`` unless every one of ``modules`` is installed; import none.

    For a module's top, where importing the optional package itself would cost time or load more than
    the module uses (python-control imports matplotlib). Parameters as for :func:`require`.
    """
    if not modules:
        raise ValueError("modules must name at least one module to look for")
    if not extra:
        raise ValueError("extra must name the package extra that installs the modules")
    for name in modules:
        if importlib.util.find_spec(name) is None:
            _import(name, extra)


def _import(name: str, extra: str) -> ModuleType:
    try:
        return importlib.import_module(name)
    except ImportError as exc:
        top = name.partition(".")[0]
        dist = _DISTRIBUTION.get(top, top)
        raise ImportError(f"{name} (distribution {dist}) is not installed; it comes with the {extra!r} extra: "
                          f'pip install "suspension[{extra}]"  (or "suspension[all]")', name=name) from exc
