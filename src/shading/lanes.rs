//! The lane-parallel driver behind every batch entry point (private).
//!
//! Pixels are taken [`LANES`] at a time into arrays (one per component), each lane runs the
//! same straight-line per-pixel code (the scalar path's own functions, always inlined: selects,
//! no early exit), and the colours go back. Over a tile of [`TILE`] pixels the lights are the
//! outer loop and the chunks the inner one: what depends only on the light (a directional
//! light's halfway vector for a fixed viewer) is prepared once per light and tile, the first
//! light writes the output and the others add to it while the tile is still in L1, so the
//! buffers are read and written once whatever the number of lights. A chunk is two vector
//! registers' width of `f32` lanes on x86, so that each iteration runs two independent
//! dependency chains ([`LANES`]: 8 with SSE2, 16 with AVX and up), and 4 elsewhere.
//!
//! A chunk past the end (`len` not a multiple of [`LANES`]) is padded with zeros, computed in
//! full, and only its first `count` lanes are stored. Each lane's result is exactly the scalar
//! function's for that pixel, so every batch is bit-equal to the per-pixel loop.
//!
//! One test per chunk and light is a branch: a chunk is *dark* when in every lane the light is
//! below the surface or the lobe's cosine is below the cut under which the tier's `c^α` is
//! exactly `+0` ([`Specular::zero_cut`](crate::Specular::zero_cut), computed once per call
//! from the material's exponent). A dark chunk's colours are computed without the lobe, which
//! gives the same bits (the lobe would add `+0`); around a highlight of exponent 100 about a
//! third of a sphere's pixels are in dark chunks at the default tier, about 70 % at the fast
//! tier (whose results below `2⁻³²` are `+0`). Where every pixel is lit, the test costs a few
//! instructions per chunk. Not tested: the near-mirror tiers and a per-pixel exponent (no cut).
//!
//! A point light's chunk is tested twice before that, where it pays. Where every pixel faces
//! away from the light (a bound of `n·l` from the unnormalised offset,
//! [`facing_bound`](crate::scene::light::facing_bound), is negative in every lane of a plain
//! chunk) and the diffuse term is 0 there ([`Diffuse::ZERO_FACING_AWAY`](crate::Diffuse::ZERO_FACING_AWAY)),
//! its colours are the ambient parts, computed without any geometry. Where the lobe reads
//! a halfway vector (at every tier but the fast one, where it measured dearer), a bound of its cosine from
//! `l + v` unnormalised ([`halfway_cosine_bound`](crate::geometry::halfway::halfway_cosine_bound))
//! finds most dark chunks before the halfway vectors are computed. Each bound errs only
//! upwards, so a chunk left out is one the full test would find dark: the same bits.
//!
//! An array of structs (`&[Vec3<T>]` in, `&mut [Rgb<T>]` out) is read one of two ways, chosen
//! by the target: without AVX (8 lanes with SSE2, 4 elsewhere) each chunk gathers its lanes
//! from the interleaved components ([`Interleaved`], [`InterleavedOut`]), where the shuffles
//! fold into the arithmetic; with AVX's wider registers they cost more than the arithmetic, so each tile of [`SPLIT_TILE`] pixels is split
//! into component arrays on the stack first and its colours interleaved back after its last
//! light ([`Split`], [`SplitOut`]), each in one loop the compiler vectorises. Both read and
//! write the same lanes, so the results are the same bits; the tests run both on every target.
//!
//! A point light's chunk is *plain* when every offset from its positions to the light is (and,
//! with a camera position, to the eye; the directional pass tests the eye's alone)
//! (no scaling or overflow handling needed, the same bits without them:
//! [`plain_score`](crate::scene::light::plain_score)). Where a pass asks for it
//! ([`Kernel::BOUNDS`]) and has at least [`BOUNDS_FROM`] lights, the least and greatest
//! position of each tile (struct-of-arrays positions only) are folded once before its lights,
//! and a light whose offsets from that whole box are plain
//! ([`plain_box`](crate::scene::light::plain_box)) skips the test per chunk in that tile
//! (doc/performance.md has what it saves and costs).

use crate::Rgb;
use crate::geometry::vec3::Vec3;
use crate::math::Float;
use crate::shading::model::saturate_channel;

