//! The Live page's armband over Chromium's WebDriver BiDi Bluetooth emulation (issue #14): a
//! simulated Myo with its services; the test answers the chooser and the connection, checks the
//! exact command bytes the page writes and its subscriptions, then streams 20 s of EMG packets
//! (with some of the wrong length) and checks the page's counts and the exported recording value
//! for value. A dropped connection is shown with the samples kept and tried again; the armband
//! comes back as a fresh simulation, is connected again with its mode set again, and the stream
//! goes on with the gap marked in the recording and shaded on the chart.
#![expect(clippy::unwrap_used, reason = "tests fail by panicking")]

use std::collections::BTreeSet;
use std::time::{Duration, Instant};

use handscope_domain::stream::StreamKind;
use handscope_e2e::browser::{Browser, TIMEOUT};
use handscope_e2e::server::StaticServer;
use serde_json::{Value, json};

use crate::util::{dist_dir, export_recording};

const ADDRESS: &str = "09:09:09:01:02:03";
const CCCD: &str = "00002902-0000-1000-8000-00805f9b34fb";
const BATTERY_SERVICE: &str = "0000180f-0000-1000-8000-00805f9b34fb";
const BATTERY_LEVEL: &str = "00002a19-0000-1000-8000-00805f9b34fb";
/// 50 packets a second for 20 s. Each reaches the page as one answered read, stamped when it
/// arrives, and the export holds what arrived in the last `LIVE_MEMORY_SECS` (120 s): on a
/// loaded 2-core machine 1,600 reads once took longer than that, and the first packets had left
/// the export, so the test sends fewer.
const N_PACKETS: usize = 1_000;
/// Packets of 16 bytes instead of 17, sent among the others: counted, never stored.
const N_MALFORMED: usize = 5;
/// Packets sent after the armband came back.
const N_AFTER: usize = 100;

fn myo(short: u16) -> String {
    format!("d506{short:04x}-a904-deb9-4748-2c7f4a124842")
}

/// The EMG packet number `idx`: eight little-endian u16 that differ per packet and channel.
fn packet(idx: usize) -> Vec<u8> {
    let mut bytes: Vec<u8> = (0..8)
        .flat_map(|ch| (((idx * 37 + ch * 4_099) % 65_536) as u16).to_le_bytes())
        .collect();
    bytes.push(0);
    bytes
}

/// One BiDi Bluetooth command for the page's context, failing the test on error.
fn bluetooth(browser: &mut Browser, method: &str, mut params: Value) -> Value {
    params["context"] = json!(browser.context);
    browser
        .bidi
        .command(&format!("bluetooth.{method}"), params, TIMEOUT)
        .unwrap()
}

/// The simulated armband: adapter, peripheral, and the services the page uses.
fn simulate_armband(browser: &mut Browser) {
    bluetooth(browser, "simulateAdapter", json!({ "state": "powered-on" }));
    bluetooth(
        browser,
        "simulatePreconnectedPeripheral",
        json!({ "address": ADDRESS, "name": "Myo", "manufacturerData": [],
                "knownServiceUuids": [myo(0x0001)] }),
    );
    let characteristics = [
        (myo(0x0001), myo(0x0201), json!({ "read": true })),
        (myo(0x0001), myo(0x0401), json!({ "write": true })),
        (
            myo(0x0004),
            myo(0x0104),
            json!({ "read": true, "notify": true }),
        ),
        (
            BATTERY_SERVICE.to_owned(),
            BATTERY_LEVEL.to_owned(),
            json!({ "read": true, "notify": true }),
        ),
    ];
    let services: BTreeSet<&String> = characteristics.iter().map(|(s, _, _)| s).collect();
    for service in services {
        bluetooth(
            browser,
            "simulateService",
            json!({ "address": ADDRESS, "uuid": service, "type": "add" }),
        );
    }
    for (service, characteristic, properties) in &characteristics {
        bluetooth(
            browser,
            "simulateCharacteristic",
            json!({ "address": ADDRESS, "serviceUuid": service, "characteristicUuid": characteristic,
                    "characteristicProperties": properties, "type": "add" }),
        );
        if properties["notify"] == true {
            bluetooth(
                browser,
                "simulateDescriptor",
                json!({ "address": ADDRESS, "serviceUuid": service,
                        "characteristicUuid": characteristic, "descriptorUuid": CCCD, "type": "add" }),
            );
        }
    }
}

