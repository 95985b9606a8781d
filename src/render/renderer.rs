//! The renderer: draws a [`Scene`] into any texture view of its target
//! format, a window's surface or an offscreen texture alike. Pass 1 draws
//! the background and the lit mesh into the 3D viewport, multisampled with a
//! depth buffer and resolved into the target; pass 2 draws the 2D layer
//! (plot, captions) with egui-wgpu on top.

use bytemuck::{Pod, Zeroable};
use egui::{LayerId, ViewportId, ViewportInfo};
use glam::Vec3;
use wgpu::util::DeviceExt;

use super::mesh::{self, MeshOptions, Vertex, linear};
use super::overlay::{self, FrameLayout};
use super::scene::Scene;
use crate::palette as colors;

pub const SHADER: &str = include_str!("../../shaders/mesh.wgsl");
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct Globals {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    light: [f32; 4],
    background_top: [f32; 4],
    background_bottom: [f32; 4],
}

/// Multisampled colour and depth attachments for one size.
struct Attachments {
    size: [u32; 2],
    color: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

pub struct Renderer {
    target_format: wgpu::TextureFormat,
    sample_count: u32,
    mesh_pipeline: wgpu::RenderPipeline,
    background_pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    attachments: Option<Attachments>,
    egui_context: egui::Context,
    egui_renderer: egui_wgpu::Renderer,
    pub mesh_options: MeshOptions,
}

impl Renderer {
    /// A renderer for targets of `target_format` (best an sRGB one: the
    /// shaders write linear colour), multisampled `sample_count` times.
    pub fn new(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        sample_count: u32,
    ) -> Renderer {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("stepbeam mesh"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("globals"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("stepbeam"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let multisample = wgpu::MultisampleState {
            count: sample_count,
            ..Default::default()
        };
        let color_target = [Some(wgpu::ColorTargetState {
            format: target_format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        })];
        let vertex_layout = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4],
        };
        let mesh_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("mesh"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_mesh"),
                buffers: &[Some(vertex_layout)],
                compilation_options: Default::default(),
            },
            primitive: wgpu::PrimitiveState {
                // Two-sided: the cutaway shows inner surfaces.
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample,
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_mesh"),
                targets: &color_target,
                compilation_options: Default::default(),
            }),
            multiview_mask: None,
            cache: None,
        });
        let background_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("background"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_background"),
                buffers: &[],
                compilation_options: Default::default(),
            },
            primitive: Default::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(false),
                depth_compare: Some(wgpu::CompareFunction::Always),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample,
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_background"),
                targets: &color_target,
                compilation_options: Default::default(),
            }),
            multiview_mask: None,
            cache: None,
        });
        let empty = |usage, label| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: &[0; 64],
                usage: usage | wgpu::BufferUsages::COPY_DST,
            })
        };
        let egui_renderer =
            egui_wgpu::Renderer::new(device, target_format, egui_wgpu::RendererOptions::default());
        Renderer {
            target_format,
            sample_count,
            mesh_pipeline,
            background_pipeline,
            globals,
            bind_group,
            vertices: empty(wgpu::BufferUsages::VERTEX, "vertices"),
            indices: empty(wgpu::BufferUsages::INDEX, "indices"),
            attachments: None,
            egui_context: egui::Context::default(),
            egui_renderer,
            mesh_options: MeshOptions::default(),
        }
    }

    pub fn target_format(&self) -> wgpu::TextureFormat {
        self.target_format
    }

    /// Points per pixel for a frame: 720 pixels high is one point per pixel.
    pub fn pixels_per_point_for(size_px: [u32; 2]) -> f32 {
        (size_px[1] as f32 / 720.0).clamp(0.75, 4.0)
    }

    /// Draws `scene` into `target` (of size `size_px`), submits, and returns
    /// where the parts of the frame went.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        pixels_per_point: f32,
        scene: &Scene,
    ) -> FrameLayout {
        let size_px = [size_px[0].max(1), size_px[1].max(1)];
        // The 2D layer first: it decides the layout.
        let (paint_jobs, textures, layout) =
            prepare_overlay(&self.egui_context, scene, size_px, pixels_per_point);

        // The mesh.
        let mesh = mesh::build(scene, &self.mesh_options);
        self.upload(device, queue, &mesh.vertices, &mesh.indices);
        let vp = layout.viewport;
        let aspect = (vp.width() / vp.height()).max(1e-3);
        let eye: Vec3 = scene.camera.eye();
        let globals = Globals {
            clip_from_world: scene.camera.clip_from_world(aspect).to_cols_array_2d(),
            eye: [eye.x, eye.y, eye.z, 1.0],
            light: [0.35, 0.8, 0.6, 0.0],
            background_top: linear(colors::BACKGROUND_TOP),
            background_bottom: linear(colors::BACKGROUND_BOTTOM),
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        self.ensure_attachments(device, size_px);
        let attachments = self
            .attachments
            .as_ref()
            .expect("attachments were just made");

        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        {
            let (view, resolve) = match &attachments.color {
                Some(msaa) => (msaa, Some(target)),
                None => (target, None),
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("3d"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &attachments.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let ppp = pixels_per_point;
            pass.set_viewport(
                vp.left() * ppp,
                vp.top() * ppp,
                (vp.width() * ppp).max(1.0),
                (vp.height() * ppp).max(1.0),
                0.0,
                1.0,
            );
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_pipeline(&self.background_pipeline);
            pass.draw(0..3, 0..1);
            if !mesh.indices.is_empty() {
                pass.set_pipeline(&self.mesh_pipeline);
                pass.set_vertex_buffer(0, self.vertices.slice(..));
                pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.indices.len() as u32, 0, 0..1);
            }
        }

        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size_px,
            pixels_per_point,
        };
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.egui_renderer.update_texture(device, queue, *id, delta);
            }
        }
        let extra =
            self.egui_renderer
                .update_buffers(device, queue, &mut encoder, &paint_jobs, &screen);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("2d"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            self.egui_renderer
                .render(&mut pass.forget_lifetime(), &paint_jobs, &screen);
        }
        for id in &textures.free {
            self.egui_renderer.free_texture(id);
        }
        queue.submit(extra.into_iter().chain(std::iter::once(encoder.finish())));
        layout
    }

    fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        vertices: &[Vertex],
        indices: &[u32],
    ) {
        let (vb, ib) = (
            bytemuck::cast_slice(vertices),
            bytemuck::cast_slice(indices),
        );
        if vb.len() as u64 > self.vertices.size() {
            self.vertices = grown(device, "vertices", wgpu::BufferUsages::VERTEX, vb.len());
        }
        if ib.len() as u64 > self.indices.size() {
            self.indices = grown(device, "indices", wgpu::BufferUsages::INDEX, ib.len());
        }
        queue.write_buffer(&self.vertices, 0, vb);
        queue.write_buffer(&self.indices, 0, ib);
    }

    fn ensure_attachments(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if self.attachments.as_ref().is_some_and(|a| a.size == size) {
            return;
        }
        let texture = |format, samples, label| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width: size[0],
                        height: size[1],
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        self.attachments = Some(Attachments {
            size,
            color: (self.sample_count > 1)
                .then(|| texture(self.target_format, self.sample_count, "msaa colour")),
            depth: texture(DEPTH_FORMAT, self.sample_count, "depth"),
        });
    }
}