/// Pixels per chunk. On x86 two vector registers of `f32`: 8 lanes with SSE2 (the default
/// x86-64 target), 16 with AVX, AVX2 or AVX-512 (where LLVM keeps to 256-bit registers, as it
/// does on the project's AVX-512 host). Each lane's work is one long dependency chain
/// (normalisations, `pow`), so two registers' worth per chunk gives the processor two
/// independent chains to overlap: measured faster for every batch loop on both SSE2 and AVX2
/// than one register's worth, despite the spilled registers; with AVX-512, 32 lanes gave
/// nothing over 16 (doc/performance.md). Elsewhere (WebAssembly,
/// Arm) one 128-bit register: 4 lanes, not measured wider. A compile-time choice by the
/// target's features; each lane's arithmetic is the same, so results are the same bits
/// whatever the width.
#[cfg(target_feature = "avx")]
pub(crate) const LANES: usize = 16;
/// Pixels per chunk (see above).
#[cfg(all(
    any(target_arch = "x86", target_arch = "x86_64"),
    not(target_feature = "avx")
))]
pub(crate) const LANES: usize = 8;
/// Pixels per chunk (see above).
#[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
pub(crate) const LANES: usize = 4;
/// Pixels per tile (the lights loop inside it); a multiple of every `LANES`.
pub(crate) const TILE: usize = 256;
/// Pixels per tile where an array of structs is split into component arrays ([`Split`],
/// [`SplitOut`]): a tile's split, its lights and its interleaving run one after another, and
/// shorter phases overlap more in the processor (natively, AVX-512: 4.05 ns per pixel for a
/// sun with tiles of 256, 3.3 with 128, 3.45 with 64; doc/performance.md).
#[cfg_attr(not(any(test, target_feature = "avx")), allow(dead_code))]
pub(crate) const SPLIT_TILE: usize = 128;

/// The number of lights from which a pass that asks for its tiles' [`Bounds`] gets them: the
/// fold is a pass over the tile's positions of its own, which costs more time than one light's
/// tests per chunk save (doc/performance.md).
pub(crate) const BOUNDS_FROM: usize = 4;

/// Three lane arrays: the components of a chunk's vectors or colours.
pub(crate) type Lanes<T> = [[T; LANES]; 3];

/// Elements `start..start + count` of `s` (`count ≤ LANES`) into a zero-padded array: for a
/// full chunk one bounds check, then a fixed-size copy.
#[inline(always)]
pub(crate) fn load<T: Float>(s: &[T], start: usize, count: usize) -> [T; LANES] {
    let mut a = [T::ZERO; LANES];
    if count == LANES {
        if let Some(c) = s.get(start..start + LANES) {
            a.copy_from_slice(c);
        }
    } else {
        load_tail(s, start, count, &mut a);
    }
    a
}

#[inline(never)]
fn load_tail<T: Float>(s: &[T], start: usize, count: usize, a: &mut [T; LANES]) {
    for (o, &x) in a.iter_mut().zip(s.iter().skip(start).take(count)) {
        *o = x;
    }
}

/// The first `count` lanes of `a` into `s` from `start`.
#[inline(always)]
pub(crate) fn store<T: Float>(s: &mut [T], start: usize, count: usize, a: &[T; LANES]) {
    if count == LANES {
        if let Some(c) = s.get_mut(start..start + LANES) {
            c.copy_from_slice(a);
        }
    } else {
        store_tail(s, start, count, a);
    }
}

#[inline(never)]
fn store_tail<T: Float>(s: &mut [T], start: usize, count: usize, a: &[T; LANES]) {
    for (o, &x) in s.iter_mut().skip(start).take(count).zip(a) {
        *o = x;
    }
}

/// Elements `start..start + count` of three slices (the components of vectors, or colour
/// channels) as lane arrays, each as [`load`].
#[inline(always)]
fn load3<T: Float>(x: &[T], y: &[T], z: &[T], start: usize, count: usize) -> Lanes<T> {
    [
        load(x, start, count),
        load(y, start, count),
        load(z, start, count),
    ]
}

/// The first `count` lanes of each of `c`'s arrays into the three slices from `start`, each as
/// [`store`].
#[inline(always)]
fn store3<T: Float>(
    x: &mut [T],
    y: &mut [T],
    z: &mut [T],
    start: usize,
    count: usize,
    c: &Lanes<T>,
) {
    store(x, start, count, &c[0]);
    store(y, start, count, &c[1]);
    store(z, start, count, &c[2]);
}

/// What a tile's positions span: per component the least and the greatest, and whether every
/// component of every position was finite (a NaN is skipped by the comparisons, so `lo` and
/// `hi` bound the positions only where `finite`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bounds<T> {
    pub(crate) lo: Vec3<T>,
    pub(crate) hi: Vec3<T>,
    pub(crate) finite: bool,
}

