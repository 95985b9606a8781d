//! The load's path along the beam: s(t) = s₀ + v₀t + a t²/2 (docs/theory.md §3).

/// Constant-acceleration motion along the beam axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadMotion {
    pub start_m: f64,
    pub speed_m_per_s: f64,
    pub acceleration_m_per_s2: f64,
}

impl LoadMotion {
    pub fn position_m(&self, t_s: f64) -> f64 {
        self.start_m + t_s * (self.speed_m_per_s + 0.5 * self.acceleration_m_per_s2 * t_s)
    }

    /// ṡ(t).
    pub fn speed_at_m_per_s(&self, t_s: f64) -> f64 {
        self.speed_m_per_s + self.acceleration_m_per_s2 * t_s
    }

    /// The time at which the load reaches x = `length_m`, or `None` if it
    /// never does moving forward (it stops, or it does not move at all).
    pub fn exit_time_s(&self, length_m: f64) -> Option<f64> {
        self.arrival_time_s(length_m)
    }

    /// The time at which the load reaches x = `x_m` (> start), if it does.
    pub fn arrival_time_s(&self, x_m: f64) -> Option<f64> {
        let distance = x_m - self.start_m;
        let (v, a) = (self.speed_m_per_s, self.acceleration_m_per_s2);
        if distance.is_nan() || distance <= 0.0 || v < 0.0 {
            return None;
        }
        let discriminant = v * v + 2.0 * a * distance;
        if discriminant.is_nan() || discriminant <= 0.0 {
            return None;
        }
        // √(v² + 2ad) without overflow where the terms are huge.
        let root = if discriminant.is_finite() {
            discriminant.sqrt()
        } else {
            let scale = v
                .max(std::f64::consts::SQRT_2 * a.abs().sqrt() * distance.sqrt())
                .max(f64::MIN_POSITIVE);
            scale * ((v / scale).powi(2) + 2.0 * (a / scale) * (distance / scale)).sqrt()
        };
        // 2d / (v + √(v² + 2ad)): the root of s(t) = L without cancellation.
        let t = 2.0 * distance / (v + root);
        (t.is_finite() && t > 0.0).then_some(t)
    }
}
