//! Every WGSL chunk of `phong::wgsl` parses and validates under `naga`, and every whole-library
//! module translates to GLSL ES 300 (WebGL2) through naga's `glsl-out`.

use phong::wgsl;

/// A fragment shader that calls every public function of the library, so the GLSL back end
/// writes (and type-checks) them all.
const FRAGMENT: &str = r#"
const PHONG_INTEGER_N: u32 = 8u;
@fragment
fn fs_main(@location(0) n: vec3f, @location(1) l: vec3f, @location(2) v: vec3f, @location(3) p: vec3f) -> @location(0) vec4f {
    let m = PhongMaterial(vec3f(0.05), vec3f(0.8, 0.1, 0.1), vec3f(0.5), 64.0);
    let light = PhongLight(vec3f(1.0), vec3f(1.0), vec3f(1.0));
    var c = phong(m, light, n, l, v) + blinn_phong(m, light, n, l, v);
    c += phong_point(m, light, vec3f(1.0, 2.0, 3.0), v, p, n) + blinn_phong_point(m, light, vec3f(1.0, 2.0, 3.0), v, p, n);
    c += phong_point_inverse_square(m, light, vec3f(1.0), v, p, n) + blinn_phong_point_inverse_square(m, light, vec3f(1.0), v, p, n);
    c += phong_point_gl(m, light, vec3f(1.0), vec3f(1.0, 0.09, 0.032), v, p, n) + blinn_phong_point_gl(m, light, vec3f(1.0), vec3f(1.0, 0.09, 0.032), v, p, n);
    c += phong_spot(m, light, vec3f(0.0, 3.0, 0.0), vec3f(0.0, -1.0, 0.0), 0.9, 0.8, v, p, n);
    c += blinn_phong_spot(m, light, vec3f(0.0, 3.0, 0.0), vec3f(0.0, -1.0, 0.0), 0.9, 0.8, v, p, n);
    c += phong_two_sided(m, light, n, l, v) + blinn_phong_two_sided(m, light, n, l, v);
    c += reflect_incident(-l, n) + ambient(m.ambient, light.ambient) + diffuse_two_sided(m.diffuse, light.diffuse, n, l);
    c += phong_specular(m.specular, light.specular, 8.0, n, l, v) + blinn_phong_specular(m.specular, light.specular, 8.0, n, halfway(l, v));
    c += lambert_brdf(m.diffuse) * lambert_two_sided(n, l);
    let s = phong_pow_hardware(n.x, 2.0) + phong_pow_fast(n.x, 2.0) + phong_pow_integer(n.x, 3u)
        + phong_pow_spherical_gaussian(n.x, 2.0) + phong_pow_schlick(n.x, 2.0)
        + phong_brdf(n, l, v, 8.0) + blinn_phong_brdf(n, l, v, 8.0) + blinn_phong_normalization_approx(8.0)
        + phong_falloff_inverse_square(p.x) + phong_falloff_gl(vec3f(1.0), p.y)
        + phong_spot_cone(vec3f(0.0, 0.0, -1.0), 0.9, 0.8, l);
    return vec4f(c, s);
}
"#;

fn validate(name: &str, source: &str) -> (naga::Module, naga::valid::ModuleInfo) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    (module, info)
}

/// Each chunk with the chunks it needs before it (a chunk alone may name a function of an
/// earlier one), parsed and validated; every library and GLSL ES 300 from it.
#[test]
fn every_chunk_validates_and_translates_to_glsl_es_300() {
    let mut prefix = String::new();
    for &(name, chunk) in wgsl::CHUNKS {
        // The tier selectors are alternatives: each is checked on the common prefix.
        let is_tier = name.starts_with("TIER_");
        let mut source = prefix.clone();
        if name == "LOBES" || name == "MODEL" || name == "NORMALIZED" {
            source.push_str(wgsl::TIER_FAST);
        }
        if name == "TIER_INTEGER" {
            source.push_str("const PHONG_INTEGER_N: u32 = 8u;\n");
        }
        source.push_str(chunk);
        validate(name, &source);
        if !is_tier {
            prefix.push_str(chunk);
        }
    }
    for &(tier, library) in wgsl::LIBRARIES {
        let source = format!("{library}\n{FRAGMENT}");
        let (module, info) = validate(tier, &source);
        let options = naga::back::glsl::Options {
            version: naga::back::glsl::Version::Embedded {
                version: 300,
                is_webgl: true,
            },
            ..Default::default()
        };
        let pipeline = naga::back::glsl::PipelineOptions {
            shader_stage: naga::ShaderStage::Fragment,
            entry_point: "fs_main".into(),
            multiview: None,
        };
        let mut glsl = String::new();
        let mut writer = naga::back::glsl::Writer::new(
            &mut glsl,
            &module,
            &info,
            &options,
            &pipeline,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .unwrap_or_else(|e| panic!("{tier}: {e}"));
        writer.write().unwrap_or_else(|e| panic!("{tier}: {e}"));
        assert!(glsl.starts_with("#version 300 es"), "{tier}");
        // `PHONG_GLSL_OUT=dir` writes each library's GLSL ES 300 fragment shader there.
        if let Some(dir) = std::env::var_os("PHONG_GLSL_OUT") {
            std::fs::write(
                std::path::Path::new(&dir).join(format!("{tier}.frag")),
                &glsl,
            )
            .unwrap();
        }
        assert!(glsl.contains("blinn_phong"), "{tier}");
    }
}

/// Every function of every library is run against the crate by `tests/gpu.rs` (its name appears
/// there as a call or, for the bodies built by `format!`, as a quoted name), but for the helpers the tested functions call: adding a function without a test
/// fails here.
#[test]
fn every_function_is_checked_on_the_gpu() {
    const HELPERS: &[&str] = &[
        "phong_is_nan",
        "phong_is_finite",
        "phong_clamp01",
        "phong_saturate",
        "phong_model_parts",
        "phong_model_parts_with",
        "phong_fast_log2_unit",
        "phong_fast_exp2_nonpos",
        "phong_pow",
    ];
    let tests = include_str!("gpu.rs");
    for &(tier, library) in wgsl::LIBRARIES {
        let source = format!("const PHONG_INTEGER_N: u32 = 8u;\n{library}");
        let (module, _) = validate(tier, &source);
        for (_, f) in module.functions.iter() {
            let name = f.name.as_deref().unwrap_or_default();
            if HELPERS.contains(&name) {
                continue;
            }
            assert!(
                tests.contains(&format!("{name}(")) || tests.contains(&format!("\"{name}\"")),
                "{tier}: `{name}` is not run by tests/gpu.rs"
            );
        }
    }
}