impl<T: Float> Bounds<T> {
    /// The bounds of the vectors whose components are `x`, `y`, `z` (of the same length, not
    /// empty, a multiple of [`LANES`] long), folded component by component.
    #[inline(always)]
    fn of(x: &[T], y: &[T], z: &[T]) -> Self {
        let (x, y, z) = (slice_bounds(x), slice_bounds(y), slice_bounds(z));
        Bounds {
            lo: Vec3::new(x.0, y.0, z.0),
            hi: Vec3::new(x.1, y.1, z.1),
            finite: x.2 & y.2 & z.2,
        }
    }

    /// Nothing known (not finite): for positions not read or not folded.
    const UNKNOWN: Self = Bounds {
        lo: Vec3::ZERO,
        hi: Vec3::ZERO,
        finite: false,
    };
}

/// The least and the greatest of `s` (not empty, a multiple of [`LANES`] long) and whether all
/// were finite, folded in lanes: per lane a least, a greatest and a sum (finite only where
/// every element is; it may also overflow, which only makes the test fail where it need not).
#[inline(always)]
fn slice_bounds<T: Float>(s: &[T]) -> (T, T, bool) {
    let least = |x: T, y: T| if y < x { y } else { x };
    let greatest = |x: T, y: T| if y > x { y } else { x };
    let mut lo = [T::ZERO; LANES];
    lo.copy_from_slice(&s[..LANES]);
    let (mut hi, mut sum) = (lo, lo);
    for c in s[LANES..].chunks_exact(LANES) {
        for i in 0..LANES {
            lo[i] = least(lo[i], c[i]);
            hi[i] = greatest(hi[i], c[i]);
            sum[i] += c[i];
        }
    }
    let (mut l, mut h, mut t) = (lo[0], hi[0], sum[0]);
    for i in 1..LANES {
        (l, h, t) = (least(l, lo[i]), greatest(h, hi[i]), t + sum[i]);
    }
    (l, h, t.is_finite())
}

/// Where a chunk's vectors come from: a tile's view of an [`Input`].
pub(crate) trait Source<T: Float> {
    /// Elements `start..start + count` as lane arrays, zero-padded.
    fn load(&self, start: usize, count: usize) -> Lanes<T>;
    /// The [`Bounds`] of elements `from..to` (`from < to`, `to − from` a multiple of
    /// [`LANES`]).
    fn bounds(&self, from: usize, to: usize) -> Bounds<T>;
}

/// An entry point's vectors: what each tile's chunks read from them.
pub(crate) trait Input<T: Float> {
    /// The most pixels a tile may have.
    const TILE: usize = TILE;
    /// Room for a tile, made once per call and reused by every tile.
    type Buf;
    /// What a tile's chunks load from.
    type Tile<'b>: Source<T>
    where
        Self: 'b;
    /// The first `len` elements (`len` at most the length): every slice then has the same
    /// length, so the compiler checks a chunk's bounds once for all of them.
    fn first(&self, len: usize) -> Self;
    /// An empty [`Input::Buf`].
    fn buf() -> Self::Buf;
    /// The tile of elements `from..to` (`to − from` at most [`Input::TILE`]), read with the
    /// same indices as the whole.
    fn tile<'b>(&'b self, from: usize, to: usize, buf: &'b mut Self::Buf) -> Self::Tile<'b>;
}

/// Struct of arrays: its tiles read the slices themselves.
impl<T: Float> Source<T> for crate::batch::Components<'_, T> {
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        load3(self.x, self.y, self.z, start, count)
    }
    /// Component by component, a chunk at a time.
    #[inline(always)]
    fn bounds(&self, from: usize, to: usize) -> Bounds<T> {
        Bounds::of(&self.x[from..to], &self.y[from..to], &self.z[from..to])
    }
}

impl<'a, T: Float> Input<T> for crate::batch::Components<'a, T> {
    type Buf = ();
    type Tile<'b>
        = Self
    where
        Self: 'b;
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        Self::new(&self.x[..len], &self.y[..len], &self.z[..len])
    }
    #[inline(always)]
    fn buf() {}
    #[inline(always)]
    fn tile(&self, _: usize, _: usize, (): &mut ()) -> Self {
        *self
    }
}

/// An array of structs whose chunks gather their lanes from the interleaved components: the
/// form for narrow vectors (SSE2), where the gathers fold into the arithmetic (a [`Split`]
/// tile there cost more instructions and more time).
#[derive(Clone, Copy)]
#[cfg_attr(not(any(test, not(target_feature = "avx"))), allow(dead_code))]
pub(crate) struct Interleaved<'a, T>(pub(crate) &'a [Vec3<T>]);

