"""cos and expm1 that numba's loop vectoriser can see through, for the per-vertex loops of the time step.

libm's ``cos`` and ``expm1`` are opaque calls: a loop that calls them runs one point at a time (≈ 7 and 6 ns per
value here). Written as a range reduction and polynomials, the same functions are plain arithmetic that LLVM
vectorises with the rest of the loop body (≈ 2.4 ns each on the development machine), which took the regular-wave
Froude-Krylov evaluation from 45 to 30 µs.

Method (Muller, *Elementary Functions: Algorithms and Implementation*, 3rd ed., Birkhäuser 2016, ch. 11 and 12):

* cos: Cody-Waite reduction ``x = q π/2 + r``, ``|r| ≤ π/4``, with π/2 split into three parts whose leading part
  has 33 significant bits, so that ``q·(π/2)_1`` is exact for ``|q| < 2²⁰`` (``|x| ≤ 1.6e6``); the Taylor series
  of cos r to r¹⁸ and of sin r to r¹⁷ (truncation below ``(π/4)²⁰/20! ≈ 4e-21``); the quadrant ``q mod 4`` picks
  ±cos r or ±sin r.
* expm1: ``x = k ln 2 + r``, ``|r| ≤ ln 2/2``, ln 2 split in two; ``expm1 r`` from its Taylor series to r¹⁴
  (truncation below ``(ln 2/2)¹⁵/15! ≈ 1e-19``), summed without cancellation; then
  ``expm1 x = 2^k expm1 r + (2^k − 1)``, with 2^k built from its exponent bits (so k = 0 keeps the full relative
  accuracy of small arguments).

Against libm the cosine's absolute error is below 3.5e-16 for ``|x| ≤ 1e5`` and expm1 is within 2 ulp
(test_vector_math_accuracy.py). Callers reduce their phases (relative to a nearby point, constants modulo 2π) so
that the cosine's argument stays small.

float32 versions (8 lanes per AVX2 register; the irregular-sea pressure sums of ``WaveField``'s ``mixed`` precision):
``x = 2π q + r`` with 2π split in two (exact for ``|q| < 2¹⁵``), ``cos r = ∓cos t`` with ``t = |r|`` or ``π − |r|``
in [0, π/2], and the Taylor series of cos t to t¹⁰ (truncation below ``(π/2)¹²/12! ≈ 5e-7·(π/2)^0``, 4e-8 here);
expm1 as in float64 with the series to r⁷. :func:`cos_of` and :func:`expm1_of` pick the version by argument type,
so that one kernel serves both precisions.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic, overload

__all__ = ["COS_ARGUMENT_LIMIT", "COS_ARGUMENT_LIMIT_32", "vector_cos", "vector_expm1", "vector_cos32",
           "vector_expm1_32", "cos_of", "expm1_of", "cos_array", "expm1_array", "EXPM1_IN_RANGE_LIMIT",
           "expm1_in_range_of"]

COS_ARGUMENT_LIMIT = 1.6e6
"""Largest |x| for which :func:`vector_cos`'s range reduction is exact."""
COS_ARGUMENT_LIMIT_32 = 2.0e5
"""Largest |x| for which :func:`vector_cos32`'s range reduction is exact."""

_TWO_OVER_PI = 2.0 / math.pi
# π/2 = _PIO2_1 + _PIO2_2 + _PIO2_3 (33 + 33 + 53 bits).
_PIO2_1 = 1.5707963267341256e+00
_PIO2_2 = 6.0771005065061922e-11
_PIO2_3 = 2.0222662487959506e-21
_LN2_HI = 6.93147180369123816490e-01
_LN2_LO = 1.90821492927058770002e-10
_INV_LN2 = 1.0 / math.log(2.0)
_EXPM1_TAYLOR = tuple(1.0 / math.factorial(n) for n in range(2, 15))
_EXPM1_OVERFLOW = 709.782712893384
_COS_TAYLOR = tuple((-1.0) ** n / math.factorial(2 * n) for n in range(10))
_SIN_TAYLOR = tuple((-1.0) ** n / math.factorial(2 * n + 1) for n in range(9))


