//! The Live page's recordings (issue #14): recorded from the simulated devices with a marker and
//! a modality segment set by keys and buttons, stored as they grow; a reload in the middle
//! offers the recording for recovery with at most the last second missing, value for value;
//! the recovered recording is on Review and Progress, and replays as if it were live. With
//! IndexedDB full, the page says so and the recording goes on in memory, exported when stopped.
#![expect(clippy::unwrap_used, reason = "tests fail by panicking")]

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use base64::Engine as _;
use handscope_domain::format::native::{Limits, read_recording};
use handscope_domain::recording::{Modality, Recording};
use handscope_domain::stream::StreamKind;
use handscope_e2e::browser::{Browser, TIMEOUT};
use handscope_e2e::server::StaticServer;

use crate::util::dist_dir;

/// Samples to record before the reload: about 5 s of the armband's 50 Hz and the
/// exoskeleton's 20 Hz.
const SAMPLES: u64 = 350;

/// The app served, and a browser for the test called `name` whose downloads go to the returned
/// directory. Nothing is opened yet, so a preload script can still be added.
fn launch(name: &str) -> (StaticServer, Browser, PathBuf) {
    let server = StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch(name).unwrap();
    let dir = std::env::temp_dir().join(format!("handscope-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    browser.save_downloads_to(&dir).unwrap();
    (server, browser, dir)
}

fn read(path: &Path) -> Recording {
    let imported = read_recording(std::fs::File::open(path).unwrap(), &Limits::default()).unwrap();
    assert_eq!(imported.warnings, [], "{}", path.display());
    imported.recording
}

/// The recorder's `data-` attribute `name`.
fn recorder(browser: &mut Browser, name: &str) -> String {
    browser
        .eval(&format!(
            "document.querySelector('#recorder').dataset.{name}"
        ))
        .unwrap()
        .as_str()
        .unwrap_or_default()
        .to_owned()
}

/// Types the patient's pseudonym, connects both simulated devices and starts recording.
fn start_recording(browser: &mut Browser, patient: &str) {
    browser
        .wait_for("document.querySelector('#record-start')")
        .unwrap();
    browser
        .eval(&format!(
            "(input => (input.value = '{patient}', input.dispatchEvent(new Event('change'))))\
             (document.querySelector('#record-patient'))"
        ))
        .unwrap();
    browser
        .eval(
            "document.querySelector('#simulate-armband').click(), \
             document.querySelector('#simulate-exo').click(), \
             document.querySelector('#record-start').click()",
        )
        .unwrap();
    browser
        .wait_for("document.querySelector('#recorder').dataset.state === 'recording'")
        .unwrap();
}

/// A key pressed on the page.
fn press(browser: &mut Browser, key: &str) {
    browser
        .eval(&format!(
            "window.dispatchEvent(new KeyboardEvent('keydown', {{ key: '{key}' }}))"
        ))
        .unwrap();
}

/// The bytes IndexedDB holds under `key`, read by the page's own IndexedDB, once they are there.
fn stored_bytes(browser: &mut Browser, key: &str) -> Vec<u8> {
    let deadline = Instant::now() + TIMEOUT;
    loop {
        if let Some(bytes) = stored_bytes_now(browser, key) {
            return bytes;
        }
        assert!(Instant::now() < deadline, "nothing stored under {key}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn stored_bytes_now(browser: &mut Browser, key: &str) -> Option<Vec<u8>> {
    let base64 = browser
        .eval(&format!(
            "new Promise((resolve, reject) => {{ \
               const open = indexedDB.open('handscope'); \
               open.onerror = () => reject(open.error); \
               open.onsuccess = () => {{ \
                 const get = open.result.transaction('files').objectStore('files').get({key:?}); \
                 get.onsuccess = () => {{ \
                   if (!get.result) return resolve(null); \
                   let text = ''; \
                   for (const byte of get.result.bytes) text += String.fromCharCode(byte); \
                   resolve(btoa(text)); \
                 }}; \
               }}; \
             }})"
        ))
        .unwrap();
    Some(
        base64::engine::general_purpose::STANDARD
            .decode(base64.as_str()?)
            .unwrap(),
    )
}

#[test]
fn a_reload_mid_recording_offers_it_for_recovery_with_at_most_the_last_second_missing() {
    let (server, mut browser, downloads) = launch("live-recording");
    let url = format!("{}/#/live", server.origin);
    browser.navigate(&url).unwrap();
    // The demo model, so the recovered recording is scored on Progress.
    browser
        .wait_for("document.querySelector('#live-demo-model')")
        .unwrap();
    browser
        .eval("document.querySelector('#live-demo-model').click()")
        .unwrap();
    start_recording(&mut browser, "P07");
    // Passive asked for by its key, then a marker by its key and one by the button.
    press(&mut browser, "2");
    browser
        .wait_for("document.querySelector('#recorder').dataset.modality === 'passive'")
        .unwrap();
    press(&mut browser, "m");
    browser
        .eval("document.querySelector('#record-mark').click()")
        .unwrap();
    browser
        .wait_for(&format!(
            "Number(document.querySelector('#recorder').dataset.samples) >= {SAMPLES}"
        ))
        .unwrap();
    assert_eq!(recorder(&mut browser, "markers"), "2");

    // What was recorded until now, exported, and then the page reloaded at once.
    browser
        .eval("document.querySelector('#record-export').click()")
        .unwrap();
    let exported = browser.next_download().unwrap();
    browser.reload().unwrap();
    let name = exported.file_name().unwrap().to_str().unwrap().to_owned();
    assert!(name.starts_with("live P07 "), "{name}");
    let before = read(&exported);
    let until_before = before
        .stream(StreamKind::Emg)
        .unwrap()
        .time_span()
        .unwrap()
        .1;

    // The next load offers it, and recovers it on a click.
    browser
        .wait_for("document.querySelector('#unfinished')?.dataset.count === '1'")
        .unwrap();
    let offered = browser
        .eval("document.querySelector('#unfinished .unfinished').dataset.name")
        .unwrap();
    assert_eq!(offered.as_str(), Some(name.as_str()));
    browser
        .eval("document.querySelector('#unfinished .recover').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#unfinished').dataset.count === '0'")
        .unwrap();

    // Stored as a finished recording: the samples exported, value for value, but for at most
    // the last second; the segment and both markers.
    browser
        .wait_for(&format!(
            "document.querySelector('.app-nav a[data-page=review]').click() || \
             document.querySelector('li.recording[data-file={name:?}]')"
        ))
        .unwrap();
    let stored = stored_bytes(&mut browser, &format!("recording/{name}"));
    let recovered = read_recording(stored.as_slice(), &Limits::default()).unwrap();
    assert_eq!(recovered.warnings, []);
    let recovered = recovered.recording;
    for kind in [StreamKind::Emg, StreamKind::Exo] {
        let (kept, sent) = (
            recovered.stream(kind).unwrap(),
            before.stream(kind).unwrap(),
        );
        // The page went on recording for a moment between the export and the reload.
        let common = kept.len().min(sent.len());
        let width = kind.n_channels();
        assert!(common > 0, "{kind}");
        assert_eq!(kept.times()[..common], sent.times()[..common], "{kind}");
        assert_eq!(
            kept.values()[..common * width],
            sent.values()[..common * width],
            "{kind}"
        );
    }
    let until = recovered
        .stream(StreamKind::Emg)
        .unwrap()
        .time_span()
        .unwrap()
        .1;
    assert!(
        until_before - until <= 1.0,
        "recovered until {until} s of {until_before} s"
    );
    assert_eq!(recovered.segments[0].modality, Modality::Passive);
    assert_eq!(
        recovered
            .markers
            .iter()
            .map(|m| m.label.as_str())
            .collect::<Vec<_>>(),
        ["marker 1", "marker 2"]
    );
    assert_eq!(recovered.metadata.patient, "P07");
    assert_eq!(
        recovered.metadata.devices[&StreamKind::Emg].name,
        "simulated armband"
    );
    // Its parts are gone once it is finished: the next load offers nothing.
    browser.navigate(&url).unwrap();
    browser
        .wait_for("document.querySelector('#unfinished')?.dataset.count === '0'")
        .unwrap();

    // Replayed as if it were live, through the model in use (the demo model, kept in storage).
    browser
        .wait_for(&format!(
            "[...document.querySelectorAll('#live-replay option')].some((o) => o.value === {name:?})"
        ))
        .unwrap();
    browser
        .eval(&format!(
            "(select => (select.value = {name:?}, select.dispatchEvent(new Event('change'))))\
             (document.querySelector('#live-replay'))"
        ))
        .unwrap();
    browser
        .eval("document.querySelector('#live-replay-start').click()")
        .unwrap();
    browser
        .wait_for(
            "Number(document.querySelector('#armband-diagnostics').dataset.samples) > 100 && \
             Number(document.querySelector('#live-estimates').dataset.frames) > 50",
        )
        .unwrap();

    // On Progress, scored by the demo model.
    browser
        .eval("document.querySelector('.app-nav a[data-page=progress]').click()")
        .unwrap();
    browser
        .wait_for("document.querySelectorAll('#progress-table tr.session').length === 1")
        .unwrap();

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&downloads).ok();
}

#[test]
fn with_indexeddb_full_recording_goes_on_in_memory_and_stopping_offers_the_file() {
    let (server, mut browser, downloads) = launch("live-recording-full");
    // At the browser boundary only: every write is refused as a full disk refuses it.
    browser
        .add_preload_script(
            "() => { for (const method of ['put', 'add']) { \
               IDBObjectStore.prototype[method] = function () { \
                 throw new DOMException('The quota has been exceeded.', 'QuotaExceededError'); \
               }; \
             } }",
        )
        .unwrap();
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .unwrap();
    start_recording(&mut browser, "P08");
    browser
        .wait_for(
            "document.querySelector('#record-problem').textContent.includes('IndexedDB is full')",
        )
        .unwrap();
    browser
        .wait_for("Number(document.querySelector('#recorder').dataset.samples) >= 140")
        .unwrap();
    let samples: usize = recorder(&mut browser, "samples").parse().unwrap();
    browser
        .eval("document.querySelector('#record-stop').click()")
        .unwrap();
    let file = browser.next_download().unwrap();
    let recording = read(&file);
    let kept: usize = recording.streams.values().map(|s| s.len()).sum();
    assert!(
        kept >= samples,
        "{kept} samples in the file, {samples} counted"
    );
    assert_eq!(recording.metadata.patient, "P08");
    // And it is on Review, in memory.
    let name = file.file_name().unwrap().to_str().unwrap().to_owned();
    browser
        .wait_for(&format!(
            "document.querySelector('.app-nav a[data-page=review]').click() || \
             document.querySelector('li.recording[data-file={name:?}]')"
        ))
        .unwrap();
    std::fs::remove_dir_all(&downloads).ok();
}
