//! The Live page's exoskeleton over Web Serial (issue #14), through a shim of `navigator.serial`
//! injected before the page loads: the browser's boundary is the only thing replaced. The shim's
//! port delivers 30 s of a simulated session's protocol lines in chunks that cut lines anywhere,
//! with lines missing and lines that do not parse among them; the test checks the baud rate the
//! port is opened at, the bytes of the commands the page sends, the page's counts, the exported
//! recording value for value, a changed column mapping kept over a reload, and an unplugged
//! port: opened again by itself when it comes back, asked for when it does not, the stream going
//! on with each gap marked.
#![expect(clippy::unwrap_used, reason = "tests fail by panicking")]

use handscope_domain::exo::{self, Command};
use handscope_domain::recording::{Modality, Segment};
use handscope_domain::sim::{SimConfig, simulate_sequence};
use handscope_domain::stream::StreamKind;
use handscope_e2e::browser::Browser;
use handscope_e2e::server::StaticServer;

use crate::util::{dist_dir, export_recording};

/// The session's length: 600 lines at 20 Hz.
const SECS: f64 = 30.0;
/// Every this many lines one is left out (its sequence number is skipped).
const DROP_EVERY: usize = 97;
/// Every this many lines a line that does not parse is sent after it.
const GARBAGE_EVERY: usize = 151;

/// A `navigator.serial` with one port, recording what the page does with it. The page's bytes
/// written are kept in `__serial.written`; `__serial.feed(text)` delivers text,
/// `__serial.unplug()` fails the read as an unplugged USB device does, and while `__serial.gone`
/// the port cannot be opened, as one that is not plugged back in.
const SHIM: &str = r#"() => {
  const shim = { written: [], baud: null, requested: 0, opened: 0, closed: false, gone: false };
  window.__serial = shim;
  const port = {
    readable: null,
    writable: null,
    getInfo: () => ({ usbVendorId: 0x2341, usbProductId: 0x0043 }),
    async open(options) {
      if (shim.gone) throw new DOMException('Failed to open serial port.', 'NetworkError');
      shim.opened += 1;
      shim.baud = options.baudRate;
      this.readable = new ReadableStream({ start(controller) { shim.controller = controller; } });
      this.writable = new WritableStream({ write(chunk) { shim.written.push(...chunk); } });
    },
    async close() { shim.closed = true; },
  };
  shim.feed = (text) => shim.controller.enqueue(new TextEncoder().encode(text));
  shim.unplug = () => shim.controller.error(new DOMException('The device has been lost.', 'NetworkError'));
  Object.defineProperty(Navigator.prototype, 'serial', {
    configurable: true,
    get: () => ({ requestPort: async () => { shim.requested += 1; return port; }, getPorts: async () => [port] }),
  });
}"#;

/// The diagnostics strip's `data-<name>`.
fn strip(browser: &mut Browser, name: &str) -> String {
    browser
        .eval(&format!(
            "document.querySelector('#exo-diagnostics')?.dataset.{name} ?? ''"
        ))
        .unwrap()
        .as_str()
        .unwrap_or_default()
        .to_owned()
}

/// Sets the input or select `selector` to `value` as a user would, with a `change` event.
fn set_value(browser: &mut Browser, selector: &str, value: &str) {
    browser
        .eval(&format!(
            "(() => {{ const element = document.querySelector({selector:?}); \
             element.value = {value:?}; \
             element.dispatchEvent(new Event('change', {{ bubbles: true }})); }})()"
        ))
        .unwrap();
}

/// The bytes the page has written to the port.
fn written(browser: &mut Browser) -> Vec<u8> {
    serde_json::from_value(browser.eval("window.__serial.written").unwrap()).unwrap()
}

