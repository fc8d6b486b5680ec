//! The page's language: the first of the browser's languages that Handscope speaks, unless the
//! user chose another with the switch in the header, which this computer remembers. Texts come
//! from `handscope-locale`'s catalogues; a view follows the language through [`tr`].

use handscope_locale::Locale;
use leptos::prelude::*;

use crate::adapters::{settings, window};

/// Where the chosen language is remembered.
const LANGUAGE_KEY: &str = "handscope.language";

/// The language the page speaks, provided to every component by [`crate::App`].
#[derive(Clone, Copy)]
pub struct Language(RwSignal<Locale>);

impl Language {
    /// The remembered choice, else the browser's preference; the document's `lang` follows it.
    pub fn new() -> Self {
        let locale = settings::load(LANGUAGE_KEY)
            .and_then(|tag| Locale::from_tag(&tag))
            .unwrap_or_else(|| Locale::negotiate(window::preferred_languages()));
        let language = Language(RwSignal::new(locale));
        Effect::new(move |_| window::set_document_language(language.get().tag()));
        language
    }

    /// The language now, tracked: a view reading it is redrawn when it changes.
    pub fn get(self) -> Locale {
        self.0.get()
    }

    /// The language now, untracked (for a message made once, in an event handler).
    pub fn now(self) -> Locale {
        self.0.get_untracked()
    }

    /// Speaks `locale` from now on, and remembers it on this computer.
    pub fn choose(self, locale: Locale) {
        settings::save(LANGUAGE_KEY, locale.tag());
        self.0.set(locale);
    }
}

/// The page's language, from the context [`crate::App`] provides.
pub fn language() -> Language {
    expect_context::<Language>()
}

/// Message `id` in the page's language, as a view's text or an attribute that follows it.
pub fn tr(id: &'static str) -> impl Fn() -> String + Clone + Send + Sync + 'static {
    let language = language();
    move || language.get().t(id)
}

/// The language switch: the four languages by their own names.
#[component]
pub fn LanguageSwitch() -> impl IntoView {
    let language = language();
    view! {
        <label class="language-switch">
            {tr("language-label")} " "
            <select on:change=move |ev| {
                if let Some(locale) = Locale::from_tag(&event_target_value(&ev)) {
                    language.choose(locale);
                }
            }>
                {Locale::ALL
                    .into_iter()
                    .map(|locale| view! {
                        <option value=locale.tag() selected=move || language.get() == locale lang=locale.tag()>
                            {locale.native_name()}
                        </option>
                    })
                    .collect_view()}
            </select>
        </label>
    }
}
