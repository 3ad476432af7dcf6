//! Log categories and the call into the master's logger.
//!
//! Policy: messages of status `fmi2Error` and `fmi2Fatal` are always sent, whatever
//! `loggingOn` says, and so are `fmi2Discard` messages (the master needs the reason of a
//! discarded step; FMI 2.0 and the FMU SDK / Reference FMUs do the same). Everything else
//! is debug logging, sent only when its category is on:
//! - `loggingOn = fmi2True` at instantiation switches on the status categories
//!   (`logStatusWarning`; the other three are always on), not `logCalls`. FMI 2.0 leaves
//!   the choice to the FMU ("Which LogCategories the FMU sets is unspecified", section
//!   2.1.5). Masters built on the FMI Library, libcosim among them, instantiate with
//!   `loggingOn = fmi2True` whenever their own log level is above "nothing" and then
//!   discard what they do not want; with `logCalls` on, every call would format a message
//!   for that (under libcosim this doubled the time of a simulation).
//! - `logCalls` (and `logAll`, everything) only when asked for by name with
//!   `fmi2SetDebugLogging`, or by `fmi2SetDebugLogging(fmi2True, 0, NULL)`, which FMI 2.0
//!   defines as "all debug messages".
//!
//! A message is only formatted once its category is known to be on ([`Logger::log`] takes
//! it unformatted). It is passed as the single argument of the format `"%s"`, so a `%` in a
//! message or an instance name cannot be interpreted by the master's printf.

use std::ffi::{CStr, CString};
use std::fmt::Display;

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

/// The log categories of the FMU, `(name, description)`, in the order of
/// [`Category`]; written to `<LogCategories>` by the modelDescription generator.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages of calls that return fmi2Warning"),
    ("logStatusDiscard", "Messages of calls that return fmi2Discard (always sent)"),
    ("logStatusError", "Messages of calls that return fmi2Error (always sent)"),
    ("logStatusFatal", "Messages of calls that return fmi2Fatal (always sent)"),
    ("logCalls", "Every FMI function call with its arguments (only when named in fmi2SetDebugLogging)"),
    ("logAll", "All of the above"),
];

const CATEGORY_NAMES: [&CStr; 6] =
    [c"logStatusWarning", c"logStatusDiscard", c"logStatusError", c"logStatusFatal", c"logCalls", c"logAll"];

/// A log category; the discriminant is the index into [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    StatusWarning = 0,
    StatusDiscard = 1,
    StatusError = 2,
    StatusFatal = 3,
    Calls = 4,
}

impl Category {
    /// The category a message of this status is filed under.
    pub fn for_status(status: fmi2Status) -> Category {
        match status {
            fmi2Status::fmi2Discard => Category::StatusDiscard,
            fmi2Status::fmi2Error => Category::StatusError,
            fmi2Status::fmi2Fatal => Category::StatusFatal,
            _ => Category::StatusWarning,
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// Bits of every category (what `logAll` switches).
const ALL: u8 = 0b1_1111;

/// Bits of the status categories: what `loggingOn` at instantiation switches on.
const STATUS: u8 = 0b0_1111;

/// The master's logger, its environment, and which categories are on.
#[derive(Debug, Clone)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: u8,
}

// The environment pointer is the master's; we only hand it back to the logger.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Logger {
        Logger { callback, environment, instance_name, enabled: if logging_on { STATUS } else { 0 } }
    }

    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// True when messages of `category` are sent (check before formatting).
    pub fn enabled(&self, category: Category) -> bool {
        match category {
            Category::StatusDiscard | Category::StatusError | Category::StatusFatal => true,
            _ => self.enabled & category.bit() != 0,
        }
    }

    /// `fmi2SetDebugLogging`: validate every name first (an unknown name
    /// changes nothing), then switch the named categories (all when none is
    /// named) to `logging_on`.
    pub fn set_debug_logging(&mut self, logging_on: bool, names: &[&CStr]) -> Result<(), UnknownCategory> {
        let mut bits = 0u8;
        for name in names {
            match CATEGORY_NAMES.iter().position(|c| c == name) {
                Some(5) => bits |= ALL,
                Some(i) => bits |= 1 << i,
                None => return Err(UnknownCategory(name.to_string_lossy().into_owned())),
            }
        }
        if names.is_empty() {
            bits = ALL;
        }
        if logging_on {
            self.enabled |= bits;
        } else {
            self.enabled &= !bits;
        }
        Ok(())
    }

