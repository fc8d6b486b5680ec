//! A text not yet in any language: a catalogue id and its arguments, as values. The model and
//! calibration workers answer with these, and the app stores them with what it keeps (a file's
//! warnings, a model's validation), so that each is worded in the language the page has when
//! it shows the text, not the one it had when the text was made. It also keeps the catalogues
//! (and Fluent) out of the model worker's module: only what words a message links them.

use serde::{Deserialize, Serialize};

/// A catalogue message with its arguments, worded by [`crate::Locale::word`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Message {
    /// The catalogue id, e.g. `error-model-not-onnx`.
    pub id: String,
    /// The arguments by name, in the order given.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub args: Vec<(String, Arg)>,
}

impl Message {
    /// Message `id` without arguments.
    pub fn new(id: &str) -> Message {
        Message {
            id: id.to_owned(),
            args: Vec::new(),
        }
    }

    /// Message `id` with its arguments, by name.
    pub fn with(id: &str, args: &[(&str, Arg)]) -> Message {
        Message {
            id: id.to_owned(),
            args: args
                .iter()
                .map(|(name, value)| ((*name).to_owned(), value.clone()))
                .collect(),
        }
    }

    /// A text in no catalogue, the same in every language: a library's own message.
    pub fn plain(text: impl std::fmt::Display) -> Message {
        Message::joined([crate::args::text(text)], "")
    }

    /// The message with one more argument.
    pub fn arg(mut self, name: &str, value: impl Into<Arg>) -> Message {
        self.args.push((name.to_owned(), value.into()));
        self
    }

    /// `items` joined by `separator` (the same in every language: `": "`, `"; "`) as one text:
    /// a file's name and what is wrong with it, a reason and its details.
    pub fn joined(items: impl IntoIterator<Item = Arg>, separator: &str) -> Message {
        Message::with(LIST, &[(LIST, crate::args::joined(items, separator))])
    }
}

/// The pseudo-id of [`Message::joined`]'s message: its one argument is the list.
pub(crate) const LIST: &str = "-list";

/// A message argument as a value; how it is written depends on the language it is worded in.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Arg {
    /// A whole number: its plain digits in English (`12345`, as `format!` writes it), the
    /// locale's number in the others (`12.345`).
    Int(u64),
    /// A finite number: Rust's shortest `{}` form in English, the locale's number with up to
    /// 6 decimals in the others.
    Float(f64),
    /// A finite `f32`, as [`Arg::Float`] but with its own shortest form in English.
    Float32(f32),
    /// A finite number with exactly `decimals` decimals: `{:.N}` in English, the locale's
    /// number in the others.
    Fixed {
        /// The number.
        value: f64,
        /// Its decimals.
        decimals: u8,
    },
    /// A finite number with exactly `decimals` decimals, the locale's number in every language
    /// (English too: `12,345.5`): what a page shows beside its own texts.
    Decimal {
        /// The number.
        value: f64,
        /// Its decimals.
        decimals: u8,
    },
    /// A text said as it is: a name, a file's name, a library's message.
    Text(String),
    /// Another message, worded in the same language.
    Message(Box<Message>),
    /// Several arguments joined.
    List {
        /// The arguments, each worded in turn.
        items: Vec<Arg>,
        /// What goes between two of them.
        separator: Separator,
    },
}

/// What separates a list's items.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Separator {
    /// A catalogue word (`error-list-and`: "and", "e", "et", "und"), with a space each side.
    Word(String),
    /// Punctuation the same in every language (`", "`, `"; "`).
    Text(String),
}

impl From<&str> for Arg {
    fn from(text: &str) -> Arg {
        Arg::Text(text.to_owned())
    }
}

impl From<String> for Arg {
    fn from(text: String) -> Arg {
        Arg::Text(text)
    }
}

impl From<Message> for Arg {
    fn from(message: Message) -> Arg {
        Arg::Message(Box::new(message))
    }
}

macro_rules! whole_numbers {
    ($($ty:ty),*) => {$(
        impl From<$ty> for Arg {
            fn from(n: $ty) -> Arg {
                Arg::Int(n as u64)
            }
        }
    )*};
}
whole_numbers!(u8, u16, u32, u64, usize);