impl<T: Float> Source<T> for Interleaved<'_, T> {
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        let mut a = [[T::ZERO; LANES]; 3];
        if count == LANES {
            if let Some(c) = self.0.get(start..start + LANES) {
                for i in 0..LANES {
                    a[0][i] = c[i].x;
                    a[1][i] = c[i].y;
                    a[2][i] = c[i].z;
                }
            }
        } else {
            for (i, u) in self.0.iter().skip(start).take(count).enumerate() {
                a[0][i] = u.x;
                a[1][i] = u.y;
                a[2][i] = u.z;
            }
        }
        a
    }
    /// Not folded (not finite: the batch tests each chunk): folds of the interleaved
    /// components, element by element or a chunk at a time, cost more instructions than the
    /// tests they save (doc/performance.md).
    #[inline(always)]
    fn bounds(&self, _: usize, _: usize) -> Bounds<T> {
        Bounds::UNKNOWN
    }
}

impl<T: Float> Input<T> for Interleaved<'_, T> {
    type Buf = ();
    type Tile<'b>
        = Self
    where
        Self: 'b;
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        Self(&self.0[..len])
    }
    #[inline(always)]
    fn buf() {}
    #[inline(always)]
    fn tile(&self, _: usize, _: usize, (): &mut ()) -> Self {
        *self
    }
}

/// An array of structs split a tile at a time into one array per component, in one loop over
/// the tile that the compiler vectorises as wide loads and shuffles; its chunks then load as
/// from a struct of arrays. The form for wide vectors (AVX and up), where gathering each
/// chunk's lanes from the interleaved components costs more (doc/performance.md).
#[derive(Clone, Copy)]
#[cfg_attr(not(any(test, target_feature = "avx")), allow(dead_code))]
pub(crate) struct Split<'a, T>(pub(crate) &'a [Vec3<T>]);

/// A [`Split`] tile: `c[j][i]` is component `j` of element `from + i`.
#[cfg_attr(not(any(test, target_feature = "avx")), allow(dead_code))]
pub(crate) struct SplitTile<'b, T> {
    from: usize,
    c: &'b [[T; SPLIT_TILE]; 3],
}

impl<T: Float> Source<T> for SplitTile<'_, T> {
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        let [x, y, z] = self.c;
        load3(x, y, z, start - self.from, count)
    }
    #[inline(always)]
    fn bounds(&self, from: usize, to: usize) -> Bounds<T> {
        let ([x, y, z], a, b) = (self.c, from - self.from, to - self.from);
        Bounds::of(&x[a..b], &y[a..b], &z[a..b])
    }
}

impl<T: Float> Input<T> for Split<'_, T> {
    const TILE: usize = SPLIT_TILE;
    type Buf = [[T; SPLIT_TILE]; 3];
    type Tile<'b>
        = SplitTile<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        Self(&self.0[..len])
    }
    #[inline(always)]
    fn buf() -> Self::Buf {
        [[T::ZERO; SPLIT_TILE]; 3]
    }
    #[inline(always)]
    fn tile<'b>(&'b self, from: usize, to: usize, buf: &'b mut Self::Buf) -> SplitTile<'b, T> {
        let [x, y, z] = &mut *buf;
        let src = self.0.get(from..to).unwrap_or(&[]);
        for (((u, x), y), z) in src
            .iter()
            .zip(x.iter_mut())
            .zip(y.iter_mut())
            .zip(z.iter_mut())
        {
            (*x, *y, *z) = (u.x, u.y, u.z);
        }
        SplitTile { from, c: buf }
    }
}

/// The array-of-structs input and output of a target without AVX: [`Interleaved`] and
/// [`InterleavedOut`] (both pairs of forms are tested on every target).
#[cfg(not(target_feature = "avx"))]
pub(crate) use self::{Interleaved as Aos, InterleavedOut as AosOut};
/// The array-of-structs input and output of a target with AVX: [`Split`] and
/// [`SplitOut`] (both pairs of forms are tested on every target).
#[cfg(target_feature = "avx")]
pub(crate) use self::{Split as Aos, SplitOut as AosOut};

/// A source that is not read (directional lights with a fixed viewer need no positions).
#[derive(Clone, Copy)]
pub(crate) struct Unread;

impl<T: Float> Source<T> for Unread {
    #[inline(always)]
    fn load(&self, _: usize, _: usize) -> Lanes<T> {
        [[T::ZERO; LANES]; 3]
    }
    /// Not finite: nothing is known of positions not read.
    #[inline(always)]
    fn bounds(&self, _: usize, _: usize) -> Bounds<T> {
        Bounds::UNKNOWN
    }
}

impl<T: Float> Input<T> for Unread {
    type Buf = ();
    type Tile<'b> = Unread;
    #[inline(always)]
    fn first(&self, _: usize) -> Self {
        Unread
    }
    #[inline(always)]
    fn buf() {}
    #[inline(always)]
    fn tile(&self, _: usize, _: usize, (): &mut ()) -> Self {
        Unread
    }
}

