# Handscope: errors texts (de). docs/translating.md says how to edit this file.

## The exoskeleton's serial lines
# $line is the line as received, in quotes; $column a column number counting from 0.

error-exo-missing-column = die Zeile { $line } hat keine Spalte { $column }
error-exo-not-a-number = Spalte { $column } von { $line } ist keine Zahl
# $bytes: the line's length in bytes.
error-exo-garbled = eine Zeile von { $bytes } Byte, die keine Messwertzeile ist

## Features taken from a recording's frames
# $set is a feature set's name (e.g. emg-exo), $kind a stream's (emg, exo, tracker), $name a feature's.

error-features-missing-stream = der Merkmalssatz { $set } braucht den Datenstrom { $kind }, der in der Aufzeichnung fehlt
error-features-constant = das Merkmal { $name } ist über die Trainingsframes konstant ({ $value })
error-features-no-frames = kein Trainingsframe hat alle Merkmale von { $set }

## Scores (R², RMSE)

error-metrics-empty = keine Werte zu bewerten
error-metrics-length-mismatch = { $n_true } wahre Werte, aber { $n_pred } Vorhersagen
# $idx: the value's index; $value: NaN or inf.
error-metrics-true-not-finite = der wahre Wert { $idx } ist { $value }, keine endliche Zahl
# $which: "predicted" or another list's name.
error-metrics-not-finite = der Wert { $which } { $idx } ist { $value }, keine endliche Zahl
error-metrics-too-few = ein Konfidenzintervall braucht mindestens 2 Werte, erhalten: { $n }

## The Myo armband's Bluetooth packets
# $what is one of the packet names below.

error-myo-packet = ein Paket { $what } hat { $got } Byte, erwartet: { $expected }
error-myo-packet-firmware = Firmware-Version
error-myo-packet-battery = Akkustand
error-myo-packet-battery-range = Akkustand (0 bis 100)
error-myo-packet-filtered-emg = gefiltertes EMG
error-myo-packet-raw-emg = Roh-EMG

## A recording's patient and date, as given

error-recording-no-patient = Geben Sie das Pseudonym des Patienten an
# $typed: what was typed, in quotes; $pattern: how a date is typed in this language (date-pattern).
error-recording-date = { $typed } ist kein Datum: Geben Sie es als { $pattern } an, oder als „Tag N“, wenn die Studie ihre Tage nummeriert

## Samples joining a stream
# $kind: the stream's name (emg, exo, tracker); $time and $previous: seconds.

error-stream-channel-count = der Messwert von { $kind } hat { $found } Kanäle, erwartet: { $expected }
error-stream-backwards = der Zeitstempel { $time } s von { $kind } liegt vor dem vorherigen ({ $previous } s)
# $field: "time" or a channel's name.
error-stream-not-finite = der Messwert von { $kind } bei { $time } s hat einen nicht endlichen Wert in { $field }

## The hand tracker's file (ground truth)

# $reason: the CSV reader's message (English).
error-tracker-csv = die Tracker-Datei konnte nicht als CSV gelesen werden: { $reason }
error-tracker-no-time = die Tracker-Datei hat keine Spalte `time_s` (docs/tracker.md listet die Spalten auf)
# $missing: a column's name.
error-tracker-no-opening = die Tracker-Datei hat weder eine Spalte `opening_rad` noch die Drehung jedes Fingergelenks (`{ $missing }` fehlt; docs/tracker.md listet die Spalten auf)
error-tracker-no-rows = die Tracker-Datei hat keine Zeile mit einer Zeit und einem Öffnungsgrad ({ $rows } Zeilen übersprungen)
error-tracker-no-exo = die Aufzeichnung hat keinen Exoskelett-Datenstrom, an dem der Tracker ausgerichtet werden könnte
# $tracker_secs, $exo_secs: durations in whole seconds.
error-tracker-no-overlap = die Tracker-Datei ({ $tracker_secs } s) überlappt den Exoskelett-Datenstrom der Aufzeichnung ({ $exo_secs } s) nicht genug, um beide auszurichten, auch nicht mit gemeinsamem Anfang

