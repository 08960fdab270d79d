//! The JavaScript classes: thin wasm-bindgen wrappers over [`crate::engine`].
//!
//! Every refusal becomes a thrown JavaScript `Error` whose message is the crate's `Display`
//! message (or, for wrong shapes and unknown names, [`Failure::Input`]'s).

use crate::engine::{self, triple, Failure, Lights as LightSet, Model, Setup, Tier};
use core::cell::RefCell;
use phong::{Rgb, Vec3};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

fn js(e: Failure) -> JsError {
    JsError::new(&e.to_string())
}

fn rgb(what: &str, xs: &[f32]) -> Result<[f32; 3], JsError> {
    triple(what, xs).map_err(js)
}

#[wasm_bindgen(typescript_custom_section)]
const MODEL_TS: &str = engine::MODEL_TS;

#[wasm_bindgen(typescript_custom_section)]
const TIER_TS: &str = engine::TIER_TS;

#[wasm_bindgen(typescript_custom_section)]
const FALLOFF_TS: &str = engine::FALLOFF_TS;

/// A validated material: ambient, diffuse and specular reflectances `Ra`, `Rd`, `Rs` (each
/// `[r, g, b]` in `[0, 1]`) and the specular exponent `α` (finite, `≥ 0`).
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct Material {
    inner: phong::Material<f32>,
}

#[wasm_bindgen]
impl Material {
    /// Checks and builds a material. Throws an `Error` with the crate's message for a
    /// reflectance outside `[0, 1]` or NaN, a negative or non-finite exponent, or an array that
    /// is not three numbers.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] ambient: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] diffuse: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] specular: &[f32],
        exponent: f32,
    ) -> Result<Material, JsError> {
        let inner = phong::Material::new(
            rgb("ambient reflectance", ambient)?,
            rgb("diffuse reflectance", diffuse)?,
            rgb("specular reflectance", specular)?,
            exponent,
        )
        .map_err(|e| js(e.into()))?;
        Ok(Self { inner })
    }

    /// The same material with another exponent (throws for a negative or non-finite one).
    #[wasm_bindgen(js_name = withExponent)]
    pub fn with_exponent(&self, exponent: f32) -> Result<Material, JsError> {
        let exponent = phong::Exponent::new(exponent).map_err(|e| js(e.into()))?;
        Ok(Self {
            inner: phong::Material {
                lobe: exponent,
                ..self.inner
            },
        })
    }

    /// `α`.
    #[wasm_bindgen(getter)]
    pub fn exponent(&self) -> f32 {
        self.inner.lobe.get()
    }

    /// `Ra` as `[r, g, b]`.
    #[wasm_bindgen(getter)]
    pub fn ambient(&self) -> Vec<f32> {
        self.inner.ambient.rgb().to_array().to_vec()
    }

    /// `Rd` as `[r, g, b]`.
    #[wasm_bindgen(getter)]
    pub fn diffuse(&self) -> Vec<f32> {
        self.inner.diffuse.rgb().to_array().to_vec()
    }

    /// `Rs` as `[r, g, b]`.
    #[wasm_bindgen(getter)]
    pub fn specular(&self) -> Vec<f32> {
        self.inner.specular.rgb().to_array().to_vec()
    }
}

fn light(ambient: &[f32], diffuse: &[f32], specular: &[f32]) -> Result<phong::Light<f32>, JsError> {
    phong::Light::new(
        rgb("ambient intensity", ambient)?,
        rgb("diffuse intensity", diffuse)?,
        rgb("specular intensity", specular)?,
    )
    .map_err(|e| js(e.into()))
}

/// A directional light: intensities `La`, `Ld`, `Ls` (each `[r, g, b]`, finite, `≥ 0`) and the
/// direction towards the light, the same at every surface point.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct DirectionalLight {
    inner: phong::DirectionalLight<f32>,
}

