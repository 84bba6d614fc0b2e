//! Running out of memory is bad input too: an allocation that fails ends the CLI with status 2
//! and one line on stderr, as every other refusal does, instead of Rust's default abort (signal 6).
//! The limits of the core bound the work of every accepted request; this is the last line of
//! defence when the machine has less memory than they allow (a container with a 1 GiB limit).

use std::alloc::{GlobalAlloc, Layout, System};

/// The system allocator, exiting with status 2 when an allocation fails.
pub struct ExitOnFailure;

// SAFETY: every method forwards to `System` unchanged; only a failed allocation takes the other
// path, which does not return.
unsafe impl GlobalAlloc for ExitOnFailure {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if p.is_null() {
            out_of_memory(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc_zeroed(layout) };
        if p.is_null() {
            out_of_memory(layout.size());
        }
        p
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if p.is_null() {
            out_of_memory(new_size);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Writes `illum: out of memory (an allocation of N bytes failed)` and exits with status 2,
/// without allocating (the message is built on the stack, written with one system call, and
/// `_exit` skips the exit handlers, which might allocate).
fn out_of_memory(size: usize) -> ! {
    let mut buf = [0u8; 96];
    let mut n = 0;
    let mut put = |bytes: &[u8]| {
        for &b in bytes {
            if n < buf.len() {
                buf[n] = b;
                n += 1;
            }
        }
    };
    put(b"illum: out of memory (an allocation of ");
    let mut digits = [0u8; 20];
    let mut k = digits.len();
    let mut v = size;
    loop {
        k -= 1;
        digits[k] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    put(&digits[k..]);
    put(b" bytes failed)\n");
    // SAFETY: writing a stack buffer to the standard error descriptor, then ending the process.
    unsafe {
        libc::write(2, buf.as_ptr().cast(), n);
        libc::_exit(2);
    }
}
