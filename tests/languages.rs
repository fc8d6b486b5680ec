//! The app in English, Italian, French and German (issue #19): every page, in the states a
//! session reaches (the demo recording estimated by the demo model on Review, its session on
//! Progress), shows no English text once another language is chosen; the page's `lang` follows;
//! the choice survives a reload; the printed Progress report is in the chosen language; a browser
//! that prefers French gets French; axe-core finds nothing in any language; what the model worker
//! answers is worded by the page, in the language of the moment, and its module holds no
//! catalogue.
#![expect(
    clippy::unwrap_used,
    reason = "the helpers fail the test by panicking, as the tests do"
)]

use std::collections::{BTreeMap, BTreeSet};

use handscope_domain::units::AngleUnit;
use handscope_e2e::axe;
use handscope_e2e::browser::Browser;
use handscope_locale::Locale;
use serde_json::json;

use crate::util::{dist_dir, estimate_with_demo_model, open_app, open_page, pick_demo_recording};

/// The pages, in the navigation's order.
const PAGES: [&str; 4] = ["live", "review", "calibrate", "progress"];

/// JavaScript: every text a user reads or hears on the page, trimmed and distinct: text nodes
/// (those of hidden or print-only elements too), options, and the attributes a screen reader
/// speaks or a tooltip shows.
const TEXTS: &str = "(() => { \
    const out = new Set(); \
    const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT); \
    while (walk.nextNode()) { \
      const node = walk.currentNode; \
      if (node.parentElement && node.parentElement.closest('script, style, noscript')) continue; \
      const text = node.textContent.trim(); \
      if (text) out.add(text); \
    } \
    for (const el of document.querySelectorAll('[aria-label], [title], [placeholder], [alt]')) { \
      for (const name of ['aria-label', 'title', 'placeholder', 'alt']) { \
        const value = (el.getAttribute(name) || '').trim(); \
        if (value) out.add(value); \
      } \
    } \
    return [...out]; })()";

/// The texts on the page now.
fn texts(browser: &mut Browser) -> BTreeSet<String> {
    let found = browser.eval(TEXTS).unwrap();
    found
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|text| text.as_str().map(str::to_owned))
        .collect()
}

/// Texts of the demo recording, not of the app: its patient's pseudonym and its session's name.
const DATA: [&str; 2] = ["sim-user-1", "online"];

/// Units every language writes alike.
const UNITS: [&str; 1] = ["baud"];

/// Whether `text` reads as words (not a number, a unit, a file, a device's name or data).
fn is_words(text: &str) -> bool {
    let file_name = !text.contains(' ') && text.contains('.');
    !file_name
        && !DATA.contains(&text)
        && !UNITS.contains(&text)
        && text
            .split(|c: char| !c.is_alphabetic())
            .any(|word| word.chars().count() >= 3 && word.chars().all(char::is_lowercase))
}

/// The texts that `locale`'s catalogue writes as English does ("compliance", "Live", "EMG"):
/// the same on both pages without anything being left untranslated. Messages with arguments
/// are compared as the page fills them in where the test knows how (the angle units' names).
fn same_in_both(locale: Locale) -> BTreeSet<String> {
    let units = AngleUnit::ALL.map(|unit| (unit.label(Locale::En), unit.label(locale)));
    handscope_locale::ids()
        .into_iter()
        .flat_map(|(_, ids)| ids)
        .map(|id| (Locale::En.t(id), locale.t(id)))
        .chain(units)
        .filter(|(english, other)| english == other)
        .map(|(english, _)| english)
        .collect()
}

/// Opens `page` and waits until its heading is in `locale`'s language (not English's, unless
/// the language is English).
fn visit(browser: &mut Browser, page: &str, english_heading: Option<&str>) {
    open_page(browser, page);
    browser
        .wait_for(&format!(
            "document.querySelector('main')?.dataset.page === '{page}' \
             && document.querySelector('main h2')"
        ))
        .unwrap();
    if let Some(heading) = english_heading {
        browser
            .wait_for(&format!(
                "document.querySelector('main h2').textContent !== {heading:?}"
            ))
            .unwrap();
    }
    // The charts and tables of the page redrawn in the new language.
    browser
        .wait_for("new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => done(true))))")
        .unwrap();
}

/// Picks `locale` in the header's language switch, as a user would.
fn choose(browser: &mut Browser, locale: Locale) {
    browser
        .eval(&format!(
            "(() => {{ const select = document.querySelector('.language-switch select'); \
               select.value = '{}'; select.dispatchEvent(new Event('change')); }})()",
            locale.tag()
        ))
        .unwrap();
    browser
        .wait_for(&format!(
            "document.documentElement.lang === '{}'",
            locale.tag()
        ))
        .unwrap();
}

