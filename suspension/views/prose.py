"""Numbers for a chapter's prose: glue them with myst-nb so that the text quotes the computation.

myst-nb formats a glued ``text/plain`` value with a format spec (``{glue:text}`key:.1f```), which fails for
a numpy 2 scalar (its repr is ``np.float64(...)``). :func:`glue_number` glues a plain float instead.
"""

from __future__ import annotations

from .._extras import require

glue = require("myst_nb", extra="book").glue


def glue_number(key: str, value: float) -> None:
    """Glue ``value`` under ``key`` as a plain float rounded to 6 significant digits, not displayed.

    The text shows fewer digits; the rounding keeps floating-point noise out of any compared output.
    ``value`` may be a Python or numpy number (any unit: the caller's prose states it).
    """
    x = float(value)
    glue(key, float(f"{x:.6g}"), display=False)
