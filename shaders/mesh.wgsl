// The beam, the projectile and the supports: lit triangles, and a vertical
// gradient behind them. Colours are linear; the target is sRGB, so the
// hardware encodes them on write.

struct Globals {
    clip_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    // Direction towards the key light (w unused).
    light: vec4<f32>,
    background_top: vec4<f32>,
    background_bottom: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    var out: MeshOut;
    out.clip = globals.clip_from_world * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.color = v.color;
    return out;
}

@fragment
fn fs_mesh(f: MeshOut) -> @location(0) vec4<f32> {
    let to_eye = normalize(globals.eye.xyz - f.world);
    var n = normalize(f.normal);
    // Two-sided: the cutaway shows the bore from inside.
    if (dot(n, to_eye) < 0.0) {
        n = -n;
    }
    let l = normalize(globals.light.xyz);
    let h = normalize(l + to_eye);
    // Key light, a cool fill from below, sky/ground ambient, Blinn highlight.
    let key = max(dot(n, l), 0.0);
    let fill = 0.25 * max(dot(n, normalize(vec3<f32>(-0.4, -0.6, 0.7))), 0.0);
    let ambient = mix(0.18, 0.32, 0.5 + 0.5 * n.y);
    let specular = 0.25 * pow(max(dot(n, h), 0.0), 48.0);
    let lit = f.color.rgb * (ambient + 0.75 * key + fill) + vec3<f32>(specular);
    return vec4<f32>(lit, 1.0);
}

struct BackgroundOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) height: f32,
};

// One triangle covering the viewport.
@vertex
fn vs_background(@builtin(vertex_index) index: u32) -> BackgroundOut {
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    var out: BackgroundOut;
    out.clip = vec4<f32>(x, y, 1.0, 1.0);
    out.height = 0.5 * (y + 1.0);
    return out;
}

@fragment
fn fs_background(f: BackgroundOut) -> @location(0) vec4<f32> {
    let t = clamp(f.height, 0.0, 1.0);
    return vec4<f32>(mix(globals.background_bottom.rgb, globals.background_top.rgb, t), 1.0);
}
