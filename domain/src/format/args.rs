//! The arguments of error texts ([`handscope_locale::Localize`]), written so that English stays
//! exactly what `format!` wrote before the catalogues (`12345`, not `12,345`; `NaN`; Rust's
//! shortest float), and the other languages get their own numbers (`12.345`, `0,5`), which also
//! pick a plural form. The domain's errors use these, and so do the crates built on it
//! (estimate, trainer, the workers).

use std::fmt;

use handscope_locale::{Locale, Value, decimal};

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
/// implement [`handscope_locale::Localize`]: what the CLI and logs print.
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

#[cfg(test)]
mod tests {
    use handscope_locale::{Locale, Localize};

    use crate::format::native::NativeError;
    use crate::recording::GivenFactsError;
    use crate::stream::{SampleError, StreamKind};

    #[test]
    fn english_numbers_are_as_format_wrote_them_and_the_others_the_locales() {
        let large = NativeError::TooLarge {
            offset: 123_456,
            max_samples: 10_000_000,
        };
        assert_eq!(
            large.to_string(),
            "byte 123456: more than 10000000 samples, the limit for one recording"
        );
        assert_eq!(
            large.localize(Locale::De),
            "Byte 123.456: mehr als 10.000.000 Messwerte, die Grenze für eine Aufzeichnung"
        );
        let backwards = SampleError::Backwards {
            kind: StreamKind::Emg,
            previous: 2.5,
            time: f64::NAN,
        };
        assert_eq!(
            backwards.to_string(),
            "emg timestamp NaN s goes back before the previous 2.5 s"
        );
        assert!(backwards.localize(Locale::It).contains("NaN s"));
        assert!(backwards.localize(Locale::It).contains("2,5 s"));
    }

    #[test]
    fn a_date_is_asked_for_in_the_languages_own_pattern() {
        let date = GivenFactsError::Date("32/13".to_owned());
        assert_eq!(
            date.to_string(),
            "\"32/13\" is not a date: give it as YYYY-MM-DD, or as \"day N\" where the study \
             numbers its days"
        );
        assert!(date.localize(Locale::It).contains("GG/MM/AAAA"));
        assert!(date.localize(Locale::De).contains("TT.MM.JJJJ"));
    }
}