/// Where a chunk's colours go: a tile's view of an [`Output`].
pub(crate) trait Sink<T: Float> {
    /// Elements `start..start + count` as lane arrays (to add to), zero-padded.
    fn load(&self, start: usize, count: usize) -> Lanes<T>;
    /// Writes the first `count` lanes to `start..start + count`.
    fn store(&mut self, start: usize, count: usize, c: &Lanes<T>);
    /// Hands the tile's colours on, once its lights are done.
    #[inline(always)]
    fn finish(self)
    where
        Self: Sized,
    {
    }
}

/// An entry point's colours: what each tile's chunks write to.
pub(crate) trait Output<T: Float> {
    /// The most pixels a tile may have.
    const TILE: usize = TILE;
    /// The output itself, shortened.
    type First<'b>: Output<T>
    where
        Self: 'b;
    /// The first `len` elements (as [`Input::first`]).
    fn first(&mut self, len: usize) -> Self::First<'_>;
    /// Room for a tile, made once per call and reused by every tile.
    type Buf;
    /// What a tile's chunks write to.
    type Tile<'b>: Sink<T>
    where
        Self: 'b;
    /// An empty [`Output::Buf`].
    fn buf() -> Self::Buf;
    /// The tile of elements `from..to` (`to − from` at most [`Output::TILE`]), written with
    /// the same indices as the whole; its [`Sink::finish`] puts the colours in place.
    fn tile<'b>(&'b mut self, from: usize, to: usize, buf: &'b mut Self::Buf) -> Self::Tile<'b>;
}

impl<T: Float> Sink<T> for crate::batch::Channels<'_, T> {
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        load3(self.r, self.g, self.b, start, count)
    }
    #[inline(always)]
    fn store(&mut self, start: usize, count: usize, c: &Lanes<T>) {
        store3(self.r, self.g, self.b, start, count, c);
    }
}

/// Struct of arrays: its tiles write the slices themselves.
impl<T: Float> Output<T> for crate::batch::Channels<'_, T> {
    type First<'b>
        = crate::batch::Channels<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn first(&mut self, len: usize) -> Self::First<'_> {
        crate::batch::Channels::new(&mut self.r[..len], &mut self.g[..len], &mut self.b[..len])
    }
    type Buf = ();
    type Tile<'b>
        = crate::batch::Channels<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn buf() {}
    #[inline(always)]
    fn tile<'b>(&'b mut self, _: usize, _: usize, (): &'b mut ()) -> Self::Tile<'b> {
        crate::batch::Channels::new(self.r, self.g, self.b)
    }
}

/// Colours as an array of structs, each chunk's lanes written interleaved (see
/// [`Interleaved`]).
#[cfg_attr(not(any(test, not(target_feature = "avx"))), allow(dead_code))]
pub(crate) struct InterleavedOut<'a, T>(pub(crate) &'a mut [Rgb<T>]);

impl<T: Float> Sink<T> for InterleavedOut<'_, T> {
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        let mut a = [[T::ZERO; LANES]; 3];
        if count == LANES {
            if let Some(c) = self.0.get(start..start + LANES) {
                for i in 0..LANES {
                    a[0][i] = c[i].r;
                    a[1][i] = c[i].g;
                    a[2][i] = c[i].b;
                }
            }
        } else {
            for (i, c) in self.0.iter().skip(start).take(count).enumerate() {
                a[0][i] = c.r;
                a[1][i] = c.g;
                a[2][i] = c.b;
            }
        }
        a
    }
    #[inline(always)]
    fn store(&mut self, start: usize, count: usize, c: &Lanes<T>) {
        if count == LANES {
            if let Some(o) = self.0.get_mut(start..start + LANES) {
                for i in 0..LANES {
                    o[i] = Rgb::new(c[0][i], c[1][i], c[2][i]);
                }
            }
        } else {
            for (i, o) in self.0.iter_mut().skip(start).take(count).enumerate() {
                *o = Rgb::new(c[0][i], c[1][i], c[2][i]);
            }
        }
    }
}

impl<T: Float> Output<T> for InterleavedOut<'_, T> {
    type First<'b>
        = InterleavedOut<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn first(&mut self, len: usize) -> Self::First<'_> {
        InterleavedOut(&mut self.0[..len])
    }
    type Buf = ();
    type Tile<'b>
        = InterleavedOut<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn buf() {}
    #[inline(always)]
    fn tile<'b>(&'b mut self, _: usize, _: usize, (): &'b mut ()) -> Self::Tile<'b> {
        InterleavedOut(&mut *self.0)
    }
}

