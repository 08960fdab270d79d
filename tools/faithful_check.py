#!/usr/bin/env python3
"""Confirms the faithful tier's worst points at 50 digits with mpmath.

Reads the `worst` lines that `cargo run --release --example faithful_sweep -- --worst` prints:

    worst pow|one_minus <input bits> <alpha bits> <result bits> <ulps measured by the sweep>

(all bit patterns are f32), recomputes each exact value, c**alpha or (1 - x)**alpha, in 50-digit
arithmetic (which shares no rounding with glibc or the crate), and prints the error of the
crate's result in ulps of f32 at the exact value (2^(k-23) for a value in [2^k, 2^(k+1)),
2^-149 below 2^-126). Fails if an error exceeds the bound given as the first argument (default
0.55, Faithful::MAX_ULPS_F32) or differs from the sweep's figure by more than 1e-6 ulps (which
would mean the sweep's f64 reference is not good enough).

    cargo run --release --example faithful_sweep -- --worst | python3 tools/faithful_check.py
"""
import struct
import sys

import mpmath as mp

mp.mp.dps = 50


def f32(bits):
    return mp.mpf(struct.unpack('<f', struct.pack('<I', bits))[0])


def ulp(v):
    if v < mp.mpf(2) ** -126:
        return mp.mpf(2) ** -149
    k = int(mp.floor(mp.log(v, 2)))
    if mp.mpf(2) ** (k + 1) <= v:  # guard the floor against log rounding
        k += 1
    if mp.mpf(2) ** k > v:
        k -= 1
    return mp.mpf(2) ** (k - 23)


def main():
    bound = float(sys.argv[1]) if len(sys.argv) > 1 else 0.55
    worst = 0.0
    n = 0
    ok = True
    for line in sys.stdin:
        if not line.startswith('worst '):
            sys.stdout.write(line)
            continue
        _, form, u, a, got, sweep_ulps = line.split()
        if float(sweep_ulps) == 0.0:
            print(f'  {form}: exact at every point of the row (nothing to confirm)')
            continue
        u, a, got = f32(int(u, 16)), f32(int(a, 16)), f32(int(got, 16))
        exact = u ** a if form == 'pow' else (1 - u) ** a
        e = abs(got - exact) / ulp(exact)
        n += 1
        worst = max(worst, float(e))
        agree = abs(e - mp.mpf(sweep_ulps)) <= 1e-6
        print(f'  mpmath: {form} u={mp.nstr(u, 12)} a={mp.nstr(a, 10)}: {mp.nstr(e, 8)} ulps'
              f' (sweep {sweep_ulps}){"" if agree else "  DISAGREES"}')
        ok &= agree and e <= bound
    print(f'{n} worst points confirmed at 50 digits: max {worst:.6f} ulps (bound {bound})')
    if n == 0 or not ok:
        sys.exit(1)


if __name__ == '__main__':
    main()