## Importing CSV files
# $expected: the header the file must have, in quotes; $column, $found: column names, in quotes.

error-csv-empty = die CSV-Datei ist leer, erwartet wurde die Kopfzeile { $expected }
error-csv-missing-column = der Kopfzeile fehlt die Spalte { $column }; sie muss { $expected } lauten
# $position: the column's position, counting from 1.
error-csv-wrong-column = Spalte { $position } der Kopfzeile ist { $found }, nicht { $column }; die Kopfzeile muss { $expected } lauten
error-csv-extra-column = die Kopfzeile hat eine zusätzliche Spalte { $found }; sie muss { $expected } lauten
error-csv-too-many-rows = die CSV-Datei hat mehr als { $max_rows } Zeilen, das Höchste, was ein Import liest
# $what: one of the five texts below; $n_warnings: how many rows were skipped.
error-csv-no-valid-rows = keine gültigen Daten ({ $what }) in der CSV-Datei ({ $n_warnings } Probleme)
# $first: where the first problem was and what it was ("line 3: …", in English).
error-csv-no-valid-rows-first = keine gültigen Daten ({ $what }) in der CSV-Datei ({ $n_warnings } Probleme); das erste bei { $first }
error-csv-what-emg = EMG-Messwerte
error-csv-what-exo = Exo-Messwerte
error-csv-what-tracker = Tracker-Messwerte
error-csv-what-segments = Segmente
error-csv-what-markers = Marker
error-csv-read = die CSV-Datei kann in Zeile { $line } nicht gelesen werden
# A folder of per-stream CSV files: $file is a file's name (emg.csv), $error why it could not be read.
error-csv-dir-file = { $file }: { $error }
error-csv-dir-reading = beim Lesen von { $file }: { $error }
error-csv-dir-no-stream = kein emg.csv, exo.csv oder tracker.csv im Ordner

## Reading a recording by its file's name

# $why: one of the two texts below.
error-read-unknown-format = keine Aufzeichnung: { $why }; erwartet: .hsrec, .xdf, .csv oder ein Ordner mit CSV-Dateien je Datenstrom
error-read-extension = die Endung ist .{ $extension }
error-read-no-extension = der Name hat keine Endung
# $error: the system's message (English).
error-read-io = beim Lesen der Datei: { $error }

## Handscope's own recording files (.hsrec)

# $found, $expected: bytes in hexadecimal, as a list.
error-native-not-a-recording = keine Handscope-Aufzeichnung: die ersten Bytes sind { $found }, erwartet: { $expected }
error-native-version = Aufzeichnungsformat Version { $found }, diese Version von Handscope liest Version { $version }
# $offset: a byte's position in the file; $problem: what is wrong (English).
error-native-corrupt = Byte { $offset }: { $problem }
error-native-too-large = Byte { $offset }: mehr als { $max_samples } Messwerte, die Grenze für eine Aufzeichnung

## Importing XDF files
# $stream, $first, $second: XDF streams' labels, in quotes; $target, $kind: a stream's name (emg, exo, tracker, markers).

error-xdf-not-xdf = keine XDF-Datei: sie beginnt nicht mit „XDF:“
# $reason: the XDF library's message (English).
error-xdf-parse = die XDF-Datei kann nicht gelesen werden: { $reason }
error-xdf-channel-count = der XDF-Datenstrom { $stream } hat { $found } Kanäle, erwartet: { $expected } für { $target }
error-xdf-rule-channel-count = die Zuordnung listet { $found } Kanäle des XDF-Datenstroms { $stream } auf, { $target } nimmt { $expected }
error-xdf-channel-index = die Zuordnung nimmt Kanal { $channel } des XDF-Datenstroms { $stream }, der { $n_channels } hat
error-xdf-not-numeric = der XDF-Datenstrom { $stream } enthält Zeichenketten, { $kind } braucht Zahlen
error-xdf-ambiguous = die XDF-Datenströme { $first } und { $second } werden beide { $kind } zugeordnet; die Zuordnung muss einen wählen
error-xdf-nothing-mapped = keiner der { $n_streams } XDF-Datenströme passt zur Zuordnung

