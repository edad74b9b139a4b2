# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checking and converting the arguments of the public functions.

Points become a C-contiguous float64 array when every coordinate is a double exactly (floats,
integers up to 2**53, float32 and float16 arrays), and otherwise exact rationals ("p/q" texts,
made from ``fractions.Fraction``): nothing is rounded on the way in.
"""

from fractions import Fraction
from decimal import Decimal
import numbers

import numpy as np

from . import _core

_EXACT_INTEGER = 2 ** 53


class InvalidInputError(ValueError):
    """A bad argument or input: the library's message, and the row (point, edge, query or label)
    it is about, or ``None``."""

    def __init__(self, message, row=None):
        super().__init__(message if row is None else f"row {row}: {message}")
        self.message = message
        self.row = row


def call(function, *args):
    """Calls into the compiled module, turning its errors into InvalidInputError."""
    try:
        return function(*args)
    except _core.LibraryError as e:
        message, row = e.args
        raise InvalidInputError(message, row) from None


class Points:
    """The points of a call: `array` (n, d) float64, or `exact` (n*d rational texts)."""

    def __init__(self, array, exact, n, d):
        self.array, self.exact, self.n, self.d = array, exact, n, d

    @property
    def is_exact(self):
        return self.exact is not None


def _fraction(value, row):
    if isinstance(value, (bool, np.bool_)):
        raise InvalidInputError(f"a coordinate is a boolean ({value!r}), not a number", row)
    try:
        if isinstance(value, str):
            f = Fraction(value.strip())
        elif isinstance(value, (Fraction, numbers.Integral)):
            f = Fraction(value)
        elif isinstance(value, (float, np.floating, Decimal)):
            finite = value.is_finite() if isinstance(value, Decimal) else bool(np.isfinite(value))
            if not finite:
                raise InvalidInputError(f"a coordinate is not finite ({value!r})", row)
            f = Fraction(value)
        elif isinstance(value, numbers.Rational):
            f = Fraction(value.numerator, value.denominator)
        else:
            raise InvalidInputError(f"a coordinate is not a number: {value!r}", row)
    except (ValueError, ZeroDivisionError, ArithmeticError):
        raise InvalidInputError(f"a coordinate is not a number: {value!r}", row) from None
    return f


def _needs_exact(value):
    if isinstance(value, (str, Fraction, Decimal)):
        return True
    if isinstance(value, (numbers.Integral,)) and not isinstance(value, (bool, np.bool_)):
        return abs(int(value)) > _EXACT_INTEGER
    if isinstance(value, numbers.Rational) and not isinstance(value, numbers.Integral):
        return True
    return False


def _check_finite(array, what):
    bad = ~np.isfinite(array).all(axis=1)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise InvalidInputError(f"{what} has a coordinate that is not finite: {array[row].tolist()}", row)


def points(values, what="points", dimensions=None, exact_allowed=True):
    """Checks `values` (an (n, d) array, or a sequence of n rows of d numbers) and converts them.

    `dimensions`: None (any d >= 1), or an (inclusive) pair (low, high), high None for no bound.
    """
    if isinstance(values, np.ndarray) and values.dtype != object:
        array = values
        if array.ndim != 2:
            raise InvalidInputError(f"{what} must be a 2-dimensional array of shape (n, d), got shape {array.shape}")
        kind = array.dtype.kind
        if kind == "f":
            if array.dtype.itemsize > 8:
                narrow = array.astype(np.float64)
                if not np.array_equal(narrow.astype(array.dtype), array, equal_nan=True):
                    raise InvalidInputError(f"{what} has {array.dtype} coordinates that are not doubles; "
                                            "pass them exactly as fractions.Fraction or strings")
                array = narrow
            array = np.ascontiguousarray(array, dtype=np.float64)
        elif kind in "iu":
            if array.size and np.abs(array.astype(object)).max() > _EXACT_INTEGER:
                return points(array.astype(object), what, dimensions, exact_allowed)
            array = np.ascontiguousarray(array, dtype=np.float64)
        else:
            raise TypeError(f"{what} must hold numbers (a float or integer array), got dtype {array.dtype}")
        _check_finite(array, what)
        return _checked(Points(array, None, array.shape[0], array.shape[1]), what, dimensions)

    rows = list(values.tolist() if isinstance(values, np.ndarray) else values)
    if not rows:
        raise InvalidInputError(f"{what} is empty")
    d = None
    exact = False
    for i, row in enumerate(rows):
        if isinstance(row, (str, bytes)) or not hasattr(row, "__len__"):
            raise InvalidInputError(f"each of the {what} must be a sequence of coordinates, got {row!r}", i)
        if d is None:
            d = len(row)
        elif len(row) != d:
            raise InvalidInputError(f"{len(row)} coordinates, but the first row has {d}", i)
        for value in row:
            if isinstance(value, (bool, np.bool_)):
                raise InvalidInputError(f"a coordinate is a boolean ({value!r}), not a number", i)
            exact = exact or _needs_exact(value)
    if exact:
        if not exact_allowed:
            raise InvalidInputError(f"{what} must be doubles here (exact rationals are not taken)")
        texts = []
        for i, row in enumerate(rows):
            for value in row:
                f = _fraction(value, i)
                texts.append(f"{f.numerator}/{f.denominator}")
        return _checked(Points(None, texts, len(rows), d), what, dimensions)
    try:
        array = np.array(rows, dtype=np.float64)
    except (TypeError, ValueError):
        for i, row in enumerate(rows):
            for value in row:
                _fraction(value, i)
        raise
    if array.ndim != 2:
        raise InvalidInputError(f"{what} must be rows of coordinates")
    _check_finite(array, what)
    return _checked(Points(array, None, array.shape[0], array.shape[1]), what, dimensions)


def _checked(p, what, dimensions):
    if p.n == 0:
        raise InvalidInputError(f"{what} is empty")
    if dimensions is not None:
        low, high = dimensions
        if p.d < low or (high is not None and p.d > high):
            need = f"{low}" if low == high else f"{low} to {high}" if high is not None else f"at least {low}"
            raise InvalidInputError(f"{what} have {p.d} coordinates, but {need} are needed")
    return p


def real(value, name, at_least=None, at_most=None, positive=False):
    """A real parameter as (nearest double, exact rational text)."""
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise InvalidInputError(f"{name} must be a number, got {value!r}")
    f = _fraction(value, None)
    if at_least is not None and f < at_least:
        raise InvalidInputError(f"{name} must be at least {at_least}, got {value!r}")
    if at_most is not None and f > at_most:
        raise InvalidInputError(f"{name} must be at most {at_most}, got {value!r}")
    if positive and f <= 0:
        raise InvalidInputError(f"{name} must be positive, got {value!r}")
    return float(f), f"{f.numerator}/{f.denominator}"


def count(value, name, at_least=1):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise InvalidInputError(f"{name} must be an integer, got {value!r}")
    if int(value) < at_least:
        raise InvalidInputError(f"{name} must be at least {at_least}, got {value}")
    return int(value)


def choice(value, name, choices):
    if value not in choices:
        raise InvalidInputError(f"{name} must be one of {', '.join(repr(c) for c in choices)}, got {value!r}")
    return value


def factor(value, name, low=None, high=None, low_open=False):
    """A float parameter with an optional range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InvalidInputError(f"{name} must be a number, got {value!r}")
    v = float(value)
    if not np.isfinite(v):
        raise InvalidInputError(f"{name} must be finite, got {value!r}")
    if low is not None and (v <= low if low_open else v < low):
        raise InvalidInputError(f"{name} must be {'greater than' if low_open else 'at least'} {low}, got {value!r}")
    if high is not None and v > high:
        raise InvalidInputError(f"{name} must be at most {high}, got {value!r}")
    return v


