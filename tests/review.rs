//! The Review page in a real browser: issue #6.
//!
//! Two simulated recordings and the bundled demo model go in; the charts are drawn, the scores
//! shown equal `handscope predict`'s to 1e-6, bad files get their own message, playback survives
//! switching recordings and pages, and everything is there again after a reload. A folder of
//! per-stream CSV files loads like a recording; a model that crashes the runtime is named.
#![expect(
    clippy::unwrap_used,
    reason = "the helpers fail the test by panicking, as the tests do"
)]

use std::path::{Path, PathBuf};

use handscope_e2e::axe;
use handscope_e2e::browser::Browser;

use crate::util::{
    check_shown, cli_scores, demo_model, estimate_with_demo_model, open_app, open_page,
    open_review, simulate_user, workspace, write_exo_only_csv,
};

#[test]
fn review_loads_recordings_and_model_scores_like_the_cli_and_keeps_them_after_a_reload() {
    let dir = simulate_user("handscope-review", 20, 40);
    let first = dir.join("user1/day1-helping-1.hsrec");
    let second = dir.join("user1/online.hsrec");
    let expected: Vec<_> = [&first, &second]
        .iter()
        .map(|path| cli_scores(&demo_model(), path, &dir))
        .collect();
    // Bad files: text named as a recording, a truncated recording, one without the EMG the
    // model needs.
    let notes = dir.join("notes.hsrec");
    std::fs::write(&notes, "hello, not a recording").unwrap();
    let bytes = std::fs::read(&first).unwrap();
    let truncated = dir.join("truncated.hsrec");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let no_emg = dir.join("no-emg.csv");
    write_exo_only_csv(&no_emg);

    let (server, mut browser) = open_app("review");
    open_review(&mut browser, &server.origin);
    browser
        .set_files(
            "#file-input",
            &[&first, &second, &notes, &truncated, &no_emg],
        )
        .unwrap();
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    // A file dropped on the page, too.
    browser
        .eval(
            "(() => { const data = new DataTransfer(); \
             data.items.add(new File(['<xdf?>'], 'dropped.xdf')); \
             document.querySelector('.drop-zone').dispatchEvent(new DragEvent('drop', \
             { dataTransfer: data, bubbles: true, cancelable: true })); })()",
        )
        .unwrap();
    let done = "document.querySelectorAll('li.recording[data-status=done]').length === 2";
    browser.wait_for(done).unwrap();
    for (name, words) in [
        ("notes.hsrec", "not"),
        ("truncated.hsrec", ""),
        ("dropped.xdf", ""),
    ] {
        let message = browser
            .eval(&format!(
                "document.querySelector('li.problem[data-file=\"{name}\"]')?.textContent ?? ''"
            ))
            .unwrap();
        let message = message.as_str().unwrap_or_default().to_owned();
        assert!(
            message.starts_with(name) && message.contains(words),
            "{name}: {message:?}"
        );
    }
    let failed = browser
        .eval("document.querySelector('li.recording[data-file=\"no-emg.csv\"] .status')?.textContent ?? ''")
        .unwrap();
    assert!(
        failed
            .as_str()
            .unwrap_or_default()
            .contains("emg stream, which the recording lacks"),
        "{failed}"
    );

    for (path, expected) in [&first, &second].iter().zip(&expected) {
        let name = path.file_name().unwrap().to_str().unwrap();
        check_shown(&mut browser, name, expected);
    }
    // Compliance is one label over a segment, so a segment's R² of it is not defined, and the
    // table says so where scikit-learn would give 0 or 1; the whole recording's is a number.
    let r2_cells = browser
        .eval(
            "[...document.querySelectorAll('#scores td[data-target=y_c][data-metric=r2]')]\
             .map((td) => [td.dataset.scope, td.textContent.trim()])",
        )
        .unwrap();
    let r2_cells = r2_cells.as_array().unwrap();
    assert!(r2_cells.len() > 1, "{r2_cells:?}");
    for cell in r2_cells {
        let (scope, text) = (cell[0].as_str().unwrap(), cell[1].as_str().unwrap());
        if scope == "recording" {
            assert!(text.parse::<f64>().is_ok(), "{scope}: {text}");
        } else {
            assert_eq!(text, "not defined (the truth does not vary)", "{scope}");
        }
    }

    // Keyboard and mouse move the window; the cursor reads every series.
    browser
        .eval("document.querySelector('canvas.review-chart').focus()")
        .unwrap();
    browser
        .eval(
            "(() => { const c = document.querySelector('canvas.review-chart'); \
             c.dispatchEvent(new KeyboardEvent('keydown', { key: '+', bubbles: true })); \
             c.dispatchEvent(new WheelEvent('wheel', { deltaY: -300, clientX: 500, clientY: 300, bubbles: true, cancelable: true })); \
             c.dispatchEvent(new MouseEvent('mousemove', { clientX: 400, clientY: 300, bubbles: true })); })()",
        )
        .unwrap();
    browser
        .wait_for("[...document.querySelectorAll('#readout dd')].filter((d) => d.textContent !== 'no value here').length >= 12")
        .unwrap();
    // Angles read in degrees, or in radians once chosen (issue #19), remembered after a reload.
    let opening = "[...document.querySelectorAll('#readout div')]\
        .find((d) => d.querySelector('dt').textContent === 'hand opening, estimate')\
        ?.querySelector('dd').textContent ?? ''";
    let shown = browser.eval(opening).unwrap();
    assert!(shown.as_str().unwrap_or_default().ends_with('°'), "{shown}");
    let guide = "document.querySelector('#score-guide')?.textContent ?? ''";
    let text = browser.eval(guide).unwrap();
    assert!(
        text.as_str().unwrap_or_default().contains(
            "the paper's model on its five users: hand opening R² 0.74, typical error 6.9°"
        ),
        "{text}"
    );
    browser
        .eval(
            "(() => { const s = document.querySelector('#angle-unit'); s.value = 'radians'; \
             s.dispatchEvent(new Event('change', { bubbles: true })); })()",
        )
        .unwrap();
    browser
        .wait_for(&format!("({opening}).endsWith(' rad')"))
        .unwrap();
    let text = browser.eval(guide).unwrap();
    assert!(
        text.as_str()
            .unwrap_or_default()
            .contains("hand opening R² 0.74, typical error 0.120 rad"),
        "{text}"
    );
    let header = browser
        .eval("document.querySelectorAll('#scores thead th')[2].textContent")
        .unwrap();
    assert_eq!(header.as_str(), Some("hand opening: typical error (rad)"));
    browser
        .eval("document.querySelector('#play').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#clock').textContent !== '00:00.0'")
        .unwrap();
    browser
        .eval("document.querySelector('#play').click()")
        .unwrap();

    // Playback goes on while the user switches recordings and pages: each chart that goes away
    // stops its animation loop, so nothing runs on a disposed chart (no console error).
    let playing = "document.querySelector('#play').textContent === 'pause'";
    browser
        .eval("document.querySelector('#play').click()")
        .unwrap();
    browser.wait_for(playing).unwrap();
    let other = first.file_name().unwrap().to_str().unwrap();
    browser
        .eval(&format!(
            "document.querySelector('li.recording[data-file=\"{other}\"]').click()"
        ))
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelector('h3.shown')?.dataset.file === '{other}'"
        ))
        .unwrap();
    browser
        .eval("document.querySelector('#play').click()")
        .unwrap();
    browser.wait_for(playing).unwrap();
    for page in ["progress", "review"] {
        browser
            .eval(&format!(
                "document.querySelector('.app-nav a[data-page={page}]').click()"
            ))
            .unwrap();
        browser
            .wait_for(&format!(
                "document.querySelector('main').dataset.page === '{page}'"
            ))
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(300));
    }
    let errors = browser.console_errors().unwrap();
    assert!(
        errors.is_empty(),
        "console errors while switching during playback: {errors:?}"
    );

    // After a reload, the recordings and the model come back from IndexedDB.
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser.wait_for(done).unwrap();
    let name = second.file_name().unwrap().to_str().unwrap();
    check_shown(&mut browser, name, &expected[1]);
    let unit = browser
        .eval("document.querySelector('#angle-unit').value")
        .unwrap();
    assert_eq!(
        unit.as_str(),
        Some("radians"),
        "the angle unit is remembered"
    );

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    let urls = browser.requested_urls().unwrap();
    // data: URLs never leave the page (Chromium's own date-picker icon is one).
    let foreign: Vec<_> = urls
        .iter()
        .filter(|url| !url.starts_with(&server.origin) && !url.starts_with("data:"))
        .collect();
    assert!(
        foreign.is_empty(),
        "requests beyond {}: {foreign:?}",
        server.origin
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// A `secs`-long session as per-stream CSV files (`docs/csv.md`): the hand opens and closes every
/// 4 s, the exoskeleton follows it, the EMG rises as it closes, helping then opposing.
fn csv_session(secs: f64) -> Vec<(&'static str, String)> {
    use std::fmt::Write as _;
    let opening = |t: f64| 0.8 + 0.6 * (std::f64::consts::TAU * t / 4.0).sin();
    let samples = |rate: f64| (0..(secs * rate) as usize).map(move |idx| idx as f64 / rate);
    let mut tracker = String::from("time_s,opening_rad\n");
    for t in samples(90.0) {
        writeln!(tracker, "{t:.4},{:.4}", opening(t)).unwrap();
    }
    let mut exo = String::from("time_s,motor_position_rad,motor_current_a\n");
    for t in samples(20.0) {
        let current = 0.4 * (std::f64::consts::TAU * t / 4.0).cos();
        writeln!(exo, "{t:.4},{:.4},{current:.4}", 0.9 * opening(t)).unwrap();
    }
    let mut emg = String::from("time_s,emg_1,emg_2,emg_3,emg_4,emg_5,emg_6,emg_7,emg_8\n");
    for t in samples(50.0) {
        write!(emg, "{t:.4}").unwrap();
        for pad in 0..8 {
            write!(emg, ",{:.1}", 900.0 + 300.0 * f64::from(pad) * opening(t)).unwrap();
        }
        emg.push('\n');
    }
    let half = secs / 2.0;
    let segments = format!("start_s,end_s,modality\n0,{half},helping\n{half},{secs},opposing\n");
    vec![
        ("emg.csv", emg),
        ("exo.csv", exo),
        ("tracker.csv", tracker),
        ("segments.csv", segments),
    ]
}

/// Writes `files` into `dir`.
fn write_files(dir: &Path, files: &[(&str, String)]) {
    std::fs::create_dir_all(dir).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
}

/// JavaScript: the text of the file problem named `name`, or `''`.
fn problem_text(browser: &mut Browser, name: &str) -> String {
    let text = browser
        .eval(&format!(
            "document.querySelector('li.problem[data-file=\"{name}\"]')?.textContent ?? ''"
        ))
        .unwrap();
    text.as_str().unwrap_or_default().to_owned()
}

#[test]
fn a_folder_of_csv_files_loads_by_picker_and_by_drop_and_scores_like_the_cli() {
    let dir = std::env::temp_dir().join(format!("handscope-folders-{}", std::process::id()));
    let picked = dir.join("csv");
    let session = csv_session(24.0);
    write_files(&picked.join("session-a"), &session);
    // session-b: an exo.csv with a renamed column, so its other files load without it.
    let mut broken = session.clone();
    broken[1].1 = broken[1].1.replacen("motor_position_rad", "position", 1);
    write_files(&picked.join("session-b"), &broken);
    // session-c: segments but no stream file at all.
    write_files(&picked.join("session-c"), &session[3..]);
    // Who and when (issue #17): session-a says it in a session.csv, another folder by its path.
    let facts = "key,value\npatient,P03\ndate,Day_2\n".to_owned();
    write_files(&picked.join("session-a"), &[("session.csv", facts)]);
    write_files(&picked.join("P07/2026-03-02/seq1"), &session);
    let expected = cli_scores(&demo_model(), &picked.join("session-a"), &dir);

    let (server, mut browser) = open_app("review-folders");
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#folder-input')")
        .unwrap();
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    // Choosing the folder `csv` hands the page every file under it, each with its path.
    browser.set_files("#folder-input", &[&picked]).unwrap();
    // The same session's files dropped together, without a folder.
    let files: Vec<String> = session
        .iter()
        .map(|(name, text)| format!("new File([{}], {name:?})", serde_json::json!(text)))
        .collect();
    let drop = format!(
        "(() => {{ const data = new DataTransfer(); \
         for (const file of [{}]) data.items.add(file); \
         document.querySelector('.drop-zone').dispatchEvent(new DragEvent('drop', \
         {{ dataTransfer: data, bubbles: true, cancelable: true }})); }})()",
        files.join(", ")
    );
    // Dropped twice: a second recording, not the first one replaced (issue #19).
    browser.eval(&drop).unwrap();
    browser.eval(&drop).unwrap();
    let done = "document.querySelectorAll('li.recording[data-status=done]').length === 4";
    browser.wait_for(done).unwrap();
    for name in [
        "csv/session-a/",
        "CSV files/",
        "CSV files (2)/",
        "csv/P07/2026-03-02/seq1/",
    ] {
        check_shown(&mut browser, name, &expected);
    }
    for (name, meta) in [
        ("csv/session-a/", "P03 · day 2"),
        ("csv/P07/2026-03-02/seq1/", "P07 · 2026-03-02 · seq1"),
    ] {
        let shown = browser
            .eval(&format!(
                "document.querySelector('li.recording[data-file=\"{name}\"] .meta')?.textContent ?? ''"
            ))
            .unwrap();
        assert_eq!(shown.as_str().unwrap_or_default(), meta, "{name}");
    }

    let exo = problem_text(&mut browser, "csv/session-b/exo.csv");
    assert!(
        exo.starts_with("csv/session-b/exo.csv: ")
            && exo.contains("\"position\", not \"motor_position_rad\"")
            && exo.contains("the rest of csv/session-b/ is read without it"),
        "{exo:?}"
    );
    browser
        .wait_for("document.querySelector('li.recording[data-file=\"csv/session-b/\"][data-status=failed]')")
        .unwrap();
    let failed = browser
        .eval("document.querySelector('li.recording[data-file=\"csv/session-b/\"] .status').textContent")
        .unwrap();
    assert!(
        failed.as_str().unwrap_or_default().ends_with(
            "exo stream, which the recording lacks (it has the emg and tracker streams): \
                 csv/session-b/ has no exo.csv"
        ),
        "{failed}"
    );
    let empty = problem_text(&mut browser, "csv/session-c/");
    assert!(
        empty.starts_with("csv/session-c/: no stream could be read")
            && empty.contains("emg.csv, exo.csv, tracker.csv"),
        "{empty:?}"
    );

    // Kept in IndexedDB: after a reload both folders' recordings come back and score the same.
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser.wait_for(done).unwrap();
    for name in [
        "csv/session-a/",
        "CSV files/",
        "CSV files (2)/",
        "csv/P07/2026-03-02/seq1/",
    ] {
        check_shown(&mut browser, name, &expected);
    }
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// A model file that every check passes but that makes tract panic (made by
/// `scripts/fixtures/damaged_model.py`) ends the worker's WebAssembly instance, as wasm32 does
/// not unwind: the page names the file and the problem, restarts the worker with the model it had,
/// and goes on estimating recordings.
#[test]
fn a_model_that_crashes_the_runtime_is_named_and_the_worker_restarts_with_the_previous_model() {
    let dir = simulate_user("handscope-crash", 10, 20);
    // Chromium reads picked files by their plain path: no `..` in it.
    let damaged = workspace()
        .join("model-runtime/tests/data/damaged_transpose.onnx")
        .canonicalize()
        .unwrap();
    let (server, mut browser) = open_app("review-crash");
    open_review(&mut browser, &server.origin);
    browser
        .set_files("#file-input", &[&dir.join("user1/day1-passive-1.hsrec")])
        .unwrap();
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('li.recording[data-status=done]')")
        .unwrap();

    browser.set_files("#file-input", &[&damaged]).unwrap();
    browser
        .wait_for("document.querySelector('li.problem[data-file=\"damaged_transpose.onnx\"]')")
        .unwrap();
    let message = problem_text(&mut browser, "damaged_transpose.onnx");
    assert!(
        message.contains("the model runtime stopped on this file, which is probably damaged")
            && message.contains("restarted with the previous model"),
        "{message}"
    );

    // The restarted worker has the demo model again: a new recording is estimated and scored.
    browser
        .set_files("#file-input", &[&dir.join("user1/online.hsrec")])
        .unwrap();
    browser
        .wait_for(
            "document.querySelectorAll('li.recording[data-status=done]').length === 2 \
             && !document.querySelector('li.recording[data-status=failed]')",
        )
        .unwrap();
    let model = browser
        .eval("document.querySelector('#model-status')?.textContent ?? ''")
        .unwrap();
    assert!(
        model
            .as_str()
            .unwrap_or_default()
            .starts_with("Model: model.onnx"),
        "the page should still show the demo model, shows {model:?}"
    );
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// A model as PyTorch 2.9 exports it by default (dynamo, the weights in `<file>.onnx.data`; made
/// by `scripts/fixtures/pytorch_exporters.py` with Handscope's metadata added), picked together
/// with its weights file: it loads, scores like `handscope predict` on the same two files, and is
/// there after a reload (stored as one self-contained file). Picked alone, the page names the
/// weights file it needs; a weights file alone is named too.
#[test]
fn a_dynamo_export_picked_with_its_weights_file_scores_like_the_cli() {
    let dir = simulate_user("handscope-dynamo", 12, 20);
    let recording = dir.join("user1/day1-opposing-1.hsrec");
    let exporters = workspace()
        .join("model-runtime/tests/data/exporters")
        .canonicalize()
        .unwrap();
    let model = exporters.join("handscope_dynamo_l2_h32_bf_states.onnx");
    let weights = exporters.join("dynamo_l2_h32_bf_states.onnx.data");
    let expected = cli_scores(&model, &recording, &dir);

    let (server, mut browser) = open_app("review-dynamo");
    open_review(&mut browser, &server.origin);
    browser
        .set_files("#file-input", &[&recording, &model, &weights])
        .unwrap();
    let done = "document.querySelector('li.recording[data-status=done]') \
                && (document.querySelector('#model-status')?.textContent ?? '')\
                   .startsWith('Model: handscope_dynamo_l2_h32_bf_states.onnx')";
    browser.wait_for(done).unwrap();
    check_shown(&mut browser, "day1-opposing-1.hsrec", &expected);

    browser.reload().unwrap();
    browser.wait_for(done).unwrap();
    check_shown(&mut browser, "day1-opposing-1.hsrec", &expected);

    // Alone, from a folder without its weights file; then the weights file alone.
    let alone = dir.join("alone.onnx");
    std::fs::copy(&model, &alone).unwrap();
    browser.set_files("#file-input", &[&alone]).unwrap();
    browser
        .wait_for("document.querySelector('li.problem[data-file=\"alone.onnx\"]')")
        .unwrap();
    let message = problem_text(&mut browser, "alone.onnx");
    assert!(
        message.contains(
            "\"dynamo_l2_h32_bf_states.onnx.data\" (holding 7 of its tensors) was not given"
        ) && message.contains("pick or drop both files together"),
        "{message}"
    );
    browser.set_files("#file-input", &[&weights]).unwrap();
    browser
        .wait_for(
            "document.querySelector('li.problem[data-file=\"dynamo_l2_h32_bf_states.onnx.data\"]')",
        )
        .unwrap();
    let message = problem_text(&mut browser, "dynamo_l2_h32_bf_states.onnx.data");
    assert!(
        message.contains("holds a model's weights: pick or drop it together with its .onnx file"),
        "{message}"
    );
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// JavaScript: sets the input `selector` inside the facts form of the recording `file` to
/// `value`, as typing would.
fn type_fact(file: &str, selector: &str, value: &str) -> String {
    format!(
        "(() => {{ const input = document.querySelector('form.facts[data-file={file:?}] {selector}'); \
           input.value = {value:?}; input.dispatchEvent(new Event('input', {{ bubbles: true }})); }})()"
    )
}

#[test]
fn a_recording_without_patient_or_date_is_given_both_and_keeps_them_after_a_reload() {
    let dir = std::env::temp_dir().join(format!("handscope-facts-{}", std::process::id()));
    write_files(&dir, &csv_session(12.0));
    let (server, mut browser) = open_app("facts");
    open_review(&mut browser, &server.origin);
    let files: Vec<_> = ["emg.csv", "exo.csv", "tracker.csv", "segments.csv"]
        .iter()
        .map(|name| dir.join(name))
        .collect();
    let picked: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    browser.set_files("#file-input", &picked).unwrap();
    estimate_with_demo_model(&mut browser, 1);
    let name = browser
        .eval("document.querySelector('li.recording').dataset.file")
        .unwrap();
    let name = name.as_str().unwrap().to_owned();
    let meta =
        format!("document.querySelector('li.recording[data-file={name:?}] .meta').textContent");
    assert_eq!(
        browser.eval(&meta).unwrap(),
        "no patient given · no date given"
    );

    // A date in no known form is refused, saying how to write it; nothing changes.
    browser
        .eval(&format!(
            "document.querySelector('li.recording[data-file={name:?}] .facts-open').click()"
        ))
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelector('form.facts[data-file={name:?}]')"
        ))
        .unwrap();
    browser
        .eval(&type_fact(&name, ".facts-patient", "P09"))
        .unwrap();
    browser
        .eval(&type_fact(&name, ".facts-date", "March 4"))
        .unwrap();
    let submit =
        format!("document.querySelector('form.facts[data-file={name:?}]').requestSubmit()");
    browser.eval(&submit).unwrap();
    browser
        .wait_for(&format!(
            "(document.querySelector('form.facts[data-file={name:?}] [role=alert]')?.textContent ?? '') \
             .includes('is not a date')"
        ))
        .unwrap();
    assert_eq!(
        browser.eval(&meta).unwrap(),
        "no patient given · no date given"
    );
    // The form, open with its message, is accessible as the rest of the page.
    let violations = axe::violations(&mut browser).unwrap();
    assert!(violations.is_empty(), "{violations:#?}");

    browser
        .eval(&type_fact(&name, ".facts-date", "2026-03-04"))
        .unwrap();
    browser.eval(&submit).unwrap();
    browser
        .wait_for(&format!("{meta} === 'P09 · 2026-03-04'"))
        .unwrap();

    // Progress has the session under the patient and date given, and so after a reload.
    let progress_lists_it = "(() => { const rows = document.querySelectorAll('#progress-table tr.session'); \
        return rows.length === 1 && rows[0].querySelector('td').textContent === '2026-03-04' \
          && document.querySelector('#patient').value === 'P09'; })()";
    open_page(&mut browser, "progress");
    browser.wait_for(progress_lists_it).unwrap();
    browser.reload().unwrap();
    browser.wait_for(progress_lists_it).unwrap();
    std::fs::remove_dir_all(&dir).ok();
}
