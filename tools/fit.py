# Lawson (IRLS) minimax fits in mpmath for the pow kernels.
import mpmath as mp, sys, struct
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
elif what == 'log32s':
    # log2(1+t) = s*P(z), s = t/(2+t), z = s^2; all deg+1 coefficients fitted, rounded to f32.
    smax = (3-2*mp.sqrt(2))*1.0001
    zmax = smax**2
    T = lambda z: 2*LOG2E*(mp.atanh(mp.sqrt(z))/mp.sqrt(z)) if z > 0 else 2*LOG2E
    pts = cheb(mp.mpf(0), zmax, 300)
    target = lambda z: mp.mpf(1)
    basis = [ (lambda k: (lambda z: z**k/T(z)))(k) for k in range(deg+1)]
    m, c = lawson(target, basis, pts)
    cr = [f32(x) for x in c]
    grid = cheb(mp.mpf(0), zmax, 2000)
    e = max(abs((mp.polyval([mp.mpf(x) for x in cr[::-1]], z) - T(z))/T(z)) for z in grid)
    print('fit', mp.nstr(m, 5), 'rounded', mp.nstr(e, 5))
    for x in cr: print(repr(x))