## The page and its model worker

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-protocol-unreadable = die Nachricht des Modell-Workers konnte nicht gelesen werden ({ $reason }); laden Sie die Seite neu

## Loading and running a model file (ONNX)

error-model-too-large = die Modelldatei hat { $n_bytes } Byte, mehr als die { $max_bytes }, die ein Handzustandsmodell haben darf
# $reason: the decoder's message (English).
error-model-not-onnx = kein ONNX-Modell (oder ein abgeschnittenes): { $reason }
# $op_types: a list of ONNX operator names.
error-model-unsupported = das Modell verwendet Operatoren, die diese Laufzeit nicht unterstützt: { $op_types }
# $problem: what is wrong with the model's graph (English, technical).
error-model-layout = kein Handzustandsmodell: { $problem }
error-model-width-mismatch = die Eingabe des Modells hat die Breite { $model_width }, aber seine Merkmalsliste nennt { $n_features } Merkmale
error-model-frame-width = Frame { $frame_idx } hat { $found } Merkmale, das Modell nimmt { $expected }
# $feature: a feature's name, in quotes; $value: NaN or inf.
error-model-non-finite-input = Frame { $frame_idx }: das Merkmal { $feature } ist { $value }, keine endliche Zahl
error-model-stateless = das Modell hat keine Zustandseingänge und kann daher nicht Frame für Frame laufen: Führen Sie es über die ganze Aufzeichnung aus
# $files: one or more of error-model-missing-file, joined by error-list-and.
error-model-missing-weights = das Modell hält seine Gewichte in einer eigenen Datei: { $files } wurde nicht mitgegeben. Legen Sie sie neben das Modell (die Kommandozeile liest sie aus dem Ordner des Modells; auf der Seite beide Dateien zusammen wählen oder ablegen), oder exportieren Sie mit torch.onnx.export(..., external_data=False), damit die Gewichte in der .onnx-Datei bleiben
# $name: the file's name, in quotes; $n_tensors: how many of the model's tensors it holds.
error-model-missing-file = { $name } (mit { $n_tensors } seiner Tensoren)
# Joins the last two of a list ("a" and "b"): missing files, streams.
error-list-and = und
# $reason: tract's message (English); $advice: one of the two texts below. Code stays as it is.
error-model-traced-length = das Modell wurde für genau { $frames } Frame(s) exportiert (der Dynamo-Exporter von PyTorch verfolgt nn.LSTM bei der Länge der Beispieleingabe), und sein Graph legt diese Länge dort fest, wo er keine andere ausführen kann ({ $reason }). { $advice }
error-model-traced-advice-one-frame = Exportieren Sie es erneut mit einer Beispieleingabe aus mehreren Frames (etwa 60) oder mit torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
error-model-traced-advice = Exportieren Sie es mit torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
# $reason: tract's panic message (English).
error-model-damaged = die Laufzeit konnte diese Modelldatei nicht lesen (sie ist wahrscheinlich beschädigt): { $reason }

## What is wrong with a model's graph (after "not a hand-state model:")
# $name, $output: an input's, output's or tensor's name in the file, in quotes; $shape, $output_shape: shapes as [?, ?, 10].

