//! The window: winit's event loop, a wgpu surface that survives resizing,
//! minimising and outdated or lost surfaces, egui over it, and the 3D view
//! drawn by the renderer into a texture the central panel shows.

use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use winit::application::ApplicationHandler;
use winit::dpi::{LogicalSize, PhysicalSize};
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Fullscreen, Window, WindowId};

use super::messages::error_chain;
use super::panels::{Action, AppState, Source};
use super::simulation::Simulation;
use crate::render::headless::{self, RenderError};
use crate::render::{Renderer, Scene};
use crate::scenario::Scenario;

/// The 3D view's texture format: sRGB, as the renderer wants.
const VIEW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

#[derive(Debug, Clone)]
pub struct Options {
    /// Where the scenario came from (the title bar names it).
    pub source: Source,
    /// Milliseconds of the transit per second of wall time.
    pub slow_motion_ms_per_s: f64,
    /// Or a lesson's pace: the transit lasts this many seconds on screen.
    pub pace_s: Option<f64>,
    /// Close after this many frames (the smoke test of CI).
    pub exit_after_frames: Option<u64>,
    /// Keep each drawn frame's caption and wall time (for a test that
    /// checks the playback rate from outside).
    pub log_frames: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            source: Source::Preset("paper".into()),
            slow_motion_ms_per_s: super::simulation::DEFAULT_SLOW_MOTION * 1e3,
            pace_s: None,
            exit_after_frames: None,
            log_frames: false,
        }
    }
}

/// What a session did, for the smoke test and the README's figures.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    pub frames: u64,
    pub adapter: String,
    /// Mean wall time of a redraw (UI, 3D view, present).
    pub mean_frame: Duration,
    /// From a scenario change to its first frame (the last one seen).
    pub last_scenario_latency: Option<Duration>,
    /// With `log_frames`: each frame's wall time from the first (s) and
    /// the caption it drew.
    pub frame_log: Vec<(f64, String)>,
}

#[derive(Debug, thiserror::Error)]
pub enum WindowError {
    #[error("cannot open a window ({0}); the command-line tools work without one: stepbeam --help")]
    NoDisplay(String),
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error("the window's surface cannot be used: {0}")]
    Surface(String),
}

/// winit's error as a user should read it: its "os error at
/// <source file>:<line>: " prefix (a path inside the cargo registry) left
/// out.
fn platform_message(error: impl std::fmt::Display) -> String {
    let text = error.to_string();
    match text.strip_prefix("os error at ") {
        Some(rest) => rest.split_once(": ").map_or(text.clone(), |(_, message)| {
            message.trim_end_matches('.').to_string()
        }),
        None => text,
    }
}

/// Asks the event loop to redraw: sent by the simulation thread.
#[derive(Debug, Clone, Copy)]
struct Wake;

/// Opens the window on `scenario` and runs until it is closed.
pub fn run(scenario: Scenario, options: Options) -> Result<Summary, WindowError> {
    let event_loop = EventLoop::<Wake>::with_user_event()
        .build()
        .map_err(|e| WindowError::NoDisplay(platform_message(e)))?;
    event_loop.set_control_flow(ControlFlow::Wait);
    let proxy = event_loop.create_proxy();
    let simulation = Simulation::spawn(scenario.clone(), move || {
        let _ = proxy.send_event(Wake);
    })
    .map_err(|e| WindowError::NoDisplay(format!("cannot start the simulation thread: {e}")))?;
    let mut state = AppState::from_source(scenario, options.source.clone());
    state.set_slow_motion(options.slow_motion_ms_per_s);
    if let Some(pace_s) = options.pace_s {
        state.set_pace(Some(pace_s));
    }
    let mut app = App {
        state,
        simulation,
        options,
        context: egui::Context::default(),
        window: None,
        gpu: None,
        egui_winit: None,
        error: None,
        summary: Summary::default(),
        frame_time_total: Duration::ZERO,
        next_repaint: None,
        started: Instant::now(),
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| WindowError::NoDisplay(platform_message(e)))?;
    match app.error.take() {
        Some(e) => Err(e),
        None => Ok(app.summary),
    }
}

