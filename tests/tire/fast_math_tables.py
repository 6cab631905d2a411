#!/usr/bin/env python3
"""Prints the table of tire/fast_math.c (needs mpmath): atan(c) as a pair hi + lo of doubles,
hi = atan(c) rounded to nearest, lo = the rest rounded, for the node c at the middle of each of
the 16 equal bins of each octave [2^e, 2^(e+1)), e = -6 .. 5 (see fast_atan in tire/fast_math.h).

    python3 tests/tire/fast_math_tables.py > table.txt   # then paste into tire/fast_math.c
"""
import mpmath

mpmath.mp.dps = 60
for e in range(-6, 6):
    for j in range(16):
        c = mpmath.mpf(2) ** e * (1 + mpmath.mpf(2 * j + 1) / 32)
        a = mpmath.atan(c)
        hi = float(a)
        lo = float(a - mpmath.mpf(hi))
        print("    {%s, %s}," % (hi.hex(), lo.hex()))
