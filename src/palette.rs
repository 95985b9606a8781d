//! The colours of the picture and the plots (sRGB), in one place: the
//! renderer, the window's panels and the studies' PNGs take them from here,
//! so that a curve has the same colour wherever it is drawn.

pub const INERTIAL: [u8; 3] = [0, 114, 189];
pub const GRAVITY_ONLY: [u8; 3] = [217, 83, 25];
pub const EULER: [u8; 3] = [119, 172, 48];
pub const FEM: [u8; 3] = [126, 47, 142];
/// The projectile: a saturated red-orange no other part of the picture uses.
pub const PROJECTILE: [u8; 3] = [255, 64, 0];
pub const BARREL: [u8; 3] = [118, 128, 140];
/// The cut faces of the cutaway view.
pub const SECTION: [u8; 3] = [196, 180, 150];
pub const SUPPORT: [u8; 3] = [70, 70, 78];
pub const BACKGROUND_TOP: [u8; 3] = [250, 251, 253];
pub const BACKGROUND_BOTTOM: [u8; 3] = [222, 228, 236];
/// Observation points, in turn (Okabe–Ito colours the others do not use).
pub const PROBES: [[u8; 3]; 5] = [
    [0, 158, 115],
    [204, 121, 167],
    [230, 159, 0],
    [86, 180, 233],
    [60, 60, 60],
];

/// The colour of observation point i.
pub fn probe(i: usize) -> [u8; 3] {
    PROBES[i % PROBES.len()]
}