/// Colours as an array of structs, a tile's summed in one array per channel while its lights
/// run, then interleaved into place by [`Sink::finish`] in one loop (see [`Split`]).
#[cfg_attr(not(any(test, target_feature = "avx")), allow(dead_code))]
pub(crate) struct SplitOut<'a, T>(pub(crate) &'a mut [Rgb<T>]);

/// A [`SplitOut`] tile: channel `j` of element `from + i` in `c[j][i]`, for `out`.
#[cfg_attr(not(any(test, target_feature = "avx")), allow(dead_code))]
pub(crate) struct SplitOutTile<'o, T> {
    from: usize,
    c: &'o mut [[T; SPLIT_TILE]; 3],
    out: &'o mut [Rgb<T>],
}

impl<T: Float> Sink<T> for SplitOutTile<'_, T> {
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        let [x, y, z] = &*self.c;
        load3(x, y, z, start - self.from, count)
    }
    #[inline(always)]
    fn store(&mut self, start: usize, count: usize, c: &Lanes<T>) {
        let [r, g, b] = &mut *self.c;
        store3(r, g, b, start - self.from, count, c);
    }
    #[inline(always)]
    fn finish(self) {
        let [r, g, b] = &*self.c;
        for (((o, r), g), b) in self.out.iter_mut().zip(r).zip(g).zip(b) {
            *o = Rgb::new(*r, *g, *b);
        }
    }
}

impl<T: Float> Output<T> for SplitOut<'_, T> {
    const TILE: usize = SPLIT_TILE;
    type First<'b>
        = SplitOut<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn first(&mut self, len: usize) -> Self::First<'_> {
        SplitOut(&mut self.0[..len])
    }
    type Buf = [[T; SPLIT_TILE]; 3];
    type Tile<'b>
        = SplitOutTile<'b, T>
    where
        Self: 'b;
    #[inline(always)]
    fn buf() -> Self::Buf {
        [[T::ZERO; SPLIT_TILE]; 3]
    }
    #[inline(always)]
    fn tile<'b>(&'b mut self, from: usize, to: usize, buf: &'b mut Self::Buf) -> Self::Tile<'b> {
        SplitOutTile {
            from,
            c: buf,
            out: self.0.get_mut(from..to).unwrap_or(&mut []),
        }
    }
}

/// What a pass computes: per light, something prepared once per tile, then a chunk's colours.
pub(crate) trait Kernel<T: Float> {
    /// The light type.
    type Light;
    /// What depends only on the light (and the pass), prepared once per light and tile.
    type Prep;
    /// Whether [`Kernel::prepare`] reads the [`Bounds`] of the tile's positions (computed
    /// once per tile, before its lights, only then).
    const BOUNDS: bool = false;
    /// Prepares light `light` for a tile whose positions span `bounds` (given where
    /// [`Kernel::BOUNDS`] and the tile is of full chunks, else `None`).
    fn prepare(&self, light: &Self::Light, bounds: Option<&Bounds<T>>) -> Self::Prep;
    /// Whether `prep` says every offset of the tile to the light is plain (then the chunks
    /// are given `TILE_PLAIN`; never for a kernel that does not ask for [`Bounds`]).
    #[inline(always)]
    fn tile_plain(&self, _prep: &Self::Prep) -> bool {
        false
    }
    /// Whether [`Kernel::covered`] may say a pixel is not covered (then each chunk's mask is
    /// read, a chunk with no pixel covered is left out, and the others keep the output of
    /// the pixels not covered).
    const MASKED: bool = false;
    /// Which of the `count` pixels from `start` are shaded (every one unless
    /// [`Kernel::MASKED`]).
    #[inline(always)]
    fn covered(&self, _start: usize, _count: usize) -> [bool; LANES] {
        [true; LANES]
    }
    /// Whether the first light adds to the output as the others do (else it overwrites it).
    #[inline(always)]
    fn adds(&self) -> bool {
        false
    }
    /// Light `k`'s chunks of the tile `from..to`, added to `out` ([`light_chunks`] of this
    /// kernel). A kernel that hands each light to another kernel overrides it, so that it
    /// chooses once per light and tile, outside the loop over the chunks.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn light_chunks(
        &self,
        light: &Self::Light,
        prep: &Self::Prep,
        k: usize,
        n: &impl Source<T>,
        p: &impl Source<T>,
        out: &mut impl Sink<T>,
        from: usize,
        to: usize,
        count: usize,
    ) where
        Self: Sized,
    {
        light_chunks(self, self, light, prep, k, n, p, out, from, to, count);
    }
    /// The colours of light `k`'s part for the chunk at `start` (`count` lanes valid), from
    /// its normals `n` and positions `p`, given to `emit` (once); `TILE_PLAIN` where
    /// [`Kernel::tile_plain`] said so. The directional pass calls `emit` in each of its two
    /// branches (colours returned from both were merged through the stack, and an
    /// array-of-structs sink then read them back across two stores); the point pass once,
    /// after its branches (in each, its loop was slower).
    #[allow(clippy::too_many_arguments)]
    fn chunk<const TILE_PLAIN: bool>(
        &self,
        light: &Self::Light,
        prep: &Self::Prep,
        k: usize,
        start: usize,
        count: usize,
        n: &Lanes<T>,
        p: &Lanes<T>,
        emit: impl Emit<T>,
    );
}

