//! What the FMI 2.0 and 3.0 logger callbacks share: the host's environment
//! pointer, carried to another thread untouched, and the category names as
//! C strings.

use super::c_abi::c_text;
use crate::fmi::core::logging::CATEGORIES;
use std::ffi::{CString, c_void};

/// The host's environment pointer, handed back to its callback untouched.
pub(crate) struct Environment(pub(crate) *mut c_void);

// SAFETY: the pointer is never dereferenced here, only passed back to the
// host's own callback; an instance is called from one thread at a time (FMI
// 2.0 and 3.0 alike), and its logger with it.
unsafe impl Send for Environment {}

/// The log categories' names, indexed by `Category as usize`.
pub(crate) fn category_names() -> Vec<CString> {
    CATEGORIES.iter().map(|c| c_text(c.name)).collect()
}
