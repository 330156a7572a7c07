"""Result objects: the core's JSON view of a result (the keys of `stewart-cli COMMAND --json`), with NumPy
arrays for its numbers.

`result["key"]` is the value as the CLI's JSON has it (lists, None for a value that does not exist);
`result.key` is the same value with every rectangular list of numbers as a float64 NumPy array (None → NaN);
`result.json` is the whole dict. SI units throughout (docs/conventions.md).
"""

import numpy as np


def _numeric(value):
    """True for a (nested) list whose leaves are all numbers or None (at least one number)."""
    if not isinstance(value, list) or not value:
        return False
    stack, seen_number = [value], False
    while stack:
        item = stack.pop()
        if isinstance(item, list):
            stack.extend(item)
        elif item is None:
            continue
        elif isinstance(item, bool) or not isinstance(item, (int, float)):
            return False
        else:
            seen_number = True
    return seen_number


def _as_array(value):
    """A rectangular numeric list as float64 (None → NaN), bool lists as bool arrays, else unchanged."""
    if _numeric(value):
        try:
            return np.array(value, dtype=np.float64)  # None becomes nan
        except (ValueError, TypeError):
            return value
    if isinstance(value, list) and value and all(
        isinstance(v, list) and v and all(isinstance(b, bool) for b in v) for v in value
    ):
        return np.array(value, dtype=bool)
    if isinstance(value, dict):
        return Result(value)
    return value


class Result:
    """A result of the core: the CLI's JSON keys by item (as JSON) and by attribute (as NumPy arrays)."""

    _kind = "Result"

    def __init__(self, json):
        object.__setattr__(self, "_json", json)
        object.__setattr__(self, "_cache", {})

    @property
    def json(self):
        """The result as `stewart-cli ... --json` prints it (a dict)."""
        return self._json

    def __getitem__(self, key):
        return self._json[key]

    def __iter__(self):
        return iter(self._json)

    def __len__(self):
        return len(self._json)

    def __contains__(self, key):
        return key in self._json

    def keys(self):
        """The JSON keys, in the CLI's order."""
        return self._json.keys()

    def __getattr__(self, name):
        json = object.__getattribute__(self, "_json")
        if name not in json:
            raise AttributeError(f"{type(self).__name__} has no key {name!r}; keys: {', '.join(json)}")
        cache = object.__getattribute__(self, "_cache")
        if name not in cache:
            cache[name] = _as_array(json[name])
        return cache[name]

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._json))

    def __repr__(self):
        shown = []
        for key, value in self._json.items():
            if isinstance(value, (int, float, str, bool)) or value is None:
                shown.append(f"{key}={value!r}")
            else:
                array = getattr(self, key)
                if isinstance(array, np.ndarray):
                    shown.append(f"{key}=<{'×'.join(map(str, array.shape))} {array.dtype}>")
        return f"{self._kind}({', '.join(shown)})"


class MapResult(Result):
    """A workspace map: `values` (rows = y, columns = x) float64 [the metric's unit] — a view of the core's
    buffer, not a copy (its .base is the core's grid) —, `reasons` the primary reason code of each cell
    (uint8; REASON_NAMES maps a code to its name, 0 = reachable), `reason_masks` every reason bit of each cell
    (uint8, also a view), `x` and `y` the axes (name, unit, minimum, maximum, count, values).
    `to_json()` gives the CLI's JSON (reasons as names, null where reachable, non-finite values null)."""

    _kind = "MapResult"

    @property
    def values(self):
        """The metric per cell (rows = y, columns = x), float64, NaN where it does not exist; read-only view
        of the core's buffer (values.base is the core's grid)."""
        return self._json["values"]

    @property
    def reasons(self):
        """The primary reason of each cell (uint8 code; reason_names maps it, 0 = reachable)."""
        return self._json["reasons"]

    @property
    def reason_masks(self):
        """Every reason bit of each cell (uint8; bit values as in reason_names), a view of the core's buffer."""
        return self._json["reason_masks"]

    @property
    def pose(self):
        """The fixed pose (x, y, z [m], rx, ry, rz [rad]), or None: each cell at its design's home pose."""
        return self._json["pose"]

    @property
    def reason_names(self):
        """{code: name} of the reason codes in `reasons` (0: reachable)."""
        from ._core import REASON_NAMES

        return dict(REASON_NAMES)

    def to_json(self):
        """The map as `stewart-cli map --json` prints it, as a dict."""
        from ._core import REASON_NAMES

        j = dict(self._json)
        j["x"] = dict(j["x"], values=j["x"]["values"].tolist())
        j["y"] = dict(j["y"], values=j["y"]["values"].tolist())
        j["pose"] = None if j["pose"] is None else list(j["pose"])
        values = j["values"]
        j["values"] = [[float(v) if np.isfinite(v) else None for v in row] for row in values]
        names = {code: (None if code == 0 else name) for code, name in REASON_NAMES.items()}
        j["reasons"] = [[names[int(c)] for c in row] for row in j["reasons"]]
        del j["reason_masks"]
        return j

    def __repr__(self):
        x, y = self._json["x"], self._json["y"]
        return (
            f"MapResult(metric={self._json['metric']!r}, x={x['name']} {x['count']}, y={y['name']} "
            f"{y['count']}, reachable_cells={self._json['reachable_cells']}, "
            f"values=<{y['count']}×{x['count']} float64>)"
        )
