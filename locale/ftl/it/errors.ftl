# Handscope: errors texts (it). docs/translating.md says how to edit this file.

## The exoskeleton's serial lines
# $line is the line as received, in quotes; $column a column number counting from 0.

error-exo-missing-column = la riga { $line } non ha la colonna { $column }
error-exo-not-a-number = la colonna { $column } di { $line } non è un numero
# $bytes: the line's length in bytes.
error-exo-garbled = una riga di { $bytes } byte che non è una riga di campione

## Features taken from a recording's frames
# $set is a feature set's name (e.g. emg-exo), $kind a stream's (emg, exo, tracker), $name a feature's.

error-features-missing-stream = l'insieme di feature { $set } richiede il flusso { $kind }, che manca nella registrazione
error-features-constant = la feature { $name } è costante ({ $value }) su tutti i frame di addestramento
error-features-no-frames = nessun frame di addestramento ha tutte le feature di { $set }

## Scores (R², RMSE)

error-metrics-empty = nessun valore da valutare
error-metrics-length-mismatch = { $n_true } valori veri ma { $n_pred } previsioni
# $idx: the value's index; $value: NaN or inf.
error-metrics-true-not-finite = il valore vero { $idx } è { $value }, non un numero finito
# $which: "predicted" or another list's name.
error-metrics-not-finite = il valore { $which } { $idx } è { $value }, non un numero finito
error-metrics-too-few = un intervallo di confidenza richiede almeno 2 valori, ricevuti { $n }

## The Myo armband's Bluetooth packets
# $what is one of the packet names below.

error-myo-packet = un pacchetto { $what } ha { $got } byte, attesi { $expected }
error-myo-packet-firmware = versione del firmware
error-myo-packet-battery = livello della batteria
error-myo-packet-battery-range = livello della batteria (da 0 a 100)
error-myo-packet-filtered-emg = EMG filtrato
error-myo-packet-raw-emg = EMG grezzo

## A recording's patient and date, as given

error-recording-no-patient = indica lo pseudonimo del paziente
# $typed: what was typed, in quotes; $pattern: how a date is typed in this language (date-pattern).
error-recording-date = { $typed } non è una data: scrivila come { $pattern }, oppure come "giorno N" se lo studio numera i suoi giorni

## Samples joining a stream
# $kind: the stream's name (emg, exo, tracker); $time and $previous: seconds.

error-stream-channel-count = il campione { $kind } ha { $found } canali, attesi { $expected }
error-stream-backwards = l'istante { $time } s di { $kind } torna indietro rispetto al precedente { $previous } s
# $field: "time" or a channel's name.
error-stream-not-finite = il campione { $kind } a { $time } s ha un valore non finito in { $field }

## The hand tracker's file (ground truth)

# $reason: the CSV reader's message (English).
error-tracker-csv = il file del tracker non si può leggere come CSV: { $reason }
error-tracker-no-time = il file del tracker non ha la colonna `time_s` (docs/tracker.md elenca le colonne)
# $missing: a column's name.
error-tracker-no-opening = il file del tracker non ha né una colonna `opening_rad` né la rotazione di ogni articolazione delle dita (manca `{ $missing }`; docs/tracker.md elenca le colonne)
error-tracker-no-rows = il file del tracker non ha alcuna riga con un istante e un grado di apertura ({ $rows } righe saltate)
error-tracker-no-exo = la registrazione non ha un flusso dell'esoscheletro con cui allineare il tracker
# $tracker_secs, $exo_secs: durations in whole seconds.
error-tracker-no-overlap = il file del tracker ({ $tracker_secs } s) non si sovrappone abbastanza al flusso dell'esoscheletro della registrazione ({ $exo_secs } s) per allinearli, nemmeno facendo coincidere gli inizi

## Importing CSV files
# $expected: the header the file must have, in quotes; $column, $found: column names, in quotes.