#[test]
fn the_exoskeleton_streams_over_serial_and_its_recording_holds_exactly_the_lines_sent() {
    let server = StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch("live-exoskeleton").unwrap();
    let downloads = std::env::temp_dir().join(format!("handscope-exo-{}", std::process::id()));
    std::fs::create_dir_all(&downloads).unwrap();
    browser.save_downloads_to(&downloads).unwrap();
    browser.add_preload_script(SHIM).unwrap();
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#connect-exo')")
        .unwrap();
    assert_eq!(
        browser
            .eval("document.querySelector('#no-serial') === null")
            .unwrap(),
        true
    );

    set_value(&mut browser, "#exo-baud", "230400");
    browser
        .eval("document.querySelector('#connect-exo').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#exo-diagnostics').dataset.state === 'connected'")
        .unwrap();
    assert_eq!(browser.eval("window.__serial.baud").unwrap(), 230_400);
    let name = browser
        .eval("document.querySelector('#exo-diagnostics .connection').textContent")
        .unwrap();
    assert_eq!(name, "USB serial 2341:0043, 230400 baud");

    // The Live page with a device connected, its diagnostics and controls shown.
    let violations = handscope_e2e::axe::violations(&mut browser).unwrap();
    assert!(
        violations.is_empty(),
        "axe-core, the exoskeleton connected: {violations:#?}"
    );

    // 30 s of a simulated session's motor, as the firmware's lines.
    let config = SimConfig::default();
    let plan = [Segment {
        start: 0.0,
        end: SECS,
        modality: Modality::Passive,
    }];
    let simulated = simulate_sequence(&config.user(0), &config.session(0, 0), &plan, SECS, 3);
    let motor = simulated.stream(StreamKind::Exo).unwrap();
    let mut text = String::new();
    let mut sent = Vec::new();
    let (mut dropped, mut garbage) = (0, 0);
    for idx in 0..motor.len() {
        let sample = motor.sample(idx).unwrap();
        if idx % DROP_EVERY == DROP_EVERY - 1 {
            dropped += 1;
            continue;
        }
        let device_ms = (motor.times()[idx] * 1e3).round() as u32;
        text.push_str(&exo::sample_line(
            idx as u32, device_ms, sample[0], sample[1],
        ));
        sent.push([sample[0], sample[1]]);
        if idx % GARBAGE_EVERY == GARBAGE_EVERY - 1 {
            garbage += 1;
            text.push_str("T,oops,12,not a number\n");
        }
    }
    text.push_str("A,banner Handscope exo 1.0\n");
    // Chunks of 61 bytes: lines are cut anywhere, as a USB serial adapter delivers them.
    let bytes = text.as_bytes();
    for chunk in bytes.chunks(61 * 40) {
        let pieces: Vec<String> = chunk
            .chunks(61)
            .map(|piece| format!("__serial.feed({:?})", String::from_utf8_lossy(piece)))
            .collect();
        browser.eval(&pieces.join(", ")).unwrap();
    }
    browser
        .wait_for(&format!(
            "document.querySelector('#exo-diagnostics').dataset.samples === '{}'",
            sent.len()
        ))
        .unwrap();
    assert_eq!(strip(&mut browser, "dropped"), dropped.to_string());
    assert_eq!(strip(&mut browser, "malformed"), garbage.to_string());

    // The commands, byte for byte.
    for (button, command) in [
        ("#exo-start", Command::StartCycle),
        ("#exo-stop-cycle", Command::StopCycle),
        ("#exo-stop", Command::Stop),
    ] {
        let before = written(&mut browser).len();
        browser
            .eval(&format!("document.querySelector({button:?}).click()"))
            .unwrap();
        browser
            .wait_for(&format!("window.__serial.written.length > {before}"))
            .unwrap();
        assert_eq!(
            written(&mut browser)[before..],
            *command.bytes(),
            "{button}"
        );
        browser
            .wait_for("document.querySelector('#exo-command-note').textContent.startsWith('sent')")
            .unwrap();
    }

    // The exported recording holds exactly the samples sent, value for value, in order.
    let imported = export_recording(&mut browser, "#export-live");
    let stream = imported.recording.stream(StreamKind::Exo).unwrap();
    assert_eq!(stream.len(), sent.len());
    for (idx, values) in sent.iter().enumerate() {
        assert_eq!(stream.sample(idx).unwrap(), values, "sample {idx}");
    }
    assert_eq!(
        imported.recording.metadata.devices[&StreamKind::Exo].name,
        "USB serial 2341:0043, 230400 baud"
    );

    // A line format for another device: current in mA, kept on this machine over a reload.
    set_value(&mut browser, "#exo-current-scale", "0.001");
    set_value(&mut browser, "#exo-position-column", "minus one");
    browser
        .wait_for("document.querySelector('#exo-mapping-problem').textContent.includes('not a column number')")
        .unwrap();
    browser
        .eval(&format!(
            "__serial.feed('T,{},45000,1.5,250\\n')",
            motor.len()
        ))
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelector('#exo-diagnostics').dataset.last === '1.5 0.25' && \
             document.querySelector('#exo-diagnostics').dataset.samples === '{}'",
            sent.len() + 1
        ))
        .unwrap();

    // Unplugged and plugged back in: opened again by itself, and the stream goes on.
    browser.eval("__serial.unplug()").unwrap();
    browser
        .wait_for("document.querySelector('#exo-diagnostics').dataset.state === 'reconnecting'")
        .unwrap();
    assert_eq!(strip(&mut browser, "samples"), (sent.len() + 1).to_string());
    browser
        .wait_for("document.querySelector('#exo-diagnostics').dataset.state === 'connected' && __serial.opened === 2")
        .unwrap();
    // Unplugged for good: after its attempts the page asks for the port, keeping the samples.
    browser
        .eval("__serial.gone = true, __serial.unplug()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#exo-diagnostics').dataset.state === 'lost'")
        .unwrap();
    assert_eq!(strip(&mut browser, "samples"), (sent.len() + 1).to_string());
    let reason = browser
        .eval("document.querySelector('#exo-diagnostics .connection').textContent")
        .unwrap();
    assert_eq!(
        reason,
        "connection lost (The device has been lost.; the port did not come back: connect it \
         again): the samples so far are kept"
    );
    // Connected again by the user: the same stream goes on, and both gaps are marked.
    browser
        .eval("__serial.gone = false, document.querySelector('#connect-exo').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#exo-diagnostics').dataset.state === 'connected'")
        .unwrap();
    browser
        .eval(&format!(
            "__serial.feed('T,{},45000,1.25,500\\n')",
            motor.len() + 1
        ))
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelector('#exo-diagnostics').dataset.samples === '{}'",
            sent.len() + 2
        ))
        .unwrap();
    let imported = export_recording(&mut browser, "#export-live");
    let stream = imported.recording.stream(StreamKind::Exo).unwrap();
    assert_eq!(stream.len(), sent.len() + 2);
    assert_eq!(stream.sample(sent.len() + 1).unwrap(), [1.25, 0.5]);
    let labels: Vec<&str> = imported
        .recording
        .markers
        .iter()
        .map(|m| m.label.as_str())
        .collect();
    assert_eq!(
        labels,
        [
            "exoskeleton: connection lost",
            "exoskeleton: back",
            "exoskeleton: connection lost",
            "exoskeleton: back"
        ]
    );

    browser
        .navigate(&format!("{}/#/live", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#exo-current-scale')?.value === '0.001'")
        .unwrap();
    assert_eq!(
        browser
            .eval("document.querySelector('#exo-baud').value")
            .unwrap(),
        "230400"
    );

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&downloads).ok();
}
