#!/usr/bin/env python3
"""Tables and constants of the faithful f32 power kernel (src/math/faithful.rs), from mpmath at
60 digits, printed as Rust. `python3 tools/faithful_tables.py` prints what the source holds (before `cargo fmt`);
the unit tests of src/math/faithful.rs check the tables against libm-independent properties.

Logarithm: the reduced significand m in [from_bits(0x3f358000), 2*that) is split into 128
intervals by the top 7 bits of its offset mantissa; interval i gets r_i, 1/(its centre) rounded
to 12 significant bits (so r_i times a 12-bit number is exact in f32), and -ln r_i as an f32 pair.
The interval holding 1 has r = 1 exactly (m = 1 at its centre in bit terms).
Exponential: 2^(j/64), j = 0..63, as f32 pairs.
"""
import struct
from mpmath import mp, mpf, log, ln2

mp.dps = 60
O_BITS = 0x3F358000


def f32(x):
    return struct.unpack('<f', struct.pack('<f', float(x)))[0]


def bits(x):
    return struct.unpack('<I', struct.pack('<f', x))[0]


def from_bits(b):
    return struct.unpack('<f', struct.pack('<I', b))[0]


def round_sig(x, n):
    """x rounded to n significant bits (x > 0)."""
    x = mpf(x)
    e = mp.floor(mp.log(x, 2))
    s = mpf(2) ** (n - 1 - e)
    return mp.nint(x * s) / s


def hex_f32(x):
    return f"{x!r:>26}, // {bits(x):#010x}"


print("/// `[r, -ln r (high), -ln r (low)]` per interval of the reduced significand.")
print("#[allow(clippy::excessive_precision, clippy::unreadable_literal)]")
print("const LOG_TABLE: [[f32; 3]; 128] = [")
for i in range(128):
    lo = mpf(from_bits(O_BITS + (i << 16)))
    hi = mpf(from_bits(O_BITS + ((i + 1) << 16)))
    if lo <= 1 < hi:
        r = mpf(1)
    else:
        r = round_sig(2 / (lo + hi), 12)
    rf = f32(r)
    assert mpf(rf) == r
    t = -log(r)
    th = f32(t)
    tl = f32(t - mpf(th))
    print(f"    [{rf!r}, {th!r}, {tl!r}], // {i}: m in [{float(lo):.6f}, {float(hi):.6f})")
print("];")
print()
print("/// `[2^(j/64) (high), (low)]`.")
print("#[allow(clippy::excessive_precision, clippy::unreadable_literal)]")
print("const EXP_TABLE: [[f32; 2]; 64] = [")
for j in range(64):
    v = mpf(2) ** (mpf(j) / 64)
    h = f32(v)
    lo = f32(v - mpf(h))
    print(f"    [{h!r}, {lo!r}],")
print("];")
print()
l2h = round_sig(ln2, 16)
print("#[allow(clippy::excessive_precision)]")
print(f"const LN2_HI: f32 = {f32(l2h)!r}; // 16 bits, {bits(f32(l2h)):#010x}")
print("#[allow(clippy::excessive_precision)]")
print(f"const LN2_LO: f32 = {f32(ln2 - l2h)!r}; // {bits(f32(ln2 - l2h)):#010x}")
ih = f32(1 / ln2)
print("#[allow(clippy::excessive_precision)]")
print(f"const INV_LN2_HI: f32 = {ih!r}; // {bits(ih):#010x}")
print("#[allow(clippy::excessive_precision)]")
print(f"const INV_LN2_LO: f32 = {f32(1 / ln2 - mpf(ih))!r}; // {bits(f32(1/ln2 - mpf(ih))):#010x}")
for k, name in ((1, "P1"), (2, "P2"), (3, "P3")):
    v = f32(ln2 ** k / mp.factorial(k))
    print("#[allow(clippy::excessive_precision)]")
    print(f"const {name}: f32 = {v!r}; // ln2^{k}/{k}!, {bits(v):#010x}")
