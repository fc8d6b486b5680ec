//! The Review and Progress pages in a real browser: issue #6.
//!
//! Two simulated recordings and the bundled demo model go in; the charts are drawn, the scores
//! shown equal `handscope predict`'s to 1e-6, bad files get their own message, everything is
//! there again after a reload, and deleting the patient removes it for good.
#![expect(
    clippy::unwrap_used,
    reason = "the helpers fail the test by panicking, as the tests do"
)]

use std::path::Path;

use handscope_e2e::browser::Browser;

use crate::util::{
    check_shown, cli_scores, demo_model, drawn_fraction, open_app, simulate_user, workspace,
};

#[test]
fn review_loads_recordings_and_model_scores_like_the_cli_and_keeps_them_until_deleted() {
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
    let mut csv = String::from("time_s,stream,channel,value\n");
    for idx in 0..200 {
        let t = f64::from(idx) * 0.05;
        csv.push_str(&format!(
            "{t},exo,motor_position_rad,{}\n{t},exo,motor_current_a,0.2\n",
            t.sin()
        ));
    }
    std::fs::write(&no_emg, csv).unwrap();

    let (server, mut browser) = open_app("review");
    let downloads = dir.join("downloads");
    std::fs::create_dir_all(&downloads).unwrap();
    browser.save_downloads_to(&downloads).unwrap();
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#file-input')")
        .unwrap();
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
        .wait_for("[...document.querySelectorAll('#readout dd')].filter((d) => d.textContent !== '—').length >= 12")
        .unwrap();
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

    // Progress: both sessions of the patient, in date order, with a chart.
    browser
        .eval("document.querySelector('.app-nav a[data-page=progress]').click()")
        .unwrap();
    browser
        .wait_for("document.querySelectorAll('#progress-table tr.session').length === 2")
        .unwrap();
    browser
        .wait_for(&format!(
            "{} > 0.02",
            drawn_fraction("canvas.progress-chart")
        ))
        .unwrap();
    let sessions = browser
        .eval("[...document.querySelectorAll('#progress-table tr.session td:first-child')].map((td) => td.textContent)")
        .unwrap();
    let dates: Vec<&str> = sessions
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|d| d.as_str())
        .collect();
    assert!(dates.len() == 2 && dates[0] < dates[1], "{dates:?}");
    check_progress_csv(&mut browser, &downloads, &[20.0, 40.0]);

    // The report fits one A4 page.
    let pdf = browser.print_a4().unwrap();
    let text = String::from_utf8_lossy(&pdf);
    let pages = text.matches("/Type /Page\n").count()
        + text.matches("/Type /Page/").count()
        + text.matches("/Type /Page>").count()
        + text.matches("/Type /Page ").count();
    assert_eq!(pages, 1, "the printed report has {pages} pages");

    // Deleting asks first, naming what goes; cancelling keeps everything.
    browser
        .eval("document.querySelector('#delete-patient').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#delete-question')")
        .unwrap();
    let question = browser
        .eval("document.querySelector('#delete-question').textContent")
        .unwrap();
    let question = question.as_str().unwrap();
    assert!(
        question.contains(" recordings, ")
            && question.contains(&format!("{} to {}", dates[0], dates[1])),
        "the confirmation does not name the sessions: {question}"
    );
    browser
        .eval("document.querySelector('#delete-cancel').click()")
        .unwrap();
    assert_eq!(
        browser
            .eval("document.querySelectorAll('#progress-table tr.session').length")
            .unwrap(),
        2
    );
    browser
        .eval("document.querySelector('#delete-patient').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#delete-confirm-button')")
        .unwrap();
    browser
        .eval("document.querySelector('#delete-confirm-button').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#no-sessions')")
        .unwrap();
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#model-status')?.textContent.includes('model.onnx')")
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(500));
    let left = browser
        .eval("[...document.querySelectorAll('li.recording')].map((li) => li.dataset.file)")
        .unwrap();
    // Only the file without a pseudonym is left: it is no patient's.
    assert_eq!(
        left,
        serde_json::json!(["no-emg.csv"]),
        "deleted recordings came back after a reload"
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

/// The Progress page's columns, as `#progress-table` shows them.
const TABLE_ROWS: &str = "[...document.querySelectorAll('#progress-table tr.session')]\
    .map((tr) => [...tr.children].map((td) => td.textContent))";

/// Exports the Progress page's CSV (a real download, saved by the browser into `downloads`) and
/// checks it against the table the page shows: the header, one row per session in the table's
/// order with its date, session and cycle count, the mean ranges of motion the table rounds, the
/// shares of time it shows in per cent, and in all about as many seconds as each session lasts
/// (`secs`, in the table's order).
fn check_progress_csv(browser: &mut Browser, downloads: &Path, secs: &[f64]) {
    browser
        .eval("document.querySelector('#export-csv').click()")
        .unwrap();
    let path = browser.next_download().unwrap();
    let patient = browser
        .eval("document.querySelector('#patient').value")
        .unwrap();
    assert_eq!(path.parent(), Some(downloads), "{}", path.display());
    assert_eq!(
        path.file_name().and_then(|name| name.to_str()),
        Some(format!("progress-{}.csv", patient.as_str().unwrap()).as_str())
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("date,session,cycles,mean_rom_rad,mean_true_rom_rad,stiff_s,neutral_s,compliant_s")
    );
    let rows: Vec<Vec<&str>> = lines.map(|line| line.split(',').collect()).collect();
    let table = browser.eval(TABLE_ROWS).unwrap();
    let table: Vec<Vec<&str>> = table
        .as_array()
        .unwrap()
        .iter()
        .map(|row| {
            row.as_array()
                .unwrap()
                .iter()
                .map(|c| c.as_str().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), secs.len(), "{text}");
    assert_eq!(rows.len(), table.len(), "{text}");
    let number = |cell: &str| cell.parse::<f64>().unwrap();
    for ((row, shown), secs) in rows.iter().zip(&table).zip(secs) {
        assert_eq!(row.len(), 8, "{row:?}");
        // date, session, cycles | ROM (rad), per cycle, true ROM | stiff, neutral, compliant
        assert_eq!(row[..3], shown[..3], "CSV {row:?}, page {shown:?}");
        for (cell, shown) in [(row[3], shown[3]), (row[4], shown[5])] {
            if cell.is_empty() {
                assert_eq!(shown, "—", "CSV {row:?}, page {shown:?}");
            } else {
                let gap = (number(cell) - number(shown)).abs();
                assert!(gap <= 0.0051, "CSV {row:?}, page {shown:?}");
            }
        }
        let times: Vec<f64> = row[5..].iter().map(|cell| number(cell)).collect();
        let total: f64 = times.iter().sum();
        assert!(
            (total - secs).abs() < 0.1 * secs,
            "{total} s estimated of a {secs} s session: {row:?}"
        );
        for (time, shown) in times.iter().zip(&shown[6..]) {
            let percent = number(shown.trim_end_matches(" %"));
            assert!(
                (100.0 * time / total - percent).abs() <= 0.51,
                "CSV {row:?}, page {shown:?}"
            );
        }
    }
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
    let done = "document.querySelectorAll('li.recording[data-status=done]').length === 3";
    browser.wait_for(done).unwrap();
    for name in ["csv/session-a/", "CSV files/", "CSV files (2)/"] {
        check_shown(&mut browser, name, &expected);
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
        failed
            .as_str()
            .unwrap_or_default()
            .ends_with("exo stream, which the recording lacks: csv/session-b/ has no exo.csv"),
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
    for name in ["csv/session-a/", "CSV files/", "CSV files (2)/"] {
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
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#file-input')")
        .unwrap();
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