/// What the simulated armband saw the page do.
#[derive(Default)]
struct Seen {
    /// Bytes written to the command characteristic, in order.
    commands: Vec<Vec<u8>>,
    /// Characteristics the page subscribed to.
    subscribed: BTreeSet<String>,
}

/// Answers every Bluetooth event queued so far: the chooser, the connection, reads (with
/// `read_data` for the characteristic), writes and subscriptions. Returns how many reads it
/// answered.
fn answer_events(
    browser: &mut Browser,
    seen: &mut Seen,
    read_data: &mut dyn FnMut(&str) -> Vec<u8>,
) -> usize {
    browser
        .bidi
        .pump(Instant::now() + Duration::from_millis(20))
        .unwrap();
    for prompt in browser
        .bidi
        .take_events("bluetooth.requestDevicePromptUpdated")
    {
        // The prompt is updated as devices are found: accept once it lists the armband.
        let Some(device) = prompt["devices"][0]["id"].as_str() else {
            continue;
        };
        let mut params = json!({ "prompt": prompt["prompt"], "accept": true, "device": device });
        params["context"] = json!(browser.context);
        if let Err(error) =
            browser
                .bidi
                .command("bluetooth.handleRequestDevicePrompt", params, TIMEOUT)
        {
            eprintln!("answering the chooser {prompt}: {error:#}");
        }
    }
    for _ in browser
        .bidi
        .take_events("bluetooth.gattConnectionAttempted")
    {
        // An attempt on a simulation that was just replaced may be refused: the page tries again.
        let params = json!({ "context": browser.context, "address": ADDRESS, "code": 0 });
        if let Err(error) =
            browser
                .bidi
                .command("bluetooth.simulateGattConnectionResponse", params, TIMEOUT)
        {
            eprintln!("answering a connection attempt: {error:#}");
        }
    }
    let mut reads = 0;
    for event in browser
        .bidi
        .take_events("bluetooth.characteristicEventGenerated")
    {
        let characteristic = event["characteristicUuid"].as_str().unwrap().to_owned();
        let mut response = json!({
            "address": ADDRESS,
            "serviceUuid": event["serviceUuid"],
            "characteristicUuid": characteristic,
            "code": 0,
        });
        match event["type"].as_str().unwrap() {
            "read" => {
                response["type"] = json!("read");
                response["data"] = json!(read_data(&characteristic));
                reads += 1;
            }
            "write-with-response" => {
                let data = event["data"].as_array().unwrap();
                seen.commands
                    .push(data.iter().map(|b| b.as_u64().unwrap() as u8).collect());
                response["type"] = json!("write");
            }
            other => {
                if other == "subscribe-to-notifications" {
                    seen.subscribed.insert(characteristic);
                }
                response["type"] = json!(other);
            }
        }
        bluetooth(browser, "simulateCharacteristicResponse", response);
    }
    reads
}

/// The EMG values a packet holds: its eight little-endian u16.
fn emg_values(packet: &[u8]) -> Vec<f32> {
    packet[..16]
        .chunks_exact(2)
        .map(|pair| f32::from(u16::from_le_bytes([pair[0], pair[1]])))
        .collect()
}

/// Delivers `packets` to the page's EMG listener, one answered read at a time.
fn deliver(browser: &mut Browser, seen: &mut Seen, packets: &[Vec<u8>]) {
    let read = format!("window.__subscribed['{}'].readValue()", myo(0x0104));
    let context = browser.context.clone();
    for (idx, bytes) in packets.iter().enumerate() {
        browser
            .bidi
            .send(
                "script.evaluate",
                json!({ "expression": read, "target": { "context": context }, "awaitPromise": false }),
            )
            .unwrap();
        let deadline = Instant::now() + TIMEOUT;
        let mut data = |_: &str| bytes.clone();
        while answer_events(browser, seen, &mut data) == 0 {
            assert!(
                Instant::now() < deadline,
                "the page's read {idx} was never asked"
            );
        }
    }
}

/// Answers the simulated armband's events until the strip's state is `state`.
fn answer_until(
    browser: &mut Browser,
    seen: &mut Seen,
    read_data: &mut dyn FnMut(&str) -> Vec<u8>,
    state: &str,
) {
    let deadline = Instant::now() + TIMEOUT;
    while strip(browser, "state") != state {
        assert!(
            Instant::now() < deadline,
            "the armband is {:?}, not {state:?}",
            strip(browser, "state")
        );
        answer_events(browser, seen, read_data);
    }
}

