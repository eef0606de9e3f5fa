"""Everything that draws or interacts: matplotlib figures, schematics and ipywidgets explorers over the
physics subpackages. Views import physics; physics never imports views. Import the modules directly."""

from .._extras import ensure

ensure("matplotlib", "PIL", "ipywidgets", "IPython", "traitlets", "cycler", "schemdraw", extra="views")
