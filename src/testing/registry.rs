//! The crate's axes, each listed once: precision tiers, diffuse terms, specular lobes, their
//! compositions, light kinds and the public shading functions.
//!
//! Tests, fuzz targets, benches, examples, the firmware and the wasm harness iterate these
//! lists instead of naming items by hand, and a coverage test (`tests/coverage.rs`) fails when a
//! public tier, term, lobe or function is missing from them. Per-item facts are consts of the
//! item ([`Pow::FACTS`]), so no test compares names.
//!
//! Two forms of each list: a visitor, for code generic over the item's type
//! ([`for_each_tier`], [`for_each_composition`]); and a slice of values with function pointers,
//! for code that picks items at run time ([`TIERS`], [`functions`]).
//!
//! ```
//! use phong::precision::Pow;
//! use phong::registry::{self, TierVisitor};
//!
//! struct ZeroGivesZero;
//! impl TierVisitor for ZeroGivesZero {
//!     fn visit<P: Pow>(&mut self) {
//!         let a = phong::Exponent::new(0.0f32).unwrap();
//!         assert_eq!(P::pow(0.0, a), 0.0, "{}", P::NAME);
//!     }
//! }
//! registry::for_each_tier(&mut ZeroGivesZero);
//! assert!(registry::TIERS.iter().all(|t| (t.pow_f32)(0.0, Default::default()) == 0.0));
//! ```

use crate::math::Float;
use crate::precision::{
    Exact, Facts, Faithful, Fast, Integer, NearMirror, Pow, SchlickPow, SphericalGaussian,
};
use crate::{
    BlinnPhong, Clamped, Diffuse, Exponent, Intensity, Light, Material, NoDiffuse, NoSpecular,
    Phong, Reflectance, Rgb, Specular, TwoSided, Vec3,
};

/// The exponent of the registered [`Integer`] tier.
pub const INTEGER_N: u32 = 8;

/// The one list of precision tiers: `$m!(Type, Type, …)`, in table order.
macro_rules! tiers {
    ($m:ident) => {
        $m!(
            Faithful,
            Exact,
            Fast,
            Integer<INTEGER_N>,
            SphericalGaussian,
            SchlickPow,
            NearMirror<Faithful>,
            NearMirror<Exact>,
            NearMirror<Fast>
        )
    };
}

/// The one list of diffuse terms.
macro_rules! diffuse_terms {
    ($m:ident) => {
        $m!(NoDiffuse);
        $m!(Clamped);
        $m!(TwoSided);
    };
}

/// Code run once per registered precision tier, by type.
pub trait TierVisitor {
    /// Called once for each tier `P`.
    fn visit<P: Pow>(&mut self);
}

/// Code run once per registered diffuse term, by type.
pub trait DiffuseVisitor {
    /// Called once for each diffuse term `D`.
    fn visit<D: Diffuse>(&mut self);
}

/// Code run once per registered specular lobe (each lobe at each tier, and
/// [`NoSpecular`]), by type.
pub trait SpecularVisitor {
    /// Called once for each specular choice `S`.
    fn visit<S: Specular>(&mut self);
}

/// Code run once per registered composition `Shader<D, S>`, by type.
pub trait CompositionVisitor {
    /// Called once for each diffuse term `D` and specular choice `S`.
    fn visit<D: Diffuse, S: Specular>(&mut self);
}

/// Visits every registered precision tier.
pub fn for_each_tier<V: TierVisitor>(v: &mut V) {
    macro_rules! visit {
        ($($p:ty),*) => {
            $(v.visit::<$p>();)*
        };
    }
    tiers!(visit);
}

/// Visits every registered diffuse term.
pub fn for_each_diffuse<V: DiffuseVisitor>(v: &mut V) {
    macro_rules! visit {
        ($d:ty) => {
            v.visit::<$d>();
        };
    }
    diffuse_terms!(visit);
}

/// The one list of specular lobes (each generic over its tier): `$m!(Lobe, Lobe, …)`.
macro_rules! lobes {
    ($m:ident) => {
        $m!(Phong, BlinnPhong)
    };
}

/// The number of registered lobes (each at every tier; [`NoSpecular`] not counted): the length
/// of the list [`for_each_specular`] reads, so no count elsewhere is kept by hand.
pub const LOBES: usize = {
    macro_rules! count {
        ($($l:ident),*) => { [$(stringify!($l)),*].len() };
    }
    lobes!(count)
};

