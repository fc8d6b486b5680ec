# Handscope: errors texts (en). docs/translating.md says how to edit this file.

## The exoskeleton's serial lines
# $line is the line as received, in quotes; $column a column number counting from 0.

error-exo-missing-column = the line { $line } has no column { $column }
error-exo-not-a-number = column { $column } of { $line } is not a number
# $bytes: the line's length in bytes.
error-exo-garbled = a line of { $bytes } bytes that is not a sample line

## Features taken from a recording's frames
# $set is a feature set's name (e.g. emg-exo), $kind a stream's (emg, exo, tracker), $name a feature's.

error-features-missing-stream = feature set { $set } needs the { $kind } stream, which the recording lacks
error-features-constant = feature { $name } is constant ({ $value }) over the training frames
error-features-no-frames = no training frame has every feature of { $set }

## Scores (R², RMSE)

error-metrics-empty = no values to score
error-metrics-length-mismatch = { $n_true } true values but { $n_pred } predictions
# $idx: the value's index; $value: NaN or inf.
error-metrics-true-not-finite = true value { $idx } is { $value }, not a finite number
# $which: "predicted" or another list's name.
error-metrics-not-finite = { $which } value { $idx } is { $value }, not a finite number
error-metrics-too-few = a confidence interval needs at least 2 values, got { $n }

## The Myo armband's Bluetooth packets
# $what is one of the packet names below.

error-myo-packet = a { $what } packet has { $got } bytes, expected { $expected }
error-myo-packet-firmware = firmware version
error-myo-packet-battery = battery level
error-myo-packet-battery-range = battery level (0 to 100)
error-myo-packet-filtered-emg = filtered EMG
error-myo-packet-raw-emg = raw EMG

## A recording's patient and date, as given

error-recording-no-patient = give the patient's pseudonym
# $typed: what was typed, in quotes; $pattern: how a date is typed in this language (date-pattern).
error-recording-date = { $typed } is not a date: give it as { $pattern }, or as "day N" where the study numbers its days

## Samples joining a stream
# $kind: the stream's name (emg, exo, tracker); $time and $previous: seconds.

error-stream-channel-count = { $kind } sample has { $found } channels, expected { $expected }
error-stream-backwards = { $kind } timestamp { $time } s goes back before the previous { $previous } s
# $field: "time" or a channel's name.
error-stream-not-finite = { $kind } sample at { $time } s has a non-finite { $field }

## The hand tracker's file (ground truth)

# $reason: the CSV reader's message (English).
error-tracker-csv = the tracker file could not be read as CSV: { $reason }
error-tracker-no-time = the tracker file has no `time_s` column (docs/tracker.md lists the columns)
# $missing: a column's name.
error-tracker-no-opening = the tracker file has neither an `opening_rad` column nor every finger joint's rotation (`{ $missing }` is missing; docs/tracker.md lists the columns)
error-tracker-no-rows = the tracker file has no row with a time and an opening degree ({ $rows } rows skipped)
error-tracker-no-exo = the recording has no exoskeleton stream to align the tracker with
# $tracker_secs, $exo_secs: durations in whole seconds.
error-tracker-no-overlap = the tracker file ({ $tracker_secs } s) does not overlap the recording's exoskeleton stream ({ $exo_secs } s) enough to align them, even with their starts together

## Importing CSV files
# $expected: the header the file must have, in quotes; $column, $found: column names, in quotes.

error-csv-empty = the CSV input is empty, expected the header { $expected }
error-csv-missing-column = the header lacks column { $column }; it must be { $expected }
# $position: the column's position, counting from 1.
error-csv-wrong-column = header column { $position } is { $found }, not { $column }; the header must be { $expected }
error-csv-extra-column = the header has an extra column { $found }; it must be { $expected }
error-csv-too-many-rows = the CSV input has more than { $max_rows } rows, the most an import reads
# $what: one of the five texts below; $n_warnings: how many rows were skipped.
error-csv-no-valid-rows = no valid { $what } in the CSV input ({ $n_warnings } problems)
# $first: where the first problem was and what it was ("line 3: …", in English).
error-csv-no-valid-rows-first = no valid { $what } in the CSV input ({ $n_warnings } problems); the first at { $first }
error-csv-what-emg = emg samples
error-csv-what-exo = exo samples
error-csv-what-tracker = tracker samples
error-csv-what-segments = segments
error-csv-what-markers = markers
error-csv-read = cannot read the CSV input at line { $line }
# A folder of per-stream CSV files: $file is a file's name (emg.csv), $error why it could not be read.
error-csv-dir-file = { $file }: { $error }
error-csv-dir-reading = reading { $file }: { $error }
error-csv-dir-no-stream = no emg.csv, exo.csv or tracker.csv in the directory

