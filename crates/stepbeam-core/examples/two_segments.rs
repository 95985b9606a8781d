use stepbeam_core::{Beam, BeamTheory, ModeSet, MovingLoad, Segment, Supports, TransitSettings};

/// A cantilever of two steel tubes (1.5 m of 0.2 m with a 0.1 m bore, then
/// 1 m of 0.15 m with 0.08 m): its first three natural frequencies, and the
/// tip's deflection as a 10 kg mass at 100 m/s leaves it.
pub fn main() -> Result<(), Box<dyn std::error::Error>> {
    let beam = Beam::new(
        vec![Segment::tube(1.5, 0.1, 0.2), Segment::tube(1.0, 0.08, 0.15)],
        Supports::CANTILEVER,
    )?;
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8)?;
    let hz = modes.frequencies_hz();
    println!("first three: {:.2}, {:.2}, {:.2} Hz", hz[0], hz[1], hz[2]);
    let load = MovingLoad::at_speed(10.0, 100.0);
    let transit = stepbeam_core::simulate(&modes, &load, &TransitSettings::default())?;
    let exit = transit.exit();
    println!("tip at exit: {:.4} µm", exit.deflection_m * 1e6);
    Ok(())
}
