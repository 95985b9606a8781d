//! Brent's method (zeroin) for a root bracketed by a sign change.

/// A root of `f` in [a, b] where f(a) and f(b) differ in sign, to an absolute
/// tolerance of about `tolerance` + 4ε|x|. `fa` and `fb` are f(a) and f(b).
/// Returns `None` when the bracket holds no sign change.
pub fn brent(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    tolerance: f64,
    max_iterations: usize,
) -> Option<f64> {
    let mut search = Brent::new(a, b, fa, fb, tolerance, max_iterations);
    loop {
        match search.step() {
            BrentStep::Evaluate(x) => search.supply(f(x)),
            BrentStep::Done(root) => return root,
        }
    }
}

/// Brent's method as a state machine: it asks for one value of f at a time
/// ([`Brent::step`]) and is given it ([`Brent::supply`]), so that several
/// searches can run side by side and have their functions evaluated
/// together. [`brent`] drives one to its end; both take the same iterates.
#[derive(Debug, Clone)]
pub struct Brent {
    a: f64,
    b: f64,
    c: f64,
    fa: f64,
    fb: f64,
    fc: f64,
    d: f64,
    e: f64,
    tolerance: f64,
    iterations_left: usize,
    state: State,
}

/// What a search wants next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BrentStep {
    /// f at this x, given back by [`Brent::supply`].
    Evaluate(f64),
    /// The root, or `None` where the bracket held no sign change.
    Done(Option<f64>),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum State {
    /// The next step is taken from the bracket as it stands.
    Ready,
    /// f(b) is awaited at b.
    Waiting,
    Done(Option<f64>),
}

impl Brent {
    /// A search on [a, b] with f(a) = `fa`, f(b) = `fb`.
    pub fn new(a: f64, b: f64, fa: f64, fb: f64, tolerance: f64, max_iterations: usize) -> Brent {
        let done = if fa == 0.0 {
            Some(Some(a))
        } else if fb == 0.0 {
            Some(Some(b))
        } else if fa.signum() == fb.signum() {
            Some(None)
        } else {
            None
        };
        Brent {
            a,
            b,
            c: a,
            fa,
            fb,
            fc: fa,
            d: b - a,
            e: b - a,
            tolerance,
            iterations_left: max_iterations,
            state: done.map_or(State::Ready, State::Done),
        }
    }

    /// The x at which f is wanted (the same until it is supplied), or the
    /// result.
    pub fn step(&mut self) -> BrentStep {
        match self.state {
            State::Done(root) => BrentStep::Done(root),
            State::Waiting => BrentStep::Evaluate(self.b),
            State::Ready => {
                self.state = self.advance();
                self.step()
            }
        }
    }

    /// f at the x [`Brent::step`] asked for.
    pub fn supply(&mut self, fx: f64) {
        if self.state == State::Waiting {
            self.fb = fx;
            self.iterations_left -= 1;
            self.state = State::Ready;
        }
    }

    /// One iteration of zeroin up to its evaluation: the next b, or the end.
    fn advance(&mut self) -> State {
        if self.iterations_left == 0 {
            return State::Done(Some(self.b));
        }
        if self.fb.signum() == self.fc.signum() {
            self.c = self.a;
            self.fc = self.fa;
            self.d = self.b - self.a;
            self.e = self.d;
        }
        if self.fc.abs() < self.fb.abs() {
            self.a = self.b;
            self.b = self.c;
            self.c = self.a;
            self.fa = self.fb;
            self.fb = self.fc;
            self.fc = self.fa;
        }
        let (a, b, c, fa, fb, fc) = (self.a, self.b, self.c, self.fa, self.fb, self.fc);
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * self.tolerance;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return State::Done(Some(b));
        }
        if self.e.abs() >= tol && fa.abs() > fb.abs() {
            // Inverse quadratic interpolation, or the secant step when a == c.
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((self.e * q).abs()) {
                self.e = self.d;
                self.d = p / q;
            } else {
                self.d = m;
                self.e = m;
            }
        } else {
            self.d = m;
            self.e = m;
        }
        self.a = b;
        self.fa = fb;
        self.b += if self.d.abs() > tol {
            self.d
        } else {
            tol.copysign(m)
        };
        State::Waiting
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_bracketed_root_to_machine_precision() {
        let f = |x: f64| x.cos() - x;
        let root = brent(f, 0.0, 1.0, f(0.0), f(1.0), 0.0, 100).unwrap();
        assert!((root - 0.739_085_133_215_160_6).abs() < 1e-15);
    }

    /// Searches run side by side, their values supplied in turns, take the
    /// iterates one search alone takes: the same roots, bit for bit.
    #[test]
    fn searches_side_by_side_find_what_each_finds_alone() {
        let functions: [fn(f64) -> f64; 3] = [
            |x| x.cos() - x,
            |x| x * x * x - 2.0 * x - 5.0,
            |x| (x - 0.3).powi(3),
        ];
        let brackets = [(0.0, 1.0), (2.0, 3.0), (-1.0, 2.0)];
        let mut searches: Vec<Brent> = functions
            .iter()
            .zip(&brackets)
            .map(|(f, &(a, b))| Brent::new(a, b, f(a), f(b), 0.0, 100))
            .collect();
        let mut roots = [None; 3];
        while roots.iter().any(Option::is_none) {
            for (i, search) in searches.iter_mut().enumerate() {
                match search.step() {
                    BrentStep::Evaluate(x) => search.supply(functions[i](x)),
                    BrentStep::Done(root) => roots[i] = Some(root),
                }
            }
        }
        for (i, f) in functions.iter().enumerate() {
            let (a, b) = brackets[i];
            let alone = brent(f, a, b, f(a), f(b), 0.0, 100);
            assert_eq!(
                roots[i].flatten().map(f64::to_bits),
                alone.map(f64::to_bits)
            );
            assert!(alone.is_some());
        }
    }

    #[test]
    fn refuses_a_bracket_without_a_sign_change() {
        let f = |x: f64| x * x + 1.0;
        assert!(brent(f, -1.0, 1.0, 2.0, 2.0, 0.0, 100).is_none());
    }
}