#[wasm_bindgen]
impl DirectionalLight {
    /// Checks and builds the light; `towardsLight` is any finite non-zero vector (normalised
    /// here). Throws an `Error` with the crate's message otherwise.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] ambient: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] diffuse: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] specular: &[f32],
        #[wasm_bindgen(js_name = towardsLight, unchecked_param_type = "ArrayLike<number>")]
        towards_light: &[f32],
    ) -> Result<DirectionalLight, JsError> {
        let l = rgb("direction", towards_light)?;
        let inner = phong::DirectionalLight::new(light(ambient, diffuse, specular)?, l)
            .map_err(|e| js(e.into()))?;
        Ok(Self { inner })
    }

    /// The unit direction towards the light, `[x, y, z]`.
    #[wasm_bindgen(getter)]
    pub fn direction(&self) -> Vec<f32> {
        self.inner.l().to_array().to_vec()
    }
}

#[wasm_bindgen]
extern "C" {
    /// A point light's falloff as JavaScript passes it: `"none"`, `"inverse-square"` or
    /// `{ constant, linear, quadratic }` (the TypeScript type `Falloff`).
    #[wasm_bindgen(typescript_type = "Falloff")]
    pub type FalloffArg;

    #[wasm_bindgen(method, getter, structural)]
    fn constant(this: &FalloffArg) -> JsValue;
    #[wasm_bindgen(method, getter, structural)]
    fn linear(this: &FalloffArg) -> JsValue;
    #[wasm_bindgen(method, getter, structural)]
    fn quadratic(this: &FalloffArg) -> JsValue;
}

/// The engine's falloff of a JavaScript value: absent (`undefined`, `null`) is none.
fn read_falloff(f: Option<FalloffArg>) -> Result<engine::Falloff, JsError> {
    let Some(f) = f else {
        return Ok(engine::Falloff::None);
    };
    if let Some(name) = f.as_string() {
        return engine::Falloff::parse(&name).map_err(js);
    }
    let number = |v: JsValue| v.as_f64().map(|x| x as f32);
    match (
        number(f.constant()),
        number(f.linear()),
        number(f.quadratic()),
    ) {
        (Some(c), Some(l), Some(q)) => engine::Falloff::gl(c, l, q).map_err(js),
        _ => Err(js(Failure::Input(engine::FALLOFF_SHAPE.into()))),
    }
}

/// A point light: intensities `La`, `Ld`, `Ls`, its position and its falloff; the direction to
/// it (and the distance, with a falloff) is computed at each surface point.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct PointLight {
    inner: engine::PointLight,
}

#[wasm_bindgen]
impl PointLight {
    /// Checks and builds the light (finite position). `falloff` is optional, none by default:
    /// `"inverse-square"` for `1/d²`, or `{ constant, linear, quadratic }` for OpenGL's
    /// `1/(constant + linear·d + quadratic·d²)` (each finite and `≥ 0`). Throws an `Error`
    /// with the crate's message for an invalid value, and for a falloff of another shape.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] ambient: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] diffuse: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] specular: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] position: &[f32],
        falloff: Option<FalloffArg>,
    ) -> Result<PointLight, JsError> {
        let inner = engine::PointLight::new(
            rgb("ambient intensity", ambient)?,
            rgb("diffuse intensity", diffuse)?,
            rgb("specular intensity", specular)?,
            rgb("position", position)?,
            read_falloff(falloff)?,
        )
        .map_err(js)?;
        Ok(Self { inner })
    }

    /// The light's position, `[x, y, z]`.
    #[wasm_bindgen(getter)]
    pub fn position(&self) -> Vec<f32> {
        self.inner.point.position().to_array().to_vec()
    }

    /// The kind of the light's falloff: `"none"`, `"inverse-square"` or `"gl"`.
    #[wasm_bindgen(getter, unchecked_return_type = "FalloffKind")]
    pub fn falloff(&self) -> String {
        self.inner.falloff.name().into()
    }

    /// `[constant, linear, quadratic]` of a `gl` falloff (as stored, `f32`); `undefined` for
    /// the other kinds.
    #[wasm_bindgen(getter, js_name = falloffCoefficients)]
    pub fn falloff_coefficients(&self) -> Option<Vec<f32>> {
        self.inner.falloff.coefficients().map(|c| c.to_vec())
    }

    /// The falloff's factor at distance `distance` from the light (rounded to `f32`): 1
    /// without falloff; otherwise in `[0, 3.4028235e38]`, NaN giving 0 and a zero denominator
    /// (the light's own position) the largest `f32`. Diffuse and specular light are multiplied
    /// by it.
    #[wasm_bindgen(js_name = falloffAt)]
    pub fn falloff_at(&self, distance: f32) -> f32 {
        self.inner.falloff.factor(distance)
    }
}