error-csv-empty = il file CSV è vuoto, era attesa l'intestazione { $expected }
error-csv-missing-column = all'intestazione manca la colonna { $column }; deve essere { $expected }
# $position: the column's position, counting from 1.
error-csv-wrong-column = la colonna { $position } dell'intestazione è { $found }, non { $column }; l'intestazione deve essere { $expected }
error-csv-extra-column = l'intestazione ha una colonna in più, { $found }; deve essere { $expected }
error-csv-too-many-rows = il file CSV ha più di { $max_rows } righe, il massimo che un'importazione legge
# $what: one of the five texts below; $n_warnings: how many rows were skipped.
error-csv-no-valid-rows = nessun dato valido ({ $what }) nel file CSV ({ $n_warnings } problemi)
# $first: where the first problem was and what it was ("line 3: …", in English).
error-csv-no-valid-rows-first = nessun dato valido ({ $what }) nel file CSV ({ $n_warnings } problemi); il primo a { $first }
error-csv-what-emg = campioni emg
error-csv-what-exo = campioni exo
error-csv-what-tracker = campioni del tracker
error-csv-what-segments = segmenti
error-csv-what-markers = marcatori
error-csv-read = impossibile leggere il file CSV alla riga { $line }
# A folder of per-stream CSV files: $file is a file's name (emg.csv), $error why it could not be read.
error-csv-dir-file = { $file }: { $error }
error-csv-dir-reading = lettura di { $file }: { $error }
error-csv-dir-no-stream = nella cartella non ci sono emg.csv, exo.csv né tracker.csv

## Reading a recording by its file's name

# $why: one of the two texts below.
error-read-unknown-format = non è una registrazione: { $why }, attesi .hsrec, .xdf, .csv o una cartella di file CSV per flusso
error-read-extension = l'estensione è .{ $extension }
error-read-no-extension = il nome non ha estensione
# $error: the system's message (English).
error-read-io = lettura del file: { $error }

## Handscope's own recording files (.hsrec)

# $found, $expected: bytes in hexadecimal, as a list.
error-native-not-a-recording = non è una registrazione di Handscope: i primi byte sono { $found }, attesi { $expected }
error-native-version = versione { $found } del formato di registrazione, questa versione di Handscope legge la versione { $version }
# $offset: a byte's position in the file; $problem: what is wrong (English).
error-native-corrupt = byte { $offset }: { $problem }
error-native-too-large = byte { $offset }: più di { $max_samples } campioni, il limite per una registrazione

## Importing XDF files
# $stream, $first, $second: XDF streams' labels, in quotes; $target, $kind: a stream's name (emg, exo, tracker, markers).

error-xdf-not-xdf = non è un file XDF: non inizia con "XDF:"
# $reason: the XDF library's message (English).
error-xdf-parse = impossibile analizzare il file XDF: { $reason }
error-xdf-channel-count = il flusso XDF { $stream } ha { $found } canali, attesi { $expected } per { $target }
error-xdf-rule-channel-count = la mappatura elenca { $found } canali del flusso XDF { $stream }, { $target } ne prende { $expected }
error-xdf-channel-index = la mappatura prende il canale { $channel } del flusso XDF { $stream }, che ne ha { $n_channels }
error-xdf-not-numeric = il flusso XDF { $stream } contiene stringhe, { $kind } richiede numeri
error-xdf-ambiguous = i flussi XDF { $first } e { $second } corrispondono entrambi a { $kind }; la mappatura deve sceglierne uno
error-xdf-nothing-mapped = nessuno dei { $n_streams } flussi XDF corrisponde alla mappatura

## The page and its model worker

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-protocol-unreadable = il messaggio del worker del modello non si può leggere ({ $reason }); ricarica la pagina

## Loading and running a model file (ONNX)