struct ViewTarget {
    texture: wgpu::Texture,
    /// The sRGB view the renderer draws through.
    view: wgpu::TextureView,
    id: egui::TextureId,
    size: [u32; 2],
}

struct Gpu {
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    egui_renderer: egui_wgpu::Renderer,
    scene: Renderer,
    view: Option<ViewTarget>,
}

struct App {
    state: AppState,
    simulation: Simulation,
    options: Options,
    context: egui::Context,
    window: Option<Arc<Window>>,
    gpu: Option<Gpu>,
    egui_winit: Option<egui_winit::State>,
    error: Option<WindowError>,
    summary: Summary,
    frame_time_total: Duration,
    next_repaint: Option<Instant>,
    started: Instant,
}

impl App {
    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), WindowError> {
        // Logical sizes, so that a HiDPI screen gets the same layout: 1440 ×
        // 900, or the screen where it is smaller. Below the minimum the side
        // panels would squeeze the view (they fold from the top bar, and F11
        // folds them away for a small projector).
        let (mut width, mut height) = (1440.0_f64, 900.0_f64);
        if let Some(monitor) = event_loop.primary_monitor() {
            let screen: LogicalSize<f64> = monitor.size().to_logical(monitor.scale_factor());
            width = width.min(screen.width);
            height = height.min(screen.height);
        }
        let attributes = Window::default_attributes()
            .with_title(self.state.window_title())
            .with_inner_size(LogicalSize::new(width.max(1000.0), height.max(620.0)))
            .with_min_inner_size(LogicalSize::new(1000.0, 620.0));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| WindowError::NoDisplay(platform_message(e)))?,
        );
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| WindowError::Surface(e.to_string()))?;
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let info = adapter.get_info();
        self.summary.adapter = format!("{} ({:?})", info.name, info.backend);
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("stepbeam window"),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoDevice(e.to_string()))?;
        let caps = surface.get_capabilities(&adapter);
        // An sRGB format: the renderer writes linear colour.
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| f.is_srgb())
            .or_else(|| caps.formats.first().copied())
            .ok_or_else(|| WindowError::Surface("no surface format".into()))?;
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: vec![],
        };
        if size.width > 0 && size.height > 0 {
            surface.configure(&device, &config);
        }
        let samples = if adapter
            .get_texture_format_features(VIEW_FORMAT)
            .flags
            .sample_count_supported(4)
        {
            4
        } else {
            1
        };
        let egui_renderer =
            egui_wgpu::Renderer::new(&device, format, egui_wgpu::RendererOptions::default());
        let scene = Renderer::new(&device, VIEW_FORMAT, samples);
        self.egui_winit = Some(egui_winit::State::new(
            self.context.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(device.limits().max_texture_dimension_2d as usize),
        ));
        self.gpu = Some(Gpu {
            surface,
            device,
            queue,
            config,
            egui_renderer,
            scene,
            view: None,
        });
        self.window = Some(window);
        Ok(())
    }

    /// Reconfigures the surface; never at 0×0 (a minimised window).
    fn resize(&mut self, size: PhysicalSize<u32>) {
        if let Some(gpu) = &mut self.gpu
            && size.width > 0
            && size.height > 0
        {
            gpu.config.width = size.width;
            gpu.config.height = size.height;
            gpu.surface.configure(&gpu.device, &gpu.config);
        }
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) {
        let started = Instant::now();
        let (Some(window), Some(gpu), Some(egui_winit)) =
            (&self.window, &mut self.gpu, &mut self.egui_winit)
        else {
            return;
        };
        for event in self.simulation.events() {
            if let super::simulation::Event::Prepared { latency, .. } = event {
                self.summary.last_scenario_latency = Some(latency);
            }
            self.state.event(&event);
        }
        if let Some(frame) = self.simulation.latest_frame() {
            self.state.receive(frame);
        }
        let frame_wall_s = self.started.elapsed().as_secs_f64();
        let size = window.inner_size();
        if size.width == 0 || size.height == 0 {
            return;
        }

        // The UI.
        let input = egui_winit.take_egui_input(window);
        let view_id = gpu.view.as_ref().map(|v| v.id);
        let output = self.context.run_ui(input, |ui| self.state.ui(ui, view_id));
        egui_winit.handle_platform_output(window, output.platform_output);
        let ppp = output.pixels_per_point;
        for action in self.state.take_actions() {
            handle(action, &mut self.state, &self.simulation, window, gpu);
        }

        // The 3D view, into its texture.
        let view_size = self.state.view_size_px;
        ensure_view(gpu, view_size);
        if let Some(view) = &gpu.view
            && let Some(scene) = self.state.scene(view.size, ppp)
        {
            gpu.scene
                .render(&gpu.device, &gpu.queue, &view.view, view.size, ppp, &scene);
            if self.options.log_frames {
                self.summary
                    .frame_log
                    .push((frame_wall_s, scene.title.clone()));
            }
        }

        // The window.
        let target = match gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) => t,
            wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
                gpu.surface.configure(&gpu.device, &gpu.config);
                t
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                gpu.surface.configure(&gpu.device, &gpu.config);
                window.request_redraw();
                return;
            }
            wgpu::CurrentSurfaceTexture::Timeout
            | wgpu::CurrentSurfaceTexture::Occluded
            | wgpu::CurrentSurfaceTexture::Validation => return,
        };
        let target_view = target.texture.create_view(&Default::default());
        let jobs = self.context.tessellate(output.shapes, ppp);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [gpu.config.width, gpu.config.height],
            pixels_per_point: ppp,
        };
        for (id, deltas) in &output.textures_delta.set {
            for delta in deltas {
                gpu.egui_renderer
                    .update_texture(&gpu.device, &gpu.queue, *id, delta);
            }
        }
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("window"),
            });
        let extra =
            gpu.egui_renderer
                .update_buffers(&gpu.device, &gpu.queue, &mut encoder, &jobs, &screen);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &target_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            gpu.egui_renderer
                .render(&mut pass.forget_lifetime(), &jobs, &screen);
        }
        for id in &output.textures_delta.free {
            gpu.egui_renderer.free_texture(id);
        }
        gpu.queue
            .submit(extra.into_iter().chain(std::iter::once(encoder.finish())));
        window.pre_present_notify();
        gpu.queue.present(target);

        self.summary.frames += 1;
        self.frame_time_total += started.elapsed();
        self.summary.mean_frame = self.frame_time_total / self.summary.frames as u32;
        self.state.adapter_line = format!(
            "{} · frame {:.1} ms{}",
            self.summary.adapter,
            self.summary.mean_frame.as_secs_f64() * 1e3,
            self.summary
                .last_scenario_latency
                .map_or(String::new(), |l| format!(
                    " · last change analysed in {:.2} ms",
                    l.as_secs_f64() * 1e3
                ))
        );
        if self
            .options
            .exit_after_frames
            .is_some_and(|n| self.summary.frames >= n)
        {
            event_loop.exit();
            return;
        }
        // egui asks for repaints (animations, tooltips) with a delay.
        let delay = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map_or(Duration::MAX, |v| v.repaint_delay);
        if delay.is_zero() || self.options.exit_after_frames.is_some() {
            window.request_redraw();
        } else if delay < Duration::from_secs(3600) {
            self.next_repaint = Some(Instant::now() + delay);
        }
    }
}

