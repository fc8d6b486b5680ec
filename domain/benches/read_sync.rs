//! Reads and synchronises a one-hour simulated session and prints time and peak memory, for the
//! project's format beside the same recording as a long CSV table and as XDF.
//!
//! When Python has pyxdf (`pip install pyxdf`), the XDF file is also loaded with
//! `pyxdf.load_xdf(path, dejitter_timestamps=False)` in a subprocess, best of 3, and the table
//! compares that with our read; without pyxdf the benchmark says so and leaves the column empty.
//!
//! Peak memory is counted by this binary's own allocator: heap bytes live at once (a realloc
//! counts its change in size), beyond what the input file already holds, compared with the
//! recording's raw sample data (timestamps and values). Run with `cargo bench -p handscope-domain`.
//!
//! Then a two-hour live session, time-compressed (the pipeline takes the session time as an
//! argument): the simulated patient's bytes through the ingests, the frames built every 20 ms,
//! estimates kept for the chart and the recording written with a part taken every half second,
//! as the Live page does. It prints the heap in use after 5 minutes and at the end, beside the
//! raw sample data the session holds, and the samples delivered and stored.
#![expect(clippy::unwrap_used, reason = "a benchmark fails by panicking")]
#![expect(
    unsafe_code,
    reason = "a counting global allocator must implement GlobalAlloc"
)]
#![expect(
    clippy::disallowed_methods,
    reason = "a benchmark reads the clock and writes a temporary file; the library does not"
)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::fmt::Write as _;
use std::io::Write as _;
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use handscope_domain::format::csv::read_long_csv;
use handscope_domain::format::native::{Limits, read_recording, write_recording};
use handscope_domain::format::xdf::{XdfMapping, read_xdf, write_xdf};
use handscope_domain::live::{
    EmgIngest, ExoIngest, FrameBuilder, LIVE_INPUTS, LIVE_MEMORY_SECS, LiveEstimates, LiveRecorder,
    SimulatedPatient,
};
use handscope_domain::myo::EmgMode;
use handscope_domain::recording::Metadata;
use handscope_domain::recording::{Modality, Recording, Segment};
use handscope_domain::sim::{SimConfig, simulate_sequence};
use handscope_domain::stream::{Stream, StreamKind};
use handscope_domain::sync::{SyncConfig, synchronise};

struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded to the system allocator unchanged; only counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        PEAK.fetch_max(live, Ordering::Relaxed);
        // SAFETY: the caller's layout is passed on as is.
        unsafe { System.alloc(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // Counted as the change in size: glibc grows large blocks in place (mremap), so the old
        // and the new block are not both resident.
        if new_size >= layout.size() {
            let live = LIVE.fetch_add(new_size - layout.size(), Ordering::Relaxed) + new_size
                - layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        } else {
            LIVE.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
        }
        // SAFETY: `ptr` came from this allocator with `layout`, as the caller guarantees.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: `ptr` came from `System.alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const SECS: f64 = 3600.0;

/// Loads the file given as the first argument 3 times and prints the best time in seconds, then
/// the streams' names and sample counts, to check that pyxdf read all of them.
const PYXDF_SCRIPT: &str = "
import sys, time, pyxdf
best = float('inf')
for _ in range(3):
    started = time.perf_counter()
    streams, _ = pyxdf.load_xdf(sys.argv[1], dejitter_timestamps=False)
    best = min(best, time.perf_counter() - started)
print(best)
print(' '.join(f\"{s['info']['name'][0]}={len(s['time_stamps'])}\" for s in streams))
";

fn main() {
    let recording = one_hour();
    let raw_mb = recording.sample_bytes() as f64 / 1e6;
    let hsrec = write_recording(&recording, Vec::new()).unwrap();
    let csv = long_csv(&recording);
    let mut xdf = Vec::new();
    write_xdf(&recording, &mut xdf).unwrap();
    println!(
        "one hour: {} samples, {raw_mb:.1} MB of raw sample data",
        recording.streams.values().map(|s| s.len()).sum::<usize>()
    );
    // write_xdf writes a modality marker at each segment's start, and at its end where no segment
    // starts.
    let segments = &recording.segments;
    let n_closed = segments
        .windows(2)
        .filter(|w| w[1].start != w[0].end)
        .count();
    let n_markers =
        recording.markers.len() + segments.len() + n_closed + usize::from(!segments.is_empty());
    let expected = recording
        .streams
        .values()
        .map(|stream| format!("{}={}", stream.kind(), stream.len()))
        .chain([format!("markers={n_markers}")]);
    let pyxdf_secs = pyxdf_load_secs(&xdf, &expected.collect::<Vec<_>>().join(" "));
    println!();
    println!(
        "| input | file (MB) | read (s) | synchronise at 50 Hz (s) | total (s) | peak memory (MB) | peak / raw | pyxdf load_xdf (s) | pyxdf / our read |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    measure("hsrec (this project)", &hsrec, raw_mb, None, |bytes| {
        read_recording(bytes, &Limits::default()).unwrap().recording
    });
    measure("long CSV (docs/csv.md)", &csv, raw_mb, None, |bytes| {
        read_long_csv(bytes).unwrap().recording
    });
    measure("XDF (write_xdf)", &xdf, raw_mb, pyxdf_secs, |bytes| {
        read_xdf(bytes, &XdfMapping::default()).unwrap().recording
    });
    live_session();
}

/// pyxdf's best time to load `xdf` from a temporary file, or `None` (with a note) without pyxdf;
/// panics unless pyxdf finds the `expected` streams, e.g. `emg=180000 markers=240`.
/// Two hours of a live session in 20 ms steps; prints the heap in use after 5 minutes and at
/// the end.
fn live_session() {
    const STEP: f64 = 0.02;
    const SESSION_SECS: f64 = 7200.0;
    let started = Instant::now();
    let base = LIVE.load(Ordering::Relaxed);
    let mut patient = SimulatedPatient::new(0.0, 7);
    let mut emg = EmgIngest::new(EmgMode::Filtered50Hz);
    let mut exo = ExoIngest::new(Default::default());
    let mut frames = FrameBuilder::new(SyncConfig::default(), LIVE_INPUTS.to_vec());
    let mut estimates = LiveEstimates::default();
    let mut recorder = LiveRecorder::start(&Metadata::default(), 0.0);
    let (mut packets, mut lines, mut stored_parts) = (0u64, 0u64, 0usize);
    // The parts go to a file, as the page's go to IndexedDB: read back at the end, they show
    // that nothing was dropped.
    let parts_path =
        std::env::temp_dir().join(format!("handscope-bench-live-{}.hsrec", std::process::id()));
    let mut parts_file = std::io::BufWriter::new(std::fs::File::create(&parts_path).unwrap());
    let mut after_5_min = None;
    let mut step = 0u32;
    loop {
        step += 1;
        let now = f64::from(step) * STEP;
        if now > SESSION_SECS {
            break;
        }
        for (time, packet) in patient.emg_due(now) {
            emg.push(time, &packet);
            packets += 1;
        }
        for (time, line) in patient.exo_due(now) {
            exo.push(time, &line);
            lines += 1;
        }
        let streams: std::collections::BTreeMap<StreamKind, &Stream> = [
            (StreamKind::Emg, emg.stream()),
            (StreamKind::Exo, exo.stream()),
        ]
        .into();
        let built = frames.advance(now, &streams);
        let values = vec![[0.5_f32, 0.0]; built.len()];
        estimates.push(&built.times, &built.newest_inputs, &values);
        estimates.drawn(now);
        for stream in [emg.stream(), exo.stream()] {
            recorder.record(stream).unwrap();
        }
        if step.is_multiple_of(25)
            && let Some(part) = recorder.take_part()
        {
            // Stored and dropped, as the page does.
            stored_parts += part.bytes.len();
            parts_file.write_all(&part.bytes).unwrap();
        }
        // What the page keeps of the recent past, forgotten every 10 s as the page does.
        if step.is_multiple_of(500) {
            let before = now - LIVE_MEMORY_SECS;
            emg.forget_before(before);
            exo.forget_before(before);
            estimates.forget_before(before);
        }
        if after_5_min.is_none() && now >= 300.0 {
            after_5_min = Some((LIVE.load(Ordering::Relaxed) - base, raw_bytes(&emg, &exo)));
        }
    }
    let (heap_5, raw_5) = after_5_min.unwrap();
    let (heap_end, raw_end) = (LIVE.load(Ordering::Relaxed) - base, raw_bytes(&emg, &exo));
    let mb = |bytes: usize| bytes as f64 / 1e6;
    println!();
    println!(
        "a two-hour live session, time-compressed ({:.1} s here): heap in use, beside the raw sample data it holds",
        started.elapsed().as_secs_f64()
    );
    println!("| after | heap in use | raw sample data | estimates kept |");
    println!("|---|---|---|---|");
    println!("| 5 min | {:.1} MB | {:.1} MB | |", mb(heap_5), mb(raw_5));
    println!(
        "| 120 min | {:.1} MB | {:.1} MB | {} |",
        mb(heap_end),
        mb(raw_end),
        estimates.len()
    );
    println!(
        "growth after the first 5 minutes: {:+.1} % of the heap then (target < 10 %); {:.1} MB stored as parts",
        (heap_end as f64 / heap_5 as f64 - 1.0) * 100.0,
        mb(stored_parts)
    );
    parts_file
        .write_all(&recorder.finish(SESSION_SECS).unwrap().bytes)
        .unwrap();
    drop(parts_file);
    let recorded = read_recording(
        std::fs::File::open(&parts_path).unwrap(),
        &Limits::default(),
    )
    .unwrap()
    .recording;
    std::fs::remove_file(&parts_path).ok();
    let recorded_samples = |kind| recorded.stream(kind).map_or(0, Stream::len);
    println!(
        "the recording's parts, read back: {} EMG and {} exoskeleton samples",
        recorded_samples(StreamKind::Emg),
        recorded_samples(StreamKind::Exo)
    );
    let counts = (emg.counts(), exo.counts());
    println!(
        "delivered {packets} EMG packets and {lines} exoskeleton lines; stored {} and {}; refused {} and {}",
        counts.0.samples,
        counts.1.samples,
        counts.0.malformed + counts.0.clock_back,
        counts.1.malformed + counts.1.clock_back + counts.1.dropped
    );
}

fn raw_bytes(emg: &EmgIngest, exo: &ExoIngest) -> usize {
    emg.stream().sample_bytes() + exo.stream().sample_bytes()
}

fn pyxdf_load_secs(xdf: &[u8], expected: &str) -> Option<f64> {
    let has_pyxdf = Command::new("python3")
        .args(["-c", "import pyxdf"])
        .output()
        .is_ok_and(|output| output.status.success());
    if !has_pyxdf {
        println!("pyxdf skipped: `python3 -c \"import pyxdf\"` fails (pip install pyxdf)");
        return None;
    }
    let path = std::env::temp_dir().join(format!("handscope-bench-{}.xdf", std::process::id()));
    std::fs::write(&path, xdf).unwrap();
    let output = Command::new("python3")
        .args(["-c", PYXDF_SCRIPT])
        .arg(&path)
        .output();
    std::fs::remove_file(&path).ok();
    let output = output.unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    let mut lines = stdout.lines();
    match lines.next().map(str::parse::<f64>) {
        Some(Ok(secs)) if output.status.success() => {
            let found = lines.next().unwrap_or_default();
            assert_eq!(found, expected, "streams as pyxdf reads them");
            Some(secs)
        }
        _ => {
            let stderr = String::from_utf8_lossy(&output.stderr);
            println!("pyxdf failed on our XDF file: {}", stderr.trim());
            None
        }
    }
}

fn measure(
    name: &str,
    bytes: &[u8],
    raw_mb: f64,
    pyxdf_secs: Option<f64>,
    read: impl Fn(&[u8]) -> Recording,
) {
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let started = Instant::now();
    let recording = read(bytes);
    let read_secs = started.elapsed().as_secs_f64();
    let frames = synchronise(&recording, &SyncConfig::default()).unwrap();
    let total_secs = started.elapsed().as_secs_f64();
    let peak_mb = (PEAK.load(Ordering::Relaxed) - base) as f64 / 1e6;
    assert!(frames.n_frames > 170_000);
    let pyxdf = pyxdf_secs.map_or_else(
        || "| – | – |".to_owned(),
        |secs| format!("| {secs:.3} | {:.1} |", secs / read_secs),
    );
    println!(
        "| {name} | {:.1} | {read_secs:.3} | {:.3} | {total_secs:.3} | {peak_mb:.1} | {:.2} {pyxdf}",
        bytes.len() as f64 / 1e6,
        total_secs - read_secs,
        peak_mb / raw_mb
    );
}

fn one_hour() -> Recording {
    let config = SimConfig::default();
    let plan: Vec<Segment> = (0..(SECS / 30.0) as usize)
        .map(|idx| Segment {
            start: idx as f64 * 30.0,
            end: (idx + 1) as f64 * 30.0,
            modality: Modality::ALL[idx % 3],
        })
        .collect();
    simulate_sequence(&config.user(0), &config.session(0, 0), &plan, SECS, 1)
}

fn long_csv(recording: &Recording) -> Vec<u8> {
    let mut out = String::from("time_s,stream,channel,value\n");
    for stream in recording.streams.values() {
        let channels = stream.kind().channels();
        for (idx, &time) in stream.times().iter().enumerate() {
            for (channel, value) in channels.iter().zip(stream.sample(idx).unwrap()) {
                writeln!(out, "{time},{},{channel},{value}", stream.kind()).unwrap();
            }
        }
    }
    for segment in &recording.segments {
        writeln!(
            out,
            "{},segment,{},{}",
            segment.start, segment.modality, segment.end
        )
        .unwrap();
    }
    out.into_bytes()
}