error-model-too-large = il file del modello ha { $n_bytes } byte, più dei { $max_bytes } che un modello dello stato della mano può avere
# $reason: the decoder's message (English).
error-model-not-onnx = non è un modello ONNX (o è troncato): { $reason }
# $op_types: a list of ONNX operator names.
error-model-unsupported = il modello usa operatori che questo runtime non supporta: { $op_types }
# $problem: what is wrong with the model's graph (English, technical).
error-model-layout = non è un modello dello stato della mano: { $problem }
error-model-width-mismatch = l'ingresso del modello ha larghezza { $model_width }, ma il suo elenco di feature ne nomina { $n_features }
error-model-frame-width = il frame { $frame_idx } ha { $found } feature, il modello ne prende { $expected }
# $feature: a feature's name, in quotes; $value: NaN or inf.
error-model-non-finite-input = frame { $frame_idx }: la feature { $feature } è { $value }, non un numero finito
error-model-stateless = il modello non ha ingressi di stato, quindi non può elaborare un frame alla volta: eseguilo sull'intera registrazione
# $files: one or more of error-model-missing-file, joined by error-list-and.
error-model-missing-weights = il modello tiene i suoi pesi in un file separato: { $files } non è stato fornito. Mettilo accanto al modello (la riga di comando lo legge dalla cartella del modello; nella pagina, scegli o trascina entrambi i file insieme), oppure esporta con torch.onnx.export(..., external_data=False) per tenere i pesi dentro il file .onnx
# $name: the file's name, in quotes; $n_tensors: how many of the model's tensors it holds.
error-model-missing-file = { $name } (che contiene { $n_tensors } dei suoi tensori)
# Joins the last two of a list ("a" and "b"): missing files, streams.
error-list-and = e
# $reason: tract's message (English); $advice: one of the two texts below. Code stays as it is.
error-model-traced-length = il modello è stato esportato per esattamente { $frames } frame (l'esportatore dynamo di PyTorch traccia nn.LSTM alla lunghezza dell'input di esempio) e il suo grafo fissa quella lunghezza dove non può eseguirne un'altra ({ $reason }). { $advice }
error-model-traced-advice-one-frame = Esportalo di nuovo con un input di esempio di più frame (60, per esempio), oppure con torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
error-model-traced-advice = Esportalo con torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
# $reason: tract's panic message (English).
error-model-damaged = il runtime non è riuscito a leggere questo file del modello (probabilmente è danneggiato): { $reason }

## What is wrong with a model's graph (after "not a hand-state model:")
# $name, $output: an input's, output's or tensor's name in the file, in quotes; $shape, $output_shape: shapes as [?, ?, 10].

error-graph-no-inputs = il grafo non ha ingressi
error-graph-data-input = l'ingresso { $name } dovrebbe essere [batch, frames, features] con un numero fisso di feature, trovato { $shape }
error-graph-no-outputs = il grafo non ha uscite
error-graph-output = l'uscita { $name } dovrebbe essere [batch, frames, 2] (apertura, compliance), trovato { $shape }
error-graph-state-outputs = { $n_inputs } ingressi di stato ma { $n_outputs } uscite di stato: ogni ingresso di stato richiede la sua uscita aggiornata
error-graph-state-shape = l'ingresso di stato { $name } non ha una forma fissa
error-graph-state-mismatch = l'ingresso di stato { $name } è { $shape } ma la sua uscita { $output } è { $output_shape }
error-graph-dangling-output = l'uscita del grafo { $name } non è prodotta da alcun nodo, ingresso o inizializzatore
# $n: the dimension declared; $max: the most a hand-state model declares.
error-graph-large-dimension = { $name } dichiara una dimensione di { $n }, più di quella di qualunque modello dello stato della mano (al massimo { $max })
# $dims: a list of dimensions; $max_bytes: the largest model file, in bytes.
error-graph-large-tensor = il tensore { $name } dichiara le dimensioni { $dims }, più valori di quanti ne contenga un file di modello di al massimo { $max_bytes } byte
# $names: a list of names.
error-graph-undefined = il grafo usa valori che nulla definisce: { $names }
error-graph-state-values = { $given } valori di stato forniti, il modello ha { $expected } ingressi di stato
error-graph-returned = il modello ha restituito { $n_values } valori per { $n_frames } frame, attesi { $expected }

## A model file's metadata
# $key: a metadata key (handscope.features…), in quotes; $found: the value found, in quotes.

error-metadata-missing-key = ai metadati del modello manca la chiave { $key }
# $expected: one of the three texts below.
error-metadata-bad-value = metadati del modello { $key }: { $found } non è { $expected }
error-metadata-expected-rate = un numero positivo di hertz
error-metadata-expected-stream-rates = coppie flusso=hertz come emg=50,exo=20
error-metadata-expected-numbers = un elenco di numeri finiti separati da virgole (std > 0)
error-metadata-length-mismatch = i metadati del modello elencano { $n_features } feature ma { $n_values } valori in { $key }

