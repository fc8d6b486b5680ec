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
# $typed: what was typed, in quotes.
error-recording-date = { $typed } is not a date: give it as YYYY-MM-DD, or as "day N" where the study numbers its days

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
