//! The registries (`phong::registry`) against the source: a public tier, diffuse term, lobe,
//! light kind or shading function that is missing from its list fails here, so no test that
//! iterates the lists can silently lose it. (The model is libm's `check_coverage`.)

use phong::registry::{
    self, CompositionVisitor, DiffuseVisitor, LIGHT_KINDS, SpecularVisitor, TIERS, TierVisitor,
};
use phong::{Diffuse, Pow, Specular};
use std::collections::BTreeSet;
use std::path::Path;

/// The source files below `src/<dir>`.
fn sources(dir: &str) -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join(dir);
    let mut out = Vec::new();
    let mut stack = vec![root];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(std::fs::read_to_string(&p).unwrap());
            }
        }
    }
    out
}

/// The type names `X` of every `impl … Trait for X` (generic parameters dropped).
fn implementors(dir: &str, tr: &str) -> BTreeSet<String> {
    let needle = format!(" {tr} for ");
    let mut names = BTreeSet::new();
    for src in sources(dir) {
        for line in src.lines().map(str::trim_start) {
            if !line.starts_with("impl") {
                continue;
            }
            if let Some(k) = line.find(&needle) {
                let rest = &line[k + needle.len()..];
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                names.insert(name);
            }
        }
    }
    names
}

/// The last path segment of a type name, without generic arguments:
/// `phong::precision::NearMirror<phong::precision::Fast>` → `NearMirror`.
fn base(type_name: &str) -> String {
    let head = type_name.split('<').next().unwrap();
    head.rsplit("::").next().unwrap().to_string()
}

#[test]
fn every_tier_is_registered() {
    let registered: BTreeSet<String> = TIERS.iter().map(|t| base((t.type_name)())).collect();
    let public = implementors("precision", "Pow");
    assert!(
        public.contains("Exact") && public.contains("Fast"),
        "{public:?}"
    );
    let missing: Vec<_> = public.difference(&registered).collect();
    assert!(
        missing.is_empty(),
        "tiers missing from registry::TIERS: {missing:?}"
    );
}

#[test]
fn every_diffuse_term_and_lobe_is_registered() {
    struct D(BTreeSet<String>);
    impl DiffuseVisitor for D {
        fn visit<X: Diffuse>(&mut self) {
            self.0.insert(base(core::any::type_name::<X>()));
        }
    }
    struct S(BTreeSet<String>);
    impl SpecularVisitor for S {
        fn visit<X: Specular>(&mut self) {
            self.0.insert(base(core::any::type_name::<X>()));
        }
    }
    let mut d = D(BTreeSet::new());
    registry::for_each_diffuse(&mut d);
    let mut s = S(BTreeSet::new());
    registry::for_each_specular(&mut s);
    let terms = implementors("terms", "Diffuse");
    let lobes = implementors("lobes", "Specular");
    assert_eq!(terms.len(), 3, "{terms:?}");
    assert!(lobes.len() >= 3, "{lobes:?}");
    let missing: Vec<_> = terms.difference(&d.0).collect();
    assert!(missing.is_empty(), "diffuse terms missing: {missing:?}");
    let missing: Vec<_> = lobes.difference(&s.0).collect();
    assert!(missing.is_empty(), "lobes missing: {missing:?}");
}

#[test]
fn every_composition_of_every_tier() {
    struct C(BTreeSet<String>);
    impl CompositionVisitor for C {
        fn visit<D: Diffuse, S: Specular>(&mut self) {
            self.0
                .insert(core::any::type_name::<phong::Shader<D, S>>().to_string());
        }
    }
    let mut c = C(BTreeSet::new());
    registry::for_each_composition(&mut c);
    assert_eq!(c.0.len(), registry::composition_count());
    struct T(usize);
    impl TierVisitor for T {
        fn visit<P: Pow>(&mut self) {
            self.0 += 1;
        }
    }
    let mut t = T(0);
    registry::for_each_tier(&mut t);
    assert_eq!(t.0, TIERS.len());
    // Every diffuse term with no specular and with each lobe at each tier, all distinct.
    assert_eq!(c.0.len(), 3 * (1 + registry::LOBES * TIERS.len()));
}