## Writing a trained model as ONNX
# $layer: a layer as the graph names it (English: "dense layer 1", "the head"); $tensor, $size: a tensor's or size's name in code.

error-export-weight-length = { $layer }: { $tensor } ha { $found } valori, ma la sua forma { $shape } ne richiede { $expected }
error-export-non-finite-weight = { $layer }: { $tensor }[{ $idx }] è { $value }, non un numero finito
error-export-zero-size = { $layer }: { $size } è 0
# $architecture: MLP or LSTM.
error-export-no-layers = il modello { $architecture } non ha strati
error-export-feature-count = i metadati nominano { $n_features } feature, ma { $layer } prende { $n_in } ingressi
error-export-layer-input = { $layer } prende { $n_in } ingressi, ma { $previous } restituisce { $n_previous } valori per frame
error-export-output-count = { $layer } restituisce { $n_out } valori per frame, ma un modello dello stato della mano ne restituisce 2 (apertura, compliance)
error-export-no-features = i metadati non nominano alcuna feature
# $targets: a list of names.
error-export-target-count = i metadati nominano gli obiettivi { $targets }, ma un modello dello stato della mano ne restituisce 2 (apertura, compliance)
error-export-bad-name = metadati del modello { $key }: il nome { $name } è vuoto, contiene una virgola o ha spazi attorno

## Running a model over a recording
# $feature: a feature's name, in quotes; $kind: a stream's name (emg, exo, tracker).

# $expected: the model's features; $channels: every stream's channels, as "emg_1, … (emg); …".
error-estimate-unknown-feature = la feature { $feature } del modello non è un canale di alcun flusso: il modello si aspetta { $expected }, e le registrazioni hanno { $channels }
# $has: one of the three texts below.
error-estimate-missing-stream = la feature { $feature } del modello viene dal flusso { $kind }, che manca nella registrazione (ha { $has })
error-estimate-has-no-stream = nessun flusso
error-estimate-has-one-stream = solo il flusso { $stream }
# $streams: streams' names joined by error-list-and ("exo and tracker").
error-estimate-has-streams = i flussi { $streams }
# $model_hz, $recording_hz: rates with one decimal.
error-estimate-stream-rate = il modello è stato addestrato sul flusso { $kind } a { $model_hz } Hz, ma quello di questa registrazione arriva a { $recording_hz } Hz, quindi i suoi campioni non significherebbero ciò che il modello ha imparato: ricampiona il flusso a { $model_hz } Hz, oppure calibra un modello su registrazioni di questo tipo
error-estimate-not-live = la feature { $feature } del modello viene dal flusso { $kind }, che non è disponibile dal vivo
error-estimate-no-frames = nessun frame: i flussi della registrazione non si sovrappongono

## Training a model

error-train-empty = nessun frame di addestramento
# $target: 0 (opening) or 1 (compliance); $value: NaN or inf.
error-train-not-finite = l'obiettivo { $target } del frame di addestramento { $frame_idx } è { $value }, non un numero finito
# $column: the feature's or target's index; $value: inf or -inf.
error-train-infinite-feature = la feature { $column } del frame { $frame_idx } è { $value }
error-train-infinite-target = l'obiettivo { $column } del frame { $frame_idx } è { $value }
# $what: what the value is (English, from the code).
error-train-infinite = { $what } { $column } del frame { $frame_idx } è { $value }
error-train-shape = { $n_values } valori di feature con { $n_features } feature per frame non formano { $n_targets } frame
error-train-feature-width = la sequenza { $sequence_idx } ha { $found } feature per frame, attese { $expected }
# $model: error-train-linear-regression or a model's name (MLP, SVR, LSTM).
error-train-too-few-frames = { $model } richiede almeno { $needed } frame etichettati, ricevuti { $found }
error-train-linear-regression = la regressione lineare
error-train-collinear = la feature { $feature_idx } è costante o collineare sui frame di addestramento
# $message: the SVR library's message (English).
error-train-svr = la SVR per l'obiettivo { $target } non è riuscita: { $message }
error-onnx-svr = i modelli SVR non si possono esportare in ONNX: usa lstm, mlp, linear o dummy

