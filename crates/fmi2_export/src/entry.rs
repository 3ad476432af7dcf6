//! The common frame of every C entry point that takes an instance ([`enter`]), and the C
//! arrays it hands on as slices ([`slice`], [`slice_mut`]). Below both `api` (co-simulation
//! and the common functions) and `model_exchange`, which use it alike.

use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::Instance;
use super::logging::Category;
use super::model::FmuModel;
use super::state_machine::Call;
use super::types::*;

use fmi2Status::{fmi2Error, fmi2Fatal, fmi2OK};

fn panic_message(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(no message)")
}

/// The common frame of every function taking an instance.
pub(crate) unsafe fn enter<M: FmuModel>(
    c: fmi2Component,
    call: Call,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    let ptr = c as *mut Instance<M>;
    if ptr.is_null() {
        return fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from `instantiate::<M>` (caller's contract).
        let inst = unsafe { &mut *ptr };
        if inst.logger.enabled(Category::Calls) {
            inst.log(fmi2OK, Category::Calls, format_args!("{}({})", call.name(), args()));
        }
        if !call.allowed_for(inst.interface(), inst.state()) {
            return inst.refuse_state(call);
        }
        body(inst)
    }));
    result.unwrap_or_else(|payload| {
        let msg = format!("internal error (panic): {}", panic_message(&*payload));
        // SAFETY: as above; the body's borrow ended with the unwind.
        catch_unwind(AssertUnwindSafe(|| unsafe { (*ptr).fatal(call, &msg) })).unwrap_or(fmi2Fatal)
    })
}

/// `(vr, n)` as a slice; NULL is only allowed for `n == 0`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}
