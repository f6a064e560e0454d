//! The floor: scene (a) written directly on ash, no abstraction, on lavapipe.
//!
//! The six faces are rendered in ONE layered rendering straight into the cube image (a
//! 2D-array view of it as the colour attachment, `gl_Layer = gl_InstanceIndex` from the
//! vertex shader, one instanced draw: Vulkan 1.2's `shaderOutputLayer`), then the final
//! 1024×768 pass draws the environment again and the sphere sampling the cube with GL's
//! REFLECTION_MAP vectors. Geometry counts are those of scene (a): 36 quads of cubes per
//! view and a 48×24 sphere. Each frame is one command buffer, one submit and a fence wait
//! (the equivalent of glFinish).
//!
//! This is a measurement tool, so `unsafe` Vulkan calls are used directly; each block says
//! why it is sound.

use crate::scenes::{H, W};
use ash::vk;
use ffvk_scenes::{CUBES, CUBE_FACES, CUBE_HALF, SLIDE_FACES, SPHERE};
use std::ffi::{c_void, CStr};
use std::sync::atomic::{AtomicU32, Ordering};

const CM: u32 = crate::scenes::CM_SIZE as u32;
const COLOR_FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;
const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;

/// Validation messages of severity warning or error seen by any floor's messenger.
pub static VALIDATION_MESSAGES: AtomicU32 = AtomicU32::new(0);

const ENV_VS: &str = r#"#version 450
#ifdef LAYERED
#extension GL_ARB_shader_viewport_layer_array : require
#endif
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 color;
layout(location = 0) out vec3 v_color;
layout(set = 0, binding = 0) uniform U { mat4 mvp[7]; mat4 mv; mat3 nmat; } u;
void main() {
    gl_Position = u.mvp[gl_InstanceIndex] * vec4(pos, 1.0);
#ifdef LAYERED
    gl_Layer = gl_InstanceIndex;
#endif
    v_color = color;
}
"#;

const ENV_FS: &str = r#"#version 450
layout(location = 0) in vec3 v_color;
layout(location = 0) out vec4 o;
void main() { o = vec4(v_color, 1.0); }
"#;

/// GL's REFLECTION_MAP texgen in eye space, then the cube lookup, MODULATE with white.
const SPHERE_VS: &str = r#"#version 450
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 v_refl;
layout(set = 0, binding = 0) uniform U { mat4 mvp[7]; mat4 mv; mat3 nmat; } u;
void main() {
    gl_Position = u.mvp[6] * vec4(pos, 1.0);
    vec3 e = normalize((u.mv * vec4(pos, 1.0)).xyz);
    vec3 n = normalize(u.nmat * normal);
    v_refl = e - 2.0 * dot(n, e) * n;
}
"#;

const SPHERE_FS: &str = r#"#version 450
layout(location = 0) in vec3 v_refl;
layout(location = 0) out vec4 o;
layout(set = 0, binding = 1) uniform samplerCube cube;
void main() { o = texture(cube, v_refl); }
"#;

// ---- a little matrix maths (column-major, as GL) ----------------------------------------

type Mat = [f32; 16];

fn mul(a: &Mat, b: &Mat) -> Mat {
    let mut r = [0.0; 16];
    for c in 0..4 {
        for row in 0..4 {
            r[c * 4 + row] = (0..4).map(|k| a[k * 4 + row] * b[c * 4 + k]).sum();
        }
    }
    r
}

fn perspective(fovy: f32, aspect: f32, n: f32, f: f32) -> Mat {
    let t = 1.0 / (fovy.to_radians() / 2.0).tan();
    [
        t / aspect,
        0.0,
        0.0,
        0.0,
        0.0,
        t,
        0.0,
        0.0,
        0.0,
        0.0,
        (f + n) / (n - f),
        -1.0,
        0.0,
        0.0,
        2.0 * f * n / (n - f),
        0.0,
    ]
}