    /// Send `message` with `status` under `category`, formatting it only if that category is on.
    pub fn log(&self, status: fmi2Status, category: Category, message: impl Display) {
        if self.enabled(category) {
            self.send(status, category, message);
        }
    }

    /// Send `message` under `category` whether or not that category is on: for the one
    /// warning a master must not miss, the refused debug-logging request itself (FMI 2.0
    /// says the logger was called for every fmi2Warning).
    pub fn send(&self, status: fmi2Status, category: Category, message: impl Display) {
        let Some(callback) = self.callback else { return };
        let mut message = message.to_string();
        if message.contains('\0') {
            message = message.replace('\0', "\\0");
        }
        // Cannot fail: NULs were replaced above.
        let Ok(message) = CString::new(message) else { return };
        // SAFETY: every pointer is a valid NUL-terminated string for the call's
        // duration; the format "%s" consumes exactly the one string argument.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                CATEGORY_NAMES[category as usize].as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A log category `fmi2SetDebugLogging` was given that is not one of [`LOG_CATEGORIES`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownCategory(pub String);

impl std::fmt::Display for UnknownCategory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown log category \"{}\" (known: {})",
            self.0,
            LOG_CATEGORIES.iter().map(|c| c.0).collect::<Vec<_>>().join(", ")
        )
    }
}

impl std::error::Error for UnknownCategory {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_match_the_public_table() {
        assert_eq!(LOG_CATEGORIES.len(), CATEGORY_NAMES.len());
        for (pair, c) in LOG_CATEGORIES.iter().zip(CATEGORY_NAMES) {
            assert_eq!(pair.0, c.to_str().unwrap());
        }
    }

    #[test]
    fn logging_on_switches_on_the_status_categories_and_not_the_calls() {
        let on = Logger::new(None, std::ptr::null_mut(), c"x".into(), true);
        assert!(on.enabled(Category::StatusWarning));
        assert!(!on.enabled(Category::Calls));
        let off = Logger::new(None, std::ptr::null_mut(), c"x".into(), false);
        assert!(!off.enabled(Category::StatusWarning));
        for l in [&on, &off] {
            for c in [Category::StatusDiscard, Category::StatusError, Category::StatusFatal] {
                assert!(l.enabled(c), "{c:?} is always sent");
            }
        }
    }

    #[test]
    fn a_message_of_a_category_that_is_off_is_not_formatted() {
        struct Counted<'a>(&'a std::cell::Cell<usize>);
        impl Display for Counted<'_> {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                self.0.set(self.0.get() + 1);
                f.write_str("formatted")
            }
        }
        let formatted = std::cell::Cell::new(0);
        let l = Logger::new(None, std::ptr::null_mut(), c"x".into(), true);
        l.log(fmi2Status::fmi2OK, Category::Calls, Counted(&formatted));
        assert_eq!(formatted.get(), 0);
    }

    #[test]
    fn debug_logging_switches() {
        let mut l = Logger::new(None, std::ptr::null_mut(), c"x".into(), false);
        assert!(!l.enabled(Category::Calls));
        assert!(l.enabled(Category::StatusError));
        l.set_debug_logging(true, &[c"logCalls"]).unwrap();
        assert!(l.enabled(Category::Calls));
        assert!(!l.enabled(Category::StatusWarning));
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.enabled(Category::StatusWarning));
        l.set_debug_logging(false, &[c"logAll"]).unwrap();
        assert!(!l.enabled(Category::Calls));
        let err = l.set_debug_logging(true, &[c"logCalls", c"logNope"]).unwrap_err().to_string();
        assert!(err.contains("logNope"), "{err}");
        assert!(!l.enabled(Category::Calls), "a refused call changes nothing");
    }
}
