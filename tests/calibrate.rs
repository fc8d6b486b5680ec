//! The Calibrate page in a real browser (issue #15): a simulated patient's calibration and
//! later-day recordings go in, a calibration missing a modality is refused saying so, a
//! calibration with the paper's settings trains in its worker with its losses drawn, its scores are `handscope evaluate`'s
//! within 0.02 R², and the accepted model, downloaded, gives in `handscope predict` the scores the
//! Review page shows with it.
#![expect(
    clippy::unwrap_used,
    reason = "the helpers fail the test by panicking, as the tests do"
)]

use std::path::{Path, PathBuf};
use std::time::Duration;

use handscope_e2e::browser::Browser;

use crate::util::{
    check_shown, cli_scores, drawn_fraction, handscope, open_app, open_page, open_review, simulate,
};

/// How long the calibration's fits may take. Alone they take about 20 s; beside the suite's
/// other browsers on two cores one run took over 30 s, the limit of every other wait.
const FITS: Duration = Duration::from_secs(120);

/// One simulated patient: 3 calibration sequences of each modality and one of each on a later
/// day, 20 s each.
fn simulate_patient() -> PathBuf {
    simulate(
        "handscope-calibrate",
        &[
            "--sequences",
            "3",
            "--secs",
            "20",
            "--second-day",
            "1",
            "--online-secs",
            "0",
        ],
    )
}

/// `handscope evaluate` of the LSTM on f (the paper's settings): the patient's R² of `(table,
/// target)`.
fn cli_r2(dir: &Path) -> Vec<(String, String, f64)> {
    let report = dir.join("report");
    handscope(&[
        "evaluate",
        "--data",
        dir.join("user1").to_str().unwrap(),
        "--out",
        report.to_str().unwrap(),
        "--models",
        "lstm",
        "--features",
        "f",
    ]);
    let csv = std::fs::read_to_string(report.join("per_patient.csv")).unwrap();
    csv.lines()
        .skip(1)
        .map(|line| line.split(',').collect::<Vec<_>>())
        .map(|cells| {
            (
                cells[0].to_owned(),
                cells[4].to_owned(),
                cells[5].parse().unwrap(),
            )
        })
        .collect()
}