/// A set of lights whose intensities add (ambient parts included). Adding a light copies it.
#[wasm_bindgen]
#[derive(Default)]
pub struct Lights {
    inner: LightSet,
}

#[wasm_bindgen]
impl Lights {
    /// An empty set (shading with it gives black).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Lights {
        Self::default()
    }

    /// Adds a copy of a directional light.
    #[wasm_bindgen(js_name = addDirectional)]
    pub fn add_directional(&mut self, light: &DirectionalLight) {
        self.inner.directional.push(light.inner);
    }

    /// Adds a copy of a point light.
    #[wasm_bindgen(js_name = addPoint)]
    pub fn add_point(&mut self, light: &PointLight) {
        self.inner.point.push(light.inner);
    }

    /// The number of lights.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> usize {
        self.inner.directional.len() + self.inner.point.len()
    }
}

/// A shading model: the specular lobe (`"phong"`, `"blinn-phong"`) at a precision tier, with
/// clamped Lambert diffuse and ambient: `I = Σ (Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·lobe^α)`.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct Shader {
    setup: Setup,
}

#[wasm_bindgen]
impl Shader {
    /// Throws an `Error` listing the names for an unknown model or tier.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Model")] model: &str,
        #[wasm_bindgen(unchecked_param_type = "Tier")] tier: &str,
    ) -> Result<Shader, JsError> {
        Ok(Self {
            setup: Setup {
                model: Model::parse(model).map_err(js)?,
                tier: Tier::parse(tier).map_err(js)?,
            },
        })
    }

    /// Every model name.
    #[wasm_bindgen(unchecked_return_type = "Model[]")]
    pub fn models() -> Vec<String> {
        Model::ALL.iter().map(|m| m.name().into()).collect()
    }

    /// Every tier name.
    #[wasm_bindgen(unchecked_return_type = "Tier[]")]
    pub fn tiers() -> Vec<String> {
        Tier::ALL.iter().map(|t| t.name().into()).collect()
    }

    /// The model's name.
    #[wasm_bindgen(getter, unchecked_return_type = "Model")]
    pub fn model(&self) -> String {
        self.setup.model.name().into()
    }

    /// The tier's name.
    #[wasm_bindgen(getter, unchecked_return_type = "Tier")]
    pub fn tier(&self) -> String {
        self.setup.tier.name().into()
    }

    /// Whether the tier reads the material's exponent: `false` for the `integer-N` tiers,
    /// which raise the cosine to the power `N` whatever the material's exponent is.
    #[wasm_bindgen(getter, js_name = usesExponent)]
    pub fn uses_exponent(&self) -> bool {
        self.setup.tier.uses_exponent()
    }

    /// The colour `[r, g, b]` at one surface point with unit normal `normal`, seen from the
    /// direction `view` (normalised here; throws for a zero or non-finite one). `position` is
    /// needed only with point lights (throws without it). The normal is not normalised: pass a
    /// unit vector.
    #[wasm_bindgen(js_name = shadePixel)]
    pub fn shade_pixel(
        &self,
        material: &Material,
        lights: &Lights,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] normal: &[f32],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] view: &[f32],
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number>")] position: Option<
            Box<[f32]>,
        >,
    ) -> Result<Vec<f32>, JsError> {
        let n = Vec3::from(rgb("normal", normal)?);
        let v = engine::view(rgb("view", view)?).map_err(js)?;
        let p = match position {
            Some(p) => Some(Vec3::from(rgb("position", &p)?)),
            None => None,
        };
        let c = self
            .setup
            .shade_pixel(&material.inner, &lights.inner, v, n, p)
            .map_err(js)?;
        Ok(c.to_array().to_vec())
    }

    /// The colours of a whole buffer, as a new `Float32Array` of `r, g, b` per pixel:
    /// `normals` holds unit normals `x, y, z` per pixel, `positions` (needed only with point
    /// lights) the surface points in the same layout. Bit-equal to `shadePixel` per pixel.
    /// Throws for wrong lengths or a bad `view`.
    pub fn shade(
        &self,
        material: &Material,
        lights: &Lights,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] view: &[f32],
        normals: &[f32],
        positions: Option<Box<[f32]>>,
    ) -> Result<Vec<f32>, JsError> {
        let mut out = vec![0.0; normals.len()];
        self.shade_into(material, lights, view, normals, positions, &mut out)?;
        Ok(out)
    }

    /// Shades a `Frame` in place: its `normals` (and `positions`, with point lights) in, its
    /// `colours` out, without copying any of them across the boundary. Bit-equal to `shade`
    /// over the same numbers. Throws for a bad `view`, point lights on a frame made without
    /// positions, and a stale view: if the module's memory grew after `frame.normals` (or
    /// `frame.positions`) was last read, what was written into that view after the growth
    /// was lost (a detached array ignores writes), so the call refuses rather than shade old
    /// numbers; read the property again (the frame's contents are kept) and refill.
    #[wasm_bindgen(js_name = shadeFrame)]
    pub fn shade_frame(
        &self,
        material: &Material,
        lights: &Lights,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] view: &ArrayLikeArg,
        frame: &mut Frame,
    ) -> Result<(), JsError> {
        // The view is read element by element, not copied into the module's memory: that
        // copy would allocate, and could grow the memory under the frame's views.
        let v = {
            let len = view.length().as_f64();
            if len != Some(3.0) {
                return Err(js(Failure::Input(format!(
                    "view needs 3 numbers, got {}",
                    len.map_or_else(|| "no length".into(), |l| l.to_string())
                ))));
            }
            let at = |i| view.get(i).as_f64().map_or(f32::NAN, |x| x as f32);
            engine::view([at(0), at(1), at(2)]).map_err(js)?
        };
        let now = buffer();
        let with_points = !lights.inner.point.is_empty();
        for (name, seen, used) in [
            ("normals", &frame.seen[0], true),
            ("positions", &frame.seen[1], with_points),
        ] {
            if used && seen.borrow().as_ref().is_some_and(|b| *b != now) {
                return Err(js(Failure::Input(format!(
                    "the module's memory grew after frame.{name} was read, so that view is \
                     detached and writes into it since then were lost; read frame.{name} \
                     again (the frame keeps its contents) and refill it"
                ))));
            }
        }
        let Frame {
            normals,
            positions,
            colours,
            ..
        } = frame;
        self.setup
            .shade_vectors(
                &material.inner,
                &lights.inner,
                v,
                normals,
                positions.as_deref(),
                colours,
            )
            .map_err(js)
    }

    /// As `shade`, writing into `out` (as long as `normals`) instead of a new array.
    #[wasm_bindgen(js_name = shadeInto)]
    pub fn shade_into(
        &self,
        material: &Material,
        lights: &Lights,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] view: &[f32],
        normals: &[f32],
        positions: Option<Box<[f32]>>,
        out: &mut [f32],
    ) -> Result<(), JsError> {
        let v = engine::view(rgb("view", view)?).map_err(js)?;
        self.setup
            .shade_buffer(
                &material.inner,
                &lights.inner,
                v,
                normals,
                positions.as_deref(),
                out,
            )
            .map_err(js)
    }
}