def concurrency(value, threads):
    """(parallel, threads) from concurrency="parallel"|"sequential" and threads >= 0."""
    choice(value, "concurrency", ("parallel", "sequential"))
    t = count(threads, "threads", at_least=0)
    return value == "parallel" and t != 1, t


def edges(values, n, what="edges"):
    """An (m, 2) int64 array of indices in [0, n)."""
    array = np.asarray(values)
    if array.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if array.dtype.kind not in "iu":
        if array.dtype.kind == "f" and np.all(np.isfinite(array)) and np.all(array == np.round(array)):
            raise TypeError(f"{what} must be an integer array, got dtype {array.dtype} (convert with astype(int))")
        raise TypeError(f"{what} must be an integer array of shape (m, 2), got dtype {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 2:
        raise InvalidInputError(f"{what} must have shape (m, 2), got {array.shape}")
    for bad, problem in (((array < 0).any(axis=1), "a negative index"),
                         ((array >= n).any(axis=1), f"an index out of range (there are {n} points)"),
                         (array[:, 0] == array[:, 1], "a self-loop")):
        rows = np.flatnonzero(bad)
        if rows.size:
            row = int(rows[0])
            raise InvalidInputError(f"candidate edge {row} ({array[row, 0]} {array[row, 1]}): {problem}", row)
    return np.ascontiguousarray(array, dtype=np.int64)


def labels(values, n):
    """Class numbers (np.unique's order) and the distinct labels, for `n` samples."""
    array = np.asarray(values)
    if array.ndim != 1:
        raise InvalidInputError(f"labels must be one-dimensional, got shape {array.shape}")
    if array.shape[0] != n:
        raise InvalidInputError(f"{array.shape[0]} labels for {n} points")
    try:
        classes, inverse = np.unique(array, return_inverse=True)
    except TypeError:
        raise TypeError("labels must be comparable with each other (one type)") from None
    return np.ascontiguousarray(inverse.astype(np.int64)), classes