#[test]
fn a_patients_model_is_calibrated_validated_like_the_cli_and_used() {
    let dir = simulate_patient();
    let expected = cli_r2(&dir);
    let user = dir.join("user1");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&user)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "hsrec"))
        .collect();
    files.sort();
    assert_eq!(files.len(), 12, "{files:?}");
    let (without_opposing, opposing): (Vec<&PathBuf>, Vec<&PathBuf>) = files
        .iter()
        .partition(|path| !path.to_str().unwrap().contains("opposing"));

    let (server, mut browser) = open_app("calibrate");
    let downloads = dir.join("downloads");
    std::fs::create_dir_all(&downloads).unwrap();
    browser.save_downloads_to(&downloads).unwrap();
    let load = |browser: &mut Browser, paths: &[&PathBuf], total: usize| {
        browser
            .navigate(&format!("{}/#/review", server.origin))
            .unwrap();
        browser
            .wait_for("document.querySelector('#file-input')")
            .unwrap();
        let paths: Vec<&Path> = paths.iter().map(|path| path.as_path()).collect();
        browser.set_files("#file-input", &paths).unwrap();
        browser
            .wait_for(&format!(
                "document.querySelectorAll('li.recording').length === {total}"
            ))
            .unwrap();
        open_page(browser, "calibrate");
        browser
            .wait_for("document.querySelector('#calibrate-start')")
            .unwrap();
    };

    // Without the opposing sequences: refused before any training, saying what is missing.
    load(&mut browser, &without_opposing, 8);
    browser
        .eval("document.querySelector('#calibrate-start').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#calibrate-status').dataset.state === 'failed'")
        .unwrap();
    let message = browser
        .eval("document.querySelector('#calibrate-status').textContent")
        .unwrap();
    assert!(
        message.as_str().unwrap().contains("no opposing sequence"),
        "{message}"
    );

    // With them: trained in the worker, each fit's losses drawn, then the validation.
    load(&mut browser, &opposing, 12);
    browser
        .eval("document.querySelector('#calibrate-start').click()")
        .unwrap();
    browser
        .wait_for_within(
            "document.querySelector('#calibrate-status').dataset.state === 'done'",
            FITS,
        )
        .unwrap();
    browser
        .wait_for(&format!("{} > 0.02", drawn_fraction("#calibrate-losses")))
        .unwrap();
    browser
        .wait_for(&format!(
            "{} > 0.02",
            drawn_fraction("#calibrate-held-out-chart")
        ))
        .unwrap();
    let shown = browser
        .eval(
            "[...document.querySelectorAll('#calibrate-scores tbody tr')].map((tr) => \
             [tr.dataset.table, Number(tr.querySelector('.r2-opening').textContent), \
              Number(tr.querySelector('.r2-compliance').textContent)])",
        )
        .unwrap();
    let shown = shown.as_array().unwrap();
    assert_eq!(shown.len(), 2, "cross-validation and later day: {shown:?}");
    for row in shown {
        let table = row[0].as_str().unwrap();
        for (target, page) in [
            ("y_o", row[1].as_f64().unwrap()),
            ("y_c", row[2].as_f64().unwrap()),
        ] {
            let cli = expected
                .iter()
                .find(|(t, y, _)| t == table && y == target)
                .map(|(_, _, r2)| *r2)
                .unwrap_or_else(|| panic!("the CLI has no {table} {target}: {expected:?}"));
            println!("{table} {target}: R² on the page {page:.3}, in the CLI {cli:.3}");
            assert!(
                (page - cli).abs() <= 0.02,
                "{table} {target}: the page's R² {page}, the CLI's {cli}"
            );
        }
    }

    // The loss chart as a table, one row per fit, each with its epochs and losses; the held-out
    // chart as text and a table.
    let fits = browser
        .eval(
            "[...document.querySelectorAll('#calibrate-losses-table tbody tr')].map((tr) => \
             [...tr.children].map((cell) => cell.textContent))",
        )
        .unwrap();
    let fits = fits.as_array().unwrap();
    assert!(fits.len() >= 2, "the folds and the final model: {fits:?}");
    for fit in fits {
        let epochs: f64 = fit[1].as_str().unwrap().parse().unwrap();
        let best: f64 = fit[3].as_str().unwrap().parse().unwrap();
        assert!(epochs >= 1.0 && best.is_finite() && best > 0.0, "{fit:?}");
    }
    assert_eq!(fits.last().unwrap()[0], "final model");
    browser
        .eval("document.querySelector('#calibrate-chart-as-text').click()")
        .unwrap();
    browser
        .wait_for(
            "document.querySelector('#calibrate-summary')?.textContent.includes('Hand opening:') \
             && document.querySelectorAll('#calibrate-as-text tbody tr').length === 20",
        )
        .unwrap();

    let violations = handscope_e2e::axe::violations(&mut browser).unwrap();
    assert!(
        violations.is_empty(),
        "axe-core, {}: {violations:#?}",
        "the validation's results, its charts as text"
    );

    // Accepted, the model is the one in use; downloaded, `handscope predict` with it gives the
    // scores Review shows with it.
    browser
        .eval("document.querySelector('#calibrate-accept').click()")
        .unwrap();
    browser
        .wait_for(
            "document.querySelector('#calibrate-accepted').textContent.includes('calibrated')",
        )
        .unwrap();
    browser
        .eval("document.querySelector('#calibrate-download').click()")
        .unwrap();
    let model = browser.next_download().unwrap();
    let later_day = user.join("day2-helping-1.hsrec");
    let expected = cli_scores(&model, &later_day, &dir);
    open_page(&mut browser, "review");
    browser
        .wait_for("document.querySelectorAll('li.recording[data-status=done]').length === 12")
        .unwrap();
    check_shown(&mut browser, "day2-helping-1.hsrec", &expected);

    // Kept among the patient's models with its validation, there after a reload and offered on
    // Review; deleting the patient's data deletes it too.
    let chosen = "document.querySelector('select.model-choice')?.selectedOptions[0]?.textContent.includes('calibrated')";
    browser.wait_for(chosen).unwrap();
    browser.reload().unwrap();
    browser
        .wait_for("document.querySelectorAll('li.recording').length === 12")
        .unwrap();
    open_page(&mut browser, "calibrate");
    browser
        .wait_for(
            "document.querySelectorAll('#calibrated-models li').length === 1 && \
             document.querySelector('#calibrated-models li').textContent.includes('cross-validation R²')",
        )
        .unwrap();
    open_page(&mut browser, "progress");
    // The patient is chosen once a session of theirs is estimated (after the reload, again).
    browser
        .wait_for("document.querySelectorAll('#progress-table tbody tr').length > 0")
        .unwrap();
    browser
        .eval("document.querySelector('#delete-patient').click()")
        .unwrap();
    // Deleting asks first, counting the calibrated model among what goes.
    browser
        .wait_for(
            "document.querySelector('#delete-question')?.textContent.includes('1 calibrated model')",
        )
        .unwrap();
    browser
        .eval("document.querySelector('#delete-confirm-button').click()")
        .unwrap();
    open_page(&mut browser, "calibrate");
    browser
        .wait_for("document.querySelector('#calibrate-empty') && !document.querySelector('#calibrated-models')")
        .unwrap();
    browser.reload().unwrap();
    browser
        .wait_for("document.querySelector('#calibrate-empty')")
        .unwrap();
    open_page(&mut browser, "review");
    browser
        .wait_for("document.querySelector('#file-input') && !document.querySelector('select.model-choice')")
        .unwrap();
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
}

