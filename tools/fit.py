"""Lawson (IRLS) minimax fits in mpmath for the fast tier's polynomial kernels.

Each mode fits one polynomial of src/math/fast.rs for the *relative* error, in 50-digit
arithmetic, rounds the coefficients to the kernel's type and prints the fitted and the rounded
error, then the coefficients, lowest degree first:

    pip install mpmath            # 1.3
    python3 tools/fit.py log32s 3   # L32:    log2(1 + t) = s*L(s^2), s = t/(2 + t)
    python3 tools/fit.py exp32 4    # Q32:    2^f = 1 + f*Q(f), f in [-1/2, 1/2]
    python3 tools/fit.py exp32 5    # Q32_HI: the same, one degree more (near-mirror form)
    python3 tools/fit.py log64 6    # A0, R64 (f64 logarithm)
    python3 tools/fit.py exp64 10   # Q64 (f64 exponential)

    python3 tools/fit.py --check        # the f32 modes, compared with the constants in the
                                        # source, and every constant's bit pattern beside it
                                        # (fast.rs, faithful.rs); exits 1 on any difference
                                        # (CI runs it)
    python3 tools/fit.py --check --all  # the f64 modes as well

The --check fits run in parallel, one process each. On the project's 2-core VM one f32 fit
takes about a minute, the f64 ones three to five; the fits are deterministic, so --check
reproduces the source's constants bit for bit.
"""
import mpmath as mp, sys, struct, re, os
mp.mp.dps = 50

def f32(x):  # round to nearest f32
    return struct.unpack('f', struct.pack('f', float(x)))[0]
def f64(x):
    return float(x)

def lawson(target, basis, pts, iters=200):
    n = len(basis)
    B = [[b(x) for b in basis] for x in pts]
    T = [target(x) for x in pts]
    w = [mp.mpf(1)/len(pts)]*len(pts)
    best = None
    for it in range(iters):
        A = mp.matrix(n, n); r = mp.matrix(n, 1)
        for i in range(len(pts)):
            wi = w[i]; Bi = B[i]
            for j in range(n):
                r[j] += wi*Bi[j]*T[i]
                for k in range(j, n):
                    A[j, k] += wi*Bi[j]*Bi[k]
        for j in range(n):
            for k in range(j):
                A[j, k] = A[k, j]
        c = mp.lu_solve(A, r)
        err = [T[i] - sum(c[j]*B[i][j] for j in range(n)) for i in range(len(pts))]
        m = max(abs(e) for e in err)
        if best is None or m < best[0]:
            best = (m, [c[j] for j in range(n)])
        s = sum(w[i]*abs(err[i]) for i in range(len(pts)))
        w = [w[i]*abs(err[i])/s for i in range(len(pts))]
    return best

def cheb(a, b, N):
    return [ (a+b)/2 + (b-a)/2*mp.cos(mp.pi*(2*i+1)/(2*N)) for i in range(N)]

LOG2E = 1/mp.log(2)

# The source's constant arrays each mode reproduces, in order (A0 is printed first by log64).
CHECKS = [('log32s', 3, ['L32']), ('exp32', 4, ['Q32']), ('exp32', 5, ['Q32_HI']),
          ('log64', 6, ['A0', 'R64']), ('exp64', 10, ['Q64'])]

def source_constants():
    """The named constants of src/math/fast.rs, as lists of floats."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src', 'math', 'fast.rs')
    src = open(path).read()
    out = {}
    for m in re.finditer(r'const (\w+): (?:\[f(?:32|64); \d+\] = \[([^\]]*)\]|f64 = ([^;]*));', src):
        body = m.group(2) if m.group(2) is not None else m.group(3)
        nums = re.findall(r'[-+]?\d[\d_]*\.\d*(?:e[-+]?\d+)?', body)
        out[m.group(1)] = [float(x.replace('_', '')) for x in nums]
    return out

def bit_patterns():
    """(value, hex) for every constant written `value, // 0x...` in the math backend's kernels."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src', 'math')
    for name in ('fast.rs', 'faithful.rs'):
        src = open(os.path.join(here, name)).read()
        for m in re.finditer(r'^\s*(?:const \w+: f64 = )?([-+]?\d[\d_]*\.\d*(?:e[-+]?\d+)?)[,;]?\s+// 0x([0-9a-f]+)$', src, re.M):
            yield name, float(m.group(1).replace('_', '')), m.group(2)