#[wasm_bindgen]
extern "C" {
    /// `view` as `shadeFrame` takes it: anything with a `length` and numbers at 0, 1, 2.
    pub type ArrayLikeArg;
    #[wasm_bindgen(method, getter, structural)]
    fn length(this: &ArrayLikeArg) -> JsValue;
    #[wasm_bindgen(method, structural, indexing_getter)]
    fn get(this: &ArrayLikeArg, index: u32) -> JsValue;

    /// A `Float32Array` over part of the module's memory.
    #[wasm_bindgen(typescript_type = "Float32Array")]
    pub type F32View;
    #[wasm_bindgen(constructor, js_class = "Float32Array")]
    fn new(buffer: &JsValue, byte_offset: u32, length: u32) -> F32View;

    type Memory;
    #[wasm_bindgen(method, getter, structural)]
    fn buffer(this: &Memory) -> JsValue;
}

/// The module's memory's current `ArrayBuffer` (a new one after each growth; the old one is
/// detached, and so is every view over it).
fn buffer() -> JsValue {
    wasm_bindgen::memory().unchecked_into::<Memory>().buffer()
}

// The views read a vector or a colour as three consecutive `f32` (both are `#[repr(C)]`).
const _: () = assert!(
    size_of::<Vec3<f32>>() == 12
        && size_of::<Rgb<f32>>() == 12
        && align_of::<Vec3<f32>>() == 4
        && align_of::<Rgb<f32>>() == 4
);