fn look_at(e: [f32; 3], c: [f32; 3], up: [f32; 3]) -> Mat {
    let norm = |v: [f32; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        [v[0] / l, v[1] / l, v[2] / l]
    };
    let cross =
        |a: [f32; 3], b: [f32; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let dot = |a: [f32; 3], b: [f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let f = norm([c[0] - e[0], c[1] - e[1], c[2] - e[2]]);
    let s = norm(cross(f, up));
    let u = cross(s, f);
    [s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, -dot(s, e), -dot(u, e), dot(f, e), 1.0]
}

fn translate(x: f32, y: f32, z: f32) -> Mat {
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, x, y, z, 1.0]
}

fn rotate(deg: f32, axis: [f32; 3]) -> Mat {
    let l = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let (x, y, z) = (axis[0] / l, axis[1] / l, axis[2] / l);
    let (s, c) = deg.to_radians().sin_cos();
    let k = 1.0 - c;
    [
        x * x * k + c,
        y * x * k + z * s,
        x * z * k - y * s,
        0.0,
        x * y * k - z * s,
        y * y * k + c,
        y * z * k + x * s,
        0.0,
        x * z * k + y * s,
        y * z * k - x * s,
        z * z * k + c,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ]
}

fn transform(m: &Mat, p: [f32; 3]) -> [f32; 3] {
    let mut r = [0.0; 3];
    for (row, out) in r.iter_mut().enumerate() {
        *out = m[row] * p[0] + m[4 + row] * p[1] + m[8 + row] * p[2] + m[12 + row];
    }
    r
}

/// GL's window y up vs Vulkan's y down: flip clip y (and keep GL's depth range by
/// remapping z from [-1, 1] to [0, 1]).
fn gl_to_vk_clip() -> Mat {
    [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5, 1.0]
}

/// Environment vertices (world space: position, colour), 36 quads as 72 triangles.
fn environment_vertices() -> Vec<[f32; 6]> {
    let mut v = Vec::new();
    for (p, c) in CUBES {
        let m = mul(&translate(p[0], p[1], p[2]), &rotate(30.0, [1.0, 1.0, 0.0]));
        for (i, f) in CUBE_FACES.iter().enumerate() {
            let k = 0.6 + 0.08 * i as f32;
            let q: Vec<[f32; 3]> =
                f.iter().map(|c| transform(&m, [c[0] * CUBE_HALF, c[1] * CUBE_HALF, c[2] * CUBE_HALF])).collect();
            for idx in [0, 1, 2, 0, 2, 3] {
                v.push([q[idx][0], q[idx][1], q[idx][2], c[0] * k, c[1] * k, c[2] * k]);
            }
        }
    }
    v
}

/// Sphere vertices (position, normal) of radius 1.8, the quad strips as triangles.
fn sphere_vertices() -> Vec<[f32; 6]> {
    use std::f32::consts::PI;
    let (slices, stacks) = SPHERE;
    let r = 1.8;
    let at = |t: f32, p: f32| {
        let (x, y, z) = (t.sin() * p.cos(), t.cos(), t.sin() * p.sin());
        [r * x, r * y, r * z, x, y, z]
    };
    let mut v = Vec::new();
    for i in 0..stacks {
        let (t0, t1) = (PI * i as f32 / stacks as f32, PI * (i + 1) as f32 / stacks as f32);
        for j in 0..slices {
            let (p0, p1) = (2.0 * PI * j as f32 / slices as f32, 2.0 * PI * (j + 1) as f32 / slices as f32);
            let (a, b, c, d) = (at(t0, p0), at(t1, p0), at(t1, p1), at(t0, p1));
            v.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    v
}

/// The uniform block: 6 face view-projections, the final one, the final modelview and
/// its normal matrix (std140 mat3 = 3 vec4 columns).
#[repr(C)]
#[derive(Clone, Copy)]
struct Uniforms {
    mvp: [Mat; 7],
    mv: Mat,
    nmat: [[f32; 4]; 3],
}

fn uniforms() -> Uniforms {
    let clip = gl_to_vk_clip();
    let mut mvp = [[0.0; 16]; 7];
    let proj = perspective(90.0, 1.0, 0.1, 20.0);
    for (m, (dir, up, _)) in mvp.iter_mut().zip(SLIDE_FACES) {
        let f = |v: [f64; 3]| [v[0] as f32, v[1] as f32, v[2] as f32];
        // GL reads the copied face bottom row first, Vulkan renders row 0 at the top:
        // rendering with y not flipped puts GL's bottom row at texel row 0, as CopyTexImage.
        let gl_clip = mul(&proj, &look_at([0.0; 3], f(dir), f(up)));
        let mut no_flip = clip;
        no_flip[5] = 1.0;
        *m = mul(&no_flip, &gl_clip);
    }
    let mv = look_at([0.0, 1.0, 7.0], [0.0; 3], [0.0, 1.0, 0.0]);
    mvp[6] = mul(&clip, &mul(&perspective(50.0, W as f32 / H as f32, 0.5, 30.0), &mv));
    // A look-at is a rotation plus translation: its normal matrix is its upper 3×3.
    let nmat = [[mv[0], mv[1], mv[2], 0.0], [mv[4], mv[5], mv[6], 0.0], [mv[8], mv[9], mv[10], 0.0]];
    Uniforms { mvp, mv, nmat }
}

unsafe extern "system" fn on_message(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    _types: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    _user: *mut c_void,
) -> vk::Bool32 {
    if severity
        .intersects(vk::DebugUtilsMessageSeverityFlagsEXT::WARNING | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR)
    {
        VALIDATION_MESSAGES.fetch_add(1, Ordering::SeqCst);
        // SAFETY: the layer passes a valid callback-data struct whose p_message, when not
        // null, is a NUL-terminated string, for the duration of the call.
        let msg = unsafe { data.as_ref() }
            .filter(|d| !d.p_message.is_null())
            .map(|d| unsafe { CStr::from_ptr(d.p_message) }.to_string_lossy().into_owned())
            .unwrap_or_default();
        eprintln!("[floor validation] {msg}");
    }
    vk::FALSE
}

struct Image {
    image: vk::Image,
    memory: vk::DeviceMemory,
}

/// Scene (a) on raw Vulkan.
pub struct Floor {
    _entry: ash::Entry,
    instance: ash::Instance,
    debug: Option<(ash::ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
    device: ash::Device,
    queue: vk::Queue,
    pool: vk::CommandPool,
    cmd: vk::CommandBuffer,
    fence: vk::Fence,
    images: Vec<Image>,
    views: Vec<vk::ImageView>,
    buffers: Vec<(vk::Buffer, vk::DeviceMemory)>,
    sampler: vk::Sampler,
    set_layout: vk::DescriptorSetLayout,
    layout: vk::PipelineLayout,
    desc_pool: vk::DescriptorPool,
    set: vk::DescriptorSet,
    pipelines: [vk::Pipeline; 3],
    env_count: u32,
    sphere_count: u32,
    // Handles into `images`, `views` and `buffers`.
    cube: vk::Image,
    cube_depth: vk::Image,
    color: vk::Image,
    depth: vk::Image,
    cube_array_view: vk::ImageView,
    cube_depth_view: vk::ImageView,
    color_view: vk::ImageView,
    depth_view: vk::ImageView,
    env_vb: vk::Buffer,
    sphere_vb: vk::Buffer,
}

fn vk_err(what: &'static str) -> impl Fn(vk::Result) -> String {
    move |e| format!("{what}: {e}")
}

fn compile(
    compiler: &ffvk_shaderc::Compiler,
    src: &str,
    kind: ffvk_shaderc::ShaderKind,
    layered: bool,
) -> Result<Vec<u32>, String> {
    let mut opts = ffvk_shaderc::Options::new().map_err(|e| e.to_string())?;
    opts.set_target_vulkan(ffvk_shaderc::VulkanVersion::V1_2);
    if layered {
        opts.add_macro("LAYERED", None);
    }
    compiler.compile(src, kind, "floor.glsl", "main", &opts).map(|a| a.words).map_err(|e| e.to_string())
}

impl Floor {
    /// Creates the floor on lavapipe, under VK_LAYER_KHRONOS_validation (with
    /// synchronization validation) when `validation`.
    pub fn new(validation: bool) -> Result<Floor, String> {
        // SAFETY: loading the system Vulkan loader; its entry points are used per spec.
        let entry = unsafe { ash::Entry::load() }.map_err(|e| format!("Vulkan loader: {e}"))?;
        let app = vk::ApplicationInfo::default().api_version(vk::API_VERSION_1_3);
        let layers = [c"VK_LAYER_KHRONOS_validation".as_ptr()];
        let exts = [ash::ext::debug_utils::NAME.as_ptr()];
        let enables = [vk::ValidationFeatureEnableEXT::SYNCHRONIZATION_VALIDATION];
        let mut features = vk::ValidationFeaturesEXT::default().enabled_validation_features(&enables);
        let mut info = vk::InstanceCreateInfo::default().application_info(&app);
        if validation {
            info = info.enabled_layer_names(&layers).enabled_extension_names(&exts).push_next(&mut features);
        }
        // SAFETY: `info` and everything it points to outlive the call.
        let instance = unsafe { entry.create_instance(&info, None) }.map_err(vk_err("vkCreateInstance"))?;
        let debug = if validation {
            let du = ash::ext::debug_utils::Instance::new(&entry, &instance);
            let mi = vk::DebugUtilsMessengerCreateInfoEXT::default()
                .message_severity(
                    vk::DebugUtilsMessageSeverityFlagsEXT::WARNING | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR,
                )
                .message_type(
                    vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                        | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                        | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
                )
                .pfn_user_callback(Some(on_message));
            // SAFETY: the callback is a plain function valid for the program's lifetime.
            let m = unsafe { du.create_debug_utils_messenger(&mi, None) }.map_err(vk_err("messenger"))?;
            Some((du, m))
        } else {
            None
        };
        // SAFETY: `instance` is live; the returned handles belong to it.
        let phys = unsafe { instance.enumerate_physical_devices() }.map_err(vk_err("enumerate devices"))?;
        let phys = phys
            .into_iter()
            .find(|&p| {
                // SAFETY: `p` came from this instance.
                let props = unsafe { instance.get_physical_device_properties(p) };
                props.device_type == vk::PhysicalDeviceType::CPU
            })
            .ok_or("no lavapipe (CPU) Vulkan device")?;
        // SAFETY: as above.
        let qf = unsafe { instance.get_physical_device_queue_family_properties(phys) }
            .iter()
            .position(|q| q.queue_flags.contains(vk::QueueFlags::GRAPHICS))
            .ok_or("no graphics queue")? as u32;
        let prio = [1.0];
        let qinfo = [vk::DeviceQueueCreateInfo::default().queue_family_index(qf).queue_priorities(&prio)];
        let mut f12 = vk::PhysicalDeviceVulkan12Features::default().shader_output_layer(true);
        let mut f13 = vk::PhysicalDeviceVulkan13Features::default().dynamic_rendering(true).synchronization2(true);
        let dinfo = vk::DeviceCreateInfo::default().queue_create_infos(&qinfo).push_next(&mut f12).push_next(&mut f13);
        // SAFETY: `phys` supports these features (lavapipe, Vulkan 1.3); `dinfo` outlives the call.
        let device = unsafe { instance.create_device(phys, &dinfo, None) }.map_err(vk_err("vkCreateDevice"))?;
        // SAFETY: queue 0 of family `qf` was requested above.
        let queue = unsafe { device.get_device_queue(qf, 0) };
        // SAFETY: as above.
        let mem_props = unsafe { instance.get_physical_device_memory_properties(phys) };
        let find_mem = |bits: u32, want: vk::MemoryPropertyFlags| -> Result<u32, String> {
            (0..mem_props.memory_type_count)
                .find(|&i| bits & (1 << i) != 0 && mem_props.memory_types[i as usize].property_flags.contains(want))
                .ok_or_else(|| "no memory type".to_owned())
        };

        let mut images = Vec::new();
        let mut views = Vec::new();
        let mut buffers = Vec::new();
        let mut make_image = |w: u32, h: u32, layers: u32, format, usage, cube: bool| -> Result<vk::Image, String> {
            let info = vk::ImageCreateInfo::default()
                .flags(if cube { vk::ImageCreateFlags::CUBE_COMPATIBLE } else { vk::ImageCreateFlags::empty() })
                .image_type(vk::ImageType::TYPE_2D)
                .format(format)
                .extent(vk::Extent3D { width: w, height: h, depth: 1 })
                .mip_levels(1)
                .array_layers(layers)
                .samples(vk::SampleCountFlags::TYPE_1)
                .tiling(vk::ImageTiling::OPTIMAL)
                .usage(usage)
                .initial_layout(vk::ImageLayout::UNDEFINED);
            // SAFETY: valid create info; the image is bound to fresh memory before use.
            unsafe {
                let image = device.create_image(&info, None).map_err(vk_err("vkCreateImage"))?;
                let req = device.get_image_memory_requirements(image);
                let ai = vk::MemoryAllocateInfo::default()
                    .allocation_size(req.size)
                    .memory_type_index(find_mem(req.memory_type_bits, vk::MemoryPropertyFlags::DEVICE_LOCAL)?);
                let memory = device.allocate_memory(&ai, None).map_err(vk_err("vkAllocateMemory"))?;
                device.bind_image_memory(image, memory, 0).map_err(vk_err("bind image"))?;
                images.push(Image { image, memory });
                Ok(image)
            }
        };
        let color_usage = vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC;
        let cube = make_image(
            CM,
            CM,
            6,
            COLOR_FORMAT,
            vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::SAMPLED,
            true,
        )?;
        let cube_depth = make_image(CM, CM, 6, DEPTH_FORMAT, vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT, false)?;
        let color = make_image(W, H, 1, COLOR_FORMAT, color_usage, false)?;
        let depth = make_image(W, H, 1, DEPTH_FORMAT, vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT, false)?;
        let mut make_view = |image, ty, format, aspect, layers| -> Result<vk::ImageView, String> {
            let info = vk::ImageViewCreateInfo::default().image(image).view_type(ty).format(format).subresource_range(
                vk::ImageSubresourceRange::default().aspect_mask(aspect).level_count(1).layer_count(layers),
            );
            // SAFETY: `image` is live and compatible with the view.
            let v = unsafe { device.create_image_view(&info, None) }.map_err(vk_err("vkCreateImageView"))?;
            views.push(v);
            Ok(v)
        };
        let (ca, da) = (vk::ImageAspectFlags::COLOR, vk::ImageAspectFlags::DEPTH);
        let cube_array_view = make_view(cube, vk::ImageViewType::TYPE_2D_ARRAY, COLOR_FORMAT, ca, 6)?;
        let cube_view = make_view(cube, vk::ImageViewType::CUBE, COLOR_FORMAT, ca, 6)?;
        let cube_depth_view = make_view(cube_depth, vk::ImageViewType::TYPE_2D_ARRAY, DEPTH_FORMAT, da, 6)?;
        let color_view = make_view(color, vk::ImageViewType::TYPE_2D, COLOR_FORMAT, ca, 1)?;
        let depth_view = make_view(depth, vk::ImageViewType::TYPE_2D, DEPTH_FORMAT, da, 1)?;

        let mut make_buffer = |bytes: &[u8], usage| -> Result<vk::Buffer, String> {
            let info = vk::BufferCreateInfo::default().size(bytes.len() as u64).usage(usage);
            // SAFETY: host-visible, coherent memory is mapped, filled within its size and
            // unmapped before the buffer is used by the GPU.
            unsafe {
                let buf = device.create_buffer(&info, None).map_err(vk_err("vkCreateBuffer"))?;
                let req = device.get_buffer_memory_requirements(buf);
                let host = vk::MemoryPropertyFlags::HOST_VISIBLE | vk::MemoryPropertyFlags::HOST_COHERENT;
                let ai = vk::MemoryAllocateInfo::default()
                    .allocation_size(req.size)
                    .memory_type_index(find_mem(req.memory_type_bits, host)?);
                let mem = device.allocate_memory(&ai, None).map_err(vk_err("vkAllocateMemory"))?;
                device.bind_buffer_memory(buf, mem, 0).map_err(vk_err("bind buffer"))?;
                let p =
                    device.map_memory(mem, 0, vk::WHOLE_SIZE, vk::MemoryMapFlags::empty()).map_err(vk_err("map"))?;
                std::ptr::copy_nonoverlapping(bytes.as_ptr(), p.cast::<u8>(), bytes.len());
                device.unmap_memory(mem);
                buffers.push((buf, mem));
                Ok(buf)
            }
        };
        let as_bytes = |v: &[[f32; 6]]| -> Vec<u8> { v.iter().flatten().flat_map(|f| f.to_ne_bytes()).collect() };
        let env = environment_vertices();
        let sph = sphere_vertices();
        let env_vb = make_buffer(&as_bytes(&env), vk::BufferUsageFlags::VERTEX_BUFFER)?;
        let sphere_vb = make_buffer(&as_bytes(&sph), vk::BufferUsageFlags::VERTEX_BUFFER)?;
        let u = uniforms();
        // SAFETY: `Uniforms` is repr(C) plain f32 data without padding.
        let u_bytes = unsafe {
            std::slice::from_raw_parts((&u as *const Uniforms).cast::<u8>(), std::mem::size_of::<Uniforms>())
        };
        let ubo = make_buffer(u_bytes, vk::BufferUsageFlags::UNIFORM_BUFFER)?;

        // SAFETY: (this whole block) plain object creation on a live device with create
        // infos that outlive each call.
        unsafe {
            let sampler = device
                .create_sampler(
                    &vk::SamplerCreateInfo::default()
                        .mag_filter(vk::Filter::LINEAR)
                        .min_filter(vk::Filter::NEAREST)
                        .mipmap_mode(vk::SamplerMipmapMode::NEAREST)
                        .address_mode_u(vk::SamplerAddressMode::CLAMP_TO_EDGE)
                        .address_mode_v(vk::SamplerAddressMode::CLAMP_TO_EDGE)
                        .address_mode_w(vk::SamplerAddressMode::CLAMP_TO_EDGE)
                        .max_lod(0.0),
                    None,
                )
                .map_err(vk_err("sampler"))?;
            let bindings = [
                vk::DescriptorSetLayoutBinding::default()
                    .binding(0)
                    .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                    .descriptor_count(1)
                    .stage_flags(vk::ShaderStageFlags::VERTEX),
                vk::DescriptorSetLayoutBinding::default()
                    .binding(1)
                    .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                    .descriptor_count(1)
                    .stage_flags(vk::ShaderStageFlags::FRAGMENT),
            ];
            let set_layout = device
                .create_descriptor_set_layout(&vk::DescriptorSetLayoutCreateInfo::default().bindings(&bindings), None)
                .map_err(vk_err("set layout"))?;
            let sl = [set_layout];
            let layout = device
                .create_pipeline_layout(&vk::PipelineLayoutCreateInfo::default().set_layouts(&sl), None)
                .map_err(vk_err("pipeline layout"))?;
            let sizes = [
                vk::DescriptorPoolSize { ty: vk::DescriptorType::UNIFORM_BUFFER, descriptor_count: 1 },
                vk::DescriptorPoolSize { ty: vk::DescriptorType::COMBINED_IMAGE_SAMPLER, descriptor_count: 1 },
            ];
            let desc_pool = device
                .create_descriptor_pool(&vk::DescriptorPoolCreateInfo::default().max_sets(1).pool_sizes(&sizes), None)
                .map_err(vk_err("descriptor pool"))?;
            let set = device
                .allocate_descriptor_sets(
                    &vk::DescriptorSetAllocateInfo::default().descriptor_pool(desc_pool).set_layouts(&sl),
                )
                .map_err(vk_err("descriptor set"))?[0];
            let bi = [vk::DescriptorBufferInfo { buffer: ubo, offset: 0, range: vk::WHOLE_SIZE }];
            let ii = [vk::DescriptorImageInfo {
                sampler,
                image_view: cube_view,
                image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
            }];
            let writes = [
                vk::WriteDescriptorSet::default()
                    .dst_set(set)
                    .dst_binding(0)
                    .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                    .buffer_info(&bi),
                vk::WriteDescriptorSet::default()
                    .dst_set(set)
                    .dst_binding(1)
                    .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                    .image_info(&ii),
            ];
            device.update_descriptor_sets(&writes, &[]);

            let compiler = ffvk_shaderc::Compiler::new().map_err(|e| e.to_string())?;
            use ffvk_shaderc::ShaderKind::{Fragment, Vertex};
            let module = |code: Vec<u32>| {
                device
                    .create_shader_module(&vk::ShaderModuleCreateInfo::default().code(&code), None)
                    .map_err(vk_err("module"))
            };
            let env_layered_vs = module(compile(&compiler, ENV_VS, Vertex, true)?)?;
            let env_vs = module(compile(&compiler, ENV_VS, Vertex, false)?)?;
            let env_fs = module(compile(&compiler, ENV_FS, Fragment, false)?)?;
            let sphere_vs = module(compile(&compiler, SPHERE_VS, Vertex, false)?)?;
            let sphere_fs = module(compile(&compiler, SPHERE_FS, Fragment, false)?)?;
            let vb =
                [vk::VertexInputBindingDescription { binding: 0, stride: 24, input_rate: vk::VertexInputRate::VERTEX }];
            let va = [
                vk::VertexInputAttributeDescription {
                    location: 0,
                    binding: 0,
                    format: vk::Format::R32G32B32_SFLOAT,
                    offset: 0,
                },
                vk::VertexInputAttributeDescription {
                    location: 1,
                    binding: 0,
                    format: vk::Format::R32G32B32_SFLOAT,
                    offset: 12,
                },
            ];
            let vi = vk::PipelineVertexInputStateCreateInfo::default()
                .vertex_binding_descriptions(&vb)
                .vertex_attribute_descriptions(&va);
            let ia = vk::PipelineInputAssemblyStateCreateInfo::default().topology(vk::PrimitiveTopology::TRIANGLE_LIST);
            let vp = vk::PipelineViewportStateCreateInfo::default().viewport_count(1).scissor_count(1);
            let rs = vk::PipelineRasterizationStateCreateInfo::default()
                .polygon_mode(vk::PolygonMode::FILL)
                .cull_mode(vk::CullModeFlags::NONE)
                .line_width(1.0);
            let ms =
                vk::PipelineMultisampleStateCreateInfo::default().rasterization_samples(vk::SampleCountFlags::TYPE_1);
            let ds = vk::PipelineDepthStencilStateCreateInfo::default()
                .depth_test_enable(true)
                .depth_write_enable(true)
                .depth_compare_op(vk::CompareOp::LESS);
            let att =
                [vk::PipelineColorBlendAttachmentState::default().color_write_mask(vk::ColorComponentFlags::RGBA)];
            let cb = vk::PipelineColorBlendStateCreateInfo::default().attachments(&att);
            let dyn_states = [vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR];
            let dy = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dyn_states);
            let cf = [COLOR_FORMAT];
            let mut pipelines = [vk::Pipeline::null(); 3];
            for (i, (vs, fs)) in
                [(env_layered_vs, env_fs), (env_vs, env_fs), (sphere_vs, sphere_fs)].into_iter().enumerate()
            {
                let stages = [
                    vk::PipelineShaderStageCreateInfo::default()
                        .stage(vk::ShaderStageFlags::VERTEX)
                        .module(vs)
                        .name(c"main"),
                    vk::PipelineShaderStageCreateInfo::default()
                        .stage(vk::ShaderStageFlags::FRAGMENT)
                        .module(fs)
                        .name(c"main"),
                ];
                let mut ri = vk::PipelineRenderingCreateInfo::default()
                    .color_attachment_formats(&cf)
                    .depth_attachment_format(DEPTH_FORMAT);
                let info = vk::GraphicsPipelineCreateInfo::default()
                    .stages(&stages)
                    .vertex_input_state(&vi)
                    .input_assembly_state(&ia)
                    .viewport_state(&vp)
                    .rasterization_state(&rs)
                    .multisample_state(&ms)
                    .depth_stencil_state(&ds)
                    .color_blend_state(&cb)
                    .dynamic_state(&dy)
                    .layout(layout)
                    .push_next(&mut ri);
                pipelines[i] = device
                    .create_graphics_pipelines(vk::PipelineCache::null(), &[info], None)
                    .map_err(|(_, e)| format!("pipeline: {e}"))?[0];
            }
            for m in [env_layered_vs, env_vs, env_fs, sphere_vs, sphere_fs] {
                device.destroy_shader_module(m, None);
            }
            let pool = device
                .create_command_pool(
                    &vk::CommandPoolCreateInfo::default()
                        .queue_family_index(qf)
                        .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER),
                    None,
                )
                .map_err(vk_err("command pool"))?;
            let cmd = device
                .allocate_command_buffers(
                    &vk::CommandBufferAllocateInfo::default().command_pool(pool).command_buffer_count(1),
                )
                .map_err(vk_err("command buffer"))?[0];
            let fence = device.create_fence(&vk::FenceCreateInfo::default(), None).map_err(vk_err("fence"))?;
            Ok(Floor {
                _entry: entry,
                instance,
                debug,
                device,
                queue,
                pool,
                cmd,
                fence,
                images,
                views,
                buffers,
                sampler,
                set_layout,
                layout,
                desc_pool,
                set,
                pipelines,
                env_count: env.len() as u32,
                sphere_count: sph.len() as u32,
                cube,
                cube_depth,
                color,
                depth,
                cube_array_view,
                cube_depth_view,
                color_view,
                depth_view,
                env_vb,
                sphere_vb,
            })
        }
    }

    fn barrier(
        &self,
        image: vk::Image,
        aspect: vk::ImageAspectFlags,
        layers: u32,
        from: vk::ImageLayout,
        to: vk::ImageLayout,
    ) {
        let all = vk::PipelineStageFlags2::ALL_COMMANDS;
        let b = [vk::ImageMemoryBarrier2::default()
            .src_stage_mask(all)
            .src_access_mask(vk::AccessFlags2::MEMORY_WRITE)
            .dst_stage_mask(all)
            .dst_access_mask(vk::AccessFlags2::MEMORY_READ | vk::AccessFlags2::MEMORY_WRITE)
            .old_layout(from)
            .new_layout(to)
            .image(image)
            .subresource_range(
                vk::ImageSubresourceRange::default().aspect_mask(aspect).level_count(1).layer_count(layers),
            )];
        // SAFETY: called while `self.cmd` is recording; `image` is live.
        unsafe {
            self.device.cmd_pipeline_barrier2(self.cmd, &vk::DependencyInfo::default().image_memory_barriers(&b))
        };
    }

    fn begin_rendering(
        &self,
        color: vk::ImageView,
        depth: vk::ImageView,
        w: u32,
        h: u32,
        layers: u32,
        clear: [f32; 4],
    ) {
        let ca = [vk::RenderingAttachmentInfo::default()
            .image_view(color)
            .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::CLEAR)
            .store_op(vk::AttachmentStoreOp::STORE)
            .clear_value(vk::ClearValue { color: vk::ClearColorValue { float32: clear } })];
        let da = vk::RenderingAttachmentInfo::default()
            .image_view(depth)
            .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::CLEAR)
            .store_op(vk::AttachmentStoreOp::DONT_CARE)
            .clear_value(vk::ClearValue { depth_stencil: vk::ClearDepthStencilValue { depth: 1.0, stencil: 0 } });
        let area = vk::Rect2D { offset: vk::Offset2D::default(), extent: vk::Extent2D { width: w, height: h } };
        let info = vk::RenderingInfo::default()
            .render_area(area)
            .layer_count(layers)
            .color_attachments(&ca)
            .depth_attachment(&da);
        let viewport =
            vk::Viewport { x: 0.0, y: 0.0, width: w as f32, height: h as f32, min_depth: 0.0, max_depth: 1.0 };
        // SAFETY: recording; the views are live and in the layouts named above.
        unsafe {
            self.device.cmd_begin_rendering(self.cmd, &info);
            self.device.cmd_set_viewport(self.cmd, 0, &[viewport]);
            self.device.cmd_set_scissor(self.cmd, 0, &[area]);
        }
    }

    /// Renders one frame and waits for it (the floor's glFinish).
    pub fn frame(&mut self) -> Result<(), String> {
        let d = &self.device;
        let (ca, da) = (vk::ImageAspectFlags::COLOR, vk::ImageAspectFlags::DEPTH);
        use vk::ImageLayout as L;
        // SAFETY: the previous frame's fence was waited for, so the command buffer is not
        // in use and may be reset and re-recorded.
        unsafe {
            d.begin_command_buffer(
                self.cmd,
                &vk::CommandBufferBeginInfo::default().flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT),
            )
            .map_err(vk_err("begin"))?;
        }
        // Passes 1-6: one layered rendering into the cube, one instanced draw.
        self.barrier(self.cube, ca, 6, L::UNDEFINED, L::COLOR_ATTACHMENT_OPTIMAL);
        self.barrier(self.cube_depth, da, 6, L::UNDEFINED, L::DEPTH_ATTACHMENT_OPTIMAL);
        self.begin_rendering(self.cube_array_view, self.cube_depth_view, CM, CM, 6, [0.3, 0.3, 0.35, 1.0]);
        // SAFETY: recording inside the rendering begun above, with compatible pipelines.
        unsafe {
            d.cmd_bind_pipeline(self.cmd, vk::PipelineBindPoint::GRAPHICS, self.pipelines[0]);
            d.cmd_bind_descriptor_sets(self.cmd, vk::PipelineBindPoint::GRAPHICS, self.layout, 0, &[self.set], &[]);
            d.cmd_bind_vertex_buffers(self.cmd, 0, &[self.env_vb], &[0]);
            d.cmd_draw(self.cmd, self.env_count, 6, 0, 0);
            d.cmd_end_rendering(self.cmd);
        }
        self.barrier(self.cube, ca, 6, L::COLOR_ATTACHMENT_OPTIMAL, L::SHADER_READ_ONLY_OPTIMAL);
        // Pass 7: environment and the reflecting sphere at 1024×768.
        self.barrier(self.color, ca, 1, L::UNDEFINED, L::COLOR_ATTACHMENT_OPTIMAL);
        self.barrier(self.depth, da, 1, L::UNDEFINED, L::DEPTH_ATTACHMENT_OPTIMAL);
        self.begin_rendering(self.color_view, self.depth_view, W, H, 1, [0.0, 0.0, 0.0, 1.0]);
        // SAFETY: as above; the cube is in SHADER_READ_ONLY_OPTIMAL as the descriptor says.
        unsafe {
            d.cmd_bind_pipeline(self.cmd, vk::PipelineBindPoint::GRAPHICS, self.pipelines[1]);
            d.cmd_bind_descriptor_sets(self.cmd, vk::PipelineBindPoint::GRAPHICS, self.layout, 0, &[self.set], &[]);
            d.cmd_bind_vertex_buffers(self.cmd, 0, &[self.env_vb], &[0]);
            d.cmd_draw(self.cmd, self.env_count, 1, 0, 6);
            d.cmd_bind_pipeline(self.cmd, vk::PipelineBindPoint::GRAPHICS, self.pipelines[2]);
            d.cmd_bind_vertex_buffers(self.cmd, 0, &[self.sphere_vb], &[0]);
            d.cmd_draw(self.cmd, self.sphere_count, 1, 0, 0);
            d.cmd_end_rendering(self.cmd);
            d.end_command_buffer(self.cmd).map_err(vk_err("end"))?;
            let cmds = [self.cmd];
            let submit = [vk::SubmitInfo::default().command_buffers(&cmds)];
            d.queue_submit(self.queue, &submit, self.fence).map_err(vk_err("submit"))?;
            d.wait_for_fences(&[self.fence], true, u64::MAX).map_err(vk_err("wait"))?;
            d.reset_fences(&[self.fence]).map_err(vk_err("reset fence"))?;
        }
        Ok(())
    }

    /// Triangles drawn per frame: (into the cube, in the final pass).
    pub fn triangles(&self) -> (u32, u32) {
        (self.env_count / 3 * 6, (self.env_count + self.sphere_count) / 3)
    }
}

impl Drop for Floor {
    fn drop(&mut self) {
        // SAFETY: the device is idled first; every object was created from it (or the
        // instance) and is destroyed exactly once, children before parents.
        unsafe {
            let _ = self.device.device_wait_idle();
            self.device.destroy_fence(self.fence, None);
            self.device.destroy_command_pool(self.pool, None);
            for p in self.pipelines {
                self.device.destroy_pipeline(p, None);
            }
            self.device.destroy_descriptor_pool(self.desc_pool, None);
            self.device.destroy_pipeline_layout(self.layout, None);
            self.device.destroy_descriptor_set_layout(self.set_layout, None);
            self.device.destroy_sampler(self.sampler, None);
            for &v in &self.views {
                self.device.destroy_image_view(v, None);
            }
            for i in &self.images {
                self.device.destroy_image(i.image, None);
                self.device.free_memory(i.memory, None);
            }
            for &(b, m) in &self.buffers {
                self.device.destroy_buffer(b, None);
                self.device.free_memory(m, None);
            }
            self.device.destroy_device(None);
            if let Some((du, m)) = &self.debug {
                du.destroy_debug_utils_messenger(*m, None);
            }
            self.instance.destroy_instance(None);
        }
    }
}
