//! Building a message's arguments ([`Arg`]), for [`crate::Localize`] and the app's texts. English
//! stays exactly what `format!` wrote before the catalogues (`12345`, not `12,345`; `NaN`;
//! Rust's shortest float), and the other languages get their own numbers (`12.345`, `0,5`),
//! which also pick a plural form. A number that is not finite is text (`NaN`, `inf`) in every
//! language, as JSON, which carries messages between the workers and the page, has no such
//! number.

use std::fmt;

use crate::{Arg, Localize, Separator};

/// A whole number.
pub fn int(n: impl Into<u64>) -> Arg {
    Arg::Int(n.into())
}

/// A count or index (`usize`), as [`int`].
pub fn count(n: usize) -> Arg {
    Arg::Int(n as u64)
}

/// A number, as Rust's `{}` writes it in English.
pub fn float(x: f64) -> Arg {
    if x.is_finite() {
        Arg::Float(x)
    } else {
        Arg::Text(format!("{x}"))
    }
}

/// An `f32`, as Rust's `{}` writes it in English (its own shortest form, not its `f64`'s).
pub fn float32(x: f32) -> Arg {
    if x.is_finite() {
        Arg::Float32(x)
    } else {
        Arg::Text(format!("{x}"))
    }
}

/// A number with exactly `decimals` decimals, as `{:.N}` writes it in English.
pub fn fixed(x: f64, decimals: usize) -> Arg {
    if x.is_finite() {
        Arg::Fixed {
            value: x,
            decimals: decimals as u8,
        }
    } else {
        Arg::Text(format!("{x:.decimals$}"))
    }
}

/// A number with exactly `decimals` decimals written the locale's way in every language, English
/// too (`12,345.5`); "–" for NaN.
pub fn decimal(x: f64, decimals: usize) -> Arg {
    if x.is_finite() {
        Arg::Decimal {
            value: x,
            decimals: decimals as u8,
        }
    } else {
        Arg::Text(crate::Locale::En.number(x, decimals))
    }
}

/// Any text, as its `Display` writes it (names, file names, a library's message).
pub fn text(value: impl fmt::Display) -> Arg {
    Arg::Text(value.to_string())
}

/// A value as `{:?}` writes it: a quoted name, a list.
pub fn debug(value: impl fmt::Debug) -> Arg {
    Arg::Text(format!("{value:?}"))
}

/// Another text for people (an error inside an error), worded in the same language.
pub fn message(inner: &impl Localize) -> Arg {
    Arg::Message(Box::new(inner.message()))
}

/// `items` joined by the catalogue's word `word` (`error-list-and`), a space each side.
pub fn joined_by_word(items: impl IntoIterator<Item = Arg>, word: &str) -> Arg {
    Arg::List {
        items: items.into_iter().collect(),
        separator: Separator::Word(word.to_owned()),
    }
}

/// `items` joined by `separator`, the same in every language (`", "`, `"; "`).
pub fn joined(items: impl IntoIterator<Item = Arg>, separator: &str) -> Arg {
    Arg::List {
        items: items.into_iter().collect(),
        separator: Separator::Text(separator.to_owned()),
    }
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
