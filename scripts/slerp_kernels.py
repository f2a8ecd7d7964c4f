#!/usr/bin/env python3
"""Prints the polynomial coefficients of slerp's kernels (include/posetween/
detail/kernels.hpp): atan on [-tan(pi/8), tan(pi/8)] as x + x u P(u) and
sin on [-pi/2, pi/2] as z + z v S(v) (u = x^2, v = z^2), each P and S a
Chebyshev fit at 60 digits (within a small factor of minimax). Needs mpmath (pip install mpmath).

    python3 scripts/slerp_kernels.py
"""
import mpmath as mp

mp.mp.dps = 60


def atan_p(u):
    if u == 0:
        return mp.mpf(-1) / 3
    r = mp.sqrt(u)
    return (mp.atan(r) / r - 1) / u


def sin_s(v):
    if v == 0:
        return mp.mpf(-1) / 6
    r = mp.sqrt(v)
    return (mp.sin(r) / r - 1) / v


# name, function, upper end of u (or v), degree: the lowest degree whose fit
# error, times the factor the kernel multiplies it by, is far below an ulp.
KERNELS = (
    ("atan_p", atan_p, mp.tan(mp.pi / 8) ** 2, 10),
    ("sin_s", sin_s, (mp.pi / 2) ** 2, 7),
)

for name, f, hi, degree in KERNELS:
    poly, err = mp.chebyfit(f, [mp.mpf(0), hi], degree + 1, error=True)
    coefficients = ", ".join(repr(float(c)) for c in reversed(poly))
    print(f"// {name}: degree {degree} on [0, {mp.nstr(hi, 6)}], fit error {mp.nstr(err, 3)}")
    print(f"constexpr double {name}[{degree + 1}] = {{{coefficients}}};")