/// A view texture of the central panel's size (re-made when it changes).
fn ensure_view(gpu: &mut Gpu, size: [u32; 2]) {
    let size = [size[0].clamp(16, 8192), size[1].clamp(16, 8192)];
    if gpu.view.as_ref().is_some_and(|v| v.size == size) {
        return;
    }
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("3d view"),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: VIEW_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT
            | wgpu::TextureUsages::TEXTURE_BINDING
            | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[wgpu::TextureFormat::Rgba8Unorm],
    });
    let view = texture.create_view(&Default::default());
    // egui samples native textures as gamma-encoded values: give it a plain
    // (non-sRGB) view of the same sRGB bytes, or midtones would darken twice.
    let for_egui = texture.create_view(&wgpu::TextureViewDescriptor {
        format: Some(wgpu::TextureFormat::Rgba8Unorm),
        ..Default::default()
    });
    let id = match gpu.view.take() {
        Some(old) => {
            gpu.egui_renderer.update_egui_texture_from_wgpu_texture(
                &gpu.device,
                &for_egui,
                wgpu::FilterMode::Linear,
                old.id,
            );
            old.id
        }
        None => gpu.egui_renderer.register_native_texture(
            &gpu.device,
            &for_egui,
            wgpu::FilterMode::Linear,
        ),
    };
    gpu.view = Some(ViewTarget {
        texture,
        view,
        id,
        size,
    });
}