/// Visits every specular choice: [`NoSpecular`], then [`Phong<P>`] and [`BlinnPhong<P>`] for
/// every registered tier `P`. The lobes are listed here, once (`lobes!`): a new lobe is one
/// more name.
pub fn for_each_specular<V: SpecularVisitor>(v: &mut V) {
    struct Lobes<'a, V>(&'a mut V);
    impl<V: SpecularVisitor> TierVisitor for Lobes<'_, V> {
        fn visit<P: Pow>(&mut self) {
            macro_rules! visit {
                ($($l:ident),*) => {
                    $(self.0.visit::<$l<P>>();)*
                };
            }
            lobes!(visit);
        }
    }
    v.visit::<NoSpecular>();
    for_each_tier(&mut Lobes(v));
}

/// Visits every composition `Shader<D, S>`: each diffuse term with each specular choice
/// (3 × (1 + [`LOBES`] × the number of tiers)).
pub fn for_each_composition<V: CompositionVisitor>(v: &mut V) {
    struct WithDiffuse<'a, V, D>(&'a mut V, core::marker::PhantomData<D>);
    impl<V: CompositionVisitor, D: Diffuse> SpecularVisitor for WithDiffuse<'_, V, D> {
        fn visit<S: Specular>(&mut self) {
            self.0.visit::<D, S>();
        }
    }
    struct Outer<'a, V>(&'a mut V);
    impl<V: CompositionVisitor> DiffuseVisitor for Outer<'_, V> {
        fn visit<D: Diffuse>(&mut self) {
            for_each_specular(&mut WithDiffuse::<V, D>(self.0, core::marker::PhantomData));
        }
    }
    for_each_diffuse(&mut Outer(v));
}

/// The number of registered compositions.
#[must_use]
pub fn composition_count() -> usize {
    struct Count(usize);
    impl CompositionVisitor for Count {
        fn visit<D: Diffuse, S: Specular>(&mut self) {
            self.0 += 1;
        }
    }
    let mut c = Count(0);
    for_each_composition(&mut c);
    c.0
}

/// One precision tier as a value: its name, facts and kernels for both float types.
#[derive(Debug, Clone, Copy)]
pub struct Tier {
    /// [`Pow::NAME`].
    pub name: &'static str,
    /// The Rust type, as `core::any::type_name` gives it.
    pub type_name: fn() -> &'static str,
    /// [`Pow::FACTS`].
    pub facts: Facts,
    /// [`Pow::NEAR_MIRROR`].
    pub near_mirror: bool,
    /// [`Pow::pow`] for `f32`.
    pub pow_f32: fn(f32, Exponent<f32>) -> f32,
    /// [`Pow::pow`] for `f64`.
    pub pow_f64: fn(f64, Exponent<f64>) -> f64,
    /// [`Pow::pow_one_minus`] for `f32`.
    pub pow_one_minus_f32: fn(f32, Exponent<f32>) -> f32,
    /// [`Pow::pow_one_minus`] for `f64`.
    pub pow_one_minus_f64: fn(f64, Exponent<f64>) -> f64,
    /// [`Pow::effective_exponent`].
    pub effective_exponent: fn(f64) -> f64,
    /// [`Pow::bound`] for `f32`.
    pub bound_f32: fn(f64) -> crate::precision::Bound,
    /// [`Pow::bound`] for `f64`.
    pub bound_f64: fn(f64) -> crate::precision::Bound,
}

impl Tier {
    /// The entry for tier `P`.
    #[must_use]
    pub const fn of<P: Pow>() -> Self {
        Self {
            name: P::NAME,
            type_name: core::any::type_name::<P>,
            facts: P::FACTS,
            near_mirror: P::NEAR_MIRROR,
            pow_f32: P::pow::<f32>,
            pow_f64: P::pow::<f64>,
            pow_one_minus_f32: P::pow_one_minus::<f32>,
            pow_one_minus_f64: P::pow_one_minus::<f64>,
            effective_exponent: P::effective_exponent,
            bound_f32: P::bound::<f32>,
            bound_f64: P::bound::<f64>,
        }
    }
}

/// Every registered precision tier as a value, in the order [`for_each_tier`] visits them.
pub const TIERS: &[Tier] = &{
    macro_rules! list {
        ($($p:ty),*) => { [$(Tier::of::<$p>()),*] };
    }
    tiers!(list)
};