## Reading a recording by its file's name

# $why: one of the two texts below.
error-read-unknown-format = not a recording: { $why }, expected .hsrec, .xdf, .csv or a folder of per-stream CSV files
error-read-extension = the extension is .{ $extension }
error-read-no-extension = the name has no extension
# $error: the system's message (English).
error-read-io = reading the file: { $error }

## Handscope's own recording files (.hsrec)

# $found, $expected: bytes in hexadecimal, as a list.
error-native-not-a-recording = not a Handscope recording: the first bytes are { $found }, expected { $expected }
error-native-version = recording format version { $found }, this version of Handscope reads version { $version }
# $offset: a byte's position in the file; $problem: what is wrong (English).
error-native-corrupt = byte { $offset }: { $problem }
error-native-too-large = byte { $offset }: more than { $max_samples } samples, the limit for one recording

## Importing XDF files
# $stream, $first, $second: XDF streams' labels, in quotes; $target, $kind: a stream's name (emg, exo, tracker, markers).

error-xdf-not-xdf = not an XDF file: it does not start with "XDF:"
# $reason: the XDF library's message (English).
error-xdf-parse = cannot parse the XDF file: { $reason }
error-xdf-channel-count = XDF stream { $stream } has { $found } channels, expected { $expected } for { $target }
error-xdf-rule-channel-count = the mapping lists { $found } channels of XDF stream { $stream }, { $target } takes { $expected }
error-xdf-channel-index = the mapping takes channel { $channel } of XDF stream { $stream }, which has { $n_channels }
error-xdf-not-numeric = XDF stream { $stream } holds strings, { $kind } needs numbers
error-xdf-ambiguous = XDF streams { $first } and { $second } both map onto { $kind }; the mapping must choose one
error-xdf-nothing-mapped = none of the { $n_streams } XDF streams matches the mapping

## The page and its model worker

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-protocol-unreadable = the model worker's message could not be read ({ $reason }); reload the page

## Loading and running a model file (ONNX)

