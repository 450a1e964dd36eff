//! C arrays and strings turned into slices and owned strings, whatever the
//! FMI version: a null pointer is refused (`None`, `Err`), never read.

use std::ffi::{CStr, CString, c_char};

/// A slice from a C array; `None` if the pointer is null while `n > 0`.
///
/// # Safety
/// `ptr` must point to `n` valid elements when non-null.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: non-null, and `n` valid elements by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A mutable slice from a C array; `None` if the pointer is null while `n > 0`.
///
/// # Safety
/// `ptr` must point to `n` valid, writable elements when non-null.
pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: non-null, and `n` writable elements by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// The text of a C string, `None` for a null pointer.
///
/// # Safety
/// `ptr` is null or a NUL-terminated string.
pub(crate) unsafe fn text(ptr: *const c_char) -> Option<String> {
    // SAFETY: non-null, so NUL-terminated by the caller's contract.
    (!ptr.is_null()).then(|| unsafe { CStr::from_ptr(ptr) }.to_string_lossy().into_owned())
}

/// The strings of a C array of C strings; `Err` names the first null one.
///
/// # Safety
/// Every non-null pointer must be a NUL-terminated string.
pub(crate) unsafe fn strings(pointers: &[*const c_char]) -> Result<Vec<String>, usize> {
    pointers
        .iter()
        .enumerate()
        // SAFETY: each pointer is null or NUL-terminated by the caller's contract.
        .map(|(i, &p)| unsafe { text(p) }.ok_or(i))
        .collect()
}

/// A C string of `text`: NULs dropped (they would end it early).
pub(crate) fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', "")).unwrap_or_default()
}