@numba.njit(inline="always")
def vector_cos(x: float) -> float:
    """cos x for ``|x| ≤ COS_ARGUMENT_LIMIT``, branch-free arithmetic (module docstring)."""
    q = math.floor(x * _TWO_OVER_PI + 0.5)
    r = ((x - q * _PIO2_1) - q * _PIO2_2) - q * _PIO2_3
    z = r * r
    c = _COS_TAYLOR[9]
    for i in range(8, -1, -1):
        c = c * z + _COS_TAYLOR[i]
    s = _SIN_TAYLOR[8]
    for i in range(7, -1, -1):
        s = s * z + _SIN_TAYLOR[i]
    s = s * r
    quadrant = np.int64(q) & 3
    value = c if (quadrant & 1) == 0 else s
    return value if (quadrant == 0 or quadrant == 3) else -value


@intrinsic
def _float_from_bits(typingctx, bits):
    """The float64 (float32) whose IEEE-754 bits are the int64 (int32) ``bits``: an LLVM bitcast, free and
    vectorisable."""
    if bits == types.int64:
        signature, target = types.float64(types.int64), ir.DoubleType()
    elif bits == types.int32:
        signature, target = types.float32(types.int32), ir.FloatType()
    else:
        return None

    def codegen(context, builder, sig, args):
        return builder.bitcast(args[0], target)

    return signature, codegen


@numba.njit(inline="always")
def vector_expm1(x: float) -> float:
    """``e^x − 1`` within 2 ulp, branch-free arithmetic (module docstring); inf above 709.78, −1 below −745."""
    value = _expm1_in_range(min(max(x, -745.0), 709.0))
    return math.inf if x > _EXPM1_OVERFLOW else value


@numba.njit(inline="always")
def _expm1_in_range(x: float) -> float:
    """:func:`vector_expm1` for −745 ≤ x ≤ 709, where its clamping and overflow test change nothing."""
    k = math.floor(x * _INV_LN2 + 0.5)
    r = (x - k * _LN2_HI) - k * _LN2_LO
    p = _EXPM1_TAYLOR[12]
    for i in range(11, -1, -1):
        p = p * r + _EXPM1_TAYLOR[i]
    p = r + r * r * p
    # 2^k as a product of two normal numbers, so that k down to −1075 (a subnormal 2^k) needs no special case.
    exponent = np.int64(k)
    half = exponent >> 1
    scale = _float_from_bits((half + 1023) << 52) * _float_from_bits((exponent - half + 1023) << 52)
    return scale * p + (scale - 1.0)


_F32 = np.float32
_INV_TWO_PI_32 = _F32(0.5 / math.pi)
_TWO_PI_HI_32 = _F32(6.28125)  # 9 significant bits: q·hi exact for |q| < 2^15
_TWO_PI_LO_32 = _F32(2.0 * math.pi - 6.28125)
_PI_32 = _F32(math.pi)
_HALF_PI_32 = _F32(0.5 * math.pi)
_COS_TAYLOR_32 = tuple(_F32(c) for c in _COS_TAYLOR[:6])
_LN2_HI_32 = _F32(0.693359375)
_LN2_LO_32 = _F32(math.log(2.0) - 0.693359375)
_INV_LN2_32 = _F32(1.0 / math.log(2.0))
_EXPM1_TAYLOR_32 = tuple(_F32(c) for c in _EXPM1_TAYLOR[:6])  # 1/2! ... 1/7!


