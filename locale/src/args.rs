//! The arguments of error texts ([`crate::Localize`]), written so that English stays exactly
//! what `format!` wrote before the catalogues (`12345`, not `12,345`; `NaN`; Rust's shortest
//! float), and the other languages get their own numbers (`12.345`, `0,5`), which also pick a
//! plural form. Every crate with errors a user reads uses these (domain, model-runtime,
//! estimate, trainer, the workers, the app).

use std::fmt;

use crate::{Locale, Value, decimal};

/// A whole number: its plain digits in English, the locale's number otherwise.
pub fn int(locale: Locale, n: impl Into<u64>) -> Value<'static> {
    let n: u64 = n.into();
    match locale {
        Locale::En => Value::from(n.to_string()),
        _ => Value::from(n),
    }
}

/// A count or index (`usize`), as [`int`].
pub fn count(locale: Locale, n: usize) -> Value<'static> {
    int(locale, n as u64)
}

/// A number as Rust's `{}` writes it in English (and where it is not finite), else the locale's
/// number with up to 6 decimals.
pub fn float(locale: Locale, x: f64) -> Value<'static> {
    if locale == Locale::En || !x.is_finite() {
        Value::from(format!("{x}"))
    } else {
        Value::from(x)
    }
}

/// An `f32` as Rust's `{}` writes it in English (its own shortest form, not its `f64`'s), else
/// the locale's number.
pub fn float32(locale: Locale, x: f32) -> Value<'static> {
    if locale == Locale::En || !x.is_finite() {
        Value::from(format!("{x}"))
    } else {
        Value::from(f64::from(x))
    }
}

/// A number with exactly `decimals` decimals, as `{:.N}` writes it in English.
pub fn fixed(locale: Locale, x: f64, decimals: usize) -> Value<'static> {
    if locale == Locale::En || !x.is_finite() {
        Value::from(format!("{x:.decimals$}"))
    } else {
        decimal(x, decimals)
    }
}

/// Any text, as its `Display` writes it (names, file names, a library's message).
pub fn text(value: impl fmt::Display) -> Value<'static> {
    Value::from(value.to_string())
}

/// A value as `{:?}` writes it: a quoted name, a list.
pub fn debug(value: impl fmt::Debug) -> Value<'static> {
    Value::from(format!("{value:?}"))
}

/// `impl Display` as the type's English text (`localize(Locale::En)`), for error types that
/// implement [`crate::Localize`]: what the CLI and logs print.
#[macro_export]
macro_rules! english_display {
    ($($ty:ty),+ $(,)?) => {$(
        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(&::handscope_locale::Localize::localize(
                    self,
                    ::handscope_locale::Locale::En,
                ))
            }
        }
    )+};
}