fn handle(
    action: Action,
    state: &mut AppState,
    simulation: &Simulation,
    window: &Window,
    gpu: &mut Gpu,
) {
    match action {
        Action::Simulate(command) => simulation.send(command),
        Action::SaveScenario(path) => state.save_to(&path),
        Action::LoadScenario(path) => state.load_from(&path),
        Action::ExportCsv(path) => state.export_to(&path),
        Action::Screenshot { path, size_px } => match screenshot(&path, size_px, state, gpu) {
            Ok(text) => state.messages.note(text),
            Err(e) => state
                .messages
                .error(format!("No screenshot: {}", error_chain(&e))),
        },
        Action::Fullscreen(on) => window.set_fullscreen(on.then_some(Fullscreen::Borderless(None))),
        Action::Title(title) => window.set_title(&title),
    }
}

/// The frame shown as PNG: the view as last drawn, or the same scene drawn
/// offscreen at `size_px` (as `stepbeam render --size` does).
fn screenshot(
    path: &Path,
    size_px: Option<[u32; 2]>,
    state: &AppState,
    gpu: &mut Gpu,
) -> Result<String, RenderError> {
    let Some(view) = &gpu.view else {
        return Err(RenderError::NotDrawn);
    };
    let image = match size_px {
        None => headless::read_back(&gpu.device, &gpu.queue, &view.texture, view.size)?,
        Some(size) => {
            // As `stepbeam render --size` draws it.
            let ppp = Renderer::pixels_per_point_for(size);
            let scene: Scene = state.scene(size, ppp).ok_or(RenderError::NotDrawn)?;
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("screenshot"),
                size: wgpu::Extent3d {
                    width: size[0],
                    height: size[1],
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: VIEW_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let target = texture.create_view(&Default::default());
            gpu.scene
                .render(&gpu.device, &gpu.queue, &target, size, ppp, &scene);
            headless::read_back(&gpu.device, &gpu.queue, &texture, size)?
        }
    };
    image.write_png(path)?;
    Ok(format!(
        "Wrote {} ({}×{})",
        path.display(),
        image.width,
        image.height
    ))
}

impl ApplicationHandler<Wake> for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_none()
            && let Err(e) = self.open(event_loop)
        {
            self.error = Some(e);
            event_loop.exit();
        }
    }

    fn user_event(&mut self, _event_loop: &ActiveEventLoop, _: Wake) {
        if let Some(window) = &self.window {
            window.request_redraw();
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let (Some(window), Some(egui_winit)) = (&self.window, &mut self.egui_winit) else {
            return;
        };
        let response = egui_winit.on_window_event(window, &event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                self.resize(size);
                if let Some(w) = &self.window {
                    w.request_redraw();
                }
            }
            WindowEvent::RedrawRequested => self.redraw(event_loop),
            _ => {
                if response.repaint {
                    window.request_redraw();
                }
            }
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        match self.next_repaint {
            Some(at) if at <= Instant::now() => {
                self.next_repaint = None;
                if let Some(w) = &self.window {
                    w.request_redraw();
                }
            }
            Some(at) => event_loop.set_control_flow(ControlFlow::WaitUntil(at)),
            None => event_loop.set_control_flow(ControlFlow::Wait),
        }
    }
}
