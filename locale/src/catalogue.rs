//! The catalogues: one Fluent bundle per language, built on first use from the `.ftl` files
//! compiled into the binary, so the app works offline and the CLI needs no files beside it.

use std::sync::OnceLock;

use fluent_bundle::concurrent::FluentBundle;
use fluent_bundle::types::{FluentNumber, FluentNumberOptions};
use fluent_bundle::{FluentArgs, FluentResource};
use unic_langid::LanguageIdentifier;

use crate::message::LIST;
use crate::{Arg, Locale, Message, Separator};

/// An argument as Fluent takes it: a number (which also picks a plural form) or a string.
type Value<'a> = fluent_bundle::FluentValue<'a>;

/// The catalogue's areas, each a file `locale/ftl/<language>/<area>.ftl`; a new file is named here.
macro_rules! areas {
    ($($area:literal),* $(,)?) => {
        /// Each area's name and its file per language, in `Locale::ALL`'s order.
        pub(crate) const SOURCES: &[(&str, [&str; 4])] = &[$(($area, [
            include_str!(concat!("../ftl/en/", $area, ".ftl")),
            include_str!(concat!("../ftl/it/", $area, ".ftl")),
            include_str!(concat!("../ftl/fr/", $area, ".ftl")),
            include_str!(concat!("../ftl/de/", $area, ".ftl")),
        ])),*];
    };
}
areas!(
    "app",
    "live",
    "review",
    "progress",
    "calibrate",
    "charts",
    "errors"
);

type Bundle = FluentBundle<FluentResource>;

fn bundle(locale: Locale) -> &'static Bundle {
    static BUNDLES: [OnceLock<Bundle>; 4] = [const { OnceLock::new() }; 4];
    let index = Locale::ALL.iter().position(|&l| l == locale).unwrap_or(0);
    BUNDLES[index].get_or_init(|| build(locale, index))
}

fn build(locale: Locale, index: usize) -> Bundle {
    let id: LanguageIdentifier = locale.tag().parse().unwrap_or_default();
    let mut bundle = FluentBundle::new_concurrent(vec![id]);
    // No Unicode isolation marks around arguments: every text here is left to right, and the
    // marks would end up in SVG files and in what a test reads.
    bundle.set_use_isolating(false);
    bundle.set_formatter(Some(FORMATTERS[index]));
    for (_, files) in SOURCES {
        // A file with a syntax error still yields the messages it could parse; the catalogue
        // tests (tests/catalogues.rs) make sure no shipped file has one.
        let resource = FluentResource::try_new(files[index].to_owned()).unwrap_or_else(|(r, _)| r);
        // A duplicated id keeps its first text; the tests refuse duplicates too.
        let _ = bundle.add_resource(resource);
    }
    bundle
}

/// Numbers in a message written the locale's way (fluent-bundle's own formatting is English).
type Formatter = fn(&Value, &intl_memoizer::concurrent::IntlLangMemoizer) -> Option<String>;
const FORMATTERS: [Formatter; 4] = [
    |v, _| number_text(Locale::En, v),
    |v, _| number_text(Locale::It, v),
    |v, _| number_text(Locale::Fr, v),
    |v, _| number_text(Locale::De, v),
];

fn number_text(locale: Locale, value: &Value) -> Option<String> {
    let Value::Number(number) = value else {
        return None;
    };
    let decimals = number.options.minimum_fraction_digits.unwrap_or_else(|| {
        // Without a precision given, as many decimals as the value has (up to 6).
        let text = format!("{:.6}", number.value);
        let trimmed = text.trim_end_matches('0');
        trimmed.len() - trimmed.find('.').map_or(trimmed.len(), |dot| dot + 1)
    });
    Some(locale.number(number.value, decimals))
}

impl Locale {
    /// The text of message `id` in this language: English where this language lacks it (the
    /// catalogue tests see that none does), the id itself where English lacks it too.
    pub fn t(self, id: &str) -> String {
        self.t_args(id, &[])
    }

    /// The text of message `id` with its arguments, by name.
    pub fn t_args(self, id: &str, args: &[(&str, Arg)]) -> String {
        self.format(id, args.iter().map(|(name, arg)| (*name, arg)))
    }

