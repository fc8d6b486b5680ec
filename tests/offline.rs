//! The app with no network, its Content-Security-Policy, its updates and deleting everything
//! (issue #18), in Chromium with the service worker the app registers.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use handscope_e2e::browser::{Browser, TIMEOUT};
use handscope_e2e::server::StaticServer;
use serde_json::json;

use crate::util::{LIVE_RUNNING, dist_dir, open_page, pick_demo_recording};

/// The app keeps working after the server has gone: every page, a recording loaded and run
/// through the demo model, the Live page's demo and simulated devices; it is installable; its
/// policy refuses an inline script and a request to another origin.
#[test]
fn with_the_server_gone_every_page_works_and_the_policy_refuses_scripts_and_other_origins() {
    let dist = copy_of_dist("offline");
    let server = StaticServer::start(&dist).unwrap();
    let origin = server.origin.clone();
    let mut browser = Browser::launch("offline").unwrap();
    browser.watch_requests().unwrap();
    browser.navigate(&format!("{origin}/")).unwrap();
    wait_controlled(&mut browser);
    let installability = browser
        .cdp("Page.getInstallabilityErrors", json!({}))
        .unwrap();
    assert_eq!(
        installability["installabilityErrors"],
        json!([]),
        "not installable: {installability}"
    );

    // No server from here on: the page comes from the service worker's cache.
    drop(server);
    browser.reload().unwrap();
    browser.wait_for(LIVE_RUNNING).unwrap();
    // The simulator's patient on both devices, in place of the demo.
    for device in ["armband", "exo"] {
        browser
            .eval(&format!(
                "document.querySelector('#simulate-{device}').click()"
            ))
            .unwrap();
    }
    let frames = browser
        .eval("Number(document.querySelector('#live-estimates').dataset.frames)")
        .unwrap()
        .as_f64()
        .unwrap();
    browser
        .wait_for(&format!(
            "Number(document.querySelector('#live-estimates').dataset.frames) > {frames} + 50"
        ))
        .unwrap();

    open_page(&mut browser, "review");
    pick_demo_recording(&mut browser);
    browser
        .wait_for("document.querySelector('li.recording[data-status=done]')")
        .unwrap();
    for (slug, heading) in [
        ("calibrate", "Calibrate a patient's model"),
        ("progress", "Progress over sessions"),
    ] {
        open_page(&mut browser, slug);
        browser
            .wait_for(&format!(
                "document.querySelector('main h2')?.textContent === {heading:?}"
            ))
            .unwrap();
    }
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors offline: {errors:?}");
    let foreign: Vec<_> = browser
        .requested_urls()
        .unwrap()
        .into_iter()
        .filter(|url| !url.starts_with(&origin) && !url.starts_with("data:"))
        .collect();
    assert!(foreign.is_empty(), "requests beyond {origin}: {foreign:?}");

    // The policy: an inline script does not run, and a fetch from another origin (a server
    // that is up) is refused before it is sent; both are reported as violations.
    let elsewhere = StaticServer::start(&dist).unwrap();
    let refused = browser
        .eval(&format!(
            "(async () => {{
               const violations = [];
               document.addEventListener('securitypolicyviolation',
                 (event) => violations.push(event.effectiveDirective));
               const script = document.createElement('script');
               script.textContent = 'window.inlineRan = true';
               document.head.append(script);
               let fetched = 'answered';
               try {{ await fetch({url:?}); }} catch (error) {{ fetched = error.name; }}
               await new Promise((resolve) => setTimeout(resolve, 200));
               return {{ inlineRan: window.inlineRan === true, fetched, violations }};
             }})()",
            url = format!("{}/index.html", elsewhere.origin)
        ))
        .unwrap();
    assert_eq!(refused["inlineRan"], json!(false), "{refused}");
    assert_eq!(refused["fetched"], json!("TypeError"), "{refused}");
    let violations = refused["violations"].as_array().unwrap();
    for directive in ["script-src-elem", "connect-src"] {
        assert!(
            violations.contains(&json!(directive)),
            "no {directive} violation: {refused}"
        );
    }
    std::fs::remove_dir_all(&dist).ok();
}

