//! A value derived once, on first use, from the rest of the struct that
//! holds it (a mode set's shape table, a mesh's first frequencies, a
//! beam's factored boundary conditions): built at most once however many
//! callers share the struct, and no part of its comparisons or its debug
//! output, since it adds nothing the rest does not determine.

use std::sync::OnceLock;

#[derive(Clone)]
pub struct Derived<T>(OnceLock<T>);

impl<T> Default for Derived<T> {
    fn default() -> Self {
        Derived(OnceLock::new())
    }
}

impl<T> Derived<T> {
    /// The value, built by `make` the first time.
    pub fn get_or_init(&self, make: impl FnOnce() -> T) -> &T {
        self.0.get_or_init(make)
    }

    /// Supplies the value where another computation has it already; a
    /// value already there is kept.
    pub fn offer(&self, value: T) {
        let _ = self.0.set(value);
    }
}

impl<T> PartialEq for Derived<T> {
    fn eq(&self, _: &Derived<T>) -> bool {
        true
    }
}

impl<T> std::fmt::Debug for Derived<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.get().is_some() {
            "derived"
        } else {
            "not yet derived"
        })
    }
}
