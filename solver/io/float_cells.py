"""Float columns as printf '%.<digits>g' text, built with numpy (solver.io's fast CSV path).

`float_bytes(x, digits)` gives the cells of a whole column at once as a NUL-padded uint8
matrix, with the bytes Python's `%.<digits>g` gives cell by cell (tests/test_speed_format.py);
solver.io joins such matrices into CSV lines.
"""

from __future__ import annotations

import numpy as np

FAST_DIGITS = 12         # the vectorised float cells are exact up to this many digits
# 10**k as exact doubles (k <= 22) and as integers
_POW10 = np.array([float(10**k) for k in range(23)])
_POW10_INT = np.array([10**k for k in range(19)], dtype=np.int64)


def bytes_matrix(strings):
    """A numpy bytes array 'S<w>' (NUL-padded already) as a (n, w) uint8 matrix."""
    if strings.dtype.itemsize == 0:
        return np.zeros((strings.size, 1), np.uint8)
    return strings.view(np.uint8).reshape(strings.size, strings.dtype.itemsize)


def float_bytes(x, digits):
    """'%.<digits>g' % (v + 0.0) of every v, as a NUL-padded uint8 matrix, with numpy.

    For a finite v != 0 the `digits` significant digits are the integer nearest to
    |v| 10^(digits - 1 - e), e = floor(log10 |v|): the scaling is one or two roundings of an
    exact power of ten (relative error < 3.4e-16), so unless that product lies within
    10^digits * 1e-15 of a rounding tie, the integer is the one printf's correctly rounded
    conversion gives. Those near-ties, and magnitudes beyond the table of exact powers, are
    formatted by Python (as solver.io.format_cell does). The layout is printf's %g: fixed
    notation for -4 <= e < digits, else d.ddde+XX; trailing zeros of the fraction and a bare
    point dropped.
    The leading digits sit in every other slot so that the point can follow any of them.
    """
    n, d = x.size, digits
    a = np.abs(x)
    with np.errstate(all="ignore"):
        if not a.any():                             # a column of zeros (-0.0 included)
            return np.full((n, 1), ord("0"), np.uint8)
        regular = (a >= 1e-280) & (a < 1e280)        # finite and not zero (NaN: False)
        e = np.floor(np.log10(np.where(regular, a, 1.0))).astype(np.int64)
        s, inside = _scaled(a, e, d)
        regular &= inside
        low, high = s < _POW10[d - 1], s >= _POW10[d]
        fix = np.flatnonzero(regular & (low | high))     # log10 was off by one
        if fix.size:
            e[fix] += high[fix].astype(np.int64) - low[fix]
            s2, inside2 = _scaled(a[fix], e[fix], d)
            s[fix] = s2
            regular[fix] = inside2 & (s2 >= _POW10[d - 1]) & (s2 < _POW10[d])
        whole = np.floor(s)
        frac = s - whole
        regular &= np.abs(frac - 0.5) > _POW10[d] * 1e-15
        m = np.where(regular, whole, _POW10[d - 1]).astype(np.int64) + (frac > 0.5)
    carry = m == _POW10_INT[d]
    m[carry] = _POW10_INT[d - 1]
    e += carry
    digit, kept = _digits(m, d)         # ASCII digits, and how many before the trailing zeros
    fixed = (e >= -4) & (e < d)
    last_int = np.where(fixed, np.maximum(e, -1), 0)      # the digit before the point
    keep = np.maximum(kept, last_int + 1)                  # integer digits stay, zeros or not
    short = np.flatnonzero(keep < d)
    if short.size:
        digit[short] = np.where(np.arange(d) >= keep[short, None], 0, digit[short])
    small = np.flatnonzero(fixed & (e < 0))               # 0.000ddd
    expo = np.flatnonzero(~fixed)
    other = np.flatnonzero(~regular)
    v = x[other]
    words = ((b"0", v == 0), (b"nan", np.isnan(v)), (b"inf", v == np.inf),
             (b"-inf", v == -np.inf))
    rest = other[~((v == 0) | np.isnan(v) | np.isinf(v))]
    cells = None
    if rest.size:                       # near-ties, magnitudes beyond the powers' table
        texts = [(f"%.{d}g" % (v + 0.0)).encode() for v in x[rest].tolist()]
        cells = bytes_matrix(np.array(texts, dtype=bytes))
    point = np.flatnonzero((last_int >= 0) & (keep > last_int + 1))
    # a slot for the point after each of the first `slots` digits: as many as some row needs
    slots = int(last_int[point].max()) + 1 if point.size else 0
    head = 6 if small.size else 1
    body = d + slots
    width = max(head + body + (5 if expo.size else 0), 4,
                0 if cells is None else cells.shape[1])
    out = np.zeros((n, width), np.uint8)
    out[:, 0] = np.where(x < 0, ord("-"), 0)
    out[:, head:head + 2 * slots:2] = digit[:, :slots]
    out[:, head + 2 * slots:head + body] = digit[:, slots:]
    out.reshape(-1)[point * width + head + 2 * last_int[point] + 1] = ord(".")
    if small.size:
        zeros = -e[small] - 1                              # zeros between the point and digits
        out[small, 1:3] = (ord("0"), ord("."))
        for k in range(3):
            out[small, 3 + k] = np.where(zeros > k, ord("0"), 0)
    if expo.size:
        mag = np.abs(e[expo])
        tail = head + body
        out[expo, tail] = ord("e")
        out[expo, tail + 1] = np.where(e[expo] < 0, ord("-"), ord("+"))
        out[expo, tail + 2] = np.where(mag >= 100, 48 + mag // 100 % 10, 0)
        out[expo, tail + 3] = 48 + mag // 10 % 10
        out[expo, tail + 4] = 48 + mag % 10
    if other.size:
        out[other] = 0
        for word, rows in words:
            out[other[rows], :len(word)] = np.frombuffer(word, np.uint8)
        if cells is not None:
            out[rest, :cells.shape[1]] = cells
    return out


# (tens digit, units digit) of 0..99 as one little-endian uint16, and its trailing zeros
_PAIRS = np.array([(48 + i // 10) | ((48 + i % 10) << 8) for i in range(100)], np.uint16)
_PAIR_ZEROS = np.array([2 if i == 0 else (1 if i % 10 == 0 else 0) for i in range(100)],
                       np.int64)


def _digits(m, d):
    """The d decimal digits of m (10^(d-1) <= m < 10^d) as an ASCII (n, d) matrix, and how many
    there are before the trailing zeros (two digits at a time)."""
    pairs = (d + 1) // 2
    out = np.empty((m.size, pairs), np.uint16)
    zeros = np.zeros(m.size, np.int64)
    ending = np.arange(m.size)            # rows whose digits so far were all zeros
    rest = m
    for i in range(pairs):
        rest, pair = np.divmod(rest, 100)
        out[:, pairs - 1 - i] = _PAIRS[pair]
        if ending.size:
            at = pair[ending]
            zeros[ending] += _PAIR_ZEROS[at]
            ending = ending[at == 0]
    chars = out.view(np.uint8)[:, 2 * pairs - d:]          # an odd d: drop the leading '0'
    return np.ascontiguousarray(chars), d - zeros


def _scaled(a, e, d):
    """|v| 10^(d - 1 - e) by exact powers of ten (one or two roundings), and where the table
    of exact powers reaches."""
    k = (d - 1) - e
    inside = (k >= -22) & (k <= 44)
    kc = np.clip(k, -22, 44)
    up, down = np.maximum(kc, 0), np.maximum(-kc, 0)
    s = np.where(kc >= 0, a * _POW10[np.minimum(up, 22)] * _POW10[np.maximum(up - 22, 0)],
                 a / _POW10[down])
    return s, inside