error-graph-no-inputs = der Graph hat keine Eingänge
error-graph-data-input = der Eingang { $name } sollte [batch, frames, features] mit fester Merkmalsanzahl sein, gefunden: { $shape }
error-graph-no-outputs = der Graph hat keine Ausgänge
error-graph-output = der Ausgang { $name } sollte [batch, frames, 2] (Öffnung, Compliance) sein, gefunden: { $shape }
error-graph-state-outputs = { $n_inputs } Zustandseingänge, aber { $n_outputs } Zustandsausgänge: jeder Zustandseingang braucht seinen aktualisierten Ausgang
error-graph-state-shape = der Zustandseingang { $name } hat keine feste Form
error-graph-state-mismatch = der Zustandseingang { $name } ist { $shape }, aber sein Ausgang { $output } ist { $output_shape }
error-graph-dangling-output = der Graph-Ausgang { $name } wird von keinem Knoten, Eingang oder Initialisierer erzeugt
# $n: the dimension declared; $max: the most a hand-state model declares.
error-graph-large-dimension = { $name } deklariert eine Dimension von { $n }, mehr als jedes Handzustandsmodell (höchstens { $max })
# $dims: a list of dimensions; $max_bytes: the largest model file, in bytes.
error-graph-large-tensor = der Tensor { $name } deklariert die Dimensionen { $dims }, mehr Werte, als eine Modelldatei von höchstens { $max_bytes } Byte enthält
# $names: a list of names.
error-graph-undefined = der Graph verwendet Werte, die nichts definiert: { $names }
error-graph-state-values = { $given } Zustandswerte gegeben, das Modell hat { $expected } Zustandseingänge
error-graph-returned = das Modell gab { $n_values } Werte für { $n_frames } Frames zurück, erwartet: { $expected }

## A model file's metadata
# $key: a metadata key (handscope.features…), in quotes; $found: the value found, in quotes.

error-metadata-missing-key = den Metadaten des Modells fehlt der Schlüssel { $key }
# $expected: one of the three texts below.
error-metadata-bad-value = Metadaten des Modells { $key }: { $found } ist nicht { $expected }
error-metadata-expected-rate = eine positive Anzahl Hertz
error-metadata-expected-stream-rates = Paare Datenstrom=Hertz wie emg=50,exo=20
error-metadata-expected-numbers = eine kommagetrennte Liste endlicher Zahlen (std > 0)
error-metadata-length-mismatch = die Metadaten des Modells listen { $n_features } Merkmale, aber { $n_values } Werte in { $key }

## Writing a trained model as ONNX
# $layer: a layer as the graph names it (English: "dense layer 1", "the head"); $tensor, $size: a tensor's or size's name in code.

error-export-weight-length = { $layer }: { $tensor } hat { $found } Werte, aber seine Form { $shape } braucht { $expected }
error-export-non-finite-weight = { $layer }: { $tensor }[{ $idx }] ist { $value }, keine endliche Zahl
error-export-zero-size = { $layer }: { $size } ist 0
# $architecture: MLP or LSTM.
error-export-no-layers = das { $architecture } hat keine Schichten
error-export-feature-count = die Metadaten nennen { $n_features } Merkmale, aber { $layer } nimmt { $n_in } Eingaben
error-export-layer-input = { $layer } nimmt { $n_in } Eingaben, aber { $previous } gibt { $n_previous } Werte je Frame zurück
error-export-output-count = { $layer } gibt { $n_out } Werte je Frame zurück, aber ein Handzustandsmodell gibt 2 zurück (Öffnung, Compliance)
error-export-no-features = die Metadaten nennen keine Merkmale
# $targets: a list of names.
error-export-target-count = die Metadaten nennen die Zielgrößen { $targets }, aber ein Handzustandsmodell gibt 2 zurück (Öffnung, Compliance)
error-export-bad-name = Metadaten des Modells { $key }: der Name { $name } ist leer, enthält ein Komma oder hat Leerzeichen am Rand

## Running a model over a recording
# $feature: a feature's name, in quotes; $kind: a stream's name (emg, exo, tracker).

