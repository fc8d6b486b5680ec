//! Numbers written the locale's way: the decimal mark and the digit groups.
//!
//! Four locales' conventions are four pairs of characters, so they are written out here rather
//! than pulled in with ICU's data (the browser's `Intl` would do it in the app, but not in the CLI
//! or in native tests, and the same chart code draws in both).

use crate::Locale;

impl Locale {
    /// The decimal mark: `.` in English, `,` in Italian, French and German.
    pub fn decimal_mark(self) -> char {
        match self {
            Locale::En => '.',
            Locale::It | Locale::Fr | Locale::De => ',',
        }
    }

    /// What separates groups of three digits: `,` in English, `.` in Italian and German, a
    /// narrow no-break space in French.
    pub fn group_separator(self) -> char {
        match self {
            Locale::En => ',',
            Locale::It | Locale::De => '.',
            Locale::Fr => '\u{202F}',
        }
    }

    /// `value` with `decimals` decimals, its digits grouped from 10,000 on (four-digit numbers
    /// stay whole: "2026", "1500"), `NaN` and infinities as "–" and "∞".
    pub fn number(self, value: f64, decimals: usize) -> String {
        if value.is_nan() {
            return "–".to_owned();
        }
        if value.is_infinite() {
            return if value > 0.0 { "∞" } else { "-∞" }.to_owned();
        }
        let text = format!("{:.*}", decimals, value.abs());
        let (whole, fraction) = text.split_once('.').unwrap_or((&text, ""));
        // Rounding may make a small negative number zero: no "-0".
        let negative = value < 0.0 && text.bytes().any(|b| b.is_ascii_digit() && b != b'0');
        let mut out = String::with_capacity(text.len() + 4);
        if negative {
            out.push('-');
        }
        if whole.len() > 4 {
            for (i, digit) in whole.chars().enumerate() {
                if i > 0 && (whole.len() - i) % 3 == 0 {
                    out.push(self.group_separator());
                }
                out.push(digit);
            }
        } else {
            out.push_str(whole);
        }
        if !fraction.is_empty() {
            out.push(self.decimal_mark());
            out.push_str(fraction);
        }
        out
    }

    /// A share in 0–1 as a whole percentage the locale's way: "42 %" in French and German, "42%"
    /// in English and Italian.
    pub fn percent(self, share: f64) -> String {
        let number = self.number(share * 100.0, 0);
        match self {
            Locale::Fr => format!("{number}\u{202F}%"),
            Locale::De => format!("{number}\u{00A0}%"),
            Locale::En | Locale::It => format!("{number}%"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_locale_writes_its_marks() {
        assert_eq!(Locale::En.number(12345.678, 2), "12,345.68");
        assert_eq!(Locale::It.number(12345.678, 2), "12.345,68");
        assert_eq!(Locale::De.number(-0.5, 3), "-0,500");
        assert_eq!(Locale::Fr.number(1234567.0, 0), "1\u{202F}234\u{202F}567");
        assert_eq!(Locale::En.number(2026.0, 0), "2026");
        assert_eq!(Locale::Fr.number(-0.0004, 2), "0,00");
        assert_eq!(Locale::En.number(f64::NAN, 2), "–");
        assert_eq!(Locale::De.percent(0.421), "42\u{00A0}%");
        assert_eq!(Locale::En.percent(1.0), "100%");
    }
}