#[test]
fn every_page_speaks_the_chosen_language_remembers_it_and_prints_in_it() {
    let (server, mut browser) = open_app("languages");
    browser
        .wait_for("document.documentElement.lang === 'en' && document.querySelector('.app-nav a')")
        .unwrap();
    // A session's states: the demo recording estimated on Review, so that Review has its chart,
    // scores and table, and Progress the recording's session.
    open_page(&mut browser, "review");
    pick_demo_recording(&mut browser);
    estimate_with_demo_model(&mut browser, 1);

    let mut english: BTreeMap<&str, (String, BTreeSet<String>)> = BTreeMap::new();
    for page in PAGES {
        visit(&mut browser, page, None);
        let heading = browser
            .eval("document.querySelector('main h2').textContent")
            .unwrap();
        english.insert(
            page,
            (heading.as_str().unwrap().to_owned(), texts(&mut browser)),
        );
    }

    let mut left_in_english = Vec::new();
    let mut violations = Vec::new();
    for locale in [Locale::It, Locale::Fr, Locale::De] {
        choose(&mut browser, locale);
        let same = same_in_both(locale);
        for page in PAGES {
            let (heading, english_texts) = &english[page];
            visit(&mut browser, page, Some(heading));
            for text in texts(&mut browser) {
                if english_texts.contains(&text) && is_words(&text) && !same.contains(&text) {
                    left_in_english.push(format!("{} {page}: {text:?}", locale.tag()));
                }
            }
            violations.extend(
                axe::violations(&mut browser)
                    .unwrap()
                    .into_iter()
                    .map(|v| format!("{} {page}: {v}", locale.tag())),
            );
        }
    }
    assert!(
        left_in_english.is_empty(),
        "texts left in English:\n{}",
        left_in_english.join("\n")
    );
    assert!(violations.is_empty(), "axe-core: {violations:#?}");

    // The printed report (print media) is in German, the last language chosen: nothing of the
    // English page is left in what prints.
    let (_, english_progress) = &english["progress"];
    browser
        .cdp("Emulation.setEmulatedMedia", json!({ "media": "print" }))
        .unwrap();
    let printed = browser.eval("document.body.innerText").unwrap();
    let printed = printed.as_str().unwrap();
    let same = same_in_both(Locale::De);
    let english_lines: Vec<&str> = printed
        .lines()
        .map(str::trim)
        .filter(|line| english_progress.contains(*line) && is_words(line) && !same.contains(*line))
        .collect();
    assert!(
        english_lines.is_empty() && printed.len() > 200,
        "printed in English: {english_lines:?}\n{printed}"
    );
    browser
        .cdp("Emulation.setEmulatedMedia", json!({ "media": "" }))
        .unwrap();

    // The choice is remembered on this computer.
    browser.reload().unwrap();
    browser
        .wait_for("document.querySelector('.language-switch select')?.value === 'de'")
        .unwrap();
    assert_eq!(browser.eval("document.documentElement.lang").unwrap(), "de");
    drop(server);
}

#[test]
fn a_browser_that_prefers_french_gets_french() {
    let server = handscope_e2e::server::StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch("languages-preferred").unwrap();
    // The browser's language list, as Chrome's settings would give it.
    browser
        .add_preload_script(
            "() => Object.defineProperty(navigator, 'languages', { get: () => ['fr-CH', 'de'] })",
        )
        .unwrap();
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser
        .wait_for("document.documentElement.lang === 'fr'")
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelector('.language-switch select').value === 'fr' \
             && document.body.innerText.includes({:?})",
            Locale::Fr.t("language-label")
        ))
        .unwrap();
}

#[test]
fn the_model_workers_answer_is_worded_by_the_page_in_the_language_of_the_moment() {
    // The catalogues are the page's: the model worker's module holds none (nor Fluent).
    let line = b"error-model-not-onnx =";
    let holds = |module: &str| {
        let bytes = std::fs::read(dist_dir().join(module)).unwrap();
        bytes.windows(line.len()).any(|window| window == line)
    };
    assert!(
        holds("handscope_app_bg.wasm"),
        "the page holds the catalogues"
    );
    assert!(
        !holds("handscope_worker_bg.wasm"),
        "the model worker holds a catalogue"
    );

    // A file that is no model, given in Italian: the worker's refusal reads in Italian, and in
    // German once German is chosen, without loading the file again.
    let (_server, mut browser) = open_app("languages-worker");
    browser
        .wait_for("document.querySelector('.app-nav a')")
        .unwrap();
    open_page(&mut browser, "review");
    choose(&mut browser, Locale::It);
    let file = std::env::temp_dir().join(format!("not-a-model-{}.onnx", std::process::id()));
    std::fs::write(&file, b"these bytes are no ONNX model").unwrap();
    browser.set_files("#file-input", &[&file]).unwrap();
    let said = |locale: Locale| {
        let text = locale.t_args("error-model-not-onnx", &[("reason", "".into())]);
        text.trim_end().trim_end_matches(':').to_owned()
    };
    for locale in [Locale::It, Locale::De] {
        choose(&mut browser, locale);
        browser
            .wait_for(&format!(
                "[...document.querySelectorAll('.problem')].some((p) => p.textContent.includes({:?}))",
                said(locale)
            ))
            .unwrap();
    }
    let problems = browser
        .eval("[...document.querySelectorAll('.problem')].map((p) => p.textContent).join('\\n')")
        .unwrap();
    assert!(
        !problems
            .as_str()
            .unwrap_or_default()
            .contains(&said(Locale::It)),
        "the Italian text stayed: {problems}"
    );
    std::fs::remove_file(&file).ok();
}