# $expected: the model's features; $channels: every stream's channels, as "emg_1, … (emg); …".
error-estimate-unknown-feature = das Merkmal { $feature } des Modells ist kein Kanal eines Datenstroms: das Modell erwartet { $expected }, und Aufzeichnungen haben { $channels }
# $has: one of the three texts below.
error-estimate-missing-stream = das Merkmal { $feature } des Modells stammt aus dem Datenstrom { $kind }, der in der Aufzeichnung fehlt (sie hat { $has })
error-estimate-has-no-stream = keinen Datenstrom
error-estimate-has-one-stream = nur den Datenstrom { $stream }
# $streams: streams' names joined by error-list-and ("exo and tracker").
error-estimate-has-streams = die Datenströme { $streams }
# $model_hz, $recording_hz: rates with one decimal.
error-estimate-stream-rate = das Modell wurde am Datenstrom { $kind } mit { $model_hz } Hz trainiert, aber der dieser Aufzeichnung kommt mit { $recording_hz } Hz, sodass seine Messwerte nicht bedeuten würden, was das Modell gelernt hat: Tasten Sie den Datenstrom auf { $model_hz } Hz um, oder kalibrieren Sie ein Modell an solchen Aufzeichnungen
error-estimate-not-live = das Merkmal { $feature } des Modells stammt aus dem Datenstrom { $kind }, der nicht live vorliegt
error-estimate-no-frames = keine Frames: die Datenströme der Aufzeichnung überlappen sich nicht

## Training a model

error-train-empty = keine Trainingsframes
# $target: 0 (opening) or 1 (compliance); $value: NaN or inf.
error-train-not-finite = Zielgröße { $target } des Trainingsframes { $frame_idx } ist { $value }, keine endliche Zahl
# $column: the feature's or target's index; $value: inf or -inf.
error-train-infinite-feature = Merkmal { $column } von Frame { $frame_idx } ist { $value }
error-train-infinite-target = Zielgröße { $column } von Frame { $frame_idx } ist { $value }
# $what: what the value is (English, from the code).
error-train-infinite = { $what } { $column } von Frame { $frame_idx } ist { $value }
error-train-shape = { $n_values } Merkmalswerte mit { $n_features } Merkmalen je Frame ergeben nicht { $n_targets } Frames
error-train-feature-width = Sequenz { $sequence_idx } hat { $found } Merkmale je Frame, erwartet: { $expected }
# $model: error-train-linear-regression or a model's name (MLP, SVR, LSTM).
error-train-too-few-frames = { $model } braucht mindestens { $needed } gelabelte Frames, erhalten: { $found }
error-train-linear-regression = die lineare Regression
error-train-collinear = Merkmal { $feature_idx } ist über die Trainingsframes konstant oder kollinear
# $message: the SVR library's message (English).
error-train-svr = die SVR für Zielgröße { $target } ist fehlgeschlagen: { $message }
error-onnx-svr = SVR-Modelle können nicht nach ONNX exportiert werden: Verwenden Sie lstm, mlp, linear oder dummy

## Choosing what to train on
# $patient: a pseudonym, in quotes; $available: the recordings' pseudonyms, in quotes; $name: a recording's name.

error-pipeline-no-recordings = keine Aufzeichnungen zum Trainieren
error-pipeline-unknown-patient = keine Aufzeichnung von Patient { $patient }: die Aufzeichnungen sind von { $available }
error-pipeline-no-ground-truth = keine der { $n_selected } gewählten Aufzeichnungen hat eine Referenz (einen Tracker-Datenstrom und Modalitätssegmente)
error-pipeline-no-frames = keine Frames: die Datenströme überlappen sich in { $name } nicht
# $error: why (error-features-…).
error-pipeline-features = { $error } in { $name }
error-pipeline-normaliser = beim Normalisieren der Trainingsmerkmale: { $error }

## The model worker (loads a model file and runs it, off the page)

error-worker-files-not-whole = die Dateien des Modells sind nicht vollständig angekommen; laden Sie sie erneut
error-worker-no-model = kein Modell geladen
error-worker-not-live = dieses Modell läuft nur über ganze Aufzeichnungen, nicht live
error-worker-no-live-run = kein Live-Lauf: Starten Sie zuerst einen
# A folder of CSV files lacks a stream the model needs. $error: error-estimate-missing-stream; $folder: the folder's name ending in "/"; $file: emg.csv, exo.csv or tracker.csv.
error-worker-folder-lacks-file = { $error }: { $folder } hat kein { $file }
# Not errors: the one line that describes a loaded model, on the Live and Review pages. $count: how many features; $features: their names; $rate: frames per second.
error-worker-summary-streaming = { $count } Merkmale ({ $features }), { $rate } Hz, Frame für Frame
error-worker-summary-batch = { $count } Merkmale ({ $features }), { $rate } Hz, nur ganze Aufzeichnungen