/// Runs `kernel` over the first `len` pixels (`len` at most every source's and the sink's
/// length, as every entry point takes the shortest: each is cut to `len` first, which
/// panics otherwise): the sum over `lights` of each light's part, as the scalar sums add them
/// (`saturate(saturate(0 + I₀) + I₁) …`); black with no lights. Full chunks first, tile by
/// tile, then the one padded chunk of the last `len % LANES` pixels.
#[inline(always)]
pub(crate) fn run<T: Float, K: Kernel<T>>(
    kernel: &K,
    lights: &[K::Light],
    n: &impl Input<T>,
    p: &impl Input<T>,
    out: &mut impl Output<T>,
    len: usize,
) {
    run_first(
        kernel,
        lights,
        &n.first(len),
        &p.first(len),
        &mut out.first(len),
        len,
    );
}

/// [`run`] on inputs and output of length `len`.
#[inline(always)]
fn run_first<T: Float, K: Kernel<T>, N: Input<T>, P: Input<T>, O: Output<T>>(
    kernel: &K,
    lights: &[K::Light],
    n: &N,
    p: &P,
    out: &mut O,
    len: usize,
) {
    let mut bufs = (N::buf(), P::buf(), O::buf());
    let step = TILE.min(N::TILE).min(P::TILE).min(O::TILE);
    let full = len - len % LANES;
    let mut tile = 0;
    while tile < full {
        let end = full.min(tile + step);
        span(kernel, lights, n, p, out, &mut bufs, tile, end, LANES);
        tile = end;
    }
    if full < len {
        span(kernel, lights, n, p, out, &mut bufs, full, len, len - full);
    }
}

/// The pixels `from..to` (one tile) in chunks of `count` (`LANES`, or the tail's length once).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn span<T: Float, K: Kernel<T>, N: Input<T>, P: Input<T>, O: Output<T>>(
    kernel: &K,
    lights: &[K::Light],
    n: &N,
    p: &P,
    out: &mut O,
    bufs: &mut (N::Buf, P::Buf, O::Buf),
    from: usize,
    to: usize,
    count: usize,
) {
    let (nb, pb, ob) = bufs;
    let (n, p, mut out) = (
        &n.tile(from, to, nb),
        &p.tile(from, to, pb),
        out.tile(from, to, ob),
    );
    lit_span(kernel, lights, n, p, &mut out, from, to, count);
    out.finish();
}

/// [`span`] on the tile's views of its inputs and output.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn lit_span<T: Float, K: Kernel<T>>(
    kernel: &K,
    lights: &[K::Light],
    n: &impl Source<T>,
    p: &impl Source<T>,
    out: &mut impl Sink<T>,
    from: usize,
    to: usize,
    count: usize,
) {
    if lights.is_empty() && !kernel.adds() {
        let mut start = from;
        while start < to {
            if K::MASKED {
                let cover = kernel.covered(start, count);
                let emit = Accumulate {
                    out: &mut *out,
                    k: 0,
                    start,
                    count,
                    adds: false,
                    cover: Some(cover),
                };
                emit.emit(&[[T::ZERO; LANES]; 3]);
            } else {
                out.store(start, count, &[[T::ZERO; LANES]; 3]);
            }
            start += count;
        }
    }
    let bounds = if K::BOUNDS && lights.len() >= BOUNDS_FROM && count == LANES && from < to {
        Some(p.bounds(from, to))
    } else {
        None
    };
    for (k, light) in lights.iter().enumerate() {
        let prep = kernel.prepare(light, bounds.as_ref());
        kernel.light_chunks(light, &prep, k, n, p, out, from, to, count);
    }
}