/// The signature of a public shading function, with the function for one float type.
#[derive(Debug, Clone, Copy)]
#[allow(clippy::type_complexity)]
pub enum Shape<T> {
    /// `(a, b) → direction`: [`reflect`](crate::reflect), [`halfway`](crate::halfway), …
    Direction(fn(Vec3<T>, Vec3<T>) -> Vec3<T>),
    /// `(n, l) → cosine factor in [0, 1]`: [`lambert`](crate::lambert), …
    Cosine(fn(Vec3<T>, Vec3<T>) -> T),
    /// `(n, l, v, α) → lobe in [0, 1]`, or a BRDF value (non-negative, finite).
    Lobe(fn(Vec3<T>, Vec3<T>, Vec3<T>, Exponent<T>) -> T),
    /// `(n, h, α) → lobe in [0, 1]`.
    HalfwayLobe(fn(Vec3<T>, Vec3<T>, Exponent<T>) -> T),
    /// `(R, L) → colour`: [`ambient`](crate::ambient).
    Term(fn(Reflectance<T>, Intensity<T>) -> Rgb<T>),
    /// `(Rd, Ld, n, l) → colour`: [`diffuse`](crate::diffuse), …
    DiffuseTerm(fn(Reflectance<T>, Intensity<T>, Vec3<T>, Vec3<T>) -> Rgb<T>),
    /// `(Rs, Ls, α, n, l, v) → colour`: [`phong_specular`](crate::phong_specular).
    SpecularTerm(
        fn(Reflectance<T>, Intensity<T>, Exponent<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    ),
    /// `(Rs, Ls, α, n, h) → colour`: [`blinn_phong_specular`](crate::blinn_phong_specular).
    HalfwaySpecularTerm(fn(Reflectance<T>, Intensity<T>, Exponent<T>, Vec3<T>, Vec3<T>) -> Rgb<T>),
    /// `(material, light, n, l, v) → colour`: [`phong()`](crate::phong()), …
    Model(fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>),
    /// `α → α'`: the exponent conversions.
    ExponentMap(fn(Exponent<T>) -> Exponent<T>),
    /// `α → factor`: the normalisation factors (non-negative, finite).
    Factor(fn(Exponent<T>) -> T),
    /// `R → colour`: [`normalized::lambert_brdf`](crate::normalized::lambert_brdf).
    Brdf(fn(Reflectance<T>) -> Rgb<T>),
    /// `() → constant`: [`normalized::lambert_normalization`](crate::normalized::lambert_normalization).
    Constant(fn() -> T),
}

/// A public shading function: its path below the crate root and its signature.
#[derive(Debug, Clone, Copy)]
pub struct Function<T> {
    /// The path below the crate root, e.g. `"phong_lobe"` or `"normalized::phong_brdf"`.
    pub name: &'static str,
    /// The function, by signature.
    pub shape: Shape<T>,
}

/// Every public shading function, once (the coverage test checks the crate root's and
/// [`normalized`](crate::normalized)'s functions against it).
#[must_use]
pub fn functions<T: Float>() -> impl ExactSizeIterator<Item = Function<T>> + Clone {
    use crate::normalized as nz;
    use Shape::*;
    let f = |name, shape| Function { name, shape };
    [
        f("reflect", Direction(crate::reflect::<T>)),
        f("reflect_incident", Direction(crate::reflect_incident::<T>)),
        f("halfway", Direction(crate::halfway::<T>)),
        f("lambert", Cosine(crate::lambert::<T>)),
        f("lambert_two_sided", Cosine(crate::lambert_two_sided::<T>)),
        f("phong_lobe", Lobe(crate::phong_lobe::<T>)),
        f(
            "blinn_phong_lobe",
            HalfwayLobe(crate::blinn_phong_lobe::<T>),
        ),
        f("ambient", Term(crate::ambient::<T>)),
        f("diffuse", DiffuseTerm(crate::diffuse::<T>)),
        f(
            "diffuse_two_sided",
            DiffuseTerm(crate::diffuse_two_sided::<T>),
        ),
        f("phong_specular", SpecularTerm(crate::phong_specular::<T>)),
        f(
            "blinn_phong_specular",
            HalfwaySpecularTerm(crate::blinn_phong_specular::<T>),
        ),
        f("phong", Model(crate::phong::<T>)),
        f("blinn_phong", Model(crate::blinn_phong::<T>)),
        f(
            "phong_to_blinn_phong",
            ExponentMap(crate::phong_to_blinn_phong::<T>),
        ),
        f(
            "blinn_phong_to_phong",
            ExponentMap(crate::blinn_phong_to_phong::<T>),
        ),
        f(
            "normalized::lambert_normalization",
            Constant(nz::lambert_normalization::<T>),
        ),
        f("normalized::lambert_brdf", Brdf(nz::lambert_brdf::<T>)),
        f(
            "normalized::phong_normalization",
            Factor(nz::phong_normalization::<T>),
        ),
        f(
            "normalized::blinn_phong_normalization",
            Factor(nz::blinn_phong_normalization::<T>),
        ),
        f(
            "normalized::blinn_phong_normalization_approx",
            Factor(nz::blinn_phong_normalization_approx::<T>),
        ),
        f("normalized::phong_brdf", Lobe(nz::phong_brdf::<T>)),
        f(
            "normalized::blinn_phong_brdf",
            Lobe(nz::blinn_phong_brdf::<T>),
        ),
    ]
    .into_iter()
}

/// A light kind: how a shader sums a slice of such lights at a surface point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightKind {
    /// [`DirectionalLight`](crate::DirectionalLight): the same `l` everywhere, prepared once per light
    /// ([`Shader::shade_directional`](crate::Shader::shade_directional)).
    Directional,
    /// [`PointLight`](crate::PointLight): `l` per surface point
    /// ([`Shader::shade_point`](crate::Shader::shade_point)).
    Point,
}

