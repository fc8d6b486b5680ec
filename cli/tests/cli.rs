//! The built `handscope` binary on simulated recordings and on broken files.
#![expect(clippy::unwrap_used, reason = "test helpers fail by panicking")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn handscope(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_handscope"))
        .args(args)
        .output()
        .expect("running handscope")
}

fn stdout(output: &Output) -> String {
    assert!(
        output.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("handscope-cli-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn simulate(dir: &Path, seed: &str) {
    simulate_with(dir, seed, &[]);
}

/// `handscope simulate` of a small dataset (2 users, 12 s sequences) with `extra` arguments.
fn simulate_with(dir: &Path, seed: &str, extra: &[&str]) {
    let out = dir.to_str().unwrap();
    let mut args = vec![
        "simulate",
        "--out",
        out,
        "--seed",
        seed,
        "--users",
        "2",
        "--sequences",
        "1",
        "--secs",
        "12",
        "--online-secs",
        "30",
    ];
    args.extend(extra);
    let printed = stdout(&handscope(&args));
    assert!(
        printed.starts_with("simulated 14 recordings of 2 users"),
        "{printed}"
    );
}

#[test]
fn simulate_is_deterministic_for_a_seed() {
    let (a, b, c) = (scratch("sim-a"), scratch("sim-b"), scratch("sim-c"));
    simulate(&a, "7");
    simulate(&b, "7");
    simulate(&c, "8");
    let file = "user2/day1-opposing-1.hsrec";
    let read = |dir: &Path| std::fs::read(dir.join(file)).unwrap();
    assert_eq!(read(&a), read(&b));
    assert_ne!(read(&a), read(&c));
    assert!(a.join("user1/online.hsrec").exists() && a.join("user1/day2-passive-1.hsrec").exists());
}

#[test]
fn simulate_switches_effects_off_by_name() {
    let dirs = ["every", "base", "dry", "dry-again"].map(|name| scratch(&format!("sim-{name}")));
    simulate(&dirs[0], "7");
    simulate_with(&dirs[1], "7", &["--without", "all"]);
    simulate_with(&dirs[2], "7", &["--without", "sweat,contact_spikes"]);
    simulate_with(
        &dirs[3],
        "7",
        &["--without", "sweat", "--without", "contact_spikes"],
    );
    let read = |dir: &PathBuf| std::fs::read(dir.join("user1/day1-helping-1.hsrec")).unwrap();
    let [every, base, dry, dry_again] = dirs.each_ref().map(read);
    assert_ne!(every, base);
    assert_ne!(every, dry);
    assert_ne!(base, dry);
    assert_eq!(dry, dry_again);

    let wrong = scratch("sim-wrong");
    let output = handscope(&[
        "simulate",
        "--out",
        wrong.to_str().unwrap(),
        "--without",
        "sweating",
    ]);
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("\"sweating\" is not a simulator effect")
            && message.contains("spasticity")
            && message.contains("tracker_latency"),
        "{message}"
    );
}

#[test]
fn info_plot_and_frames_describe_a_recording() {
    let dir = scratch("describe");
    simulate(&dir, "3");
    let recording = dir.join("user1/online.hsrec");
    let recording = recording.to_str().unwrap();

    let info = stdout(&handscope(&["info", recording]));
    assert!(
        info.contains("patient \"sim-user-1\", session \"online\""),
        "{info}"
    );
    assert!(info.contains("exo: 600 samples"), "{info}");
    assert!(info.contains("segment helping: 0.000–30.000 s"), "{info}");
    assert!(info.contains("tracker behind exoskeleton by"), "{info}");

    let svg = dir.join("online.svg");
    stdout(&handscope(&[
        "plot",
        recording,
        "--out",
        svg.to_str().unwrap(),
    ]));
    let svg = std::fs::read_to_string(svg).unwrap();
    for panel in [
        "EMG envelope (armband units)",
        "EMG 8",
        "motor position (°)",
        "motor current (A)",
        "hand opening (°), 0 = open",
        "tracker (truth)",
        "compliance, −1 opposing … 1 helping",
        "asked: helping",
    ] {
        assert!(svg.contains(panel), "{panel} missing from the plot");
    }

    let csv = dir.join("frames.csv");
    let printed = stdout(&handscope(&[
        "frames",
        recording,
        "--out",
        csv.to_str().unwrap(),
        "--rate",
        "25",
    ]));
    assert!(printed.contains("at 25 Hz"), "{printed}");
    let table = std::fs::read_to_string(csv).unwrap();
    let mut lines = table.lines();
    assert_eq!(lines.next().unwrap().split(',').count(), 1 + 8 + 2 + 1 + 1);
    let n_rows = lines.count();
    assert!(
        (745..=750).contains(&n_rows),
        "{n_rows} rows for 30 s at 25 Hz"
    );
}

#[test]
fn broken_files_get_messages_that_name_the_file_and_the_problem() {
    let dir = scratch("broken");
    simulate(&dir, "5");
    let good = std::fs::read(dir.join("user1/day1-helping-1.hsrec")).unwrap();
    let cut = dir.join("cut.hsrec");
    std::fs::write(&cut, &good[..good.len() * 2 / 3]).unwrap();
    let output = handscope(&["info", cut.to_str().unwrap()]);
    assert!(output.status.success(), "a cut recording still loads");
    assert!(
        stderr(&output).contains("the recording ends before it in"),
        "{}",
        stderr(&output)
    );

    let foreign = dir.join("notes.hsrec");
    std::fs::write(&foreign, "hello").unwrap();
    let message = stderr(&handscope(&["info", foreign.to_str().unwrap()]));
    assert!(
        message.starts_with("error: reading ")
            && message.contains("notes.hsrec: not a Handscope recording"),
        "{message}"
    );

    let csv_dir = dir.join("csv");
    std::fs::create_dir_all(&csv_dir).unwrap();
    std::fs::write(
        csv_dir.join("exo.csv"),
        "time_s,position,motor_current_a\n0,1,2\n",
    )
    .unwrap();
    let message = stderr(&handscope(&["info", csv_dir.to_str().unwrap()]));
    assert!(
        message.contains("reading exo.csv") && message.contains("motor_position_rad"),
        "{message}"
    );
}

/// Quick LSTM settings: a small network with short windows and a high rate, so that a debug
/// build trains on a tiny dataset in seconds (the defaults are the paper's).
const QUICK_LSTM: [&str; 8] = [
    "--max-epochs",
    "20",
    "--lstm-hidden",
    "8",
    "--lstm-window",
    "25",
    "--learning-rate",
    "0.01",
];

/// Simulates two users into `dir/data`, then moves user 1's online run out to `dir/online.hsrec`
/// as the held-out recording.
fn training_data(dir: &Path, seed: &str) -> (PathBuf, PathBuf) {
    let data = dir.join("data");
    simulate(&data, seed);
    let held_out = dir.join("online.hsrec");
    std::fs::rename(data.join("user1/online.hsrec"), &held_out).unwrap();
    (data, held_out)
}

fn train(data: &Path, out: &Path, arch: &str, extra: &[&str]) -> Output {
    let mut args = vec![
        "train",
        "--data",
        data.to_str().unwrap(),
        "--arch",
        arch,
        "--features",
        "f",
        "--out",
        out.to_str().unwrap(),
        "--patients",
        "sim-user-1",
        "--seed",
        "1",
    ];
    args.extend(extra);
    handscope(&args)
}

/// The score of `target` that `predict` printed, e.g. `y_o: R² 0.912, RMSE 0.101`.
fn printed_r2(printed: &str, target: &str) -> f64 {
    let line = printed
        .lines()
        .find(|line| line.starts_with(&format!("{target}: R² ")))
        .unwrap_or_else(|| panic!("no R² of {target} in {printed}"));
    line[format!("{target}: R² ").len()..]
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn train_and_predict_a_held_out_recording() {
    let dir = scratch("train");
    let (data, held_out) = training_data(&dir, "3");
    let frames_csv = dir.join("frames.csv");
    stdout(&handscope(&[
        "frames",
        held_out.to_str().unwrap(),
        "--out",
        frames_csv.to_str().unwrap(),
    ]));
    let frames_table = std::fs::read_to_string(&frames_csv).unwrap();
    let frames_header: Vec<&str> = frames_table.lines().next().unwrap().split(',').collect();
    let frames_row: Vec<&str> = frames_table.lines().nth(101).unwrap().split(',').collect();
    for (arch, extra) in [("linear", &[][..]), ("lstm", &QUICK_LSTM[..])] {
        let model = dir.join(format!("{arch}.onnx"));
        let printed = stdout(&train(&data, &model, arch, extra));
        assert!(
            printed.contains(&format!(
                "trained {arch} (seed 1) on features f at 50 Hz: 6 recordings, "
            )) && printed.contains("frames of patients sim-user-1\n"),
            "{printed}"
        );
        assert!(printed.contains(" s; wrote "), "{printed}");

        let csv = dir.join(format!("{arch}.csv"));
        let printed = stdout(&handscope(&[
            "predict",
            "--model",
            model.to_str().unwrap(),
            held_out.to_str().unwrap(),
            "--out",
            csv.to_str().unwrap(),
        ]));
        let r2 = printed_r2(&printed, "y_o");
        println!("{arch}: {printed}");
        assert!(r2 > 0.5, "{arch}: {printed}");
        // Each segment has one compliance label: its R² is said to be undefined, not 0 or 1.
        let segment_lines: Vec<&str> = printed.lines().filter(|l| l.starts_with("  ")).collect();
        assert!(!segment_lines.is_empty(), "{printed}");
        for line in segment_lines {
            assert!(
                line.contains("y_c R² not defined (the truth does not vary), RMSE "),
                "{line}"
            );
        }

        let metadata =
            handscope_model_runtime::HandStateModel::from_bytes(&std::fs::read(&model).unwrap())
                .unwrap()
                .metadata()
                .clone();
        let table = std::fs::read_to_string(&csv).unwrap();
        let header: Vec<&str> = table.lines().next().unwrap().split(',').collect();
        let mut expected = vec!["time_s"];
        expected.extend(metadata.features.iter().map(String::as_str));
        expected.extend(["y_o_hat", "y_c_hat", "y_o", "y_c"]);
        assert_eq!(header, expected);
        assert_eq!(table.lines().count(), frames_table.lines().count());

        // Row 100: the inputs are the frames' raw values, normalised with the file's statistics.
        let row: Vec<&str> = table.lines().nth(101).unwrap().split(',').collect();
        assert_eq!(row[0], frames_row[0], "the same frame clock");
        for (idx, feature) in metadata.features.iter().enumerate() {
            let raw_idx = frames_header.iter().position(|h| h == feature).unwrap();
            let raw: f64 = frames_row[raw_idx].parse().unwrap();
            let fed: f64 = row[1 + idx].parse().unwrap();
            let want = (raw - metadata.feature_mean[idx]) / metadata.feature_std[idx];
            assert!((fed - want).abs() < 1e-4, "{feature}: {fed} vs {want}");
        }
    }
}

#[test]
fn train_and_predict_name_what_is_wrong() {
    let dir = scratch("train-errors");
    let (data, held_out) = training_data(&dir, "4");
    let model = dir.join("linear.onnx");

    let message = stderr(&handscope(&[
        "train",
        "--data",
        data.to_str().unwrap(),
        "--arch",
        "linear",
        "--out",
        model.to_str().unwrap(),
        "--patients",
        "sim-user-1,sim-user-9",
    ]));
    assert!(
        message.contains(
            "no recording of patient \"sim-user-9\": the recordings are of \"sim-user-1\", \"sim-user-2\""
        ),
        "{message}"
    );

    // A recording without its EMG stream: training on f refuses it, and so does a model of f.
    let no_emg_dir = dir.join("no-emg");
    std::fs::create_dir_all(&no_emg_dir).unwrap();
    let no_emg = no_emg_dir.join("day1-helping-1.hsrec");
    strip_emg(&data.join("user1/day1-helping-1.hsrec"), &no_emg);
    let message = stderr(&handscope(&[
        "train",
        "--data",
        no_emg_dir.to_str().unwrap(),
        "--arch",
        "linear",
        "--out",
        model.to_str().unwrap(),
    ]));
    assert!(
        message.contains("feature set f needs the emg stream, which the recording lacks in ")
            && message.trim_end().ends_with("day1-helping-1.hsrec"),
        "{message}"
    );
    stdout(&train(&data, &model, "linear", &[]));
    let csv = dir.join("estimates.csv");
    let predict = |model: &Path, recording: &Path| {
        handscope(&[
            "predict",
            "--model",
            model.to_str().unwrap(),
            recording.to_str().unwrap(),
            "--out",
            csv.to_str().unwrap(),
        ])
    };
    let message = stderr(&predict(&model, &no_emg));
    assert!(
        message.contains(
            "the model's feature \"emg_1\" comes from the emg stream, which the recording lacks \
             (it has the exo and tracker streams)"
        ),
        "{message}"
    );

    let bogus = dir.join("notes.onnx");
    std::fs::write(&bogus, "hello").unwrap();
    let message = stderr(&predict(&bogus, &held_out));
    assert!(
        message.contains("notes.onnx") && message.contains("not an ONNX model"),
        "{message}"
    );
}

/// Copies the recording at `from` to `to` without its EMG stream.
fn strip_emg(from: &Path, to: &Path) {
    strip(from, to, handscope_domain::stream::StreamKind::Emg);
}

/// Copies the recording at `from` to `to` without its `kind` stream.
fn strip(from: &Path, to: &Path, kind: handscope_domain::stream::StreamKind) {
    use handscope_domain::format::native::{Limits, read_recording, write_recording};

    let file = std::fs::File::open(from).unwrap();
    let mut recording = read_recording(file, &Limits::default()).unwrap().recording;
    recording.streams.remove(&kind);
    write_recording(&recording, std::fs::File::create(to).unwrap()).unwrap();
}

/// Two simulated users with `sequences` first-day sequences per modality of 12 s, one second-day
/// sequence per modality and a 90 s online run that switches modality every 30 s.
fn simulate_for_evaluation(dir: &Path, sequences: usize) {
    let sequences = sequences.to_string();
    let args = [
        "simulate",
        "--out",
        dir.to_str().unwrap(),
        "--users",
        "2",
        "--sequences",
        &sequences,
        "--secs",
        "12",
        "--online-secs",
        "90",
    ];
    stdout(&handscope(&args));
}

/// `handscope evaluate --quick` on `data`, writing the report to `report`, with `extra` arguments.
fn evaluate(data: &Path, report: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "evaluate",
        "--data",
        data.to_str().unwrap(),
        "--out",
        report.to_str().unwrap(),
        "--quick",
    ];
    args.extend(extra);
    handscope(&args)
}

/// The paper's protocols on two simulated users, quick: every table, figure and file of the
/// report, consistent with each other and free of NaN.
#[test]
fn evaluate_writes_the_report_of_every_protocol() {
    let dir = scratch("evaluate");
    let data = dir.join("data");
    simulate_for_evaluation(&data, 2);
    let report = dir.join("report");
    let printed = stdout(&evaluate(&data, &report, &["--seed", "3"]));
    for stage in [
        "cross-validation: 60 fits in",
        "across users: 6 fits in",
        "online: 2 fits in",
    ] {
        assert!(printed.contains(stage), "no {stage:?} in {printed}");
    }
    assert!(
        printed.contains("cross-validation lstm f: ours y_o R²"),
        "{printed}"
    );

    let scores = std::fs::read_to_string(report.join("scores.csv")).unwrap();
    let mut lines = scores.lines();
    assert_eq!(
        lines.next(),
        Some("table,model,features,target,metric,mean,low,high,n_patients")
    );
    let rows: Vec<Vec<&str>> = lines.map(|line| line.split(',').collect()).collect();
    // 5 models × 3 feature sets × 2 targets × 2 metrics for cross-validation and the later day,
    // the LSTM's 3 feature sets across users, the LSTM on f online.
    let count = |table: &str| rows.iter().filter(|row| row[0] == table).count();
    assert_eq!(
        [
            count("cross-validation"),
            count("later day"),
            count("across users"),
            count("online")
        ],
        [60, 60, 12, 4]
    );
    for row in &rows {
        let mean: f64 = row[5].parse().unwrap();
        assert!(mean.is_finite(), "{row:?}");
        assert_eq!(row[8], "2", "both patients scored: {row:?}");
    }
    // The Markdown table shows the CSV's numbers, rounded.
    let lstm_r2 = rows
        .iter()
        .find(|r| r[..5] == ["cross-validation", "lstm", "f", "y_o", "r2"])
        .unwrap();
    let markdown = std::fs::read_to_string(report.join("report.md")).unwrap();
    let shown = format!("| lstm | f | {:.2} [", lstm_r2[5].parse::<f64>().unwrap());
    assert!(markdown.contains(&shown), "no {shown:?} in the Markdown");
    assert!(
        markdown.contains("simulated recordings"),
        "the data is named as simulated"
    );
    assert!(markdown.contains("| cross-validation (paper) | f | 0.74 | 0.12 | 0.72 | 0.40 | - |"));

    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    let figures = [
        "cross-validation.svg",
        "later-day.svg",
        "across-users.svg",
        "later-day-helping.svg",
        "later-day-passive.svg",
        "later-day-opposing.svg",
        "online.svg",
    ];
    for figure in figures {
        assert!(
            html.contains(&format!("src=\"figures/{figure}\"")),
            "{figure} not in the page"
        );
        let svg = std::fs::read_to_string(report.join("figures").join(figure)).unwrap();
        assert_eq!(
            svg.matches("<svg").count(),
            1,
            "{figure} is one SVG document"
        );
        assert!(
            svg.matches("<rect").count() + svg.matches("<polyline").count() > 10,
            "{figure} draws data"
        );
        assert!(!svg.contains("NaN"), "{figure} has a NaN coordinate");
    }
    for file in ["index.html", "report.md", "scores.csv", "per_patient.csv"] {
        let text = std::fs::read_to_string(report.join(file)).unwrap();
        assert!(!text.contains("NaN"), "{file} has a NaN");
    }
    let per_patient = std::fs::read_to_string(report.join("per_patient.csv")).unwrap();
    assert!(
        per_patient.contains("online,lstm,f,sim-user-2,y_c,"),
        "{per_patient}"
    );
}

#[test]
fn evaluate_says_what_is_missing() {
    use handscope_domain::stream::StreamKind;

    let dir = scratch("evaluate-missing");
    let data = dir.join("data");
    simulate_for_evaluation(&data, 1);
    // Without the tracker there is no ground truth to evaluate against.
    let bare = dir.join("bare");
    std::fs::create_dir_all(&bare).unwrap();
    strip(
        &data.join("user1/online.hsrec"),
        &bare.join("online.hsrec"),
        StreamKind::Tracker,
    );
    let report = dir.join("report");
    let output = evaluate(&bare, &report, &[]);
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("online.hsrec: no ground truth"),
        "{message}"
    );
    assert!(
        message.contains("none of the recordings under"),
        "{message}"
    );

    // One sequence per modality is too few to cross-validate: a skip with its reason, and the
    // protocols that can run still do.
    let printed = stdout(&evaluate(&data, &report, &[]));
    assert!(printed.contains("online: 2 fits"), "{printed}");
    let markdown = std::fs::read_to_string(report.join("report.md")).unwrap();
    assert!(
        markdown.contains(
            "cross-validation: sim-user-1 left out: sim-user-1 has 1 helping calibration sequence"
        ),
        "{markdown}"
    );
}

