//! A write-once, heap-free cache of each model's identity (its FMI 2.0 GUID
//! or FMI 3.0 instantiation token), so that an instantiation compares the
//! master's string with fixed bytes instead of building every model's table
//! and rendering every model description to hash it (about 2 million
//! instructions per model and description).
//!
//! Why this is not global mutable state: each cell holds the value of a pure
//! function of the compiled binary (the hash of a model description that the
//! code alone determines), so every instance, thread and process sees the
//! same bytes whether or not the cell is filled yet; a cell is written at
//! most once ([`OnceLock`], thread-safe) and never changes afterwards; it is
//! a fixed-size array in the library's static memory, owning no heap, so
//! nothing is left to free when a master unloads the library (the C harness
//! under valgrind memcheck checks this across dlopen/dlclose).

use std::sync::OnceLock;

/// The length of an identity as [`super::hash::guid_of`] writes it:
/// `{8-4-4-4-12}` hex digits in braces.
pub const IDENTITY_LEN: usize = 38;

/// One write-once cell per model, indexed by the model's place in the
/// registry's visiting order.
pub struct IdentityCells<const N: usize>([OnceLock<[u8; IDENTITY_LEN]>; N]);

impl<const N: usize> IdentityCells<N> {
    /// Empty cells (a `const`, for a `static`).
    pub const fn new() -> Self {
        Self([const { OnceLock::new() }; N])
    }

    /// Whether the identity of model `index` is `wanted`. The identity comes
    /// from the cell, or from `compute` (called only while the cell is
    /// empty; its value is stored if it has [`IDENTITY_LEN`] bytes). An
    /// `index` beyond the cells is computed every time, so that a model
    /// added to the registry without growing the cache is still found.
    pub fn matches(
        &self,
        index: usize,
        wanted: &str,
        compute: impl FnOnce() -> Result<String, String>,
    ) -> Result<bool, String> {
        let cell = self.0.get(index);
        if let Some(cached) = cell.and_then(OnceLock::get) {
            return Ok(cached.as_slice() == wanted.as_bytes());
        }
        let identity = compute()?;
        if let (Some(cell), Ok(bytes)) = (cell, <[u8; IDENTITY_LEN]>::try_from(identity.as_bytes())) {
            let _already_set_to_the_same_value = cell.set(bytes);
        }
        Ok(identity == wanted)
    }
}

impl<const N: usize> Default for IdentityCells<N> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::cell::Cell;

    const A: &str = "{0123abcd-0000-0000-0000-000000000000}";
    const B: &str = "{0123abcd-0000-0000-0000-000000000001}";

    #[test]
    fn computes_once_per_model_and_compares_afterwards() {
        let cells = IdentityCells::<2>::new();
        let calls = Cell::new(0);
        let compute = |value: &'static str| {
            calls.set(calls.get() + 1);
            Ok(value.to_owned())
        };
        assert!(cells.matches(0, A, || compute(A)).unwrap());
        assert!(
            !cells.matches(0, B, || compute(B)).unwrap(),
            "model 0's identity stays A"
        );
        assert!(cells.matches(1, B, || compute(B)).unwrap(), "model 1 has its own cell");
        assert!(!cells.matches(1, A, || compute(A)).unwrap());
        assert_eq!(calls.get(), 2, "one computation per model");
    }

    #[test]
    fn errors_and_models_beyond_the_cells_are_not_cached() {
        let cells = IdentityCells::<1>::new();
        assert!(cells.matches(0, A, || Err("no table".into())).is_err());
        assert!(
            cells.matches(0, A, || Ok(A.to_owned())).unwrap(),
            "the error was not stored"
        );
        let calls = Cell::new(0);
        for _ in 0..3 {
            let found = cells.matches(5, B, || {
                calls.set(calls.get() + 1);
                Ok(B.to_owned())
            });
            assert!(found.unwrap());
        }
        assert_eq!(calls.get(), 3, "no cell for model 5: computed every time");
        assert!(!cells.matches(0, "{short}", || Ok("{short}".into())).unwrap());
    }
}
