//! Messages to the master's logger, filtered by the declared log categories.

use std::ffi::{CString, c_char};

use fmi_sys::fmi2 as sys;

use super::spec::LOG_CATEGORIES;

/// Severity of a message; each maps to an FMI status and a log category.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// Routine information (category `logEvents`).
    Event,
    /// A trace of an fmi2 call (category `logAll`).
    Call,
    /// `fmi2Warning`
    Warning,
    /// `fmi2Discard`
    Discard,
    /// `fmi2Error`
    Error,
    /// `fmi2Fatal`
    Fatal,
}

impl Severity {
    fn category(self) -> &'static str {
        match self {
            Severity::Event => "logEvents",
            Severity::Call => "logAll",
            Severity::Warning => "logStatusWarning",
            Severity::Discard => "logStatusDiscard",
            Severity::Error => "logStatusError",
            Severity::Fatal => "logStatusFatal",
        }
    }

    fn status(self) -> sys::fmi2Status {
        match self {
            Severity::Event | Severity::Call => sys::fmi2Status_fmi2OK,
            Severity::Warning => sys::fmi2Status_fmi2Warning,
            Severity::Discard => sys::fmi2Status_fmi2Discard,
            Severity::Error => sys::fmi2Status_fmi2Error,
            Severity::Fatal => sys::fmi2Status_fmi2Fatal,
        }
    }

    /// Position of the category in [`LOG_CATEGORIES`] (checked by a test): a match, not a
    /// search, since every call asks whether call tracing is on.
    const fn category_index(self) -> usize {
        match self {
            Severity::Warning => 0,
            Severity::Discard => 1,
            Severity::Error => 2,
            Severity::Fatal => 3,
            Severity::Event => 4,
            Severity::Call => 5,
        }
    }
}

/// The master's logger callback with the instance's name and category switches.
#[derive(Debug)]
pub struct Logger {
    callback: sys::fmi2CallbackLogger,
    environment: sys::fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger calling `callback` (which may be absent). Warnings, discards, errors and
    /// fatal errors are reported from the start, so that a master learns why a call failed
    /// even before it enables debug logging; events and call traces only with `logging_on`.
    pub fn new(
        callback: sys::fmi2CallbackLogger,
        environment: sys::fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut logger = Self {
            callback,
            environment,
            instance_name: to_c_string(instance_name),
            enabled: [true; LOG_CATEGORIES.len()],
        };
        logger.set_debug_categories(logging_on, &[]).ok();
        logger
    }

    /// `fmi2SetDebugLogging`: with no category named, switch the debug categories (`logEvents`,
    /// `logAll`) on or off and keep the status categories on. With categories and
    /// `logging_on`, only the named categories among the debug ones are on afterwards (FMI 2.0,
    /// 2.1.5), and named status categories are switched on; with categories and not
    /// `logging_on`, the named ones are switched off. Unknown names are ignored and reported
    /// in the `Err`, the known ones still take effect.
    pub fn set_debug_categories(
        &mut self,
        logging_on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        if categories.is_empty() {
            for (enabled, (name, _)) in self.enabled.iter_mut().zip(LOG_CATEGORIES) {
                let is_debug = matches!(*name, "logEvents" | "logAll");
                *enabled = if is_debug { logging_on } else { true };
            }
            return Ok(());
        }
        let mut unknown = Vec::new();
        if logging_on {
            for (enabled, (name, _)) in self.enabled.iter_mut().zip(LOG_CATEGORIES) {
                if matches!(*name, "logEvents" | "logAll") {
                    *enabled = false;
                }
            }
        }
        for category in categories {
            match LOG_CATEGORIES.iter().position(|(name, _)| name == category) {
                Some(index) => self.enabled[index] = logging_on,
                None => unknown.push(category.as_str()),
            }
        }
        if unknown.is_empty() {
            return Ok(());
        }
        let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
        Err(format!(
            "unknown log category \"{}\" ignored; the declared categories are {}",
            unknown.join("\", \""),
            known.join(", ")
        ))
    }

    /// Whether a message of this severity would reach the master.
    pub fn is_enabled(&self, severity: Severity) -> bool {
        self.callback.is_some() && self.enabled[severity.category_index()]
    }

    /// Send `message` to the master. The text is passed as the argument of a `"%s"` format,
    /// so a `%` in it never reaches the master's printf, and `#` is doubled, as FMI 2.0 asks
    /// of a literal `#`.
    pub fn log(&self, severity: Severity, message: &str) {
        if !self.is_enabled(severity) {
            return;
        }
        log_raw(
            self.callback,
            self.environment,
            &self.instance_name,
            severity,
            message,
        );
    }
}

/// Send one message through a logger callback that belongs to no instance yet (used while
/// `fmi2Instantiate` checks its arguments).
pub(crate) fn log_raw(
    callback: sys::fmi2CallbackLogger,
    environment: sys::fmi2ComponentEnvironment,
    instance_name: &CString,
    severity: Severity,
    message: &str,
) {
    let Some(callback) = callback else {
        return;
    };
    let category = to_c_string(severity.category());
    // '#' starts a variable reference (#r12#) in FMI log messages; a literal one is "##".
    let text = to_c_string(&message.replace('#', "##"));
    const FORMAT: &[u8] = b"%s\0";
    // SAFETY: the master gave us this logger; every string is NUL-terminated and outlives the
    // call, and the format "%s" consumes exactly the one variadic argument passed.
    unsafe {
        callback(
            environment,
            instance_name.as_ptr(),
            severity.status(),
            category.as_ptr(),
            FORMAT.as_ptr().cast::<c_char>(),
            text.as_ptr(),
        );
    }
}

/// A C string from any Rust string: an interior NUL (which C cannot carry) becomes U+FFFD.
pub fn to_c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn category_indices_match_the_declared_categories() {
        for severity in [
            Severity::Event,
            Severity::Call,
            Severity::Warning,
            Severity::Discard,
            Severity::Error,
            Severity::Fatal,
        ] {
            assert_eq!(
                LOG_CATEGORIES[severity.category_index()].0,
                severity.category()
            );
        }
    }
}
