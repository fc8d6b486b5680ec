//! Every language says everything English says, with the same arguments, and every message the
//! code asks for exists: a missing or misspelt key fails here, not in front of a therapist.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use fluent_syntax::ast::{Entry, Expression, InlineExpression, Pattern, PatternElement};
use handscope_locale::Locale;

/// The catalogue's areas, as the crate compiles them in.
fn areas() -> Vec<&'static str> {
    handscope_locale::ids()
        .into_iter()
        .map(|(area, _)| area)
        .collect()
}

fn ftl(language: Locale, area: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("ftl")
        .join(language.tag())
        .join(format!("{area}.ftl"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Each message of a file and the variables its text uses (in any variant).
fn messages(source: &str, what: &str) -> BTreeMap<String, BTreeSet<String>> {
    let resource = fluent_syntax::parser::parse(source)
        .unwrap_or_else(|(_, errors)| panic!("{what} does not parse: {errors:?}"));
    let mut out = BTreeMap::new();
    for entry in resource.body {
        match entry {
            Entry::Message(message) => {
                assert!(
                    message.attributes.is_empty(),
                    "{what}: {} has attributes",
                    message.id.name
                );
                let value = message
                    .value
                    .unwrap_or_else(|| panic!("{what}: {} has no text", message.id.name));
                let mut variables = BTreeSet::new();
                pattern_variables(&value, &mut variables);
                let previous = out.insert(message.id.name.to_owned(), variables);
                assert!(previous.is_none(), "{what}: {} twice", message.id.name);
            }
            Entry::Junk { content } => panic!("{what}: cannot read {content:?}"),
            _ => {}
        }
    }
    out
}

fn pattern_variables(pattern: &Pattern<&str>, out: &mut BTreeSet<String>) {
    for element in &pattern.elements {
        if let PatternElement::Placeable { expression } = element {
            expression_variables(expression, out);
        }
    }
}

fn expression_variables(expression: &Expression<&str>, out: &mut BTreeSet<String>) {
    match expression {
        Expression::Inline(inline) => inline_variables(inline, out),
        Expression::Select { selector, variants } => {
            inline_variables(selector, out);
            for variant in variants {
                pattern_variables(&variant.value, out);
            }
        }
    }
}

fn inline_variables(inline: &InlineExpression<&str>, out: &mut BTreeSet<String>) {
    match inline {
        InlineExpression::VariableReference { id } => {
            out.insert(id.name.to_owned());
        }
        InlineExpression::FunctionReference { arguments, .. } => {
            for argument in &arguments.positional {
                inline_variables(argument, out);
            }
        }
        InlineExpression::Placeable { expression } => expression_variables(expression, out),
        _ => {}
    }
}

#[test]
fn every_language_has_every_message_with_the_same_arguments() {
    let mut problems = Vec::new();
    for area in areas() {
        let english = messages(&ftl(Locale::En, area), &format!("en/{area}.ftl"));
        for language in &Locale::ALL[1..] {
            let what = format!("{}/{area}.ftl", language.tag());
            let translated = messages(&ftl(*language, area), &what);
            for (id, variables) in &english {
                match translated.get(id) {
                    None => problems.push(format!("{what}: {id} missing")),
                    Some(theirs) if theirs != variables => problems.push(format!(
                        "{what}: {id} uses {theirs:?}, English {variables:?}"
                    )),
                    Some(_) => {}
                }
            }
            for id in translated.keys().filter(|id| !english.contains_key(*id)) {
                problems.push(format!("{what}: {id} is not in English"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_message_id_is_defined_once_across_areas() {
    let mut seen = BTreeMap::new();
    for area in areas() {
        for id in messages(&ftl(Locale::En, area), area).into_keys() {
            if let Some(other) = seen.insert(id.clone(), area) {
                panic!("{id} is in both {other}.ftl and {area}.ftl");
            }
        }
    }
}

fn rust_sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if name != "target" && !name.to_string_lossy().starts_with('.') {
                rust_sources(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every string literal in the workspace's code, with its file.
fn literals() -> Vec<(String, PathBuf)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    rust_sources(&root, &mut files);
    let mut out = Vec::new();
    for file in files {
        let source = std::fs::read_to_string(&file).unwrap_or_default();
        for (i, piece) in source.split('"').enumerate() {
            if i % 2 == 1 && !piece.is_empty() && piece.len() < 80 {
                out.push((piece.to_owned(), file.clone()));
            }
        }
    }
    out
}

#[test]
fn the_code_asks_only_for_messages_english_has_and_uses_them_all() {
    let english: BTreeSet<String> = areas()
        .iter()
        .flat_map(|area| messages(&ftl(Locale::En, area), area).into_keys())
        .collect();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    rust_sources(&root, &mut files);
    // A message asked for by a literal id: `t("id")`, `t_args("id", …)`, `tr("id")`, `tr_args(…)`,
    // `Message::new("id")`, `Message::with("id", …)`.
    let mut unknown = Vec::new();
    // This file's own examples (`t("id")` in comments, a missing id on purpose) are not asks.
    for file in files
        .iter()
        .filter(|f| !f.ends_with("locale/tests/catalogues.rs"))
    {
        let source = std::fs::read_to_string(file).unwrap_or_default();
        for call in [
            "t(\"",
            "t_args(\"",
            "tr(\"",
            "tr_args(\"",
            "Message::new(\"",
            "Message::with(\"",
        ] {
            for (at, _) in source.match_indices(call) {
                // `t(` itself, not the end of another name (`split(`).
                let before = source[..at].chars().next_back();
                if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                    continue;
                }
                let rest = &source[at + call.len()..];
                let id = &rest[..rest.find('"').unwrap_or(0)];
                if !english.contains(id) {
                    unknown.push(format!("{}: {id}", file.display()));
                }
            }
        }
    }
    assert!(
        unknown.is_empty(),
        "asked for, not in English:\n{}",
        unknown.join("\n")
    );
    // Every message is named somewhere in the code (ids chosen in a `match` count): a text no
    // code shows is a translator's wasted work.
    let named: BTreeSet<String> = literals().into_iter().map(|(l, _)| l).collect();
    let unused: Vec<&String> = english.iter().filter(|id| !named.contains(*id)).collect();
    assert!(
        unused.is_empty(),
        "in the catalogues, not in the code: {unused:?}"
    );
}

#[test]
fn messages_format_with_their_arguments_in_each_language() {
    use handscope_locale::args;
    assert_eq!(
        Locale::En.t_args("date-study-day", &[("day", args::int(3u32))]),
        "day 3"
    );
    assert_eq!(Locale::De.date("day 3"), "Tag 3");
    assert_eq!(Locale::It.date("2026-03-04"), "04/03/2026");
    assert_eq!(Locale::De.date("2026-03-04"), "04.03.2026");
    assert_eq!(Locale::En.date("2026-03-04"), "2026-03-04");
    assert_eq!(Locale::Fr.stored_date("4/3/2026"), "2026-03-04");
    assert_eq!(Locale::De.stored_date(" Tag 12 "), "day 12");
    assert_eq!(Locale::It.stored_date("marzo"), "marzo");
    assert_eq!(Locale::En.t("no-such-message"), "no-such-message");
    assert!(Locale::ALL.iter().all(|l| l.has("language-label")));
}

#[test]
fn a_message_is_worded_when_it_is_shown_in_the_language_of_that_moment() {
    use handscope_locale::{Message, args};
    let inner = Message::with("date-study-day", &[("day", args::int(12345u32))]);
    let outer = Message::joined(
        [args::text("a.csv"), args::message(&inner), args::float(0.5)],
        ": ",
    );
    // What a worker sends and the app stores reads back the same.
    let json = serde_json::to_string(&outer).unwrap();
    let back: Message = serde_json::from_str(&json).unwrap();
    assert_eq!(back, outer);
    assert_eq!(Locale::En.word(&back), "a.csv: day 12345: 0.5");
    assert_eq!(Locale::De.word(&back), "a.csv: Tag 12.345: 0,5");
    // A number JSON cannot carry is text in every language.
    let nan = Message::with("date-study-day", &[("day", args::float(f64::NAN))]);
    let json = serde_json::to_string(&nan).unwrap();
    assert_eq!(
        Locale::It.word(&serde_json::from_str(&json).unwrap()),
        "giorno NaN"
    );
    // Fixed decimals are English's `{:.N}`, the others' own marks; a decimal is grouped in all.
    let fixed = Message::with("date-study-day", &[("day", args::fixed(12345.25, 1))]);
    assert_eq!(Locale::En.word(&fixed), "day 12345.2");
    assert_eq!(Locale::Fr.word(&fixed), "jour 12\u{202F}345,2");
    let grouped = Message::with("date-study-day", &[("day", args::decimal(12345.25, 1))]);
    assert_eq!(Locale::En.word(&grouped), "day 12,345.2");
    // A list joined by a catalogue word.
    let list = Message::with(
        "date-study-day",
        &[(
            "day",
            args::joined_by_word([args::int(1u32), args::int(2u32)], "error-list-and"),
        )],
    );
    assert_eq!(Locale::En.word(&list), "day 1 and 2");
    assert_eq!(Locale::It.word(&list), "giorno 1 e 2");
}