    /// The text of `message` in this language.
    pub fn word(self, message: &Message) -> String {
        self.format(
            &message.id,
            message.args.iter().map(|(name, arg)| (name.as_str(), arg)),
        )
    }

    fn format<'a>(self, id: &str, args: impl Iterator<Item = (&'a str, &'a Arg)>) -> String {
        let mut fluent_args = FluentArgs::new();
        for (name, arg) in args {
            if id == LIST {
                // A joined message is its list alone (`Message::joined`).
                return self.arg_text(arg);
            }
            fluent_args.set(name.to_owned(), self.value(arg));
        }
        for locale in [self, Locale::En] {
            let bundle = bundle(locale);
            if let Some(pattern) = bundle.get_message(id).and_then(|m| m.value()) {
                let mut errors = Vec::new();
                return bundle
                    .format_pattern(pattern, Some(&fluent_args), &mut errors)
                    .into_owned();
            }
        }
        id.to_owned()
    }

    /// Whether this language's catalogue itself holds message `id` (no fallback).
    pub fn has(self, id: &str) -> bool {
        bundle(self).has_message(id)
    }
}

impl Locale {
    /// What Fluent gets for `arg` in this language ([`Arg`] says how each is written).
    fn value(self, arg: &Arg) -> Value<'static> {
        match (arg, self) {
            (Arg::Int(n), Locale::En) => Value::from(n.to_string()),
            (Arg::Int(n), _) => Value::from(*n),
            (Arg::Float(x), Locale::En) => Value::from(format!("{x}")),
            (Arg::Float(x), _) => Value::from(*x),
            (Arg::Float32(x), Locale::En) => Value::from(format!("{x}")),
            (Arg::Float32(x), _) => Value::from(f64::from(*x)),
            (Arg::Fixed { value, decimals }, Locale::En) => {
                Value::from(format!("{value:.*}", usize::from(*decimals)))
            }
            (Arg::Fixed { value, decimals } | Arg::Decimal { value, decimals }, _) => {
                Value::Number(FluentNumber::new(
                    *value,
                    FluentNumberOptions {
                        minimum_fraction_digits: Some(usize::from(*decimals)),
                        maximum_fraction_digits: Some(usize::from(*decimals)),
                        ..FluentNumberOptions::default()
                    },
                ))
            }
            (Arg::Text(_) | Arg::Message(_) | Arg::List { .. }, _) => {
                Value::from(self.arg_text(arg))
            }
        }
    }

    /// `arg` as text in this language: a text as it is, a message worded, a list joined, a
    /// number as it is written in a message.
    fn arg_text(self, arg: &Arg) -> String {
        match arg {
            Arg::Text(text) => text.clone(),
            Arg::Message(message) => self.word(message),
            Arg::List { items, separator } => {
                let separator = match separator {
                    Separator::Word(id) => format!(" {} ", self.t(id)),
                    Separator::Text(text) => text.clone(),
                };
                let items: Vec<String> = items.iter().map(|item| self.arg_text(item)).collect();
                items.join(&separator)
            }
            number => match self.value(number) {
                Value::String(text) => text.into_owned(),
                value => number_text(self, &value).unwrap_or_default(),
            },
        }
    }
}

/// Every message id of English's catalogue, area by area, for tests that look for ids left on a
/// page or missing from a language.
pub fn ids() -> Vec<(&'static str, Vec<&'static str>)> {
    SOURCES
        .iter()
        .map(|(area, files)| (*area, message_ids(files[0])))
        .collect()
}

/// The ids a Fluent source defines, in order: each line that starts a message (`id =`), as the
/// Fluent syntax has it (an identifier at the line's start; terms start with `-`).
pub(crate) fn message_ids(source: &str) -> Vec<&str> {
    source
        .lines()
        .filter_map(|line| {
            let (id, _) = line.split_once('=')?;
            let id = id.trim_end();
            let starts = id.chars().next().is_some_and(|c| c.is_ascii_alphabetic());
            let word = id
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
            (starts && word).then_some(id)
        })
        .collect()
}
