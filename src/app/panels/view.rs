//! The 3D view and plot in the middle: drag to orbit, scroll to zoom,
//! double-click for the default camera, click on the beam to add a point.

use egui::{Sense, Ui, vec2};

use super::AppState;
use crate::app::view::scene_of;
use crate::present::beam_geometry;
use crate::render::{FrameLayout, OrbitCamera, beam_x_at};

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
        let geometry = beam_geometry(&frame.analysis.scenario.beam);
        let layout = FrameLayout::new(self.view_size_px, ppp);
        let shape = layout.view_shape();
        // Framed only when a drag or a scroll takes the camera over.
        let (length_m, diameter_m) = (geometry.length_m(), geometry.max_outer_diameter_m());
        let default = move || OrbitCamera::framing(length_m, diameter_m, shape);
        if response.double_clicked() {
            self.camera = None;
        } else if response.clicked()
            && let Some(pointer) = response.interact_pointer_pos()
        {
            // A click on the beam adds an observation point there.
            let exaggeration =
                (!self.playback.auto_exaggeration).then_some(self.playback.exaggeration);
            let scene = scene_of(frame, self.camera, exaggeration, shape);
            let local = (pointer - response.rect.min).to_pos2();
            if let Some(x) = beam_x_at(&scene, &layout, local, 6.0) {
                self.add_probe(x);
            }
        } else if response.dragged() {
            let d = response.drag_delta();
            self.camera.get_or_insert_with(default).orbit(d.x, d.y);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.camera
                    .get_or_insert_with(default)
                    .zoom((-scroll * 0.002).exp());
            }
        }
    }
}