/// Light `k`'s chunks of the tile `from..to` by `kernel`, added to `out` (see [`span`]) as
/// `frame` says: its coverage ([`Kernel::covered`]) and whether it [`Kernel::adds`]
/// (`frame` is `kernel` itself, or the kernel that handed it the light).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn light_chunks<T: Float, F: Kernel<T>, K: Kernel<T>>(
    frame: &F,
    kernel: &K,
    light: &K::Light,
    prep: &K::Prep,
    k: usize,
    n: &impl Source<T>,
    p: &impl Source<T>,
    out: &mut impl Sink<T>,
    from: usize,
    to: usize,
    count: usize,
) {
    // Two loops, so that the one for a tile known plain has no test of it per chunk.
    if kernel.tile_plain(prep) {
        chunks::<T, F, K, true>(frame, kernel, light, prep, k, n, p, out, from, to, count);
    } else {
        chunks::<T, F, K, false>(frame, kernel, light, prep, k, n, p, out, from, to, count);
    }
}

/// Light `k`'s chunks from `from` to `to`, added to `out` (see [`light_chunks`]).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn chunks<T: Float, F: Kernel<T>, K: Kernel<T>, const TILE_PLAIN: bool>(
    frame: &F,
    kernel: &K,
    light: &K::Light,
    prep: &K::Prep,
    k: usize,
    n: &impl Source<T>,
    p: &impl Source<T>,
    out: &mut impl Sink<T>,
    from: usize,
    to: usize,
    count: usize,
) {
    let mut start = from;
    while start < to {
        let cover = if F::MASKED {
            let cover = frame.covered(start, count);
            if !cover.contains(&true) {
                start += count;
                continue;
            }
            Some(cover)
        } else {
            None
        };
        let (n, p) = (&n.load(start, count), &p.load(start, count));
        let emit = Accumulate {
            out: &mut *out,
            k,
            start,
            count,
            adds: frame.adds(),
            cover,
        };
        kernel.chunk::<TILE_PLAIN>(light, prep, k, start, count, n, p, emit);
        start += count;
    }
}

/// Where a kernel's chunk of colours goes (see [`Kernel::chunk`]).
pub(crate) trait Emit<T> {
    /// Takes the chunk's colours.
    fn emit(self, c: &Lanes<T>);
}

/// Light `k`'s colours for the chunk at `start` added to `out`: the first light writes
/// `saturate(0 + I₀)` (unless `adds`: then it adds too), the others add, as the scalar fold
/// does; with a `cover`, the pixels not covered keep what `out` had.
struct Accumulate<'o, O> {
    out: &'o mut O,
    k: usize,
    start: usize,
    count: usize,
    adds: bool,
    cover: Option<[bool; LANES]>,
}

impl<T: Float, O: Sink<T>> Emit<T> for Accumulate<'_, O> {
    #[inline(always)]
    fn emit(self, c: &Lanes<T>) {
        let first = self.k == 0 && !self.adds;
        let old = if first && self.cover.is_none() {
            [[T::ZERO; LANES]; 3]
        } else {
            self.out.load(self.start, self.count)
        };
        let acc = if first { [[T::ZERO; LANES]; 3] } else { old };
        let mut sum = [[T::ZERO; LANES]; 3];
        for ch in 0..3 {
            for i in 0..LANES {
                sum[ch][i] = saturate_channel(acc[ch][i] + c[ch][i]);
            }
        }
        if let Some(cover) = self.cover {
            for ch in 0..3 {
                for i in 0..LANES {
                    sum[ch][i] = if cover[i] { sum[ch][i] } else { old[ch][i] };
                }
            }
        }
        self.out.store(self.start, self.count, &sum);
    }
}

/// A chunk's lane `i` of three lane arrays as a vector.
#[inline(always)]
pub(crate) fn lane<T: Float>(a: &Lanes<T>, i: usize) -> Vec3<T> {
    Vec3::new(a[0][i], a[1][i], a[2][i])
}

/// Writes `u` into lane `i` of three lane arrays (the inverse of [`lane`]).
#[inline(always)]
pub(crate) fn set_vec<T: Float>(a: &mut Lanes<T>, i: usize, u: Vec3<T>) {
    a[0][i] = u.x;
    a[1][i] = u.y;
    a[2][i] = u.z;
}

/// The lane arrays of colours `c(i)` in lanes `i = 0 … LANES − 1`.
#[inline(always)]
pub(crate) fn colours<T: Float>(c: impl Fn(usize) -> Rgb<T>) -> Lanes<T> {
    let mut a = [[T::ZERO; LANES]; 3];
    for i in 0..LANES {
        set_lane(&mut a, i, c(i));
    }
    a
}

/// Writes `c` into lane `i` of three lane arrays.
#[inline(always)]
pub(crate) fn set_lane<T: Float>(a: &mut Lanes<T>, i: usize, c: Rgb<T>) {
    a[0][i] = c.r;
    a[1][i] = c.g;
    a[2][i] = c.b;
}