/// Clicks *connect armband* as a user would (the chooser needs a user's gesture), without
/// waiting: the page's promise waits for the test's answers.
fn click_connect(browser: &mut Browser) {
    let context = browser.context.clone();
    browser
        .bidi
        .send(
            "script.evaluate",
            json!({ "expression": "document.querySelector('#connect-armband').click()",
                    "target": { "context": context }, "awaitPromise": false, "userActivation": true }),
        )
        .unwrap();
}

/// The diagnostics strip's `data-<name>`.
fn strip(browser: &mut Browser, name: &str) -> String {
    browser
        .eval(&format!(
            "document.querySelector('#armband-diagnostics')?.dataset.{name} ?? ''"
        ))
        .unwrap()
        .as_str()
        .unwrap_or_default()
        .to_owned()
}

#[test]
fn the_armband_connects_streams_and_its_recording_holds_exactly_the_samples_sent() {
    let server = StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch("live-armband").unwrap();
    let downloads = std::env::temp_dir().join(format!("handscope-live-{}", std::process::id()));
    std::fs::create_dir_all(&downloads).unwrap();
    browser.save_downloads_to(&downloads).unwrap();
    // Keeps each characteristic the page subscribes to, so the test can read it: an answered
    // read fires the page's own listener with the bytes (the emulation has no notify command).
    browser
        .add_preload_script(
            "() => { const start = BluetoothRemoteGATTCharacteristic.prototype.startNotifications; \
             BluetoothRemoteGATTCharacteristic.prototype.startNotifications = function () { \
               (window.__subscribed ??= {})[this.uuid] = this; return start.call(this); }; }",
        )
        .unwrap();
    browser
        .bidi
        .command(
            "session.subscribe",
            json!({ "events": ["bluetooth"], "contexts": [browser.context] }),
            TIMEOUT,
        )
        .unwrap();
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#connect-armband')")
        .unwrap();
    simulate_armband(&mut browser);
    // A fresh session sometimes refuses the first gesture (docs/design.md, Testing in a real
    // browser): wait a moment first.
    std::thread::sleep(Duration::from_millis(300));
    click_connect(&mut browser);

    let mut seen = Seen::default();
    let firmware = [1u8, 0, 5, 0, 0xb2, 0x07, 2, 0];
    let mut setup_reads = |characteristic: &str| -> Vec<u8> {
        if characteristic == BATTERY_LEVEL {
            vec![87]
        } else {
            firmware.to_vec()
        }
    };
    answer_until(&mut browser, &mut seen, &mut setup_reads, "connected");
    assert_eq!(
        seen.commands,
        [vec![0x09, 0x01, 0x01], vec![0x01, 0x03, 0x01, 0x01, 0x00]],
        "never-sleep, then the 50 Hz EMG mode"
    );
    assert!(
        seen.subscribed.contains(&myo(0x0104)) && seen.subscribed.contains(BATTERY_LEVEL),
        "subscriptions: {:?}",
        seen.subscribed
    );
    let text = browser
        .eval("document.querySelector('#armband-diagnostics .connection').textContent")
        .unwrap();
    assert_eq!(text, "Myo, firmware 1.5.1970 (hardware rev. 2)");
    browser
        .wait_for("document.querySelector('#armband-diagnostics').dataset.battery === '87'")
        .unwrap();

    // The Live page with a device connected, its diagnostics and controls shown.
    let violations = handscope_e2e::axe::violations(&mut browser).unwrap();
    assert!(
        violations.is_empty(),
        "axe-core, the armband connected: {violations:#?}"
    );

    // 20 s of EMG, one read answered at a time; a few packets of the wrong length among them.
    let mut sent = Vec::new();
    let mut packets = Vec::new();
    for idx in 0..N_PACKETS + N_MALFORMED {
        let malformed = idx % 200 == 100 && idx / 200 < N_MALFORMED;
        if malformed {
            packets.push(vec![7; 16]);
        } else {
            sent.push(packet(idx));
            packets.push(packet(idx));
        }
    }
    deliver(&mut browser, &mut seen, &packets);
    let samples = N_PACKETS.to_string();
    browser
        .wait_for(&format!(
            "document.querySelector('#armband-diagnostics').dataset.samples === '{samples}'"
        ))
        .unwrap();
    assert_eq!(strip(&mut browser, "malformed"), N_MALFORMED.to_string());

    // The exported recording holds exactly the samples sent, value for value, in order.
    let imported = export_recording(&mut browser, "#export-live");
    let stream = imported.recording.stream(StreamKind::Emg).unwrap();
    assert_eq!(stream.len(), N_PACKETS);
    for (idx, bytes) in sent.iter().enumerate() {
        assert_eq!(
            stream.sample(idx).unwrap(),
            emg_values(bytes),
            "sample {idx}"
        );
    }
    assert!(stream.times().windows(2).all(|pair| pair[0] <= pair[1]));
    assert_eq!(
        imported.recording.metadata.devices[&StreamKind::Emg].firmware,
        "1.5.1970 (hardware rev. 2)"
    );

    // A dropped connection is shown, with what was recorded kept, and tried again by itself.
    bluetooth(
        &mut browser,
        "simulateGattDisconnection",
        json!({ "address": ADDRESS }),
    );
    browser
        .wait_for("document.querySelector('#armband-diagnostics').dataset.state === 'reconnecting'")
        .unwrap();
    assert_eq!(strip(&mut browser, "samples"), samples);
    // The page's own attempts find no services on the simulated armband (docs/design.md,
    // Testing in a real browser), and then it asks for the armband again.
    let mut seen = Seen::default();
    answer_until(&mut browser, &mut seen, &mut setup_reads, "lost");
    let text = browser
        .eval("document.querySelector('#armband-diagnostics .connection').textContent")
        .unwrap();
    assert_eq!(
        text,
        "connection lost (the armband did not answer: connect it again): the samples so far are kept"
    );
    // The armband comes back, as a fresh simulation, and is chosen again.
    bluetooth(&mut browser, "disableSimulation", json!({}));
    simulate_armband(&mut browser);
    std::thread::sleep(Duration::from_millis(300));
    let mut seen = Seen::default();
    click_connect(&mut browser);
    answer_until(&mut browser, &mut seen, &mut setup_reads, "connected");
    assert_eq!(
        seen.commands,
        [vec![0x09, 0x01, 0x01], vec![0x01, 0x03, 0x01, 0x01, 0x00]],
        "never-sleep and the 50 Hz mode, set again"
    );
    let after: Vec<Vec<u8>> = (N_PACKETS..N_PACKETS + N_AFTER).map(packet).collect();
    deliver(&mut browser, &mut seen, &after);
    let samples = (N_PACKETS + N_AFTER).to_string();
    browser
        .wait_for(&format!(
            "document.querySelector('#armband-diagnostics').dataset.samples === '{samples}'"
        ))
        .unwrap();

    // The stream went on across the gap, which is marked in the recording and shaded on the chart.
    let imported = export_recording(&mut browser, "#export-live");
    let stream = imported.recording.stream(StreamKind::Emg).unwrap();
    assert_eq!(stream.len(), N_PACKETS + N_AFTER);
    for (idx, bytes) in sent.iter().chain(&after).enumerate() {
        assert_eq!(
            stream.sample(idx).unwrap(),
            emg_values(bytes),
            "sample {idx}"
        );
    }
    let markers: Vec<(f64, &str)> = imported
        .recording
        .markers
        .iter()
        .map(|m| (m.time, m.label.as_str()))
        .collect();
    assert_eq!(
        markers.iter().map(|m| m.1).collect::<Vec<_>>(),
        ["armband: connection lost", "armband: back"]
    );
    let (lost, back) = (markers[0].0, markers[1].0);
    let times = stream.times();
    assert!(
        times[N_PACKETS - 1] <= lost && back <= times[N_PACKETS],
        "gap {lost}..{back}"
    );
    let shaded = browser
        .eval(
            "(() => { const canvas = document.querySelector('#live-chart'); \
               const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data; \
               let shaded = 0; \
               for (let i = 0; i < data.length; i += 4) \
                 if (data[i] === 253 && data[i + 1] === 226 && data[i + 2] === 200) shaded++; \
               return shaded; })()",
        )
        .unwrap();
    assert!(
        shaded.as_u64().unwrap() > 100,
        "gap shaded on {shaded} pixels"
    );

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&downloads).ok();
}
