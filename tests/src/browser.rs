//! Debian's Chromium under chromedriver, with one BiDi connection and one page.

use std::net::TcpListener;
use std::os::unix::process::CommandExt as _;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};
use base64::Engine as _;
use rustix::process::{Pid, Signal};
use serde_json::{Value, json};

use crate::bidi::Bidi;

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
/// How long a page action may take before the test fails.
pub const TIMEOUT: Duration = Duration::from_secs(30);
/// How long Chromium may take to quit after its session ends before its processes are killed.
const QUIT_TIMEOUT: Duration = Duration::from_secs(10);

/// A headless Chromium session with one browsing context.
pub struct Browser {
    driver: Child,
    /// chromedriver's address and the WebDriver session, ended on drop so Chromium exits with it.
    endpoint: String,
    session_id: String,
    profile: PathBuf,
    name: String,
    /// The BiDi connection, for tests that need raw commands (Bluetooth emulation).
    pub bidi: Bidi,
    /// The page's browsing context id.
    pub context: String,
}

impl Browser {
    /// Starts chromedriver and Chromium for the test called `name` (used for failure screenshots).
    pub fn launch(name: &str) -> Result<Browser> {
        for tool in [CHROMIUM, CHROMEDRIVER] {
            if !Path::new(tool).exists() {
                bail!(
                    "{tool} is missing: install Debian's chromium and chromium-driver (make test does)"
                );
            }
        }
        let port = free_port()?;
        // In a process group of its own, which the Chromium it starts joins: ending the browser
        // can then kill every process of it, and none of the test runner's.
        let driver = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .process_group(0)
            .spawn()
            .context("starting chromedriver")?;
        // Named after the run (`make test` sets HANDSCOPE_RUN), which checks at its end that none
        // is left.
        let run = std::env::var("HANDSCOPE_RUN").unwrap_or_else(|_| "dev".into());
        let profile =
            std::env::temp_dir().join(format!("handscope-e2e-{run}-{}-{port}", std::process::id()));
        let endpoint = format!("http://127.0.0.1:{port}");
        wait_ready(&endpoint)?;
        let session: Value = ureq::post(format!("{endpoint}/session"))
            .send_json(capabilities(&profile))
            .context("creating a WebDriver session")?
            .body_mut()
            .read_json()?;
        let Some(url) = session["value"]["capabilities"]["webSocketUrl"].as_str() else {
            bail!("chromedriver gave no webSocketUrl: {session}");
        };
        let session_id = session["value"]["sessionId"]
            .as_str()
            .unwrap_or_default()
            .to_owned();
        let mut bidi = Bidi::connect(url)?;
        let tree = bidi.command("browsingContext.getTree", json!({}), TIMEOUT)?;
        let Some(context) = tree["contexts"][0]["context"].as_str() else {
            bail!("Chromium has no browsing context: {tree}");
        };
        let context = context.to_owned();
        bidi.command(
            "session.subscribe",
            json!({ "events": ["log.entryAdded"] }),
            TIMEOUT,
        )?;
        Ok(Browser {
            driver,
            endpoint,
            session_id,
            profile,
            name: name.to_owned(),
            bidi,
            context,
        })
    }

    /// The browser's profile directory (its `--user-data-dir`), removed when it ends.
    pub fn profile(&self) -> &Path {
        &self.profile
    }

    /// Opens `url` and waits for the load event.
    pub fn navigate(&mut self, url: &str) -> Result<()> {
        let params = json!({ "context": self.context, "url": url, "wait": "complete" });
        self.bidi
            .command("browsingContext.navigate", params, TIMEOUT)?;
        Ok(())
    }

    /// Evaluates a JavaScript expression in the page (awaiting promises) and returns its JSON value.
    pub fn eval(&mut self, expression: &str) -> Result<Value> {
        let params = json!({
            "expression": format!("(async () => JSON.stringify(await ({expression})))()"),
            "target": { "context": self.context },
            "awaitPromise": true,
        });
        let result = self.bidi.command("script.evaluate", params, TIMEOUT)?;
        if result["type"] == "exception" {
            bail!("{expression} threw: {}", result["exceptionDetails"]["text"]);
        }
        match result["result"]["value"].as_str() {
            Some(text) => Ok(serde_json::from_str(text)?),
            None => Ok(Value::Null),
        }
    }

    /// Runs the script `source` in the page as a classic script would (its top-level names
    /// become globals), for a library the tests bring, such as axe-core.
    pub fn run_script(&mut self, source: &str) -> Result<()> {
        let params = json!({
            "expression": source,
            "target": { "context": self.context },
            "awaitPromise": false,
        });
        let result = self.bidi.command("script.evaluate", params, TIMEOUT)?;
        if result["type"] == "exception" {
            bail!("the script threw: {}", result["exceptionDetails"]["text"]);
        }
        Ok(())
    }