/// The floats of `xs` (vectors or colours, three `f32` each, `#[repr(C)]`) as a view.
fn view_of<T>(xs: &[T], per: usize, seen: &RefCell<Option<JsValue>>) -> F32View {
    let b = buffer();
    // A wasm32 address: the pointer's value is the byte offset into the memory.
    let v = F32View::new(&b, xs.as_ptr() as usize as u32, (per * xs.len()) as u32);
    *seen.borrow_mut() = Some(b);
    v
}

/// A frame of pixels kept in the module's memory: surface normals (and positions) the caller
/// writes, colours the caller reads, each a `Float32Array` view of `x, y, z` or `r, g, b` per
/// pixel. `Shader.shadeFrame` shades it without copying anything across the boundary.
///
/// A view is valid until the module's memory next grows (any call that allocates may grow
/// it: constructing objects, adding lights, `shade`/`shadeInto`, which copy their arrays
/// in); then it is detached (its `length` is 0, writes are ignored). Read the properties
/// again after such calls; `shadeFrame` throws if the normals or positions view last read
/// is detached, so a lost write never passes silently. Do not use the views after `free()`.
#[wasm_bindgen]
pub struct Frame {
    normals: Vec<Vec3<f32>>,
    positions: Option<Vec<Vec3<f32>>>,
    colours: Vec<Rgb<f32>>,
    /// The memory's buffer when the normals and the positions view were last handed out.
    seen: [RefCell<Option<JsValue>>; 2],
}

fn zeros<T: Clone>(what: &str, pixels: usize, zero: T) -> Result<Vec<T>, JsError> {
    let mut v = Vec::new();
    v.try_reserve_exact(pixels).map_err(|_| {
        js(Failure::Input(format!(
            "no memory for the {what} of {pixels} pixels"
        )))
    })?;
    v.resize(pixels, zero);
    Ok(v)
}

#[wasm_bindgen]
impl Frame {
    /// A frame of `pixels` pixels, every number 0; with `positions` true, room for the surface
    /// points too (point lights need them). Throws if the memory cannot hold it.
    #[wasm_bindgen(constructor)]
    pub fn new(pixels: u32, positions: Option<bool>) -> Result<Frame, JsError> {
        let pixels = pixels as usize;
        Ok(Self {
            normals: zeros("normals", pixels, Vec3::ZERO)?,
            positions: if positions.unwrap_or(false) {
                Some(zeros("positions", pixels, Vec3::ZERO)?)
            } else {
                None
            },
            colours: zeros("colours", pixels, Rgb::BLACK)?,
            seen: Default::default(),
        })
    }

    /// The number of pixels.
    #[wasm_bindgen(getter)]
    pub fn pixels(&self) -> u32 {
        self.normals.len() as u32
    }

    /// Whether the frame has room for positions.
    #[wasm_bindgen(getter, js_name = hasPositions)]
    pub fn has_positions(&self) -> bool {
        self.positions.is_some()
    }

    /// A new view of the normals, `x, y, z` per pixel (unit vectors: they are used as given).
    #[wasm_bindgen(getter)]
    pub fn normals(&self) -> F32View {
        view_of(&self.normals, 3, &self.seen[0])
    }

    /// A new view of the surface points, `x, y, z` per pixel; throws for a frame made without
    /// positions.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Result<F32View, JsError> {
        match &self.positions {
            Some(p) => Ok(view_of(p, 3, &self.seen[1])),
            None => Err(js(Failure::Input(
                "this frame was made without positions: new Frame(pixels, true)".into(),
            ))),
        }
    }

    /// A new view of the colours `shadeFrame` writes, `r, g, b` per pixel.
    #[wasm_bindgen(getter)]
    pub fn colours(&self) -> F32View {
        let b = buffer();
        F32View::new(
            &b,
            self.colours.as_ptr() as usize as u32,
            (3 * self.colours.len()) as u32,
        )
    }
}
