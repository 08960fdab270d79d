//! Test harness for `phong::wgsl`: runs a WGSL kernel over a buffer of `f32` inputs on the
//! first adapter `wgpu` finds (lavapipe in CI) and reads back its `f32` outputs, bit for bit.

use std::sync::OnceLock;

/// The kernel's frame: `inp`/`outp` as `u32` bits, `f(i)`/`v3(i)` to read inputs, `put(i, x)`/
/// `put3(i, x)` to write outputs, and `main` calling `body(k)` for case `k`.
const FRAME: &str = r#"
@group(0) @binding(0) var<storage, read> inp: array<u32>;
@group(0) @binding(1) var<storage, read_write> outp: array<u32>;
@group(0) @binding(2) var<uniform> cases: vec4u;
fn f(i: u32) -> f32 { return bitcast<f32>(inp[i]); }
fn v3(i: u32) -> vec3f { return vec3f(f(i), f(i + 1u), f(i + 2u)); }
fn put(i: u32, x: f32) { outp[i] = bitcast<u32>(x); }
fn put3(i: u32, x: vec3f) { put(i, x.x); put(i + 1u, x.y); put(i + 2u, x.z); }
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3u) {
    let k = gid.x + gid.y * 4194240u;
    if k >= cases.x { return; }
    body(k);
}
"#;

/// The device, created once per test binary.
pub struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    /// The adapter's name and driver, for the report.
    pub name: String,
}

/// The first adapter's device (lavapipe where it is the only Vulkan driver), once.
pub fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let instance = wgpu::Instance::new(&wgpu::InstanceDescriptor::from_env_or_default());
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::None,
            force_fallback_adapter: false,
            compatible_surface: None,
        }))
        .expect("no wgpu adapter (install mesa-vulkan-drivers for lavapipe)");
        let info = adapter.get_info();
        let mut limits = wgpu::Limits::downlevel_defaults();
        limits.max_storage_buffer_binding_size = adapter.limits().max_storage_buffer_binding_size;
        limits.max_buffer_size = adapter.limits().max_buffer_size;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: None,
            required_features: wgpu::Features::empty(),
            required_limits: limits,
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
        }))
        .expect("device");
        Gpu {
            device,
            queue,
            name: format!("{} ({}, {})", info.name, info.driver, info.driver_info),
        }
    })
}

impl Gpu {
    /// Runs `library` plus `body` (a WGSL `fn body(k: u32)` reading case `k`'s `inputs` floats
    /// from `f(k * inputs + j)` and writing `outputs` floats with `put`) over `input`, which
    /// holds `cases · inputs` floats; returns `cases · outputs` floats.
    pub fn run(
        &self,
        library: &str,
        body: &str,
        input: &[f32],
        inputs: usize,
        outputs: usize,
    ) -> Vec<f32> {
        use wgpu::util::DeviceExt;
        assert_eq!(input.len() % inputs, 0);
        let cases = input.len() / inputs;
        let source = format!("{library}\n{FRAME}\n{body}\n");
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: None,
                source: wgpu::ShaderSource::Wgsl(source.into()),
            });
        let pipeline = self
            .device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: None,
                layout: None,
                module: &module,
                entry_point: Some("main"),
                compilation_options: Default::default(),
                cache: None,
            });
        let bits: Vec<u32> = input.iter().map(|x| x.to_bits()).collect();
        let inp = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents: bytes(&bits),
                usage: wgpu::BufferUsages::STORAGE,
            });
        let size = (cases * outputs * 4) as u64;
        let outp = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let read = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents: bytes(&[cases as u32, 0, 0, 0]),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: inp.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: outp.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: uniform.as_entire_binding(),
                },
            ],
        });
        let mut encoder = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &bind, &[]);
            let groups = cases.div_ceil(64) as u32;
            let (x, y) = if groups <= 65535 {
                (groups, 1)
            } else {
                (65535, groups.div_ceil(65535))
            };
            assert!(x as u64 * 64 <= 4_194_240);
            pass.dispatch_workgroups(x, y, 1);
        }
        encoder.copy_buffer_to_buffer(&outp, 0, &read, 0, size);
        self.queue.submit([encoder.finish()]);
        let slice = read.slice(..);
        slice.map_async(wgpu::MapMode::Read, |r| r.expect("map"));
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("poll");
        let data = slice.get_mapped_range();
        data.chunks_exact(4)
            .map(|b| f32::from_bits(u32::from_le_bytes([b[0], b[1], b[2], b[3]])))
            .collect()
    }
}

fn bytes(words: &[u32]) -> &[u8] {
    bytemuck::cast_slice(words)
}