## Choosing what to train on
# $patient: a pseudonym, in quotes; $available: the recordings' pseudonyms, in quotes; $name: a recording's name.

error-pipeline-no-recordings = nessuna registrazione su cui addestrare
error-pipeline-unknown-patient = nessuna registrazione del paziente { $patient }: le registrazioni sono di { $available }
error-pipeline-no-ground-truth = nessuna delle { $n_selected } registrazioni selezionate ha un riferimento (un flusso del tracker e segmenti di modalità)
error-pipeline-no-frames = nessun frame: i flussi non si sovrappongono in { $name }
# $error: why (error-features-…).
error-pipeline-features = { $error } in { $name }
error-pipeline-normaliser = normalizzazione delle feature di addestramento: { $error }

## The model worker (loads a model file and runs it, off the page)

error-worker-files-not-whole = i file del modello non sono arrivati interi; caricali di nuovo
error-worker-no-model = nessun modello caricato
error-worker-not-live = questo modello elabora solo registrazioni intere, non dal vivo
error-worker-no-live-run = nessuna sessione dal vivo: avviane una prima
# A folder of CSV files lacks a stream the model needs. $error: error-estimate-missing-stream; $folder: the folder's name ending in "/"; $file: emg.csv, exo.csv or tracker.csv.
error-worker-folder-lacks-file = { $error }: in { $folder } manca { $file }
# Not errors: the one line that describes a loaded model, on the Live and Review pages. $count: how many features; $features: their names; $rate: frames per second.
error-worker-summary-streaming = { $count } feature ({ $features }), { $rate } Hz, frame per frame
error-worker-summary-batch = { $count } feature ({ $features }), { $rate } Hz, solo su registrazioni intere