## The calibration worker (trains a patient's model, on the Calibrate page)

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-calibration-unreadable = die Anfrage der Seite konnte nicht gelesen werden ({ $reason }); laden Sie die Seite neu
# $model: the model's name in code, in quotes.
error-calibration-model = { $model } kann hier nicht kalibriert werden: Wählen Sie lstm, mlp oder linear
# Not errors: the labels of the fits in the progress list. $fold counts from 1 to $n_folds.
error-calibration-fold = Durchgang { $fold } von { $n_folds }
error-calibration-final-model = endgültiges Modell
error-calibration-no-recordings = keine Aufzeichnungen: Wählen Sie die Kalibrierungsaufzeichnungen des Patienten
# $patient: a pseudonym, in quotes. Why each recording was left out follows, in English.
error-calibration-no-patient = keine Aufzeichnung von { $patient } hat eine Referenz zum Kalibrieren
# $patient: a pseudonym; $missing: modalities' names (helping, passive, opposing) joined by error-calibration-or.
error-calibration-missing-modality = die Kalibrierung von { $patient } hat keine Sequenz „{ $missing }“: sie braucht Sequenzen, in denen die Hand hilft, passive und solche, in denen sie sich widersetzt (die Studie: je 3)
error-calibration-or = oder
# $name: a recording's name; $share, $needed: whole percentages.
error-calibration-little-truth = { $name } hat nur für { $share } % seiner Frames eine Referenz vom Hand-Tracker (mindestens { $needed } % nötig): Importieren Sie die Datei des Trackers oder lassen Sie die Aufzeichnung weg
# $error: why (error-…).
error-calibration-onnx = das Modell konnte nicht als ONNX geschrieben werden: { $error }
error-calibration-final-not-trained = das endgültige Modell konnte nicht trainiert werden: { $error }
error-calibration-final-cannot-run = das endgültige Modell kann nicht auf { $name } laufen: { $error }
error-calibration-diverged = die Anpassung des endgültigen Modells ist divergiert (seine Schätzungen sind keine Zahlen): Versuchen Sie es mit einem anderen Seed erneut
# $why: the evaluation's reasons (English), joined by "; ".
error-calibration-not-scored = die Durchgänge konnten nicht bewertet werden: { $why }

## The page's side of the model worker

# $reason: the browser's message (English or the browser's language).
error-page-worker-refused = der Modell-Worker ist nicht gestartet: { $reason }
# $attempts: how many workers were started.
error-page-worker-never-started = der Modell-Worker ist nicht gestartet: { $attempts } Worker nacheinander haben worker.js nie geladen; laden Sie die Seite neu
# $reason: the runtime's message when it stopped (English).
error-page-worker-crashed = die Modelllaufzeit ist bei dieser Datei stehen geblieben, die wahrscheinlich beschädigt ist ({ $reason }); sie wurde mit dem vorherigen Modell neu gestartet
error-page-worker-restarted = der Modell-Worker ist stehen geblieben und wurde neu gestartet: Laden Sie die Datei erneut
# $reason: the browser's message.
error-page-worker-unreachable = der Modell-Worker ist nicht erreichbar: { $reason }