/// The public free functions of the crate root (the names its `pub use` lines export that are
/// declared as `pub fn` somewhere in `src/`) and of `normalized`.
fn public_functions() -> BTreeSet<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let all = sources("").join("\n");
    let lib = std::fs::read_to_string(root.join("lib.rs")).unwrap();
    let mut names = BTreeSet::new();
    // `pub use path::{a, B, c};` may span lines: split the file at `;`.
    for stmt in lib.split(';') {
        let Some(k) = stmt.find("pub use ") else {
            continue;
        };
        let path = &stmt[k + "pub use ".len()..];
        let items: Vec<&str> = match path.find('{') {
            Some(b) => path[b + 1..]
                .trim_end_matches(['}', ' ', '\n'])
                .split(',')
                .collect(),
            None => vec![path.rsplit("::").next().unwrap()],
        };
        for item in items.iter().map(|i| i.trim()).filter(|i| !i.is_empty()) {
            let is_fn = all.contains(&format!("pub fn {item}<"))
                || all.contains(&format!("pub fn {item}("));
            // A module of that name (`tolerance`) is not a function of the crate root.
            if is_fn && !all.contains(&format!("pub mod {item};")) {
                names.insert(item.to_string());
            }
        }
    }
    let normalized = std::fs::read_to_string(root.join("energy/normalized.rs")).unwrap();
    for line in normalized.lines() {
        if let Some(rest) = line.strip_prefix("pub fn ") {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            names.insert(format!("normalized::{name}"));
        }
    }
    names
}

#[test]
fn every_public_function_is_registered() {
    let public = public_functions();
    assert!(
        public.contains("phong_lobe") && public.contains("normalized::phong_brdf"),
        "the scan is blind: {public:?}"
    );
    let registered: BTreeSet<String> = registry::functions::<f32>()
        .map(|f| f.name.to_string())
        .collect();
    let missing: Vec<_> = public.difference(&registered).collect();
    assert!(
        missing.is_empty(),
        "functions missing from registry::functions: {missing:?}"
    );
    let stale: Vec<_> = registered.difference(&public).collect();
    assert!(stale.is_empty(), "registered but not public: {stale:?}");
    assert_eq!(
        registry::functions::<f32>().len(),
        registry::functions::<f64>().len()
    );
}

#[test]
fn every_light_kind_is_registered() {
    // Each light kind has its `Shader::shade_<kind>` sum over a slice of such lights.
    let model =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/shading/model.rs"))
            .unwrap();
    let kinds: BTreeSet<String> = model
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub fn shade_"))
        .map(|r| r.chars().take_while(|c| c.is_alphanumeric()).collect())
        .collect();
    let registered: BTreeSet<String> = LIGHT_KINDS
        .iter()
        .map(|k| format!("{k:?}").to_lowercase())
        .collect();
    assert!(kinds.contains("directional"), "{kinds:?}");
    assert_eq!(kinds, registered);
}

#[test]
fn every_batch_form_is_registered() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/shading");
    let mut public = BTreeSet::new();
    for file in ["batch.rs", "batch_visible.rs", "gbuffer.rs"] {
        let src = std::fs::read_to_string(dir.join(file)).unwrap();
        for l in src.lines() {
            if let Some(r) = l.trim().strip_prefix("pub fn shade_") {
                let rest: String = r
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                public.insert(format!("shade_{rest}"));
            }
        }
    }
    assert!(
        public.contains("shade_point_soa"),
        "the scan is blind: {public:?}"
    );
    let registered: BTreeSet<String> = registry::BATCH_FORMS
        .iter()
        .map(|f| f.name.to_string())
        .collect();
    assert_eq!(
        public, registered,
        "registry::BATCH_FORMS against the batch modules"
    );
    // Every light kind has a batch form in every layout.
    for kind in LIGHT_KINDS {
        for layout in [
            registry::Layout::ArrayOfStructs,
            registry::Layout::StructOfArrays,
            registry::Layout::GBuffer,
        ] {
            assert!(
                registry::BATCH_FORMS
                    .iter()
                    .any(|f| f.kind == *kind && f.layout == layout),
                "{kind:?} has no {layout:?} batch form"
            );
        }
    }
}

#[test]
fn every_scene_light_variant_is_registered() {
    // The variants of `pub enum SceneLight` in src/scene/lights.rs, against the registry.
    let src =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/scene/lights.rs"))
            .unwrap();
    let body = &src[src
        .find("pub enum SceneLight<T> {")
        .expect("the scan is blind")..];
    let body = &body[..body.find("\n}").unwrap()];
    let variants: Vec<String> = body
        .lines()
        .skip(1)
        .map(str::trim)
        .filter(|l| !l.starts_with("//") && !l.is_empty())
        .map(|l| l.chars().take_while(|c| c.is_alphanumeric()).collect())
        .collect();
    assert!(variants.len() >= 3, "the scan is blind: {variants:?}");
    assert_eq!(
        variants,
        registry::SCENE_LIGHTS,
        "registry::SCENE_LIGHTS against SceneLight"
    );
    // Every type with a `LightSource` impl is a variant's payload or the enum itself.
    let sources = implementors("scene", "LightSource<T>");
    for s in &sources {
        assert!(
            s == "SceneLight" || body.contains(&format!("({s}<")),
            "{s} implements LightSource but is no SceneLight variant"
        );
    }
    assert!(sources.len() >= 4, "{sources:?}");
}
