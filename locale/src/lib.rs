//! The four languages Handscope speaks, English, Italian, French and German: every text a user
//! reads comes from a Fluent catalogue (`locale/ftl/<language>/*.ftl`, docs/translating.md), and
//! numbers and dates are written the locale's way.
//!
//! ```
//! use handscope_locale::Locale;
//!
//! assert_eq!(Locale::It.number(12345.5, 1), "12.345,5");
//! assert_eq!(Locale::negotiate(["fr-CH", "en"]), Locale::Fr);
//! ```

pub mod args;
mod catalogue;
mod date;
mod message;
mod number;

pub use args::decimal;
pub use catalogue::ids;
pub use message::{Arg, Message, Separator};

/// A text for people, such as an error, that can be said in each language. An error type's
/// `Display` is its English text (`localize(Locale::En)`), which the CLI and logs print.
pub trait Localize {
    /// The text as a [`Message`], in no language yet (what a worker sends, what is stored).
    fn message(&self) -> Message;

    /// The text in `locale`.
    fn localize(&self, locale: Locale) -> String {
        locale.word(&self.message())
    }
}

impl Localize for Message {
    fn message(&self) -> Message {
        self.clone()
    }

    fn localize(&self, locale: Locale) -> String {
        locale.word(self)
    }
}

/// A language the catalogues hold, and the conventions for writing numbers and dates in it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Locale {
    /// English, the catalogues' source language.
    #[default]
    En,
    /// Italian.
    It,
    /// French.
    Fr,
    /// German.
    De,
}

impl Locale {
    /// Every language, English first.
    pub const ALL: [Locale; 4] = [Locale::En, Locale::It, Locale::Fr, Locale::De];

    /// The BCP 47 tag: `en`, `it`, `fr` or `de` (the catalogue's directory, the page's `lang`).
    pub fn tag(self) -> &'static str {
        match self {
            Locale::En => "en",
            Locale::It => "it",
            Locale::Fr => "fr",
            Locale::De => "de",
        }
    }

    /// The language's name in itself, as a language switch lists it.
    pub fn native_name(self) -> &'static str {
        match self {
            Locale::En => "English",
            Locale::It => "Italiano",
            Locale::Fr => "Français",
            Locale::De => "Deutsch",
        }
    }

    /// The locale of a BCP 47 tag by its primary language (`de-AT` is German), if we speak it.
    pub fn from_tag(tag: &str) -> Option<Locale> {
        let primary = tag.split(['-', '_']).next()?.to_ascii_lowercase();
        Locale::ALL.into_iter().find(|l| l.tag() == primary)
    }

    /// The first of a browser's preferred languages that we speak, else English.
    pub fn negotiate<S: AsRef<str>>(preferred: impl IntoIterator<Item = S>) -> Locale {
        preferred
            .into_iter()
            .find_map(|tag| Locale::from_tag(tag.as_ref()))
            .unwrap_or_default()
    }
}