## What an importer skipped in a file, or why a file cannot be read on (after "byte 120: " and the like)
# Where in the file: a text line, a byte offset, a stream by its quoted name.
error-import-line = Zeile { $line }
error-import-byte = Byte { $offset }
error-import-stream = Datenstrom { $stream }
# A warning: where ("line 3"), then what was wrong and what was done about it.
error-import-warning = { $location }: { $message }
# A problem in one file of a directory; $file is the file's name (emg.csv).
error-import-in-file = { $message } (in { $file })
# Handscope's own recordings (.hsrec): the file is a header and "chunks" of data.
error-import-no-end = kein Endblock: das Aufnahmeprogramm hat die Datei nicht geschlossen
# $problem is one of the next three messages.
error-import-torn = { $problem }; die Aufzeichnung endet davor
error-import-header-cut = Blockkopf nach { $n } von 5 Bytes abgeschnitten
error-import-chunk-cut = Block nach { $n } von { $len } Bytes abgeschnitten
error-import-last-checksum = der letzte Block besteht die Prüfsumme nicht
error-import-checksum = der Block besteht die Prüfsumme nicht
error-import-chunk-too-long = der Block gibt { $len } Bytes an, mehr als die Grenze von { $limit }
# $reason is the JSON reader's own message (English).
error-import-metadata-skipped = Metadaten übersprungen: { $reason }
error-import-modality-short = Modalitätsblock kürzer als 9 Bytes
error-import-unknown-modality = unbekannter Modalitätscode { $code }: Segment ohne Vorgabe
error-import-marker-short = Markerblock kürzer als 8 Bytes
error-import-unknown-tag = unbekannter Blocktyp { $tag } übersprungen
error-import-samples-short = Messwertblock kürzer als sein 6-Byte-Kopf
error-import-unknown-stream = Messwerte des unbekannten Datenstroms { $code } übersprungen
# $kind is a stream's name in the file: emg, exo or tracker.
error-import-channel-count = { $kind }-Messwerte haben { $found } Kanäle, erwartet: { $expected }
error-import-samples-size = { $kind }-Block mit { $n_samples } Messwerten hat { $bytes } Bytes
# $error says why the sample cannot join its stream.
error-import-sample-skipped = Messwert übersprungen: { $error }
# CSV files: $problem is what is wrong with the row.
error-import-row-skipped = { $problem }; Zeile übersprungen
error-import-not-listed = { $count } weitere Probleme ab hier sind nicht aufgeführt
# $header is the header the file must have (time_s,start_s,…).
error-import-field-count = { $found } Felder, erwartet: { $expected } ({ $header })
# $counts is the previous message.
error-import-cut-short = die letzte Zeile ist abgeschnitten (kein Zeilenende): { $counts }
# $column is a column's name in the file (time_s, modality…).
error-import-not-utf8 = { $column } ist kein UTF-8-Text
error-import-field-not-utf8 = ein Feld ist kein UTF-8-Text
error-import-row-empty = die Zeile ist leer
error-import-empty = { $column } ist leer
# $text is the field's text, in quotes.
error-import-not-finite = { $column } ist { $text }, keine endliche Zahl
# helping, passive, opposing: the modalities' names as the file writes them.
error-import-modality = { $column } ist { $text }, erwartet: helping, passive oder opposing
error-import-segment-backwards = das Segment endet bei { $end } s, nicht nach seinem Beginn bei { $start } s
error-import-segment-overlap = das Segment beginnt bei { $start } s, bevor das vorige bei { $previous } s endet
error-import-label-empty = die Beschriftung ist leer
error-import-marker-backwards = der Marker bei { $time } s liegt vor dem vorigen bei { $previous } s
# The long table (one value per row): $segment and $marker are the words "segment" and "marker" as the file writes them.
error-import-marker-value = Marker-Zeilen lassen value leer, gefunden: { $value }
error-import-long-stream = stream ist { $name }, nicht emg, exo, tracker, { $segment } oder { $marker }
# $channels lists the stream's channel names.
error-import-long-channel = channel ist { $channel }, erwartet einer der Kanäle von { $kind }: { $channels }
error-import-sample-lacks = dem { $kind }-Messwert bei { $time } s fehlt { $channels }
# $problem says why the sample cannot be kept.
error-import-sample-dropped = { $problem }; Messwert übersprungen
# session.csv: $key and $value are quoted from the file; YYYY-MM-DD, "day N", left and right are how the file must write them.
error-import-key-twice = { $key } ist ein zweites Mal angegeben
error-import-session-date = date ist { $value }, erwartet: YYYY-MM-DD (ein existierendes Datum) oder "day N"
error-import-session-hand = hand ist { $value }, erwartet: left oder right
error-import-session-key = unbekannter Schlüssel { $key }; die Schlüssel sind { $keys }
# XDF files: $type is the stream's type in quotes, $format its value type (float32, string…).
error-import-xdf-no-rule = keine Regel der Zuordnung passt auf den Typ { $type }; übersprungen ({ $n_channels } Kanäle vom Typ { $format })
error-import-xdf-untimed = { $count } Messwerte haben keinen Zeitstempel; übersprungen
# $target is emg, exo, tracker or markers.
error-import-xdf-no-samples = hat keine Messwerte; keine Daten für { $target }
error-import-xdf-lacks-channel = dem Messwert bei { $time } s fehlt ein Kanal
# $first is the first skipped sample's problem.
error-import-xdf-samples-skipped = { $n_skipped } von { $n_samples } Messwerten übersprungen; der erste: { $first }
error-import-xdf-markers-skipped = { $n_skipped } von { $n_samples } Markern übersprungen: keine endliche Zeit oder keine Beschriftung
# $modality is helping, passive or opposing.
error-import-xdf-no-duration = das Segment { $modality } bei { $start } s hat keine Dauer; verworfen
# (helping, passive, opposing, none): the names a modality marker may give.
error-import-xdf-no-modality = der Marker { $label } bei { $time } s nennt keine Modalität (helping, passive, opposing, none)
error-import-xdf-cut = der Block hier ist abgeschnitten oder seine Länge ist fehlerhaft; { $bytes } Bytes ignoriert
error-import-xdf-clock-short = der Block mit dem Uhrenabgleich hier ist zu kurz; ignoriert

