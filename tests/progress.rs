//! The Progress page in a real browser: issue #6.
//!
//! One patient's two simulated sessions, estimated by the bundled demo model, are listed in date
//! order with a chart; the exported CSV is the table the page shows; the printed report fits one
//! A4 page; deleting the patient asks first, naming what goes, and what it deleted does not come
//! back after a reload.
#![expect(
    clippy::unwrap_used,
    reason = "the helpers fail the test by panicking, as the tests do"
)]

use std::path::Path;

use handscope_e2e::browser::Browser;

use crate::util::{
    drawn_fraction, estimate_with_demo_model, open_app, open_review, simulate_user,
    write_exo_only_csv,
};

#[test]
fn progress_lists_the_sessions_in_order_exports_prints_and_deletes_only_after_asking() {
    let dir = simulate_user("handscope-progress", 20, 40);
    let first = dir.join("user1/day1-helping-1.hsrec");
    let second = dir.join("user1/online.hsrec");
    // A recording of no patient (no pseudonym): deleting the patient leaves it.
    let no_patient = dir.join("no-patient.csv");
    write_exo_only_csv(&no_patient);

    let (server, mut browser) = open_app("progress");
    let downloads = dir.join("downloads");
    std::fs::create_dir_all(&downloads).unwrap();
    browser.save_downloads_to(&downloads).unwrap();
    open_review(&mut browser, &server.origin);
    browser
        .set_files("#file-input", &[&first, &second, &no_patient])
        .unwrap();
    estimate_with_demo_model(&mut browser, 2);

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
    let violations = handscope_e2e::axe::violations(&mut browser).unwrap();
    assert!(
        violations.is_empty(),
        "axe-core, {}: {violations:#?}",
        "the deletion's question"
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
        serde_json::json!(["no-patient.csv"]),
        "deleted recordings came back after a reload"
    );

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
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
        // date, session, cycles | ROM, per cycle, true ROM, agreement | stiff, neutral, compliant;
        // the page in degrees (rounded to 0.1°), the CSV in radians.
        assert_eq!(row[..3], shown[..3], "CSV {row:?}, page {shown:?}");
        let degrees = |cell: &str| number(cell.trim_end_matches('°'));
        for (cell, shown, none) in [(row[3], shown[3], "—"), (row[4], shown[5], "no tracker")] {
            if cell.is_empty() {
                assert_eq!(shown, none, "CSV {row:?}, page {shown:?}");
            } else {
                let gap = (number(cell).to_degrees() - degrees(shown)).abs();
                assert!(gap <= 0.051, "CSV {row:?}, page {shown:?}");
            }
        }
        if !row[3].is_empty() && !row[4].is_empty() {
            let far = (number(row[3]) - number(row[4])).abs() > 15f64.to_radians();
            assert_eq!(
                shown[6].starts_with('⚠'),
                far,
                "CSV {row:?}, page {shown:?}"
            );
        }
        let times: Vec<f64> = row[5..].iter().map(|cell| number(cell)).collect();
        let total: f64 = times.iter().sum();
        assert!(
            (total - secs).abs() < 0.1 * secs,
            "{total} s estimated of a {secs} s session: {row:?}"
        );
        for (time, shown) in times.iter().zip(&shown[7..]) {
            let percent = number(shown.trim_end_matches('%'));
            assert!(
                (100.0 * time / total - percent).abs() <= 0.51,
                "CSV {row:?}, page {shown:?}"
            );
        }
    }
}