#[test]
fn a_tracker_file_on_another_clock_is_aligned_to_within_a_frame_and_applied() {
    use handscope_domain::format::native::{Limits, read_recording, write_recording};
    use handscope_domain::stream::StreamKind;
    use handscope_domain::tracker::{align, shifted};

    let dir = crate::util::simulate_user("handscope-tracker", 20, 0);
    let original = read_recording(
        std::fs::File::open(dir.join("user1/day1-helping-1.hsrec")).unwrap(),
        &Limits::default(),
    )
    .unwrap()
    .recording;
    let tracker = original.stream(StreamKind::Tracker).unwrap().clone();
    // What the alignment finds on the recording's own clock (the hand's delay behind the motor),
    // and so what it must find for the same tracker 1000.37 s ahead on another clock.
    let own = align(&original, &tracker).unwrap().offset_secs;
    let expected = own - 1000.37;
    let mut csv = String::from("# a hand tracker's export\ntime_s,opening_rad\n");
    let other_clock = shifted(&tracker, 1000.37);
    for (time, value) in other_clock.times().iter().zip(other_clock.values()) {
        csv.push_str(&format!("{time:.4},{value}\n"));
    }
    let tracker_csv = dir.join("quest.csv");
    std::fs::write(&tracker_csv, csv).unwrap();
    let bad_csv = dir.join("bad.csv");
    std::fs::write(&bad_csv, "time_s,wrist_qw\n0,1\n").unwrap();
    let mut stripped = original.clone();
    stripped.streams.remove(&StreamKind::Tracker);
    let recording = dir.join("no-tracker.hsrec");
    std::fs::write(&recording, write_recording(&stripped, Vec::new()).unwrap()).unwrap();

    let (server, mut browser) = open_app("tracker");
    open_review(&mut browser, &server.origin);
    browser.set_files("#file-input", &[&recording]).unwrap();
    browser
        .wait_for("document.querySelectorAll('li.recording').length === 1")
        .unwrap();
    open_page(&mut browser, "calibrate");
    browser
        .wait_for("document.querySelector('#calibrate-recordings')?.textContent.includes('no ground truth yet')")
        .unwrap();
    browser
        .eval("document.querySelector('#tracker-import').open = true")
        .unwrap();

    // A file without the columns: said, nothing to apply.
    browser.set_files("#tracker-file", &[&bad_csv]).unwrap();
    browser
        .wait_for("document.querySelector('#tracker-problem').textContent.includes('opening_rad')")
        .unwrap();

    browser.set_files("#tracker-file", &[&tracker_csv]).unwrap();
    browser
        .wait_for(
            "document.querySelector('#tracker-alignment').textContent.includes('another clock')",
        )
        .unwrap();
    let offset: f64 = browser
        .eval("document.querySelector('#tracker-offset').value")
        .unwrap()
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    println!("tracker offset: found {offset:.3} s, expected {expected:.3} s");
    // The alignment drawn: motor and opening over the recording's first 30 s.
    browser
        .wait_for(&format!(
            "{} > 0.02",
            crate::util::drawn_fraction("#tracker-chart")
        ))
        .unwrap();
    assert!(
        (offset - expected).abs() <= 0.02,
        "found {offset} s, expected {expected} s (one frame: 0.02 s)"
    );
    browser
        .eval("document.querySelector('#tracker-apply').click()")
        .unwrap();
    browser
        .wait_for("!document.querySelector('#calibrate-recordings').textContent.includes('no ground truth yet')")
        .unwrap();
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
}

