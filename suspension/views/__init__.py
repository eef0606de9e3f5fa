"""Everything that draws or interacts: matplotlib figures, schematics and ipywidgets explorers over the
physics subpackages. Views import physics; physics never imports views. Import the modules directly."""

from .._extras import ensure

ensure("matplotlib", "PIL", "ipywidgets", "IPython", "traitlets", "cycler", "schemdraw", extra="views")

from .style import install_book_display  # noqa: E402  (after the check of the extra)

# in the book's build only: figures also drawn at phone size (suspension.views.style.picture_html)
install_book_display()
