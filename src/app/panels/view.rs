//! The view and plot in the middle: drag to orbit (3D) or pan (side view),
//! scroll to zoom, double-click for the default camera, click on the beam
//! to add a point.

use egui::{Sense, Ui, vec2};

use super::AppState;
use crate::app::view::scene_of;
use crate::present::ViewKind;
use crate::render::{FrameLayout, beam_x_at};

impl AppState {
    /// The 3D view and plot, as drawn by the renderer into `view`; drag to
    /// orbit, scroll to zoom, double-click for the default camera.
    pub(super) fn central(&mut self, ui: &mut Ui, view: Option<egui::TextureId>) {
        let size = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        self.view_size_px = [
            (size.x * ppp).round().max(1.0) as u32,
            (size.y * ppp).round().max(1.0) as u32,
        ];
        let response = match view {
            Some(texture) => ui.add(
                egui::Image::new(egui::load::SizedTexture::new(texture, size))
                    .sense(Sense::click_and_drag()),
            ),
            None => {
                let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
                ui.painter().text(
                    rect.center(),
                    egui::Align2::CENTER_CENTER,
                    "starting…",
                    egui::FontId::proportional(16.0),
                    ui.visuals().text_color(),
                );
                response
            }
        };
        if self.presentation {
            let corner = response.rect.right_top() + vec2(-150.0, 8.0);
            if ui
                .put(
                    egui::Rect::from_min_size(corner, vec2(142.0, 24.0)),
                    egui::Button::new("Leave presentation"),
                )
                .clicked()
            {
                self.set_presentation(ui.ctx(), false);
            }
        }
        let Some(frame) = &self.frame else {
            return;
        };
        let scroll = if response.hovered() {
            ui.input(|i| i.smooth_scroll_delta.y)
        } else {
            0.0
        };
        let acting =
            response.clicked() || response.dragged() || response.double_clicked() || scroll != 0.0;
        if !acting {
            return;
        }
        let layout = FrameLayout::new(self.view_size_px, ppp);
        let shape = layout.view_shape();
        // The camera is taken over from the scene as drawn.
        let scene = scene_of(frame, &self.view, shape);
        let framed = scene.camera;
        let in_mode = frame.mode.is_some();
        if response.double_clicked() {
            self.view.camera = None;
        } else if response.clicked()
            && let Some(pointer) = response.interact_pointer_pos()
        {
            // A click on the beam adds an observation point there.
            let local = (pointer - response.rect.min).to_pos2();
            if !in_mode && let Some(x) = beam_x_at(&scene, &layout, local, 6.0) {
                self.add_probe(x);
            }
        } else if response.dragged() {
            let d = response.drag_delta();
            let camera = self.view.camera.get_or_insert(framed);
            match self.view.kind {
                ViewKind::ThreeD => camera.orbit(d.x, d.y),
                ViewKind::Side => camera.pan(d.x, d.y, shape.height_points),
            }
        }
        if scroll != 0.0 {
            self.view
                .camera
                .get_or_insert(framed)
                .zoom((-scroll * 0.002).exp());
        }
    }
}
