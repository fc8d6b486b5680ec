//! The page without IndexedDB, and with a full one: it says so and keeps working in memory.

use handscope_e2e::browser::Browser;
use handscope_e2e::server::StaticServer;

use crate::util::{dist_dir, drawn_fraction, open_review, simulate_user};

#[test]
fn without_indexeddb_the_page_says_so_and_keeps_working_in_memory() {
    let dir = simulate_user("handscope-no-idb", 10, 0);
    let recording = dir.join("user1/day1-passive-1.hsrec");
    // The preload script must be in place before the first page loads.
    let server = StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch("review-no-indexeddb").unwrap();
    browser
        .add_preload_script(
            "() => Object.defineProperty(window, 'indexedDB', { get: () => undefined })",
        )
        .unwrap();
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    browser
        .wait_for(
            "document.querySelector('.storage-note')?.textContent.includes('kept in memory only')",
        )
        .unwrap();
    browser.set_files("#file-input", &[&recording]).unwrap();
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('li.recording[data-status=done]') && document.querySelector('#scores td.score')")
        .unwrap();
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn when_indexeddb_is_full_the_page_says_so_and_keeps_working_in_memory() {
    let dir = simulate_user("handscope-idb-full", 10, 0);
    let recording = dir.join("user1/day1-opposing-1.hsrec");
    let server = StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch("review-indexeddb-full").unwrap();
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
    open_review(&mut browser, &server.origin);
    browser.set_files("#file-input", &[&recording]).unwrap();
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('.storage-note')")
        .unwrap();
    let note = browser
        .eval("document.querySelector('.storage-note').textContent")
        .unwrap();
    assert_eq!(
        note.as_str().unwrap_or_default(),
        "IndexedDB is full (QuotaExceededError: The quota has been exceeded.): files are kept in \
         memory only"
    );
    // The recording and the model are still there, estimated, scored and drawn.
    browser
        .wait_for("document.querySelector('li.recording[data-file=\"day1-opposing-1.hsrec\"][data-status=done]') && document.querySelector('#scores td.score')")
        .unwrap();
    browser
        .wait_for(&format!("{} > 0.05", drawn_fraction("canvas.review-chart")))
        .unwrap();
    browser
        .eval("document.querySelector('.app-nav a[data-page=progress]').click()")
        .unwrap();
    browser
        .wait_for("document.querySelectorAll('#progress-table tr.session').length === 1")
        .unwrap();
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&dir).ok();
}
