//! Which model this copy of the library serves. The three FMUs carry the same binary under
//! their own names (`binaries/linux64/<modelIdentifier>.so`, FMI 3.0:
//! `binaries/x86_64-linux/<modelIdentifier>.so`), so the file name tells which
//! GUID an instance may ask for; a binary not named after a model (the workspace's
//! `librp_fmu.so`, the test harness) serves all three.

use crate::variables::ModelKind;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::path::Path;
use std::sync::OnceLock;

#[repr(C)]
struct DlInfo {
    dli_fname: *const c_char,
    dli_fbase: *mut c_void,
    dli_sname: *const c_char,
    dli_saddr: *mut c_void,
}

extern "C" {
    // glibc (>= 2.34 in libc itself): finds the shared object that contains an address.
    fn dladdr(addr: *const c_void, info: *mut DlInfo) -> c_int;
}

/// The model named by this library's file name, if it is named after one.
pub fn served_model() -> Option<ModelKind> {
    static KIND: OnceLock<Option<ModelKind>> = OnceLock::new();
    *KIND.get_or_init(|| {
        let mut info = DlInfo {
            dli_fname: std::ptr::null(),
            dli_fbase: std::ptr::null_mut(),
            dli_sname: std::ptr::null(),
            dli_saddr: std::ptr::null_mut(),
        };
        // SAFETY: dladdr only looks the address up in the loader's tables and fills `info`.
        let found = unsafe { dladdr(served_model as *const c_void, &mut info) };
        if found == 0 || info.dli_fname.is_null() {
            return None;
        }
        // SAFETY: on success dli_fname is the loader's NUL-terminated path of the object.
        let path = unsafe { CStr::from_ptr(info.dli_fname) }.to_str().ok()?;
        ModelKind::from_identifier(Path::new(path).file_stem()?.to_str()?)
    })
}