/// The 2D layer of a frame, tessellated: the CPU half of the overlay, and
/// the layout it decides. `context` supplies the fonts.
pub fn prepare_overlay(
    context: &egui::Context,
    scene: &Scene,
    size_px: [u32; 2],
    pixels_per_point: f32,
) -> (
    Vec<egui::ClippedPrimitive>,
    egui::TexturesDelta,
    FrameLayout,
) {
    let mut raw = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(size_px[0] as f32, size_px[1] as f32) / pixels_per_point,
        )),
        ..Default::default()
    };
    raw.viewports.insert(
        ViewportId::ROOT,
        ViewportInfo {
            native_pixels_per_point: Some(pixels_per_point),
            ..Default::default()
        },
    );
    context.begin_pass(raw);
    let (shapes, layout) = overlay::shapes(scene, size_px, pixels_per_point, context);
    context.layer_painter(LayerId::background()).extend(shapes);
    let output = context.end_pass();
    let jobs = context.tessellate(output.shapes, output.pixels_per_point);
    (jobs, output.textures_delta, layout)
}

/// A buffer of at least `bytes`, rounded up to a power of two.
fn grown(
    device: &wgpu::Device,
    label: &str,
    usage: wgpu::BufferUsages,
    bytes: usize,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: (bytes.next_power_of_two().max(256)) as u64,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