#[test]
fn a_guided_calibration_of_simulated_devices_records_nine_sequences_that_calibrate() {
    let (_server, mut browser) = open_app("guided");
    browser
        .wait_for("document.querySelector('#record-patient')")
        .unwrap();
    browser
        .eval(
            "(() => { const input = document.querySelector('#record-patient'); input.value = 'p-guided'; \
             input.dispatchEvent(new Event('change', { bubbles: true })); \
             document.querySelector('#simulate-armband').click(); \
             document.querySelector('#simulate-exo').click(); \
             document.querySelector('#protocol').open = true; \
             const secs = document.querySelector('#protocol-secs'); secs.value = '4'; \
             secs.dispatchEvent(new Event('input', { bubbles: true })); })()",
        )
        .unwrap();
    browser
        .eval("document.querySelector('#protocol-begin').click()")
        .unwrap();
    let mut asked = Vec::new();
    for _ in 0..9 {
        browser
            .wait_for(
                "document.querySelector('#protocol-status').dataset.step === 'ready' && \
                 !document.querySelector('#protocol-start').disabled",
            )
            .unwrap();
        let status = browser
            .eval("document.querySelector('#protocol-status').textContent")
            .unwrap();
        asked.push(status.as_str().unwrap().to_owned());
        browser
            .eval("document.querySelector('#protocol-start').click()")
            .unwrap();
        browser
            .wait_for("document.querySelector('#protocol-status').dataset.step !== 'ready'")
            .unwrap();
    }
    browser
        .wait_for("document.querySelector('#protocol-status').dataset.step === 'finished'")
        .unwrap();
    assert!(asked[0].contains("Sequence 1 of 9, helping"), "{asked:?}");
    assert!(asked[2].contains("opposing") && asked[8].contains("Sequence 9 of 9, opposing"));

    // On the Calibrate page: nine sequences of the patient, each with its modality and the
    // simulated patient's tracker as ground truth; they calibrate.
    open_page(&mut browser, "calibrate");
    browser
        .wait_for("document.querySelectorAll('#calibrate-recordings li').length === 9")
        .unwrap();
    let listed = browser
        .eval("document.querySelector('#calibrate-recordings').textContent")
        .unwrap();
    let listed = listed.as_str().unwrap();
    assert!(
        !listed.contains("no ground truth") && !listed.contains("no modality"),
        "{listed}"
    );
    for modality in ["helping", "passive", "opposing"] {
        assert_eq!(listed.matches(modality).count(), 3, "{listed}");
    }
    browser
        .eval(
            "document.querySelector('#calibrate-quick').click(), \
             document.querySelector('#calibrate-start').click()",
        )
        .unwrap();
    browser
        .wait_for("['done', 'failed'].includes(document.querySelector('#calibrate-status').dataset.state)")
        .unwrap();
    let status = browser
        .eval("document.querySelector('#calibrate-status').textContent")
        .unwrap();
    assert!(
        browser
            .eval("document.querySelector('#calibrate-scores tr[data-table=\"cross-validation\"]') !== null")
            .unwrap()
            == true,
        "{status}"
    );
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
}