    /// Sends the Chrome DevTools Protocol command `method` to the page through chromedriver
    /// (`POST /session/{id}/goog/cdp/execute`), for what WebDriver has no command for, such as
    /// `Page.getInstallabilityErrors`.
    pub fn cdp(&mut self, method: &str, params: Value) -> Result<Value> {
        let url = format!(
            "{}/session/{}/goog/cdp/execute",
            self.endpoint, self.session_id
        );
        let body: Value = ureq::post(url)
            .send_json(json!({ "cmd": method, "params": params }))
            .with_context(|| format!("CDP {method}"))?
            .body_mut()
            .read_json()?;
        Ok(body["value"].clone())
    }

    /// Lets run every service worker that the BiDi mapper holds at its start.
    ///
    /// ChromeDriver's BiDi mapper attaches to each new target paused (CDP's
    /// `waitForDebuggerOnStart`) and resumes it once set up. For a service worker, started
    /// again after idling or to activate a new version, that resume is now and then missing,
    /// and the worker's fetch events stay open: the new version never activates (seen here in
    /// about half of the runs of `tests/offline.rs`'s update). [`Browser::wait_for`] calls this
    /// once a second. Resuming a worker that runs does nothing.
    pub fn resume_service_workers(&mut self) -> Result<()> {
        let targets = self.cdp("Target.getTargets", json!({}))?;
        for target in targets["targetInfos"].as_array().into_iter().flatten() {
            if target["type"] != "service_worker" {
                continue;
            }
            let attached = self.cdp(
                "Target.attachToTarget",
                json!({ "targetId": target["targetId"], "flatten": false }),
            )?;
            let session = attached["sessionId"].clone();
            let resume = json!({ "id": 1, "method": "Runtime.runIfWaitingForDebugger" });
            self.cdp(
                "Target.sendMessageToTarget",
                json!({ "sessionId": session, "message": resume.to_string() }),
            )?;
            self.cdp("Target.detachFromTarget", json!({ "sessionId": session }))?;
        }
        Ok(())
    }

    /// Runs the JavaScript function `declaration` in every page this browser opens from now on,
    /// before the page's own scripts (WebDriver BiDi `script.addPreloadScript`).
    pub fn add_preload_script(&mut self, declaration: &str) -> Result<()> {
        let params = json!({ "functionDeclaration": declaration, "contexts": [self.context] });
        self.bidi
            .command("script.addPreloadScript", params, TIMEOUT)?;
        Ok(())
    }

    /// Sets the files of the `<input type=file>` that `selector` names to `paths`, as a user
    /// choosing them would (WebDriver BiDi `input.setFiles`: the page gets a `change` event).
    pub fn set_files(&mut self, selector: &str, paths: &[&Path]) -> Result<()> {
        let params = json!({
            "expression": format!("document.querySelector({selector:?})"),
            "target": { "context": self.context },
            "awaitPromise": false,
            "resultOwnership": "root",
        });
        let result = self.bidi.command("script.evaluate", params, TIMEOUT)?;
        let Some(shared_id) = result["result"]["sharedId"].as_str() else {
            bail!("no element {selector}: {result}");
        };
        let files: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        let params = json!({
            "context": self.context,
            "element": { "sharedId": shared_id },
            "files": files,
        });
        self.bidi.command("input.setFiles", params, TIMEOUT)?;
        Ok(())
    }

    /// Saves the page's downloads into `dir` from now on, and reports when each ends (WebDriver
    /// BiDi `browser.setDownloadBehavior` and the `browsingContext.downloadEnd` event, which
    /// chromedriver 148 supports: the file the browser writes is the file a user would get).
    pub fn save_downloads_to(&mut self, dir: &Path) -> Result<()> {
        let behavior = json!({ "type": "allowed", "destinationFolder": dir.display().to_string() });
        self.bidi.command(
            "browser.setDownloadBehavior",
            json!({ "downloadBehavior": behavior }),
            TIMEOUT,
        )?;
        self.bidi.command(
            "session.subscribe",
            json!({ "events": ["browsingContext.downloadEnd"] }),
            TIMEOUT,
        )?;
        Ok(())
    }

