# Handscope: review texts (en). docs/translating.md says how to edit this file.

## The Review page

review-heading = Review a recording
review-hint = Session logs you open here stay on this computer: nothing is uploaded.
# Above the chart: a summary that opens the list of what the reader skipped in the file shown.
# (English says "warnings" for one too.)
review-warnings = { $count } warnings while reading

## Where files come in (the drop zone)

# The drop zone's sentence is in pieces around two buttons and a button-like label:
# "<lead> [choose files] or [choose a folder] or [use the demo model]".
review-drop-lead = Drop session logs (.hsrec, .xdf, .csv, or a folder's per-stream CSV files) and a model (.onnx, with its .onnx.data file if it has one) here, or
review-drop-choose-files = choose files
review-drop-choose-folder = choose a folder
# Between the drop zone's buttons.
review-drop-or = or
review-drop-demo-model = use the demo model
review-drop-hint = Nothing is uploaded: the files stay in this browser.
# Closes the list of files that could not be read or run.
review-problems-dismiss = dismiss

## Problems with a file, each shown after the file's name

# The name given to a problem of the model worker itself (in place of a file's name).
review-problem-model-worker = model worker
# $error: why one file of a folder could not be read; $folder: the folder's name.
review-problem-rest-read-without = { $error }; the rest of { $folder } is read without it
# $files: the missing or unreadable files of a folder, comma-separated.
review-problem-no-stream = no stream could be read: { $files } missing or unreadable
# $warning: the first problem met while recovering an unfinished recording.
review-problem-recovered-in-part = recovered in part: { $warning }
# $error: why an unfinished recording could not be recovered.
review-problem-not-recovered = could not be recovered: { $error }
review-problem-unknown-kind = not a recording or model: expected .hsrec, .xdf, .csv or .onnx
review-problem-weights-alone = holds a model's weights: pick or drop it together with its .onnx file
review-problem-stored-unknown = a stored file of an unknown kind
review-problem-no-samples = the file holds no samples
# $count: how many problems the reader met; $first: the first of them. (English says
# "problem(s)" whatever the count.)
review-problem-read-in-part = read in part, { $count } problem(s), the first: { $first }

## A tracker's ground truth added to a recording ($name: the recording's file name)

review-truth-not-loaded = { $name } is no longer loaded
# $error: why the file could not be written.
review-truth-not-written = { $name } could not be written with its ground truth: { $error }
review-truth-not-read-back = { $name } could not be read back

## Files that cannot be read ($detail: the browser's own message, in its words)

# $folder: the drop zone's button "choose a folder" (review-drop-choose-folder).
review-file-unreadable = the browser could not read it ({ $detail }); a folder is opened with “{ $folder }”, or by dropping the files inside it
# A file bundled with the app (the demo model) could not be fetched; $path: its path.
review-file-fetch-failed = fetching { $path } failed: { $detail }
# $status: the HTTP status number the server answered.
review-file-fetch-refused = fetching { $path } failed: the server answered { $status }
review-file-not-kept = could not keep the recording: { $detail }

## Keeping files on this computer (IndexedDB, the browser's storage)

# Shown on the Review page when files cannot be kept; $error: one of the texts below.
review-storage-memory-only = { $error }: files are kept in memory only
# Why storage is unavailable when no other reason is known.
review-storage-not-open = not open
review-storage-unavailable = IndexedDB is unavailable: { $detail }
review-storage-not-opened = IndexedDB could not be opened: { $detail }
review-storage-full = IndexedDB is full (QuotaExceededError: { $detail })
review-storage-write-failed = writing to IndexedDB failed: { $detail }
# The reason in review-storage-write-failed when a file could not be prepared for storing.
review-storage-not-built = could not build the stored value
# The reason in review-storage-write-failed when the browser gave none.
review-storage-aborted = the transaction was aborted
review-storage-read-failed = reading the stored files failed: { $detail }

## The recordings list and the model in use

# $name: the model's file name; $summary: what the model says about itself.
review-model-loaded = Model: { $name } ({ $summary })
review-model-none = No model loaded: drop an .onnx file or use the demo model.
review-status-waiting = waiting for a model
# $percent: how much of the recording the model has estimated, a whole number.
review-status-estimating-percent = estimating { $percent } %
review-status-estimating = estimating
review-status-estimated = estimated
# In a recording's row, in place of the patient and the date when the file has none.
review-facts-no-patient = no patient given
review-facts-no-date = no date given
# Button opening the small form for a recording's patient and date.
review-facts-give = give patient and date
review-facts-change = change patient or date
review-facts-patient = patient (pseudonym)
review-facts-date = date
# The date field's hint. $pattern: how a date is written (date-pattern); $day: a study's day,
# "day N" (date-study-day).
review-facts-date-hint = { $pattern } or { $day }
review-facts-save = save
review-facts-cancel = cancel
# Label before the choice between degrees and radians (on Review and Progress).
review-angles-in = angles in

## The scores table and its guide

review-scores-whole = whole recording
# A segment of the recording: $start and $end in seconds, $modality its kind of movement.
review-scores-segment = { $start }–{ $end } s { $modality }
# Header of the column saying what each row's scores are computed over.
review-scores-over = scored over
review-scores-opening-r2 = hand opening: R²
# $unit: the angle unit's symbol (°, rad).
review-scores-opening-rmse = hand opening: typical error ({ $unit })
review-scores-compliance-r2 = compliance: R²
review-scores-compliance-rmse = compliance: typical error
review-guide-label = how to read these scores
review-guide-heading = How to read these scores
review-guide-r2 = R² says how much of the movement the estimate follows: 1 is perfect, 0 no better than always guessing the average, below 0 worse than that. It is not defined where the truth does not vary (a segment has one compliance label).
# $unit: the angle unit's name (degrees, radians); $closed: a quarter turn in that unit (90°).
review-guide-rmse = The typical error (RMSE) is the size of a usual miss in the target's unit: hand opening in { $unit } (0 open, { $closed } closed), compliance on its scale from −1 (opposing) to 1 (helping).
# The published paper's scores: cross-validated over its five users (cv-…), then online.
review-guide-reference = For reference, the paper's model on its five users: hand opening R² { $cv-opening-r2 }, typical error { $cv-opening-rmse }; compliance R² { $cv-compliance-r2 }, typical error { $cv-compliance-rmse } (each user's sessions, held out in turn). In an online run: { $online-opening-r2 }, { $online-opening-rmse }; { $online-compliance-r2 }, { $online-compliance-rmse }.

## The review chart's controls

review-chart-play = play
review-chart-pause = pause
review-chart-speed = speed
review-chart-zoom-in = zoom in
review-chart-zoom-out = zoom out
# Button: show the whole recording in the chart.
review-chart-whole = whole recording
review-chart-clock-title = the playhead on the recording's clock
# The chart's accessible name, with its keys.
review-chart-label = recording chart: arrows pan, + and − zoom, space plays
review-chart-as-text = the chart as text and a table
review-chart-hide-text = hide the chart as text
review-chart-text-label = the chart as text
# Header of the table's first column, the time on the recording's clock.
review-chart-time = time
