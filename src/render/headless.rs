//! Offscreen rendering: a device without a window, a texture to draw into,
//! and the pixels read back (rows padded to 256 bytes) as an RGBA image or a
//! PNG. Works on any adapter, Mesa's llvmpipe included.

use std::path::Path;

use super::overlay::FrameLayout;
use super::renderer::Renderer;
use super::scene::Scene;

/// The offscreen target format: sRGB, so colours are right.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no graphics adapter was found ({0}); on a machine without a GPU, install Mesa's software rasteriser (Debian: mesa-vulkan-drivers)"
    )]
    NoAdapter(String),
    #[error("the graphics device could not be opened: {0}")]
    NoDevice(String),
    #[error("the frame could not be read back: {0}")]
    Readback(String),
    #[error("nothing is drawn yet")]
    NotDrawn,
    #[error("the image size {0}×{1} is outside 16×16 to {2}×{2}")]
    BadSize(u32, u32, u32),
    #[error("cannot write {path}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

/// An image read back: RGBA8, sRGB, row-major from the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Image {
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = 4 * (y as usize * self.width as usize + x as usize);
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }

    pub fn write_png(&self, path: &Path) -> Result<(), RenderError> {
        let error = |source: std::io::Error| RenderError::Write {
            path: path.display().to_string(),
            source,
        };
        // Written whole or not at all (a temporary file, then a rename).
        crate::files::write_atomically(path, |file| {
            let mut encoder = png::Encoder::new(file, self.width, self.height);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
            let mut writer = encoder.write_header().map_err(std::io::Error::other)?;
            writer
                .write_image_data(&self.rgba)
                .map_err(std::io::Error::other)?;
            writer.finish().map_err(std::io::Error::other)
        })
        .map_err(error)
    }

    pub fn read_png(path: &Path) -> std::io::Result<Image> {
        let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path)?));
        let mut reader = decoder.read_info().map_err(std::io::Error::other)?;
        let mut buffer = vec![0; reader.output_buffer_size().unwrap_or(0)];
        let info = reader
            .next_frame(&mut buffer)
            .map_err(std::io::Error::other)?;
        let rgba = match info.color_type {
            png::ColorType::Rgba => buffer[..info.buffer_size()].to_vec(),
            png::ColorType::Rgb => buffer[..info.buffer_size()]
                .chunks(3)
                .flat_map(|c| [c[0], c[1], c[2], 255])
                .collect(),
            other => {
                return Err(std::io::Error::other(format!(
                    "unsupported PNG colour type {other:?}"
                )));
            }
        };
        Ok(Image {
            width: info.width,
            height: info.height,
            rgba,
        })
    }
}

/// A window-less device with a renderer: make once, render many frames.
pub struct Headless {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub renderer: Renderer,
    /// E.g. "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)".
    pub adapter_name: String,
}

pub const MAX_SIZE: u32 = 8192;

impl Headless {
    /// On the best adapter the machine has.
    pub fn new() -> Result<Headless, RenderError> {
        Headless::with_adapter(false)
    }

    /// On a software adapter (Mesa's llvmpipe): the same pixels on every
    /// machine, for golden images.
    pub fn software() -> Result<Headless, RenderError> {
        Headless::with_adapter(true)
    }

    fn with_adapter(software: bool) -> Result<Headless, RenderError> {
        // Vulkan, Metal or DX12 first; OpenGL (whose EGL probing is noisy
        // without a display) only if none of them has an adapter.
        let request = |backends: wgpu::Backends| {
            let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
            descriptor.backends &= backends;
            let instance = wgpu::Instance::new(descriptor);
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: software,
                compatible_surface: None,
                ..Default::default()
            }))
        };
        let adapter = request(wgpu::Backends::PRIMARY)
            .or_else(|_| request(wgpu::Backends::GL))
            .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let info = adapter.get_info();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("stepbeam headless"),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoDevice(e.to_string()))?;
        // 4× MSAA where the adapter allows it for the format.
        let samples = if adapter
            .get_texture_format_features(FORMAT)
            .flags
            .sample_count_supported(4)
        {
            4
        } else {
            1
        };
        let renderer = Renderer::new(&device, FORMAT, samples);
        Ok(Headless {
            device,
            queue,
            renderer,
            adapter_name: format!("{} ({:?})", info.name, info.backend),
        })
    }

    /// Renders `scene` at `size_px` and reads the pixels back.
    pub fn render(
        &mut self,
        scene: &Scene,
        size_px: [u32; 2],
    ) -> Result<(Image, FrameLayout), RenderError> {
        let [width, height] = size_px;
        if !(16..=MAX_SIZE).contains(&width) || !(16..=MAX_SIZE).contains(&height) {
            return Err(RenderError::BadSize(width, height, MAX_SIZE));
        }
        let extent = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen"),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let ppp = Renderer::pixels_per_point_for(size_px);
        let layout = self
            .renderer
            .render(&self.device, &self.queue, &view, size_px, ppp, scene);

        let image = read_back(&self.device, &self.queue, &texture, size_px)?;
        Ok((image, layout))
    }
}

/// Copies a texture (RGBA8, COPY_SRC) into an [`Image`]; rows are padded to
/// 256 bytes on the way.
pub fn read_back(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    [width, height]: [u32; 2],
) -> Result<Image, RenderError> {
    let extent = wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    };
    // Rows padded to COPY_BYTES_PER_ROW_ALIGNMENT.
    let unpadded = 4 * width;
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let padded = unpadded.div_ceil(align) * align;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: (padded * height) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("readback"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        extent,
    );
    queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let mut rgba = Vec::with_capacity((unpadded * height) as usize);
    for row in data.chunks(padded as usize) {
        rgba.extend_from_slice(&row[..unpadded as usize]);
    }
    drop(data);
    buffer.unmap();
    Ok(Image {
        width,
        height,
        rgba,
    })
}