if sys.argv[1] == '--check':
    import subprocess
    consts = source_constants()
    bad = 0
    # Each constant's bit pattern beside it is the value's (f32 for 8 hex digits, else f64).
    n = 0
    for name, v, h in bit_patterns():
        bits = struct.unpack('<I', struct.pack('<f', v))[0] if len(h) == 8 else struct.unpack('<Q', struct.pack('<d', v))[0]
        n += 1
        if bits != int(h, 16):
            bad += 1
            print(f'{name}: {v!r} has bits {bits:#x}, the comment says 0x{h}')
    print(f'bit patterns beside the constants: {n} checked')
    todo = [c for c in CHECKS if '--all' in sys.argv or c[0].endswith('32') or c[0] == 'log32s']
    procs = [subprocess.Popen([sys.executable, os.path.abspath(__file__), m, str(d)],
                              stdout=subprocess.PIPE, text=True) for m, d, _ in todo]
    for (mode, deg, names), proc in zip(todo, procs):
        out = proc.communicate()[0].split('\n')
        if proc.returncode != 0:
            sys.exit(f'{mode} {deg} failed')
        got = []
        for line in out:
            if line.startswith('A0 '):
                got.append(float(line.split()[1]))
            elif line and not line.startswith('fit'):
                got.append(float(line))
        want = [x for n in names for x in consts[n]]
        ok = got == want
        bad += not ok
        print(f"{mode} {deg} -> {'+'.join(names)}: {'same' if ok else 'DIFFERENT'} ({len(got)} coefficients)")
        if not ok:
            print('  fitted:', got, '\n  source:', want)
    sys.exit(1 if bad else 0)

what = sys.argv[1]; deg = int(sys.argv[2])
if what == 'log32':
    a = mp.sqrt(0.5)-1; b = mp.sqrt(2)-1
    a, b = a*1.0001, b*1.0001
    pts = [t for t in cheb(a, b, 400) if abs(t) > 1e-30]
    l = lambda t: mp.log1p(t)/mp.log(2)
    target = lambda t: (l(t) - LOG2E*t)/l(t)
    basis = [ (lambda k: (lambda t: t**(k+2)/l(t)))(k) for k in range(deg)]
    m, c = lawson(target, basis, pts)
    cr = [f32(x) for x in c]
    # evaluate rounded-coef approx error on a fine grid
    grid = cheb(a, b, 3000)
    e = max(abs((LOG2E*t + t*t*mp.polyval(cr[::-1], t) - l(t))/l(t)) for t in grid if t != 0)
    print('fit', mp.nstr(m, 5), 'rounded', mp.nstr(e, 5))
    for x in cr: print(repr(x))
elif what in ('exp32', 'exp64'):
    rnd = f32 if what == 'exp32' else f64
    a, b = mp.mpf(-0.5)-1e-4, mp.mpf(0.5)+1e-4
    pts = [t for t in cheb(a, b, 300) if abs(t) > 1e-30]
    target = lambda f: (mp.power(2, f) - 1)/mp.power(2, f)
    basis = [ (lambda k: (lambda f: f**(k+1)/mp.power(2, f)))(k) for k in range(deg)]
    m, c = lawson(target, basis, pts)
    cr = [rnd(x) for x in c]
    grid = cheb(a, b, 3000)
    e = max(abs((1 + f*mp.polyval([mp.mpf(x) for x in cr[::-1]], f) - mp.power(2, f))/mp.power(2, f)) for f in grid)
    print('fit', mp.nstr(m, 5), 'rounded', mp.nstr(e, 5))
    for x in cr: print(repr(x))
elif what == 'log64':
    smax = (3-2*mp.sqrt(2))*1.0001
    zmax = smax**2
    T = lambda z: 2*LOG2E*(mp.atanh(mp.sqrt(z))/mp.sqrt(z)) if z > 0 else 2*LOG2E
    A0 = f64(2*LOG2E)
    pts = cheb(mp.mpf(0), zmax, 300)
    target = lambda z: (T(z) - A0)/T(z)
    basis = [ (lambda k: (lambda z: z**(k+1)/T(z)))(k) for k in range(deg)]
    m, c = lawson(target, basis, pts)
    cr = [f64(x) for x in c]
    grid = cheb(mp.mpf(0), zmax, 2000)
    e = max(abs((A0 + z*mp.polyval([mp.mpf(x) for x in cr[::-1]], z) - T(z))/T(z)) for z in grid)
    print('A0', repr(A0), 'fit', mp.nstr(m, 5), 'rounded', mp.nstr(e, 5))
    for x in cr: print(repr(x))
elif what in ('log32s', 'log64s'):
    # log2(1+t) = s*P(z), s = t/(2+t), z = s^2; all deg+1 coefficients fitted, rounded to f32
    # (log32s) or f64 (log64s).
    rnd = f32 if what == 'log32s' else f64
    smax = (3-2*mp.sqrt(2))*1.0001
    zmax = smax**2
    T = lambda z: 2*LOG2E*(mp.atanh(mp.sqrt(z))/mp.sqrt(z)) if z > 0 else 2*LOG2E
    pts = cheb(mp.mpf(0), zmax, 300)
    target = lambda z: mp.mpf(1)
    basis = [ (lambda k: (lambda z: z**k/T(z)))(k) for k in range(deg+1)]
    m, c = lawson(target, basis, pts)
    cr = [rnd(x) for x in c]
    grid = cheb(mp.mpf(0), zmax, 2000)
    e = max(abs((mp.polyval([mp.mpf(x) for x in cr[::-1]], z) - T(z))/T(z)) for z in grid)
    print('fit', mp.nstr(m, 5), 'rounded', mp.nstr(e, 5))
    for x in cr: print(repr(x))