/// A new version is announced, then used from the next load on, with the stored recordings
/// kept; deleting everything asks first, naming what goes, and leaves no database, cache,
/// service worker or setting.
#[test]
fn an_update_is_announced_and_used_and_deleting_everything_leaves_nothing() {
    let dist = copy_of_dist("update");
    let server = StaticServer::start(&dist).unwrap();
    let mut browser = Browser::launch("update").unwrap();
    browser
        .navigate(&format!("{}/#/review", server.origin))
        .unwrap();
    wait_controlled(&mut browser);
    pick_demo_recording(&mut browser);
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('li.recording[data-status=done]')")
        .unwrap();
    let first = cache_names(&mut browser);
    assert_eq!(first.len(), 1, "caches: {first:?}");

    // A new version on the server: its service worker differs.
    let sw = dist.join("sw.js");
    let script = std::fs::read_to_string(&sw).unwrap();
    std::fs::write(
        &sw,
        script.replacen("const VERSION = \"", "const VERSION = \"next-", 1),
    )
    .unwrap();
    browser
        .eval("navigator.serviceWorker.getRegistration().then((r) => r.update())")
        .unwrap();
    browser
        .wait_for("document.querySelector('#update-ready')?.textContent.includes('new version')")
        .unwrap();
    assert_eq!(
        cache_names(&mut browser).len(),
        2,
        "the new version is not cached beside"
    );

    // The next load takes it (this is the only tab), and the old version's files go.
    browser.reload().unwrap();
    wait_across_reloads(
        &mut browser,
        "caches.keys().then((keys) => keys.length === 1 && keys[0].startsWith('handscope-next-'))",
    );
    browser
        .wait_for(
            "document.querySelector('li.recording[data-file=\"online.hsrec\"]') && \
             !document.querySelector('#update-ready')",
        )
        .unwrap();

    // Delete everything: a confirmation first, naming what goes (the demo model is not stored,
    // so it is chosen again).
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#model-status')?.textContent.includes('model.onnx')")
        .unwrap();
    browser
        .eval("document.querySelector('#this-computer').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#erase-start')")
        .unwrap();
    browser
        .eval("document.querySelector('#erase-start').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#erase-list')")
        .unwrap();
    let listed = browser
        .eval("[...document.querySelectorAll('#erase-list li')].map((li) => li.textContent)")
        .unwrap();
    let listed: Vec<String> = serde_json::from_value(listed).unwrap();
    for expected in [
        "1 recording",
        "the model in use",
        "the settings",
        "the offline copy of the app",
    ] {
        assert!(
            listed.iter().any(|line| line.starts_with(expected)),
            "{expected:?} not in {listed:?}"
        );
    }
    let violations = handscope_e2e::axe::violations(&mut browser).unwrap();
    assert!(
        violations.is_empty(),
        "axe-core, {}: {violations:#?}",
        "the erase panel"
    );
    // Cancelling deletes nothing.
    browser
        .eval("document.querySelector('#erase-cancel').click()")
        .unwrap();
    assert_eq!(cache_names(&mut browser).len(), 1);
    browser
        .eval("document.querySelector('#erase-start').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#erase-confirm-button')")
        .unwrap();
    browser
        .eval("document.querySelector('#erase-confirm-button').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#erased')?.dataset.state === 'erased'")
        .unwrap();
    let left = browser
        .eval(
            "(async () => ({
               databases: (await indexedDB.databases()).map((db) => db.name),
               caches: await caches.keys(),
               workers: (await navigator.serviceWorker.getRegistrations()).length,
               settings: localStorage.length,
             }))()",
        )
        .unwrap();
    assert_eq!(
        left,
        json!({ "databases": [], "caches": [], "workers": 0, "settings": 0 }),
        "left on this computer"
    );
    let text = browser
        .eval("document.querySelector('#erased-text').textContent")
        .unwrap();
    assert!(
        text.as_str().unwrap().contains("Nothing of it is left"),
        "{text}"
    );
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&dist).ok();
}

/// Waits until the app's service worker controls the page.
fn wait_controlled(browser: &mut Browser) {
    if let Err(error) = browser.wait_for("navigator.serviceWorker.controller !== null") {
        let state = browser.eval(SERVICE_WORKER_STATE);
        panic!("the service worker never took control ({state:?}): {error}");
    }
}

/// JavaScript: the states of the page's service workers, for a failure's message.
const SERVICE_WORKER_STATE: &str = "navigator.serviceWorker.getRegistration().then((r) => ({ \
    active: r?.active?.state, waiting: r?.waiting?.state, installing: r?.installing?.state, \
    controller: navigator.serviceWorker.controller?.state ?? null }))";

/// Polls `expression` until it is true while the page may be reloading itself (an evaluation
/// that meets a navigation fails; it is tried again).
fn wait_across_reloads(browser: &mut Browser, expression: &str) {
    let deadline = Instant::now() + TIMEOUT;
    while Instant::now() < deadline {
        if browser.eval(expression).ok() == Some(json!(true)) {
            return;
        }
        browser.resume_service_workers().ok();
        std::thread::sleep(Duration::from_millis(100));
    }
    let state = browser.eval(SERVICE_WORKER_STATE);
    panic!("waited {TIMEOUT:?} for {expression} (service workers: {state:?})");
}

/// The page's Cache Storage caches, by name.
fn cache_names(browser: &mut Browser) -> Vec<String> {
    let names = browser
        .eval("caches.keys()")
        .expect("reading Cache Storage");
    serde_json::from_value(names).expect("cache names are strings")
}

/// A copy of the built app in a temporary folder named after `name`, which a test may change.
fn copy_of_dist(name: &str) -> PathBuf {
    let copy = std::env::temp_dir().join(format!("handscope-dist-{name}-{}", std::process::id()));
    std::fs::remove_dir_all(&copy).ok();
    copy_dir(&dist_dir(), &copy).expect("copying the built app");
    copy
}

fn copy_dir(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &target)?;
        } else {
            std::fs::copy(entry.path(), &target)?;
        }
    }
    Ok(())
}
