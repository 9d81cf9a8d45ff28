"""Readable reference labels for the book's bibliography (a Sphinx extension).

sphinxcontrib-bibtex's default ``alpha`` style builds labels such as
``[InternationalOfStandardization97]`` for an organisation as author. This extension
registers a pybtex style ``authoryear`` whose labels are what a reader looks for:

- a standard (an entry with a ``number`` field and an organisation as author): its number,
  ``[ISO 2631-1:1997]``;
- otherwise the first author's surname and the year: ``[Hunter 2007]``,
  ``[Holovashchenko et al. 2025]`` (three or more authors), ``[Smith and Jones 2019]``;
  a letter tells apart two labels that would be equal (``2020a``, ``2020b``).

Loaded through ``sphinx: local_extensions`` in ``_config.yml``, with
``bibtex_default_style: authoryear``.
"""

from __future__ import annotations

from collections import Counter

from pybtex.plugin import register_plugin
from pybtex.style.formatting.unsrt import Style as UnsrtStyle
from pybtex.style.labels import BaseLabelStyle


def _surname(person) -> str:
    return " ".join(person.prelast_names + person.last_names).strip("{}")


def entry_label(entry) -> str:
    """The label of one pybtex entry (without the letter that makes it unique)."""
    persons = entry.persons.get("author") or entry.persons.get("editor") or []
    year = entry.fields.get("year", "n.d.")
    organisation = len(persons) == 1 and not persons[0].first_names and " " in _surname(persons[0])
    if "number" in entry.fields and (organisation or not persons):
        return entry.fields["number"]
    if not persons:
        return f"{entry.fields.get('title', entry.key)[:20]} {year}"
    names = [_surname(p) for p in persons]
    if len(names) >= 3 or names[-1] == "others":
        who = f"{names[0]} et al."
    elif len(names) == 2:
        who = f"{names[0]} and {names[1]}"
    else:
        who = names[0]
    return f"{who} {year}"


class AuthorYearLabelStyle(BaseLabelStyle):
    def format_labels(self, sorted_entries):
        entries = list(sorted_entries)
        labels = [entry_label(e) for e in entries]
        count, seen = Counter(labels), Counter()
        for label in labels:
            if count[label] > 1:
                seen[label] += 1
                yield f"{label}{chr(ord('a') + seen[label] - 1)}"
            else:
                yield label


class AuthorYearStyle(UnsrtStyle):
    default_label_style = AuthorYearLabelStyle


register_plugin("pybtex.style.formatting", "authoryear", AuthorYearStyle)


def setup(app) -> dict:
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
