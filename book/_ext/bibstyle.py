"""Sphinx extension: one author–year style for citations in the text *and* the reference list.

sphinxcontrib-bibtex's ``author_year`` referencing style (``bibtex_reference_style``) writes
"Martins et al. [2006]" in the text, while its default bibliography style lists entries under
alpha keys ("[MEMPdS06]"). This extension registers

* ``authoryear``: a pybtex formatting style whose entries open with the authors and the year,
  "Martins, I., Esteves, J., … (2006). Title. *Journal* 55(1):86–94.", sorted by author, year, title.

The references page shows them without the citation-list keys (``handbook.css`` hides the label
column: a bulleted list would lose the links from the citations, sphinxcontrib-bibtex 2.7).
"""

from __future__ import annotations

import pybtex.plugin
from pybtex.style.formatting import unsrt
from pybtex.style.sorting import BaseSortingStyle
from pybtex.style.template import field as bfield
from pybtex.style.template import join, names, optional_field, sentence

_NO_DATE = optional_field("__year_is_printed_after_the_authors__")


class AuthorYearSorting(BaseSortingStyle):
    """Sort by the authors' names as printed (corporate authors such as ISO among the others), year, title."""

    def sorting_key(self, entry):
        people = entry.persons.get("author") or entry.persons.get("editor") or []
        who = " ".join(" ".join(p.last_names + p.first_names) for p in people)
        who = who.replace("{", "").replace("}", "").lower()
        return who, entry.fields.get("year", ""), entry.fields.get("title", "").replace("{", "").lower()


class AuthorYearStyle(unsrt.Style):
    """unsrt's templates with the year moved to follow the authors."""

    default_sorting_style = "authoryear"
    default_name_style = "lastfirst"

    def __init__(self, **kwargs):
        kwargs.setdefault("abbreviate_names", True)
        super().__init__(**kwargs)

    def format_names(self, role, as_sentence=True):
        formatted = names(role, sep=", ", sep2=" and ", last_sep=", and ")
        if role != "author":
            return sentence[formatted] if as_sentence else formatted
        head = join(sep=" ")[formatted, join["(", bfield("year"), ")"]]
        return sentence(sep=" ")[head] if as_sentence else head

    def format_entry(self, label, entry, bib_data=None):
        # the templates read the module-level ``date`` when they are built: blank it while this
        # style formats, so that the year is not printed twice
        saved = unsrt.date
        unsrt.date = _NO_DATE if "author" in entry.persons else saved
        try:
            return super().format_entry(label, entry, bib_data=bib_data)
        finally:
            unsrt.date = saved


pybtex.plugin.register_plugin("pybtex.style.sorting", "authoryear", AuthorYearSorting)
pybtex.plugin.register_plugin("pybtex.style.formatting", "authoryear", AuthorYearStyle)


def setup(app):
    return {"parallel_read_safe": True, "parallel_write_safe": True}