@numba.njit(inline="always")
def vector_cos32(x: np.float32) -> np.float32:
    """float32 cos x for ``|x| ≤ COS_ARGUMENT_LIMIT_32``, branch-free arithmetic (module docstring)."""
    q = np.floor(x * _INV_TWO_PI_32 + _F32(0.5))
    r = np.abs((x - q * _TWO_PI_HI_32) - q * _TWO_PI_LO_32)
    flip = r > _HALF_PI_32
    t = _PI_32 - r if flip else r
    z = t * t
    c = _COS_TAYLOR_32[5]
    for i in range(4, -1, -1):
        c = c * z + _COS_TAYLOR_32[i]
    return -c if flip else c


@numba.njit(inline="always")
def vector_expm1_32(x: np.float32) -> np.float32:
    """float32 ``e^x − 1``, branch-free arithmetic (module docstring); inf above 88.72, −1 below −87."""
    value = _expm1_32_in_range(min(max(x, _F32(-87.0)), _F32(88.0)))
    return _F32(math.inf) if x > _F32(88.72) else value


@numba.njit(inline="always")
def _expm1_32_in_range(x: np.float32) -> np.float32:
    """:func:`vector_expm1_32` for −87 ≤ x ≤ 88, where its clamping and overflow test change nothing."""
    k = np.floor(x * _INV_LN2_32 + _F32(0.5))
    r = (x - k * _LN2_HI_32) - k * _LN2_LO_32
    p = _EXPM1_TAYLOR_32[5]
    for i in range(4, -1, -1):
        p = p * r + _EXPM1_TAYLOR_32[i]
    p = r + r * r * p
    # float32 -> int32 converts 8 lanes at once; numba widens the sum to int64, cut back to the int32 bits.
    scale = _float_from_bits(np.int32((np.int32(k) + 127) << 23))
    return scale * p + (scale - _F32(1.0))


def cos_of(x):
    """cos x in the precision of x: :func:`vector_cos32` for float32, :func:`vector_cos` otherwise (compiled only)."""
    raise NotImplementedError("cos_of is for compiled code")


def expm1_of(x):
    """expm1 x in the precision of x (:func:`vector_expm1_32` or :func:`vector_expm1`; compiled only)."""
    raise NotImplementedError("expm1_of is for compiled code")


@overload(cos_of)
def _cos_of(x):
    if x == types.float32:
        return lambda x: vector_cos32(x)
    return lambda x: vector_cos(x)


@overload(expm1_of)
def _expm1_of(x):
    if x == types.float32:
        return lambda x: vector_expm1_32(x)
    return lambda x: vector_expm1(x)


EXPM1_IN_RANGE_LIMIT = 87.0
"""|x| up to which :func:`expm1_in_range_of` equals :func:`expm1_of` (in both precisions)."""


def expm1_in_range_of(x):
    """:func:`expm1_of` for ``|x| ≤ EXPM1_IN_RANGE_LIMIT``, without its clamping (fewer operations, the same
    values there; compiled only)."""
    raise NotImplementedError("expm1_in_range_of is for compiled code")


@overload(expm1_in_range_of)
def _expm1_in_range_of(x):
    if x == types.float32:
        return lambda x: _expm1_32_in_range(x)
    return lambda x: _expm1_in_range(x)


@numba.njit(cache=True)
def expm1_array(x: np.ndarray) -> np.ndarray:
    """:func:`expm1_of` of a flat array, in its precision."""
    out = np.empty_like(x)
    for i in range(x.size):
        out[i] = expm1_of(x[i])
    return out


@numba.njit(cache=True)
def cos_array(x: np.ndarray) -> np.ndarray:
    """:func:`cos_of` of a flat array, in its precision (libm's cos where ``|x|`` exceeds the reduction's range)."""
    out = np.empty_like(x)
    for i in range(x.size):
        out[i] = cos_of(x[i])
    limit = COS_ARGUMENT_LIMIT if x.itemsize == 8 else COS_ARGUMENT_LIMIT_32
    for i in range(x.size):
        if not abs(x[i]) <= limit:
            out[i] = math.cos(x[i])
    return out