    /// Waits for the next download to end and returns the path of the saved file; fails when it
    /// was canceled or [`TIMEOUT`] passes.
    pub fn next_download(&mut self) -> Result<PathBuf> {
        let deadline = Instant::now() + TIMEOUT;
        while Instant::now() < deadline {
            self.bidi
                .pump(Instant::now() + Duration::from_millis(100))?;
            if let Some(end) = self
                .bidi
                .take_events("browsingContext.downloadEnd")
                .into_iter()
                .next()
            {
                return match (end["status"].as_str(), end["filepath"].as_str()) {
                    (Some("complete"), Some(path)) => Ok(PathBuf::from(path)),
                    _ => bail!("the download did not complete: {end}"),
                };
            }
        }
        bail!("no download ended within {TIMEOUT:?}")
    }

    /// Polls `expression` until it is truthy, failing after [`TIMEOUT`]; resumes held service
    /// workers meanwhile ([`Browser::resume_service_workers`]).
    pub fn wait_for(&mut self, expression: &str) -> Result<()> {
        self.wait_for_within(expression, TIMEOUT)
    }

    /// [`Browser::wait_for`] with a limit of its own, for the few steps whose time is work the
    /// page does (a calibration's fits) and grows with what else the machine runs.
    pub fn wait_for_within(&mut self, expression: &str, limit: Duration) -> Result<()> {
        let deadline = Instant::now() + limit;
        let mut resumed = Instant::now();
        while Instant::now() < deadline {
            if truthy(&self.eval(expression)?) {
                return Ok(());
            }
            if resumed.elapsed() > Duration::from_secs(1) {
                self.resume_service_workers()?;
                resumed = Instant::now();
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        let errors = self.console_errors().unwrap_or_default();
        bail!("waited {limit:?} for {expression} (console errors: {errors:?})")
    }

    /// Reloads the page, as the browser's reload button does, and waits for the load event.
    pub fn reload(&mut self) -> Result<()> {
        let params = json!({ "context": self.context, "wait": "complete" });
        self.bidi
            .command("browsingContext.reload", params, TIMEOUT)?;
        Ok(())
    }

    /// Messages of every console error and uncaught exception so far.
    pub fn console_errors(&mut self) -> Result<Vec<String>> {
        self.bidi
            .pump(Instant::now() + Duration::from_millis(100))?;
        Ok(self
            .bidi
            .take_events("log.entryAdded")
            .into_iter()
            .filter(|entry| entry["level"] == "error")
            .map(|entry| entry["text"].as_str().unwrap_or_default().to_owned())
            .collect())
    }

    /// From now on, records every request the browser sends, for [`Browser::requested_urls`].
    ///
    /// Not on by default: while the BiDi mapper watches the network, a service worker's fetch
    /// events stay open and a waiting new version of the app never activates (`tests/offline.rs`
    /// tests updates without it).
    pub fn watch_requests(&mut self) -> Result<()> {
        self.bidi.command(
            "session.subscribe",
            json!({ "events": ["network.beforeRequestSent"] }),
            TIMEOUT,
        )?;
        Ok(())
    }

    /// Every URL requested since [`Browser::watch_requests`].
    pub fn requested_urls(&mut self) -> Result<Vec<String>> {
        self.bidi
            .pump(Instant::now() + Duration::from_millis(100))?;
        Ok(self
            .bidi
            .take_events("network.beforeRequestSent")
            .into_iter()
            .filter_map(|event| event["request"]["url"].as_str().map(String::from))
            .collect())
    }

    /// The page printed to PDF on A4 paper, as the browser's print to PDF would (BiDi
    /// `browsingContext.print`, which applies the page's print styles).
    pub fn print_a4(&mut self) -> Result<Vec<u8>> {
        let params = json!({
            "context": self.context,
            "page": { "width": 21.0, "height": 29.7 },
            "background": true,
        });
        let printed = self
            .bidi
            .command("browsingContext.print", params, TIMEOUT)?;
        Ok(base64::engine::general_purpose::STANDARD
            .decode(printed["data"].as_str().unwrap_or_default())?)
    }

    /// Gives the page a viewport of `width` × `height` CSS pixels, as a window of that size would.
    pub fn set_viewport(&mut self, width: u32, height: u32) -> Result<()> {
        let params = json!({
            "context": self.context,
            "viewport": { "width": width, "height": height },
        });
        self.bidi
            .command("browsingContext.setViewport", params, TIMEOUT)?;
        Ok(())
    }

    /// Saves a PNG of the page to `tests/artifacts/<name>.png` and returns its path.
    pub fn screenshot(&mut self, name: &str) -> Result<PathBuf> {
        let shot = self.bidi.command(
            "browsingContext.captureScreenshot",
            json!({ "context": self.context }),
            TIMEOUT,
        )?;
        let png = base64::engine::general_purpose::STANDARD
            .decode(shot["data"].as_str().unwrap_or_default())?;
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("artifacts");
        std::fs::create_dir_all(&dir)?;
        let path = dir.join(format!("{name}.png"));
        std::fs::write(&path, png)?;
        Ok(path)
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        if std::thread::panicking() {
            let name = self.name.clone();
            match self.screenshot(&name) {
                Ok(path) => eprintln!("screenshot of the failed test: {}", path.display()),
                Err(error) => eprintln!("no screenshot of the failed test: {error:#}"),
            }
        }
        self.quit();
    }
}

impl Browser {
    /// Ends the WebDriver session, so chromedriver asks Chromium to quit; waits up to
    /// [`QUIT_TIMEOUT`] for every process using this browser's profile to exit, then kills the
    /// process group chromedriver and Chromium share; stops chromedriver and removes the profile.
    /// (Killing chromedriver alone leaves its Chromium running, and using the cores, after the
    /// test.)
    fn quit(&mut self) {
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .timeout_global(Some(QUIT_TIMEOUT))
            .build()
            .into();
        let ended = agent
            .delete(format!("{}/session/{}", self.endpoint, self.session_id))
            .call();
        let deadline = Instant::now() + QUIT_TIMEOUT;
        while !processes_using(&self.profile).is_empty() && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(50));
        }
        let left = processes_using(&self.profile);
        if !left.is_empty() {
            eprintln!(
                "Chromium did not quit within {QUIT_TIMEOUT:?} of ending its session ({}): \
                 killing its {} processes",
                ended.map_or_else(|error| error.to_string(), |_| "ended".into()),
                left.len()
            );
            kill_group(self.driver.id());
            for pid in left {
                kill(pid);
            }
        }
        self.driver.kill().ok();
        self.driver.wait().ok();
        // A renderer that has just exited may still be closing files in the profile.
        for _ in 0..20 {
            if std::fs::remove_dir_all(&self.profile).is_ok() || !self.profile.exists() {
                break;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

/// The processes whose command line names `profile` (Chromium's browser, zygotes, renderers and
/// helpers all carry its `--user-data-dir`), read from `/proc`.
pub fn processes_using(profile: &Path) -> Vec<u32> {
    let needle = profile.as_os_str().as_encoded_bytes();
    let Ok(entries) = std::fs::read_dir("/proc") else {
        return Vec::new();
    };
    entries
        .filter_map(|entry| entry.ok()?.file_name().to_str()?.parse::<u32>().ok())
        .filter(|pid| {
            std::fs::read(format!("/proc/{pid}/cmdline"))
                .is_ok_and(|cmdline| cmdline.windows(needle.len()).any(|part| part == needle))
        })
        .collect()
}

/// SIGKILL to the process group `group` (chromedriver's, which its Chromium inherits). A group
/// that has already exited is no error.
fn kill_group(group: u32) {
    if let Some(group) = pid(group) {
        rustix::process::kill_process_group(group, Signal::KILL).ok();
    }
}

/// SIGKILL to one process (a helper that left the group, as a crash handler does with setsid).
fn kill(process: u32) {
    if let Some(process) = pid(process) {
        rustix::process::kill_process(process, Signal::KILL).ok();
    }
}

fn pid(raw: u32) -> Option<Pid> {
    Pid::from_raw(i32::try_from(raw).ok()?)
}

fn capabilities(profile: &Path) -> Value {
    // As root Chromium needs --no-sandbox; the networking flags keep it from calling home on a
    // closed network (docs/design.md, Testing in a real browser).
    let args = [
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--enable-features=WebBluetooth",
        "--window-size=1280,900",
    ]
    .into_iter()
    .map(String::from)
    .chain([format!("--user-data-dir={}", profile.display())])
    .collect::<Vec<_>>();
    json!({ "capabilities": { "alwaysMatch": {
        "browserName": "chrome",
        "webSocketUrl": true,
        "goog:chromeOptions": { "binary": CHROMIUM, "args": args },
    }}})
}

fn free_port() -> Result<u16> {
    Ok(TcpListener::bind("127.0.0.1:0")?.local_addr()?.port())
}

fn wait_ready(endpoint: &str) -> Result<()> {
    let deadline = Instant::now() + TIMEOUT;
    while Instant::now() < deadline {
        if ureq::get(format!("{endpoint}/status")).call().is_ok() {
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    bail!("chromedriver did not answer on {endpoint} within {TIMEOUT:?}")
}

fn truthy(value: &Value) -> bool {
    match value {
        Value::Null => false,
        Value::Bool(flag) => *flag,
        Value::Number(number) => number.as_f64().is_some_and(|x| x != 0.0),
        Value::String(text) => !text.is_empty(),
        Value::Array(_) | Value::Object(_) => true,
    }
}