error-model-too-large = the model file has { $n_bytes } bytes, more than the { $max_bytes } a hand-state model may have
# $reason: the decoder's message (English).
error-model-not-onnx = not an ONNX model (or a truncated one): { $reason }
# $op_types: a list of ONNX operator names.
error-model-unsupported = the model uses operators this runtime does not support: { $op_types }
# $problem: what is wrong with the model's graph (English, technical).
error-model-layout = not a hand-state model: { $problem }
error-model-width-mismatch = the model's input has width { $model_width }, but its feature list names { $n_features } features
error-model-frame-width = frame { $frame_idx } has { $found } features, the model takes { $expected }
# $feature: a feature's name, in quotes; $value: NaN or inf.
error-model-non-finite-input = frame { $frame_idx }: feature { $feature } is { $value }, not a finite number
error-model-stateless = the model has no state inputs, so it cannot stream one frame at a time: run it in batch
# $files: one or more of error-model-missing-file, joined by error-list-and.
error-model-missing-weights = the model keeps its weights in a separate file: { $files } was not given. Put it beside the model (the command line reads it from the model's folder; on the page, pick or drop both files together), or export with torch.onnx.export(..., external_data=False) to keep the weights inside the .onnx file
# $name: the file's name, in quotes; $n_tensors: how many of the model's tensors it holds.
error-model-missing-file = { $name } (holding { $n_tensors } of its tensors)
# Joins the last two of a list ("a" and "b"): missing files, streams.
error-list-and = and
# $reason: tract's message (English); $advice: one of the two texts below. Code stays as it is.
error-model-traced-length = the model was exported for exactly { $frames } frame(s) (PyTorch's dynamo exporter traces nn.LSTM at the example input's length) and its graph fixes that length where it cannot run any other ({ $reason }). { $advice }
error-model-traced-advice-one-frame = Export it again with an example input of several frames (60, say), or with torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
error-model-traced-advice = Export it with torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
# $reason: tract's panic message (English).
error-model-damaged = the runtime could not read this model file (it is probably damaged): { $reason }

## What is wrong with a model's graph (after "not a hand-state model:")
# $name, $output: an input's, output's or tensor's name in the file, in quotes; $shape, $output_shape: shapes as [?, ?, 10].

error-graph-no-inputs = the graph has no inputs
error-graph-data-input = input { $name } should be [batch, frames, features] with a fixed feature count, found { $shape }
error-graph-no-outputs = the graph has no outputs
error-graph-output = output { $name } should be [batch, frames, 2] (opening, compliance), found { $shape }
error-graph-state-outputs = { $n_inputs } state inputs but { $n_outputs } state outputs: each state input needs its updated output
error-graph-state-shape = state input { $name } has no fixed shape
error-graph-state-mismatch = state input { $name } is { $shape } but its output { $output } is { $output_shape }
error-graph-dangling-output = graph output { $name } is produced by no node, input or initializer
# $n: the dimension declared; $max: the most a hand-state model declares.
error-graph-large-dimension = { $name } declares a dimension of { $n }, more than any hand-state model's (at most { $max })
# $dims: a list of dimensions; $max_bytes: the largest model file, in bytes.
error-graph-large-tensor = tensor { $name } declares dimensions { $dims }, more values than a model file of at most { $max_bytes } bytes holds
# $names: a list of names.
error-graph-undefined = the graph uses values nothing defines: { $names }
error-graph-state-values = { $given } state values given, the model has { $expected } state inputs
error-graph-returned = the model returned { $n_values } values for { $n_frames } frames, expected { $expected }

## A model file's metadata
# $key: a metadata key (handscope.features…), in quotes; $found: the value found, in quotes.

error-metadata-missing-key = model metadata lacks the key { $key }
# $expected: one of the three texts below.
error-metadata-bad-value = model metadata { $key }: { $found } is not { $expected }
error-metadata-expected-rate = a positive number of hertz
error-metadata-expected-stream-rates = stream=hertz pairs such as emg=50,exo=20
error-metadata-expected-numbers = a comma-separated list of finite numbers (std > 0)
error-metadata-length-mismatch = model metadata lists { $n_features } features but { $n_values } values in { $key }

## Writing a trained model as ONNX
# $layer: a layer as the graph names it (English: "dense layer 1", "the head"); $tensor, $size: a tensor's or size's name in code.

error-export-weight-length = { $layer }: { $tensor } has { $found } values, but its shape { $shape } needs { $expected }
error-export-non-finite-weight = { $layer }: { $tensor }[{ $idx }] is { $value }, not a finite number
error-export-zero-size = { $layer }: { $size } is 0
# $architecture: MLP or LSTM.
error-export-no-layers = the { $architecture } has no layers
error-export-feature-count = the metadata names { $n_features } features, but { $layer } takes { $n_in } inputs
error-export-layer-input = { $layer } takes { $n_in } inputs, but { $previous } returns { $n_previous } values per frame
error-export-output-count = { $layer } returns { $n_out } values per frame, but a hand-state model returns 2 (opening, compliance)
error-export-no-features = the metadata names no features
# $targets: a list of names.
error-export-target-count = the metadata names the targets { $targets }, but a hand-state model returns 2 (opening, compliance)
error-export-bad-name = model metadata { $key }: the name { $name } is empty, contains a comma or has surrounding spaces

## Running a model over a recording
# $feature: a feature's name, in quotes; $kind: a stream's name (emg, exo, tracker).

# $expected: the model's features; $channels: every stream's channels, as "emg_1, … (emg); …".
error-estimate-unknown-feature = the model's feature { $feature } is not a channel of any stream: the model expects { $expected }, and recordings have { $channels }
# $has: one of the three texts below.
error-estimate-missing-stream = the model's feature { $feature } comes from the { $kind } stream, which the recording lacks (it has { $has })
error-estimate-has-no-stream = no stream
error-estimate-has-one-stream = only the { $stream } stream
# $streams: streams' names joined by error-list-and ("exo and tracker").
error-estimate-has-streams = the { $streams } streams
# $model_hz, $recording_hz: rates with one decimal.
error-estimate-stream-rate = the model was trained on the { $kind } stream at { $model_hz } Hz, but this recording's comes at { $recording_hz } Hz, so its samples would not mean what the model learned: resample the stream to { $model_hz } Hz, or calibrate a model on such recordings
error-estimate-not-live = the model's feature { $feature } comes from the { $kind } stream, which is not live
error-estimate-no-frames = no frames: the recording's streams do not overlap

## Training a model

error-train-empty = no training frames
# $target: 0 (opening) or 1 (compliance); $value: NaN or inf.
error-train-not-finite = target { $target } of training frame { $frame_idx } is { $value }, not a finite number
# $column: the feature's or target's index; $value: inf or -inf.
error-train-infinite-feature = feature { $column } of frame { $frame_idx } is { $value }
error-train-infinite-target = target { $column } of frame { $frame_idx } is { $value }
# $what: what the value is (English, from the code).
error-train-infinite = { $what } { $column } of frame { $frame_idx } is { $value }
error-train-shape = { $n_values } feature values with { $n_features } features per frame do not make { $n_targets } frames
error-train-feature-width = sequence { $sequence_idx } has { $found } features per frame, expected { $expected }
# $model: error-train-linear-regression or a model's name (MLP, SVR, LSTM).
error-train-too-few-frames = { $model } needs at least { $needed } labelled frames, got { $found }
error-train-linear-regression = linear regression
error-train-collinear = feature { $feature_idx } is constant or collinear over the training frames
# $message: the SVR library's message (English).
error-train-svr = SVR for target { $target } failed: { $message }
error-onnx-svr = SVR models cannot be exported to ONNX: use lstm, mlp, linear or dummy

## Choosing what to train on
# $patient: a pseudonym, in quotes; $available: the recordings' pseudonyms, in quotes; $name: a recording's name.

error-pipeline-no-recordings = no recordings to train on
error-pipeline-unknown-patient = no recording of patient { $patient }: the recordings are of { $available }
error-pipeline-no-ground-truth = none of the { $n_selected } selected recordings has ground truth (a tracker stream and modality segments)
error-pipeline-no-frames = no frames: the streams do not overlap in { $name }
# $error: why (error-features-…).
error-pipeline-features = { $error } in { $name }
error-pipeline-normaliser = normalising the training features: { $error }

## The model worker (loads a model file and runs it, off the page)

error-worker-files-not-whole = the model's files did not arrive whole; load them again
error-worker-no-model = no model is loaded
error-worker-not-live = this model runs over whole recordings only, not live
error-worker-no-live-run = no live run: start one first
# A folder of CSV files lacks a stream the model needs. $error: error-estimate-missing-stream; $folder: the folder's name ending in "/"; $file: emg.csv, exo.csv or tracker.csv.
error-worker-folder-lacks-file = { $error }: { $folder } has no { $file }
# Not errors: the one line that describes a loaded model, on the Live and Review pages. $count: how many features; $features: their names; $rate: frames per second.
error-worker-summary-streaming = { $count } features ({ $features }), { $rate } Hz, streaming
error-worker-summary-batch = { $count } features ({ $features }), { $rate } Hz, batch only

## The calibration worker (trains a patient's model, on the Calibrate page)

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-calibration-unreadable = the page's request could not be read ({ $reason }); reload the page
# $model: the model's name in code, in quotes.
error-calibration-model = { $model } cannot be calibrated here: choose lstm, mlp or linear
# Not errors: the labels of the fits in the progress list. $fold counts from 1 to $n_folds.
error-calibration-fold = fold { $fold } of { $n_folds }
error-calibration-final-model = final model
error-calibration-no-recordings = no recordings: choose the patient's calibration recordings
# $patient: a pseudonym, in quotes. Why each recording was left out follows, in English.
error-calibration-no-patient = no recording of { $patient } has ground truth to calibrate on
# $patient: a pseudonym; $missing: modalities' names (helping, passive, opposing) joined by error-calibration-or.
error-calibration-missing-modality = the calibration of { $patient } has no { $missing } sequence: it needs sequences of helping, passive and opposing (the paper: 3 of each)
error-calibration-or = or
# $name: a recording's name; $share, $needed: whole percentages.
error-calibration-little-truth = { $name } has hand-tracker ground truth for only { $share } % of its frames (at least { $needed } % needed): import the tracker's file or leave it out
# $error: why (error-…).
error-calibration-onnx = the model could not be written as ONNX: { $error }
error-calibration-final-not-trained = the final model could not be trained: { $error }
error-calibration-final-cannot-run = the final model cannot run on { $name }: { $error }
error-calibration-diverged = the final model's fit diverged (its estimates are not numbers): try again with another seed
# $why: the evaluation's reasons (English), joined by "; ".
error-calibration-not-scored = the folds could not be scored: { $why }

## The page's side of the model worker

# $reason: the browser's message (English or the browser's language).
error-page-worker-refused = the model worker did not start: { $reason }
# $attempts: how many workers were started.
error-page-worker-never-started = the model worker did not start: { $attempts } workers in a row never loaded worker.js; reload the page
# $reason: the runtime's message when it stopped (English).
error-page-worker-crashed = the model runtime stopped on this file, which is probably damaged ({ $reason }); it was restarted with the previous model
error-page-worker-restarted = the model worker stopped and was restarted: load the file again
# $reason: the browser's message.
error-page-worker-unreachable = could not reach the model worker: { $reason }

## What an importer skipped in a file, or why a file cannot be read on (after "byte 120: " and the like)
# Where in the file: a text line, a byte offset, a stream by its quoted name.
error-import-line = line { $line }
error-import-byte = byte { $offset }
error-import-stream = stream { $stream }
# A warning: where ("line 3"), then what was wrong and what was done about it.
error-import-warning = { $location }: { $message }
# A problem in one file of a directory; $file is the file's name (emg.csv).
error-import-in-file = { $message } (in { $file })
# Handscope's own recordings (.hsrec): the file is a header and "chunks" of data.
error-import-no-end = no end chunk: the recorder did not close the file
# $problem is one of the next three messages.
error-import-torn = { $problem }; the recording ends before it
error-import-header-cut = chunk header cut after { $n } of 5 bytes
error-import-chunk-cut = chunk cut after { $n } of { $len } bytes
error-import-last-checksum = last chunk fails its checksum
error-import-checksum = chunk fails its checksum
error-import-chunk-too-long = chunk claims { $len } bytes, more than the { $limit } limit
# $reason is the JSON reader's own message (English).
error-import-metadata-skipped = metadata skipped: { $reason }
error-import-modality-short = modality chunk shorter than 9 bytes
error-import-unknown-modality = unknown modality code { $code }: segment unlabelled
error-import-marker-short = marker chunk shorter than 8 bytes
error-import-unknown-tag = unknown chunk tag { $tag } skipped
error-import-samples-short = samples chunk shorter than its 6-byte head
error-import-unknown-stream = samples of unknown stream { $code } skipped
# $kind is a stream's name in the file: emg, exo or tracker.
error-import-channel-count = { $kind } samples have { $found } channels, expected { $expected }
error-import-samples-size = { $kind } chunk of { $n_samples } samples has { $bytes } bytes
# $error says why the sample cannot join its stream.
error-import-sample-skipped = sample skipped: { $error }
# CSV files: $problem is what is wrong with the row.
error-import-row-skipped = { $problem }; row skipped
error-import-not-listed = { $count } more problems from here on are not listed
# $header is the header the file must have (time_s,start_s,…).
error-import-field-count = { $found } fields, expected { $expected } ({ $header })
# $counts is the previous message.
error-import-cut-short = the last line is cut short (no line end): { $counts }
# $column is a column's name in the file (time_s, modality…).
error-import-not-utf8 = { $column } is not UTF-8 text
error-import-field-not-utf8 = a field is not UTF-8 text
error-import-row-empty = the row is empty
error-import-empty = { $column } is empty
# $text is the field's text, in quotes.
error-import-not-finite = { $column } is { $text }, not a finite number
# helping, passive, opposing: the modalities' names as the file writes them.
error-import-modality = { $column } is { $text }, expected helping, passive or opposing
error-import-segment-backwards = the segment ends at { $end } s, not after its start at { $start } s
error-import-segment-overlap = the segment starts at { $start } s, before the previous one ends at { $previous } s
error-import-label-empty = the label is empty
error-import-marker-backwards = the marker at { $time } s goes back before the previous one at { $previous } s
# The long table (one value per row): $segment and $marker are the words "segment" and "marker" as the file writes them.
error-import-marker-value = marker rows leave value empty, found { $value }
error-import-long-stream = stream is { $name }, not emg, exo, tracker, { $segment } or { $marker }
# $channels lists the stream's channel names.
error-import-long-channel = channel is { $channel }, expected one of { $kind }'s: { $channels }
error-import-sample-lacks = { $kind } sample at { $time } s lacks { $channels }
# $problem says why the sample cannot be kept.
error-import-sample-dropped = { $problem }; sample skipped
# session.csv: $key and $value are quoted from the file; YYYY-MM-DD, "day N", left and right are how the file must write them.
error-import-key-twice = { $key } is given a second time
error-import-session-date = date is { $value }, expected YYYY-MM-DD (a date that exists) or "day N"
error-import-session-hand = hand is { $value }, expected left or right
error-import-session-key = unknown key { $key }; the keys are { $keys }
# XDF files: $type is the stream's type in quotes, $format its value type (float32, string…).
error-import-xdf-no-rule = no rule of the mapping matches type { $type }; skipped ({ $n_channels } channels of { $format })
error-import-xdf-untimed = { $count } samples have no timestamp; skipped
# $target is emg, exo, tracker or markers.
error-import-xdf-no-samples = has no samples; no { $target }
error-import-xdf-lacks-channel = sample at { $time } s lacks a channel
# $first is the first skipped sample's problem.
error-import-xdf-samples-skipped = { $n_skipped } of { $n_samples } samples skipped; the first: { $first }
error-import-xdf-markers-skipped = { $n_skipped } of { $n_samples } markers skipped: no finite time or no label
# $modality is helping, passive or opposing.
error-import-xdf-no-duration = the { $modality } segment at { $start } s has no duration; dropped
# (helping, passive, opposing, none): the names a modality marker may give.
error-import-xdf-no-modality = marker { $label } at { $time } s names no modality (helping, passive, opposing, none)
error-import-xdf-cut = the chunk here is cut short or its length is malformed; { $bytes } bytes ignored
error-import-xdf-clock-short = the clock offset chunk here is too short; ignored

## The trainer's evaluation (Calibrate, handscope evaluate): why a recording, a fold or a table is left out.
# $patient is a pseudonym.
error-eval-no-truth = no ground truth (a tracker stream and modality segments)
error-eval-nothing-to-cross-validate = { $patient } has no calibration sequences to cross-validate
# $count is 0 or 1; $modality is helping, passive or opposing.
error-eval-too-few-sequences = { $patient } has { $count } { $modality } calibration sequence: cross-validation needs at least 2 of each modality
error-eval-no-other-patient = no other patient to train on
error-eval-nothing-to-test = { $patient } has no calibration sequences to test on
error-eval-no-online-run = { $patient } has no online run
error-eval-nothing-to-train = { $patient } has no calibration sequences to train on
error-eval-training-failed = training failed: { $error }
error-eval-predicting = predicting { $name }: { $error }
error-eval-diverged = the model's estimates of { $name } are not finite numbers (the fit diverged)
# $target is y_o or y_c.
error-eval-no-score = no score for { $target }: { $error }
error-eval-no-later-day = { $patient } has no later-day sequences
error-eval-fold-failed = a cross-validation fold failed
# One fit: $kind is lstm, mlp, linear…; $used of $total frames.
train-fit-summary = { $kind } trained on { $used } of { $total } frames
# A model: $kind, its $seed, its $features (f, f_emg, f_exo), its frame $rate, and the patients' pseudonyms.
train-summary = { $kind } (seed { $seed }) on features { $features } at { $rate } Hz: { $n_recordings } recordings, { $n_frames } frames of patients { $patients }