/// Every light kind, once.
pub const LIGHT_KINDS: &[LightKind] = &[LightKind::Directional, LightKind::Point];

/// Every variant of [`SceneLight`](crate::SceneLight), once, in declaration order (its
/// [`SceneLight::name`](crate::SceneLight::name)): the light kinds the one-call shading
/// ([`Shader::shade_lights`](crate::Shader::shade_lights)) takes in one slice, each through
/// its own [`LightSource::incident`](crate::LightSource::incident). The coverage test checks
/// the enum against it, and the one-call tests shade one light of each.
pub const SCENE_LIGHTS: &[&str] = &[
    "Ambient",
    "Directional",
    "Point",
    "PointInverseSquare",
    "PointGl",
    "Spot",
    "SpotInverseSquare",
    "SpotGl",
];

/// How a batch entry point lays out its per-pixel data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// `&[Vec3<T>]` in, `&mut [Rgb<T>]` out.
    ArrayOfStructs,
    /// [`Components`](crate::batch::Components) in, [`Channels`](crate::batch::Channels) out.
    StructOfArrays,
    /// A [`GBuffer`](crate::batch::GBuffer) in (per-pixel positions, normals, optional
    /// material channels and shadow planes), [`Channels`](crate::batch::Channels) out.
    GBuffer,
}

/// A batch entry point of [`Shader`](crate::Shader): every one is bit-equal to the scalar sum
/// of its light kind per pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BatchForm {
    /// The method's name, e.g. `"shade_point_soa"`.
    pub name: &'static str,
    /// The light kind it sums.
    pub kind: LightKind,
    /// Its layout.
    pub layout: Layout,
    /// Whether it takes a shadow factor per light and pixel.
    pub visibility: bool,
}

/// Every batch entry point, once (the coverage test checks the `pub fn shade_…` methods of the
/// batch modules against it).
pub const BATCH_FORMS: &[BatchForm] = {
    use Layout::*;
    use LightKind::*;
    const fn f(name: &'static str, kind: LightKind, layout: Layout, visibility: bool) -> BatchForm {
        BatchForm {
            name,
            kind,
            layout,
            visibility,
        }
    }
    &[
        f(
            "shade_directional_slice",
            Directional,
            ArrayOfStructs,
            false,
        ),
        f("shade_directional_soa", Directional, StructOfArrays, false),
        f("shade_point_slice", Point, ArrayOfStructs, false),
        f("shade_point_soa", Point, StructOfArrays, false),
        f(
            "shade_directional_visible_slice",
            Directional,
            ArrayOfStructs,
            true,
        ),
        f("shade_point_visible_slice", Point, ArrayOfStructs, true),
        f("shade_directional_gbuffer", Directional, GBuffer, true),
        f("shade_point_gbuffer", Point, GBuffer, true),
    ]
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_two_forms_of_the_tier_list_agree() {
        struct Names(usize);
        impl TierVisitor for Names {
            fn visit<P: Pow>(&mut self) {
                assert_eq!((TIERS[self.0].type_name)(), core::any::type_name::<P>());
                self.0 += 1;
            }
        }
        let mut n = Names(0);
        for_each_tier(&mut n);
        assert_eq!(n.0, TIERS.len());
    }

    #[test]
    fn a_tier_ignores_the_exponent_exactly_when_its_facts_say_so() {
        for t in TIERS {
            for alpha in [0.0, 0.5, 3.0, 100.0, 1e6] {
                let same = (t.effective_exponent)(alpha) == alpha;
                assert!(same || !t.facts.uses_exponent, "{}", (t.type_name)());
            }
            let ignores =
                [0.5, 3.0].map(t.effective_exponent) == [3.0, 0.5].map(t.effective_exponent);
            assert_eq!(ignores, !t.facts.uses_exponent, "{}", (t.type_name)());
        }
    }

    #[test]
    fn every_composition_once() {
        assert_eq!(composition_count(), 3 * (1 + LOBES * TIERS.len()));
    }
}