/// The paper's network as PyTorch 2.9 exports it by default (dynamo, weights in
/// `<file>.onnx.data`), with Handscope's metadata added (`scripts/fixtures/pytorch_exporters.py`).
const EXPORTERS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../model-runtime/tests/data/exporters"
);

/// `handscope predict` with a model file and its weights file beside it gives the estimates of
/// the same network exported by the TorchScript exporter, weights inside; without the weights
/// file the message names it and the export option that avoids it.
#[test]
fn predict_reads_a_dynamo_exports_weights_from_beside_it() {
    let dir = scratch("dynamo");
    simulate(&dir, "5");
    let recording = dir.join("user1/day1-helping-1.hsrec");
    let predict = |model: &Path, out: &Path| {
        handscope(&[
            "predict",
            recording.to_str().unwrap(),
            "--model",
            model.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
    };
    let exporters = Path::new(EXPORTERS);
    let dynamo = exporters.join("handscope_dynamo_l2_h32_bf_states.onnx");
    let torchscript = exporters.join("handscope_torchscript_l2_h32_bf_states.onnx");
    stdout(&predict(&dynamo, &dir.join("dynamo.csv")));
    stdout(&predict(&torchscript, &dir.join("torchscript.csv")));
    let table = |file: &str| -> Vec<Vec<f64>> {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        text.lines()
            .skip(1)
            .map(|line| {
                line.split(',')
                    .filter_map(|field| field.parse().ok())
                    .collect()
            })
            .collect()
    };
    let (dynamo_rows, torchscript_rows) = (table("dynamo.csv"), table("torchscript.csv"));
    assert!(dynamo_rows.len() > 500, "{} rows", dynamo_rows.len());
    assert_eq!(dynamo_rows.len(), torchscript_rows.len());
    for (a, b) in dynamo_rows.iter().zip(&torchscript_rows) {
        assert_eq!(a.len(), b.len());
        assert!(
            a.iter().zip(b).all(|(a, b)| (a - b).abs() < 1e-5),
            "{a:?} against {b:?}"
        );
    }

    let alone = dir.join("alone");
    std::fs::create_dir_all(&alone).unwrap();
    std::fs::copy(&dynamo, alone.join("model.onnx")).unwrap();
    let output = predict(&alone.join("model.onnx"), &dir.join("alone.csv"));
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("model.onnx")
            && message.contains(
                "\"dynamo_l2_h32_bf_states.onnx.data\" (holding 7 of its tensors) was not given"
            )
            && message.contains("external_data=False"),
        "{message}"
    );
}

/// Writes `recording` as a folder of per-stream CSV files (and its segments), as another rig
/// would, with `session` as its `session.csv` when given.
fn write_csv_folder(recording: &Path, folder: &Path, session: Option<&str>) {
    use handscope_domain::format::native::{Limits, read_recording};
    use std::fmt::Write as _;

    let file = std::fs::File::open(recording).unwrap();
    let recording = read_recording(file, &Limits::default()).unwrap().recording;
    std::fs::create_dir_all(folder).unwrap();
    for (kind, stream) in &recording.streams {
        let mut text = format!("time_s,{}\n", kind.channels().join(","));
        for (idx, time) in stream.times().iter().enumerate() {
            let values: Vec<String> = stream
                .sample(idx)
                .unwrap()
                .iter()
                .map(f32::to_string)
                .collect();
            writeln!(text, "{time},{}", values.join(",")).unwrap();
        }
        std::fs::write(folder.join(format!("{}.csv", kind.name())), text).unwrap();
    }
    let mut segments = "start_s,end_s,modality\n".to_owned();
    for segment in &recording.segments {
        writeln!(
            segments,
            "{},{},{}",
            segment.start,
            segment.end,
            segment.modality.name()
        )
        .unwrap();
    }
    std::fs::write(folder.join("segments.csv"), segments).unwrap();
    if let Some(session) = session {
        std::fs::write(folder.join("session.csv"), session).unwrap();
    }
}

/// Folders of per-stream CSV files are sorted into patients and days by their `session.csv`, or
/// by their path `<patient>/<day>/<sequence>/`, and `evaluate` says how before it fits.
#[test]
fn evaluate_sorts_csv_folders_by_session_file_and_layout() {
    let dir = scratch("evaluate-csv");
    let data = dir.join("data");
    simulate_for_evaluation(&data, 2);
    let study = dir.join("study");
    // User 1 by folder layout, with numbered days; user 2 by session.csv in flat folders.
    for (user, patient) in [("user1", "P01"), ("user2", "P02")] {
        let mut files: Vec<PathBuf> = std::fs::read_dir(data.join(user))
            .unwrap()
            .map(|entry| entry.unwrap().path())
            .filter(|path| path.extension().is_some_and(|ext| ext == "hsrec"))
            .collect();
        files.sort();
        for file in files {
            let stem = file.file_stem().unwrap().to_str().unwrap().to_owned();
            let day = if stem.starts_with("day1") {
                "day1"
            } else {
                "day2"
            };
            if patient == "P01" {
                write_csv_folder(&file, &study.join(patient).join(day).join(&stem), None);
            } else {
                let date = if day == "day1" {
                    "2026-03-02"
                } else {
                    "2026-03-09"
                };
                let session = format!("key,value\npatient,{patient}\ndate,{date}\nhand,left\n");
                write_csv_folder(
                    &file,
                    &study.join(format!("{patient}-{stem}")),
                    Some(&session),
                );
            }
        }
    }
    let printed = stdout(&evaluate(&study, &dir.join("report"), &["--seed", "3"]));
    let sorting: Vec<&str> = printed
        .lines()
        .skip_while(|line| !line.contains("sorted by patient, day and role:"))
        .skip(1)
        .take(2)
        .collect();
    assert_eq!(
        sorting,
        [
            "  P01: day 1 calibration 2 helping, 2 passive, 2 opposing; day 2 later day 1 helping, \
             1 passive, 1 opposing, 1 online run",
            "  P02: 2026-03-02 calibration 2 helping, 2 passive, 2 opposing; 2026-03-09 later day \
             1 helping, 1 passive, 1 opposing, 1 online run",
        ],
        "{printed}"
    );
    assert!(
        printed.contains("cross-validation: 60 fits in"),
        "{printed}"
    );
}