## The calibration worker (trains a patient's model, on the Calibrate page)

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-calibration-unreadable = la richiesta della pagina non si può leggere ({ $reason }); ricarica la pagina
# $model: the model's name in code, in quotes.
error-calibration-model = { $model } non si può calibrare qui: scegli lstm, mlp o linear
# Not errors: the labels of the fits in the progress list. $fold counts from 1 to $n_folds.
error-calibration-fold = fold { $fold } di { $n_folds }
error-calibration-final-model = modello finale
error-calibration-no-recordings = nessuna registrazione: scegli le registrazioni di calibrazione del paziente
# $patient: a pseudonym, in quotes. Why each recording was left out follows, in English.
error-calibration-no-patient = nessuna registrazione di { $patient } ha un riferimento su cui calibrare
# $patient: a pseudonym; $missing: modalities' names (helping, passive, opposing) joined by error-calibration-or.
error-calibration-missing-modality = la calibrazione di { $patient } non ha una sequenza { $missing }: servono sequenze in cui aiuta, passive e in cui si oppone (l'articolo: 3 di ciascuna)
error-calibration-or = o
# $name: a recording's name; $share, $needed: whole percentages.
error-calibration-little-truth = { $name } ha un riferimento del tracker della mano solo per il { $share }% dei suoi frame (ne serve almeno il { $needed }%): importa il file del tracker o escludila
# $error: why (error-…).
error-calibration-onnx = il modello non si può scrivere come ONNX: { $error }
error-calibration-final-not-trained = il modello finale non si è potuto addestrare: { $error }
error-calibration-final-cannot-run = il modello finale non può essere eseguito su { $name }: { $error }
error-calibration-diverged = l'addestramento del modello finale è divergente (le sue stime non sono numeri): riprova con un altro seed
# $why: the evaluation's reasons (English), joined by "; ".
error-calibration-not-scored = i fold non si sono potuti valutare: { $why }

## The page's side of the model worker

# $reason: the browser's message (English or the browser's language).
error-page-worker-refused = il worker del modello non si è avviato: { $reason }
# $attempts: how many workers were started.
error-page-worker-never-started = il worker del modello non si è avviato: { $attempts } worker di fila non hanno mai caricato worker.js; ricarica la pagina
# $reason: the runtime's message when it stopped (English).
error-page-worker-crashed = il runtime del modello si è fermato su questo file, che probabilmente è danneggiato ({ $reason }); è stato riavviato con il modello precedente
error-page-worker-restarted = il worker del modello si è fermato ed è stato riavviato: carica di nuovo il file
# $reason: the browser's message.
error-page-worker-unreachable = impossibile raggiungere il worker del modello: { $reason }

## What an importer skipped in a file, or why a file cannot be read on (after "byte 120: " and the like)
# Where in the file: a text line, a byte offset, a stream by its quoted name.
error-import-line = riga { $line }
error-import-byte = byte { $offset }
error-import-stream = flusso { $stream }
# A warning: where ("line 3"), then what was wrong and what was done about it.
error-import-warning = { $location }: { $message }
# A problem in one file of a directory; $file is the file's name (emg.csv).
error-import-in-file = { $message } (in { $file })
# Handscope's own recordings (.hsrec): the file is a header and "chunks" of data.
error-import-no-end = manca il blocco finale: il registratore non ha chiuso il file
# $problem is one of the next three messages.
error-import-torn = { $problem }; la registrazione finisce prima di questo punto
error-import-header-cut = intestazione del blocco interrotta dopo { $n } di 5 byte
error-import-chunk-cut = blocco interrotto dopo { $n } di { $len } byte
error-import-last-checksum = l'ultimo blocco non supera il controllo di integrità
error-import-checksum = il blocco non supera il controllo di integrità
error-import-chunk-too-long = il blocco dichiara { $len } byte, oltre il limite di { $limit }
# $reason is the JSON reader's own message (English).
error-import-metadata-skipped = metadati ignorati: { $reason }
error-import-modality-short = blocco della modalità più corto di 9 byte
error-import-unknown-modality = codice di modalità sconosciuto { $code }: segmento senza etichetta
error-import-marker-short = blocco del marcatore più corto di 8 byte
error-import-unknown-tag = tipo di blocco sconosciuto { $tag } ignorato
error-import-samples-short = blocco di campioni più corto della sua intestazione di 6 byte
error-import-unknown-stream = campioni del flusso sconosciuto { $code } ignorati
# $kind is a stream's name in the file: emg, exo or tracker.
error-import-channel-count = i campioni { $kind } hanno { $found } canali, attesi { $expected }
error-import-samples-size = il blocco { $kind } di { $n_samples } campioni ha { $bytes } byte
# $error says why the sample cannot join its stream.
error-import-sample-skipped = campione ignorato: { $error }
# CSV files: $problem is what is wrong with the row.
error-import-row-skipped = { $problem }; riga ignorata
error-import-not-listed = altri { $count } problemi da qui in poi non sono elencati
# $header is the header the file must have (time_s,start_s,…).
error-import-field-count = { $found } campi, attesi { $expected } ({ $header })
# $counts is the previous message.
error-import-cut-short = l'ultima riga è interrotta (senza fine riga): { $counts }
# $column is a column's name in the file (time_s, modality…).
error-import-not-utf8 = { $column } non è testo UTF-8
error-import-field-not-utf8 = un campo non è testo UTF-8
error-import-row-empty = la riga è vuota
error-import-empty = { $column } è vuoto
# $text is the field's text, in quotes.
error-import-not-finite = { $column } è { $text }, non un numero finito
# helping, passive, opposing: the modalities' names as the file writes them.
error-import-modality = { $column } è { $text }, atteso helping, passive o opposing
error-import-segment-backwards = il segmento finisce a { $end } s, non dopo il suo inizio a { $start } s
error-import-segment-overlap = il segmento inizia a { $start } s, prima che il precedente finisca a { $previous } s
error-import-label-empty = l'etichetta è vuota
error-import-marker-backwards = il marcatore a { $time } s torna indietro rispetto al precedente a { $previous } s
# The long table (one value per row): $segment and $marker are the words "segment" and "marker" as the file writes them.
error-import-marker-value = le righe dei marcatori lasciano vuoto value, trovato { $value }
error-import-long-stream = stream è { $name }, non emg, exo, tracker, { $segment } o { $marker }
# $channels lists the stream's channel names.
error-import-long-channel = channel è { $channel }, atteso uno dei canali di { $kind }: { $channels }
error-import-sample-lacks = al campione { $kind } a { $time } s manca { $channels }
# $problem says why the sample cannot be kept.
error-import-sample-dropped = { $problem }; campione ignorato
# session.csv: $key and $value are quoted from the file; YYYY-MM-DD, "day N", left and right are how the file must write them.
error-import-key-twice = { $key } è indicato una seconda volta
error-import-session-date = date è { $value }, atteso YYYY-MM-DD (una data esistente) o "day N"
error-import-session-hand = hand è { $value }, atteso left o right
error-import-session-key = chiave sconosciuta { $key }; le chiavi sono { $keys }
# XDF files: $type is the stream's type in quotes, $format its value type (float32, string…).
error-import-xdf-no-rule = nessuna regola della mappatura corrisponde al tipo { $type }; ignorato ({ $n_channels } canali di { $format })
error-import-xdf-untimed = { $count } campioni senza marca temporale; ignorati
# $target is emg, exo, tracker or markers.
error-import-xdf-no-samples = non ha campioni; nessun dato { $target }
error-import-xdf-lacks-channel = al campione a { $time } s manca un canale
# $first is the first skipped sample's problem.
error-import-xdf-samples-skipped = { $n_skipped } di { $n_samples } campioni ignorati; il primo: { $first }
error-import-xdf-markers-skipped = { $n_skipped } di { $n_samples } marcatori ignorati: senza tempo finito o senza etichetta
# $modality is helping, passive or opposing.
error-import-xdf-no-duration = il segmento { $modality } a { $start } s non ha durata; scartato
# (helping, passive, opposing, none): the names a modality marker may give.
error-import-xdf-no-modality = il marcatore { $label } a { $time } s non indica una modalità (helping, passive, opposing, none)
error-import-xdf-cut = il blocco qui è interrotto o la sua lunghezza è malformata; { $bytes } byte ignorati
error-import-xdf-clock-short = il blocco di correzione dell'orologio qui è troppo corto; ignorato

## The trainer's evaluation (Calibrate, handscope evaluate): why a recording, a fold or a table is left out.
# $patient is a pseudonym.
error-eval-no-truth = nessun riferimento (un flusso del tracker e i segmenti di modalità)
error-eval-nothing-to-cross-validate = { $patient } non ha sequenze di calibrazione da convalidare in modo incrociato
# $count is 0 or 1; $modality is helping, passive or opposing.
error-eval-too-few-sequences = { $patient } ha { $count } sequenza di calibrazione { $modality }: la convalida incrociata ne richiede almeno 2 per ogni modalità
error-eval-no-other-patient = nessun altro paziente su cui addestrare
error-eval-nothing-to-test = { $patient } non ha sequenze di calibrazione su cui verificare
error-eval-no-online-run = { $patient } non ha una sessione online
error-eval-nothing-to-train = { $patient } non ha sequenze di calibrazione su cui addestrare
error-eval-training-failed = addestramento non riuscito: { $error }
error-eval-predicting = stima di { $name }: { $error }
error-eval-diverged = le stime del modello per { $name } non sono numeri finiti (l'addestramento è divergente)
# $target is y_o or y_c.
error-eval-no-score = nessun punteggio per { $target }: { $error }
error-eval-no-later-day = { $patient } non ha sequenze di un giorno successivo
error-eval-fold-failed = una partizione della convalida incrociata non è riuscita
# One fit: $kind is lstm, mlp, linear…; $used of $total frames.
train-fit-summary = { $kind } addestrato su { $used } di { $total } fotogrammi
# A model: $kind, its $seed, its $features (f, f_emg, f_exo), its frame $rate, and the patients' pseudonyms.
train-summary = { $kind } (seme { $seed }) sulle caratteristiche { $features } a { $rate } Hz: { $n_recordings } registrazioni, { $n_frames } fotogrammi dei pazienti { $patients }
