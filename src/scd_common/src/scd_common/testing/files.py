"""Bad-file tests of the loaders: write a file, load it, expect the loader's clear error."""
import pytest


def load_error(load, path, content: str, error, match: str):
    """Writes ``content`` to ``path`` (a pathlib.Path), asserts that ``load(str(path))`` raises
    ``error`` with a message matching the regex ``match``, and returns that error."""
    path.write_text(content)
    with pytest.raises(error, match=match) as info:
        load(str(path))
    return info.value
