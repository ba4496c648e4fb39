//! Reading the arguments of an exported function: arrays, strings and out-pointers from C,
//! checked before use. Shared by the FMI 2.0 and 3.0 exports.

use super::{CallResult, Fail};
use std::ffi::{c_char, CStr};

/// `n` elements at `p` as a slice; `n == 0` never touches `p`.
///
/// # Safety
/// If `n > 0` and `p` is not null, `p` must point to `n` readable elements (the FMI contract
/// for array arguments).
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p.is_null(), n, std::mem::size_of::<T>(), what)?;
    // SAFETY: non-null, length checked against the address space, and valid per the caller.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Like [`slice`], writable.
///
/// # Safety
/// If `n > 0` and `p` is not null, `p` must point to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p.is_null(), n, std::mem::size_of::<T>(), what)?;
    // SAFETY: non-null, length checked against the address space, and valid per the caller.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn check_array(null: bool, n: usize, size: usize, what: &str) -> CallResult {
    if null {
        return Err(Fail::error(format!("{what} is NULL but its length is {n}")));
    }
    if n.checked_mul(size).is_none_or(|b| b > isize::MAX as usize) {
        return Err(Fail::error(format!("{what} length {n} is impossible")));
    }
    Ok(())
}

/// A C string argument, if not NULL and UTF-8.
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string.
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated per the caller.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// An out-pointer argument.
///
/// # Safety
/// `p` must be NULL or point to a writable `T`.
pub unsafe fn out<'a, T>(p: *mut T, what: &str) -> CallResult<&'a mut T> {
    // SAFETY: NULL is checked; otherwise valid per the caller.
    unsafe { p.as_mut() }.ok_or_else(|| Fail::error(format!("{what} is NULL")))
}

/// The C strings of a category list (fmi2/fmi3SetDebugLogging).
///
/// # Safety
/// `p` holds `n` pointers, each NULL or a NUL-terminated string.
pub unsafe fn c_strings<'a>(p: *const *const c_char, n: usize) -> CallResult<Vec<&'a str>> {
    // SAFETY: FMI contract for the array argument.
    let cats = unsafe { slice(p, n, "categories") }?;
    let mut names = Vec::with_capacity(n);
    for (k, &p) in cats.iter().enumerate() {
        // SAFETY: each element is NULL or a C string (FMI contract).
        let name = unsafe { c_str(p) }
            .ok_or_else(|| Fail::error(format!("categories[{k}] is NULL or not UTF-8")))?;
        names.push(name);
    }
    Ok(names)
}

/// A saved FMU state's identity, from the pointer the importer holds (NULL: none).
pub fn state_id<T>(state: *mut T) -> Option<usize> {
    (!state.is_null()).then_some(state as usize)
}

/// Get*FMUState: `save` stores into the state `*slot` names (a new one if NULL) and returns
/// its address, which goes back into `*slot`.
///
/// # Safety
/// `slot` must be NULL or point to a writable FMU-state pointer.
pub unsafe fn save_into<T>(
    slot: *mut *mut T,
    save: impl FnOnce(Option<usize>) -> CallResult<usize>,
) -> CallResult {
    // SAFETY: the caller's contract.
    let slot = unsafe { out(slot, "FMU state") }?;
    *slot = save(state_id(*slot))? as *mut T;
    Ok(())
}

/// The identity of an FMU-state argument that must not be NULL.
pub fn given<T>(state: *mut T) -> CallResult<usize> {
    state_id(state).ok_or_else(|| Fail::error("the FMU state is NULL"))
}

/// Free*FMUState: frees the state `*slot` names (NULL is a no-op) and sets `*slot` to NULL.
///
/// # Safety
/// `slot` must be NULL or point to a writable FMU-state pointer.
pub unsafe fn free_at<T>(slot: *mut *mut T, free: impl FnOnce(usize) -> CallResult) -> CallResult {
    // SAFETY: the caller's contract.
    let slot = unsafe { out(slot, "FMU state") }?;
    if let Some(id) = state_id(*slot) {
        free(id)?;
        *slot = std::ptr::null_mut();
    }
    Ok(())
}

/// Serialize*FMUState: copies `data` into the importer's buffer of exactly `size` bytes
/// (`size_function` is the call that tells the size).
///
/// # Safety
/// `bytes` must hold `size` writable bytes; `B` is a byte type.
pub unsafe fn copy_serialized<B>(
    data: &[u8],
    bytes: *mut B,
    size: usize,
    size_function: &str,
) -> CallResult {
    if data.len() != size || std::mem::size_of::<B>() != 1 {
        return Err(Fail::error(format!(
            "buffer of {size} bytes given; the state takes {} (ask {size_function})",
            data.len()
        )));
    }
    // SAFETY: the caller's contract; B is one byte wide.
    unsafe { slice_mut(bytes as *mut u8, size, "serializedState") }?.copy_from_slice(data);
    Ok(())
}

/// Deserialize*FMUState: the importer's bytes, and the state `*slot` names (a new one if
/// NULL) written back.
///
/// # Safety
/// `bytes` must hold `size` readable bytes; `slot` must be NULL or writable; `B` is a byte
/// type.
pub unsafe fn restore_from<B, T>(
    bytes: *const B,
    size: usize,
    slot: *mut *mut T,
    load: impl FnOnce(&[u8], Option<usize>) -> CallResult<usize>,
) -> CallResult {
    // SAFETY: the caller's contract; B is one byte wide.
    let data = unsafe {
        slice(
            bytes as *const u8,
            size * std::mem::size_of::<B>(),
            "serializedState",
        )
    }?;
    // SAFETY: the caller's contract.
    let slot = unsafe { out(slot, "FMU state") }?;
    *slot = load(data, state_id(*slot))? as *mut T;
    Ok(())
}
