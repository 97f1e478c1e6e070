"""Readable, diff-friendly JSON: objects one key per line, short lists (vectors, polylines,
child ids) on one line. Used for World Model files so versions diff well in git."""

import json


def dumps(value, indent=1):
    """Serialises ``value`` to JSON text (no NaN/inf: ValueError), ending without a newline."""
    return _dump(value, 0, indent)


def _is_flat(value):
    def scalar(v):
        return not isinstance(v, (list, dict))

    return isinstance(value, list) and all(
        scalar(v) or (isinstance(v, list) and all(scalar(x) for x in v)) for v in value
    )


def _dump(value, level, indent):
    pad = " " * (indent * (level + 1))
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [
            "%s%s: %s" % (pad, json.dumps(k), _dump(v, level + 1, indent)) for k, v in value.items()
        ]
        return "{\n" + ",\n".join(items) + "\n" + " " * (indent * level) + "}"
    if isinstance(value, list) and not _is_flat(value):
        items = ["%s%s" % (pad, _dump(v, level + 1, indent)) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + " " * (indent * level) + "]"
    return json.dumps(value, allow_nan=False, ensure_ascii=False, separators=(", ", ": "))
