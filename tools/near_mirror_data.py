#!/usr/bin/env python3
"""Near-mirror reference lobes for tests/it/near_mirror.rs, computed with mpmath at 40 digits.

Writes tests/data/near_mirror.csv: per line the f32 bit patterns of unit-ish n, l, v (each the
f32 rounding of a unit vector), then the exact Phong lobe cos^a of the angle between v and the
exact mirror direction 2(n.l)/(n.n) n - l of the given l about the given n, and the exact
Blinn-Phong lobe cos^a of the angle between n and the exact bisector l/|l| + v/|v|, at
a = 10^4. v is the f32 rounding of the mirror direction turned by an angle up to 0.02 (so
1 - cos <= 2e-4, lobes down to e^-2), half of the cases very close to the mirror.

    python3 tools/near_mirror_data.py > tests/data/near_mirror.csv
"""
import random
import struct

import mpmath as mp

mp.mp.dps = 40
ALPHA = 10000


def f32(x):
    return struct.unpack('<f', struct.pack('<f', float(x)))[0]


def bits(x):
    return '%08x' % struct.unpack('<I', struct.pack('<f', x))[0]


def unit(v):
    n = mp.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def rand_unit(rng):
    while True:
        v = [mp.mpf(rng.uniform(-1, 1)) for _ in range(3)]
        if 0.1 < dot(v, v) <= 1:
            return unit(v)


def main():
    rng = random.Random(20261216)
    print('# n.x n.y n.z l.x l.y l.z v.x v.y v.z (f32 bits), phong lobe, blinn-phong lobe; alpha = 1e4')
    count = 0
    while count < 400:
        n = rand_unit(rng)
        if n[2] < 0:
            n = [-c for c in n]
        l = rand_unit(rng)
        if dot(n, l) < 0.05:
            continue
        n32 = [f32(c) for c in n]
        l32 = [f32(c) for c in l]
        N = [mp.mpf(c) for c in n32]
        L = [mp.mpf(c) for c in l32]
        k = 2 * dot(N, L) / dot(N, N)
        r = unit([k * a - b for a, b in zip(N, L)])
        # turn r by a small angle about a random axis perpendicular to it
        ax = rand_unit(rng)
        ax = unit([a - dot(ax, r) * b for a, b in zip(ax, r)])
        th = mp.mpf(rng.uniform(0, 0.02)) if count % 2 else mp.mpf(rng.uniform(0, 2e-3))
        v = [mp.cos(th) * a + mp.sin(th) * b for a, b in zip(r, ax)]
        v32 = [f32(c) for c in v]
        V = [mp.mpf(c) for c in v32]
        cos_p = dot(V, r) / mp.sqrt(dot(V, V))
        h = [a / mp.sqrt(dot(L, L)) + b / mp.sqrt(dot(V, V)) for a, b in zip(L, V)]
        cos_b = dot(N, h) / mp.sqrt(dot(N, N) * dot(h, h))
        if cos_p <= 0 or cos_b <= 0:
            continue
        phong = cos_p ** ALPHA
        blinn = cos_b ** ALPHA
        print(' '.join(bits(c) for c in n32 + l32 + v32), mp.nstr(phong, 25), mp.nstr(blinn, 25))
        count += 1


if __name__ == '__main__':
    main()
