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
        // 2d / (v + √(v² + 2ad)): the root of s(t) = L without cancellation,
        // halved below so that neither 2d nor the sum overflows.
        let t = distance / (0.5 * v + 0.5 * root);
        (t.is_finite() && t > 0.0).then_some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::LoadMotion;

    /// The arrival time is the root of s(t) = x, with no overflow on huge
    /// distances or speeds: checked against the closed forms d/v (no
    /// acceleration) and √(2d/a) (from rest).
    #[test]
    fn arrival_times_of_huge_and_ordinary_transits() {
        let steady = LoadMotion {
            start_m: 0.0,
            speed_m_per_s: 100.0,
            acceleration_m_per_s2: 0.0,
        };
        let t = steady.arrival_time_s(1e308).expect("finite");
        assert!((t / 1e306 - 1.0).abs() < 1e-15, "{t}");
        let t = steady.arrival_time_s(4.0).expect("finite");
        assert!((t - 0.04).abs() < 1e-16, "{t}");
        let from_rest = LoadMotion {
            start_m: 0.0,
            speed_m_per_s: 0.0,
            acceleration_m_per_s2: 2.0,
        };
        let t = from_rest.arrival_time_s(1e300).expect("finite");
        assert!((t / 1e150 - 1.0).abs() < 1e-15, "{t}");
        let fast = LoadMotion {
            start_m: 0.0,
            speed_m_per_s: 1e308,
            acceleration_m_per_s2: 1e308,
        };
        assert!(
            fast.arrival_time_s(1.0)
                .is_some_and(|t| t > 0.0 && t < 1e-307)
        );
        let stopping = LoadMotion {
            start_m: 0.0,
            speed_m_per_s: 1.0,
            acceleration_m_per_s2: -1.0,
        };
        assert_eq!(stopping.arrival_time_s(1.0), None, "stops at 0.5 m");
    }
}
