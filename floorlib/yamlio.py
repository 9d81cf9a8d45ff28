"""Strict YAML: a safe loader that refuses duplicate keys (PyYAML keeps the last one silently).

Used for the paper's parameter file and reusable for any YAML the project reads (the book's
run manifest): ``load_yaml(path)`` parses like :func:`yaml.safe_load` and raises
``ValueError`` naming the file, the line and the key when a mapping repeats a key.
"""

from __future__ import annotations

from pathlib import Path

import yaml

__all__ = ["UniqueKeyLoader", "load_yaml"]


class UniqueKeyLoader(yaml.SafeLoader):
    """:class:`yaml.SafeLoader` that raises on a key repeated in one mapping."""

    def construct_mapping(self, node, deep=False):
        """Build a mapping, refusing a key that appears twice (file and line in the message).

        Parameters
        ----------
        node : yaml.MappingNode
            The mapping being built.
        deep : bool
            Build the values recursively (PyYAML's argument).
        """
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            line = key_node.start_mark.line + 1
            try:
                first = seen.get(key)
            except TypeError:  # an unhashable key: let PyYAML say so
                continue
            if first is not None:
                raise ValueError(
                    f"{key_node.start_mark.name}, line {line}: key = {key!r}: expected each "
                    f"key once in a mapping (it is already given on line {first})"
                )
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


def load_yaml(source: str | Path, text: str | None = None):
    """Parse a YAML file (or ``text``, named ``source`` in messages), refusing duplicate keys.

    Parameters
    ----------
    source : str or pathlib.Path
        The file to read (or only its name, when ``text`` is given).
    text : str, optional
        YAML text to parse instead of reading ``source``.

    Returns
    -------
    object
        What :func:`yaml.safe_load` returns.

    Raises
    ------
    ValueError
        A repeated key (file, line, key) or invalid YAML.

    Examples
    --------
    >>> load_yaml("example.yml", "a: 1\\nb: 2")
    {'a': 1, 'b': 2}
    >>> load_yaml("example.yml", "a: 1\\na: 2")
    Traceback (most recent call last):
    ...
    ValueError: example.yml, line 2: key = 'a': expected each key once in a mapping (it is already given on line 1)
    """
    if text is None:
        text = Path(source).read_text(encoding="utf-8")
    loader = UniqueKeyLoader(text)
    loader.name = str(source)
    try:
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        raise ValueError(f"{source}: not valid YAML ({exc})") from exc
    finally:
        loader.dispose()