## The trainer's evaluation (Calibrate, handscope evaluate): why a recording, a fold or a table is left out.
# $patient is a pseudonym.
error-eval-no-truth = keine Referenz (ein Tracker-Datenstrom und Modalitätssegmente)
error-eval-nothing-to-cross-validate = { $patient } hat keine Kalibrierungssequenzen für die Kreuzvalidierung
# $count is 0 or 1; $modality is helping, passive or opposing.
error-eval-too-few-sequences = { $patient } hat { $count } Kalibrierungssequenz { $modality }: die Kreuzvalidierung braucht mindestens 2 je Modalität
error-eval-no-other-patient = kein anderer Patient zum Trainieren
error-eval-nothing-to-test = { $patient } hat keine Kalibrierungssequenzen zum Testen
error-eval-no-online-run = { $patient } hat keine Online-Sitzung
error-eval-nothing-to-train = { $patient } hat keine Kalibrierungssequenzen zum Trainieren
error-eval-training-failed = Training fehlgeschlagen: { $error }
error-eval-predicting = Schätzung von { $name }: { $error }
error-eval-diverged = die Schätzungen des Modells für { $name } sind keine endlichen Zahlen (die Anpassung ist divergiert)
# $target is y_o or y_c.
error-eval-no-score = kein Wert für { $target }: { $error }
error-eval-no-later-day = { $patient } hat keine Sequenzen eines späteren Tages
error-eval-fold-failed = ein Durchgang der Kreuzvalidierung ist fehlgeschlagen
# One fit: $kind is lstm, mlp, linear…; $used of $total frames.
train-fit-summary = { $kind } trainiert mit { $used } von { $total } Frames
# A model: $kind, its $seed, its $features (f, f_emg, f_exo), its frame $rate, and the patients' pseudonyms.
train-summary = { $kind } (Startwert { $seed }) mit den Merkmalen { $features } bei { $rate } Hz: { $n_recordings } Aufnahmen, { $n_frames } Frames der Patienten { $patients }
