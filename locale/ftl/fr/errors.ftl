# Handscope: errors texts (fr). docs/translating.md says how to edit this file.

## The exoskeleton's serial lines
# $line is the line as received, in quotes; $column a column number counting from 0.

error-exo-missing-column = la ligne { $line } n'a pas de colonne { $column }
error-exo-not-a-number = la colonne { $column } de { $line } n'est pas un nombre
# $bytes: the line's length in bytes.
error-exo-garbled = une ligne de { $bytes } octets qui n'est pas une ligne d'échantillon

## Features taken from a recording's frames
# $set is a feature set's name (e.g. emg-exo), $kind a stream's (emg, exo, tracker), $name a feature's.

error-features-missing-stream = le jeu de caractéristiques { $set } a besoin du flux { $kind }, absent de l'enregistrement
error-features-constant = la caractéristique { $name } est constante ({ $value }) sur les trames d'entraînement
error-features-no-frames = aucune trame d'entraînement n'a toutes les caractéristiques de { $set }

## Scores (R², RMSE)

error-metrics-empty = aucune valeur à évaluer
error-metrics-length-mismatch = { $n_true } valeurs vraies mais { $n_pred } prédictions
# $idx: the value's index; $value: NaN or inf.
error-metrics-true-not-finite = la valeur vraie { $idx } vaut { $value }, pas un nombre fini
# $which: "predicted" or another list's name.
error-metrics-not-finite = la valeur { $which } { $idx } vaut { $value }, pas un nombre fini
error-metrics-too-few = un intervalle de confiance nécessite au moins 2 valeurs, reçu { $n }

## The Myo armband's Bluetooth packets
# $what is one of the packet names below.

error-myo-packet = un paquet { $what } fait { $got } octets, { $expected } attendus
error-myo-packet-firmware = version du micrologiciel
error-myo-packet-battery = niveau de batterie
error-myo-packet-battery-range = niveau de batterie (de 0 à 100)
error-myo-packet-filtered-emg = EMG filtré
error-myo-packet-raw-emg = EMG brut

## A recording's patient and date, as given

error-recording-no-patient = indiquez le pseudonyme du patient
# $typed: what was typed, in quotes; $pattern: how a date is typed in this language (date-pattern).
error-recording-date = { $typed } n'est pas une date : saisissez-la sous la forme { $pattern }, ou « jour N » si l'étude numérote ses jours

## Samples joining a stream
# $kind: the stream's name (emg, exo, tracker); $time and $previous: seconds.

error-stream-channel-count = l'échantillon { $kind } a { $found } canaux, { $expected } attendus
error-stream-backwards = l'horodatage { $kind } { $time } s revient avant le précédent, { $previous } s
# $field: "time" or a channel's name.
error-stream-not-finite = l'échantillon { $kind } à { $time } s a une valeur non finie dans { $field }

## The hand tracker's file (ground truth)

# $reason: the CSV reader's message (English).
error-tracker-csv = le fichier du suivi n'a pas pu être lu comme CSV : { $reason }
error-tracker-no-time = le fichier du suivi n'a pas de colonne `time_s` (docs/tracker.md liste les colonnes)
# $missing: a column's name.
error-tracker-no-opening = le fichier du suivi n'a ni colonne `opening_rad` ni la rotation de chaque articulation des doigts (`{ $missing }` manque ; docs/tracker.md liste les colonnes)
error-tracker-no-rows = le fichier du suivi n'a aucune ligne avec un temps et un degré d'ouverture ({ $rows } lignes ignorées)
error-tracker-no-exo = l'enregistrement n'a pas de flux de l'exosquelette avec lequel aligner le suivi
# $tracker_secs, $exo_secs: durations in whole seconds.
error-tracker-no-overlap = le fichier du suivi ({ $tracker_secs } s) ne recouvre pas assez le flux de l'exosquelette de l'enregistrement ({ $exo_secs } s) pour les aligner, même en faisant coïncider leurs débuts

## Importing CSV files
# $expected: the header the file must have, in quotes; $column, $found: column names, in quotes.

error-csv-empty = le fichier CSV est vide, l'en-tête { $expected } était attendu
error-csv-missing-column = il manque la colonne { $column } à l'en-tête ; il doit être { $expected }
# $position: the column's position, counting from 1.
error-csv-wrong-column = la colonne { $position } de l'en-tête est { $found }, pas { $column } ; l'en-tête doit être { $expected }
error-csv-extra-column = l'en-tête a une colonne de trop, { $found } ; il doit être { $expected }
error-csv-too-many-rows = le fichier CSV a plus de { $max_rows } lignes, le maximum qu'une importation lit
# $what: one of the five texts below; $n_warnings: how many rows were skipped.
error-csv-no-valid-rows = aucune donnée valide ({ $what }) dans le fichier CSV ({ $n_warnings } problèmes)
# $first: where the first problem was and what it was ("line 3: …", in English).
error-csv-no-valid-rows-first = aucune donnée valide ({ $what }) dans le fichier CSV ({ $n_warnings } problèmes) ; le premier à { $first }
error-csv-what-emg = échantillons emg
error-csv-what-exo = échantillons exo
error-csv-what-tracker = échantillons du suivi
error-csv-what-segments = segments
error-csv-what-markers = marqueurs
error-csv-read = impossible de lire le fichier CSV à la ligne { $line }
# A folder of per-stream CSV files: $file is a file's name (emg.csv), $error why it could not be read.
error-csv-dir-file = { $file } : { $error }
error-csv-dir-reading = lecture de { $file } : { $error }
error-csv-dir-no-stream = ni emg.csv, ni exo.csv, ni tracker.csv dans le dossier

## Reading a recording by its file's name

# $why: one of the two texts below.
error-read-unknown-format = ce n'est pas un enregistrement : { $why } ; attendu : .hsrec, .xdf, .csv ou un dossier de fichiers CSV par flux
error-read-extension = l'extension est .{ $extension }
error-read-no-extension = le nom n'a pas d'extension
# $error: the system's message (English).
error-read-io = lecture du fichier : { $error }

## Handscope's own recording files (.hsrec)

# $found, $expected: bytes in hexadecimal, as a list.
error-native-not-a-recording = ce n'est pas un enregistrement Handscope : les premiers octets sont { $found }, attendus { $expected }
error-native-version = format d'enregistrement version { $found }, cette version de Handscope lit la version { $version }
# $offset: a byte's position in the file; $problem: what is wrong (English).
error-native-corrupt = octet { $offset } : { $problem }
error-native-too-large = octet { $offset } : plus de { $max_samples } échantillons, la limite pour un enregistrement

## Importing XDF files
# $stream, $first, $second: XDF streams' labels, in quotes; $target, $kind: a stream's name (emg, exo, tracker, markers).

error-xdf-not-xdf = ce n'est pas un fichier XDF : il ne commence pas par « XDF: »
# $reason: the XDF library's message (English).
error-xdf-parse = impossible d'analyser le fichier XDF : { $reason }
error-xdf-channel-count = le flux XDF { $stream } a { $found } canaux, { $expected } attendus pour { $target }
error-xdf-rule-channel-count = la correspondance liste { $found } canaux du flux XDF { $stream }, { $target } en prend { $expected }
error-xdf-channel-index = la correspondance prend le canal { $channel } du flux XDF { $stream }, qui en a { $n_channels }
error-xdf-not-numeric = le flux XDF { $stream } contient des chaînes, { $kind } a besoin de nombres
error-xdf-ambiguous = les flux XDF { $first } et { $second } correspondent tous deux à { $kind } ; la correspondance doit en choisir un
error-xdf-nothing-mapped = aucun des { $n_streams } flux XDF ne correspond à la correspondance

## The page and its model worker

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-protocol-unreadable = le message du worker du modèle n'a pas pu être lu ({ $reason }) ; rechargez la page

## Loading and running a model file (ONNX)

error-model-too-large = le fichier du modèle fait { $n_bytes } octets, plus que les { $max_bytes } qu'un modèle de l'état de la main peut avoir
# $reason: the decoder's message (English).
error-model-not-onnx = ce n'est pas un modèle ONNX (ou il est tronqué) : { $reason }
# $op_types: a list of ONNX operator names.
error-model-unsupported = le modèle utilise des opérateurs que ce moteur ne prend pas en charge : { $op_types }
# $problem: what is wrong with the model's graph (English, technical).
error-model-layout = ce n'est pas un modèle de l'état de la main : { $problem }
error-model-width-mismatch = l'entrée du modèle a une largeur de { $model_width }, mais sa liste de caractéristiques en nomme { $n_features }
error-model-frame-width = la trame { $frame_idx } a { $found } caractéristiques, le modèle en prend { $expected }
# $feature: a feature's name, in quotes; $value: NaN or inf.
error-model-non-finite-input = trame { $frame_idx } : la caractéristique { $feature } vaut { $value }, pas un nombre fini
error-model-stateless = le modèle n'a pas d'entrées d'état, il ne peut donc pas traiter une trame à la fois : exécutez-le sur l'enregistrement entier
# $files: one or more of error-model-missing-file, joined by error-list-and.
error-model-missing-weights = le modèle garde ses poids dans un fichier séparé : { $files } n'a pas été fourni. Placez-le à côté du modèle (la ligne de commande le lit dans le dossier du modèle ; sur la page, choisissez ou déposez les deux fichiers ensemble), ou exportez avec torch.onnx.export(..., external_data=False) pour garder les poids dans le fichier .onnx
# $name: the file's name, in quotes; $n_tensors: how many of the model's tensors it holds.
error-model-missing-file = { $name } (qui contient { $n_tensors } de ses tenseurs)
# Joins the last two of a list ("a" and "b"): missing files, streams.
error-list-and = et
# $reason: tract's message (English); $advice: one of the two texts below. Code stays as it is.
error-model-traced-length = le modèle a été exporté pour exactement { $frames } trame(s) (l'exportateur dynamo de PyTorch trace nn.LSTM à la longueur de l'entrée d'exemple) et son graphe fixe cette longueur là où il ne peut en exécuter aucune autre ({ $reason }). { $advice }
error-model-traced-advice-one-frame = Exportez-le à nouveau avec une entrée d'exemple de plusieurs trames (60, par exemple), ou avec torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
error-model-traced-advice = Exportez-le avec torch.onnx.export(..., dynamo=False, dynamic_axes={"{"}"x": {"{"}1: "frames"{"}"}{"}"})
# $reason: tract's panic message (English).
error-model-damaged = le moteur n'a pas pu lire ce fichier de modèle (il est probablement endommagé) : { $reason }

## What is wrong with a model's graph (after "not a hand-state model:")
# $name, $output: an input's, output's or tensor's name in the file, in quotes; $shape, $output_shape: shapes as [?, ?, 10].

error-graph-no-inputs = le graphe n'a pas d'entrées
error-graph-data-input = l'entrée { $name } devrait être [batch, frames, features] avec un nombre fixe de caractéristiques, trouvé { $shape }
error-graph-no-outputs = le graphe n'a pas de sorties
error-graph-output = la sortie { $name } devrait être [batch, frames, 2] (ouverture, compliance), trouvé { $shape }
error-graph-state-outputs = { $n_inputs } entrées d'état mais { $n_outputs } sorties d'état : chaque entrée d'état a besoin de sa sortie mise à jour
error-graph-state-shape = l'entrée d'état { $name } n'a pas de forme fixe
error-graph-state-mismatch = l'entrée d'état { $name } est { $shape } mais sa sortie { $output } est { $output_shape }
error-graph-dangling-output = la sortie du graphe { $name } n'est produite par aucun nœud, aucune entrée ni aucun initialiseur
# $n: the dimension declared; $max: the most a hand-state model declares.
error-graph-large-dimension = { $name } déclare une dimension de { $n }, plus que celle de tout modèle de l'état de la main (au plus { $max })
# $dims: a list of dimensions; $max_bytes: the largest model file, in bytes.
error-graph-large-tensor = le tenseur { $name } déclare les dimensions { $dims }, plus de valeurs qu'un fichier de modèle d'au plus { $max_bytes } octets n'en contient
# $names: a list of names.
error-graph-undefined = le graphe utilise des valeurs que rien ne définit : { $names }
error-graph-state-values = { $given } valeurs d'état fournies, le modèle a { $expected } entrées d'état
error-graph-returned = le modèle a renvoyé { $n_values } valeurs pour { $n_frames } trames, { $expected } attendues

## A model file's metadata
# $key: a metadata key (handscope.features…), in quotes; $found: the value found, in quotes.

error-metadata-missing-key = il manque la clé { $key } aux métadonnées du modèle
# $expected: one of the three texts below.
error-metadata-bad-value = métadonnées du modèle { $key } : { $found } n'est pas { $expected }
error-metadata-expected-rate = un nombre positif de hertz
error-metadata-expected-stream-rates = des paires flux=hertz telles que emg=50,exo=20
error-metadata-expected-numbers = une liste de nombres finis séparés par des virgules (std > 0)
error-metadata-length-mismatch = les métadonnées du modèle listent { $n_features } caractéristiques mais { $n_values } valeurs dans { $key }

## Writing a trained model as ONNX
# $layer: a layer as the graph names it (English: "dense layer 1", "the head"); $tensor, $size: a tensor's or size's name in code.

error-export-weight-length = { $layer } : { $tensor } a { $found } valeurs, mais sa forme { $shape } en demande { $expected }
error-export-non-finite-weight = { $layer } : { $tensor }[{ $idx }] vaut { $value }, pas un nombre fini
error-export-zero-size = { $layer } : { $size } vaut 0
# $architecture: MLP or LSTM.
error-export-no-layers = le modèle { $architecture } n'a aucune couche
error-export-feature-count = les métadonnées nomment { $n_features } caractéristiques, mais { $layer } prend { $n_in } entrées
error-export-layer-input = { $layer } prend { $n_in } entrées, mais { $previous } renvoie { $n_previous } valeurs par trame
error-export-output-count = { $layer } renvoie { $n_out } valeurs par trame, mais un modèle de l'état de la main en renvoie 2 (ouverture, compliance)
error-export-no-features = les métadonnées ne nomment aucune caractéristique
# $targets: a list of names.
error-export-target-count = les métadonnées nomment les cibles { $targets }, mais un modèle de l'état de la main en renvoie 2 (ouverture, compliance)
error-export-bad-name = métadonnées du modèle { $key } : le nom { $name } est vide, contient une virgule ou est entouré d'espaces

## Running a model over a recording
# $feature: a feature's name, in quotes; $kind: a stream's name (emg, exo, tracker).

# $expected: the model's features; $channels: every stream's channels, as "emg_1, … (emg); …".
error-estimate-unknown-feature = la caractéristique { $feature } du modèle n'est le canal d'aucun flux : le modèle attend { $expected }, et les enregistrements ont { $channels }
# $has: one of the three texts below.
error-estimate-missing-stream = la caractéristique { $feature } du modèle vient du flux { $kind }, absent de l'enregistrement (il a { $has })
error-estimate-has-no-stream = aucun flux
error-estimate-has-one-stream = seulement le flux { $stream }
# $streams: streams' names joined by error-list-and ("exo and tracker").
error-estimate-has-streams = les flux { $streams }
# $model_hz, $recording_hz: rates with one decimal.
error-estimate-stream-rate = le modèle a été entraîné sur le flux { $kind } à { $model_hz } Hz, mais celui de cet enregistrement arrive à { $recording_hz } Hz : ses échantillons ne voudraient pas dire ce que le modèle a appris. Rééchantillonnez le flux à { $model_hz } Hz, ou calibrez un modèle sur de tels enregistrements
error-estimate-not-live = la caractéristique { $feature } du modèle vient du flux { $kind }, qui n'est pas disponible en direct
error-estimate-no-frames = aucune trame : les flux de l'enregistrement ne se recouvrent pas

## Training a model

error-train-empty = aucune trame d'entraînement
# $target: 0 (opening) or 1 (compliance); $value: NaN or inf.
error-train-not-finite = la cible { $target } de la trame d'entraînement { $frame_idx } vaut { $value }, pas un nombre fini
# $column: the feature's or target's index; $value: inf or -inf.
error-train-infinite-feature = la caractéristique { $column } de la trame { $frame_idx } vaut { $value }
error-train-infinite-target = la cible { $column } de la trame { $frame_idx } vaut { $value }
# $what: what the value is (English, from the code).
error-train-infinite = { $what } { $column } de la trame { $frame_idx } vaut { $value }
error-train-shape = { $n_values } valeurs de caractéristiques avec { $n_features } caractéristiques par trame ne font pas { $n_targets } trames
error-train-feature-width = la séquence { $sequence_idx } a { $found } caractéristiques par trame, { $expected } attendues
# $model: error-train-linear-regression or a model's name (MLP, SVR, LSTM).
error-train-too-few-frames = { $model } nécessite au moins { $needed } trames étiquetées, reçu { $found }
error-train-linear-regression = la régression linéaire
error-train-collinear = la caractéristique { $feature_idx } est constante ou colinéaire sur les trames d'entraînement
# $message: the SVR library's message (English).
error-train-svr = la SVR pour la cible { $target } a échoué : { $message }
error-onnx-svr = les modèles SVR ne peuvent pas être exportés en ONNX : utilisez lstm, mlp, linear ou dummy

## Choosing what to train on
# $patient: a pseudonym, in quotes; $available: the recordings' pseudonyms, in quotes; $name: a recording's name.

error-pipeline-no-recordings = aucun enregistrement sur lequel entraîner
error-pipeline-unknown-patient = aucun enregistrement du patient { $patient } : les enregistrements sont de { $available }
error-pipeline-no-ground-truth = aucun des { $n_selected } enregistrements choisis n'a de référence (un flux de suivi et des segments de modalité)
error-pipeline-no-frames = aucune trame : les flux ne se recouvrent pas dans { $name }
# $error: why (error-features-…).
error-pipeline-features = { $error } dans { $name }
error-pipeline-normaliser = normalisation des caractéristiques d'entraînement : { $error }

## The model worker (loads a model file and runs it, off the page)

error-worker-files-not-whole = les fichiers du modèle ne sont pas arrivés entiers ; chargez-les à nouveau
error-worker-no-model = aucun modèle n'est chargé
error-worker-not-live = ce modèle ne traite que des enregistrements entiers, pas en direct
error-worker-no-live-run = aucune séance en direct : démarrez-en une d'abord
# A folder of CSV files lacks a stream the model needs. $error: error-estimate-missing-stream; $folder: the folder's name ending in "/"; $file: emg.csv, exo.csv or tracker.csv.
error-worker-folder-lacks-file = { $error } : { $folder } n'a pas de { $file }
# Not errors: the one line that describes a loaded model, on the Live and Review pages. $count: how many features; $features: their names; $rate: frames per second.
error-worker-summary-streaming = { $count } caractéristiques ({ $features }), { $rate } Hz, trame par trame
error-worker-summary-batch = { $count } caractéristiques ({ $features }), { $rate } Hz, enregistrements entiers seulement

## The calibration worker (trains a patient's model, on the Calibrate page)

# $reason: the JSON reader's message (English), for whoever fixes the bug.
error-calibration-unreadable = la demande de la page n'a pas pu être lue ({ $reason }) ; rechargez la page
# $model: the model's name in code, in quotes.
error-calibration-model = { $model } ne peut pas être calibré ici : choisissez lstm, mlp ou linear
# Not errors: the labels of the fits in the progress list. $fold counts from 1 to $n_folds.
error-calibration-fold = pli { $fold } sur { $n_folds }
error-calibration-final-model = modèle final
error-calibration-no-recordings = aucun enregistrement : choisissez les enregistrements de calibrage du patient
# $patient: a pseudonym, in quotes. Why each recording was left out follows, in English.
error-calibration-no-patient = aucun enregistrement de { $patient } n'a de référence pour le calibrage
# $patient: a pseudonym; $missing: modalities' names (helping, passive, opposing) joined by error-calibration-or.
error-calibration-missing-modality = le calibrage de { $patient } n'a pas de séquence { $missing } : il faut des séquences où il aide, passives et où il s'oppose (l'article : 3 de chaque)
error-calibration-or = ou
# $name: a recording's name; $share, $needed: whole percentages.
error-calibration-little-truth = { $name } n'a de référence du suivi de la main que pour { $share } % de ses trames (au moins { $needed } % nécessaires) : importez le fichier du suivi ou écartez-le
# $error: why (error-…).
error-calibration-onnx = le modèle n'a pas pu être écrit en ONNX : { $error }
error-calibration-final-not-trained = le modèle final n'a pas pu être entraîné : { $error }
error-calibration-final-cannot-run = le modèle final ne peut pas s'exécuter sur { $name } : { $error }
error-calibration-diverged = l'ajustement du modèle final a divergé (ses estimations ne sont pas des nombres) : réessayez avec une autre graine
# $why: the evaluation's reasons (English), joined by "; ".
error-calibration-not-scored = les plis n'ont pas pu être évalués : { $why }

## The page's side of the model worker

# $reason: the browser's message (English or the browser's language).
error-page-worker-refused = le worker du modèle n'a pas démarré : { $reason }
# $attempts: how many workers were started.
error-page-worker-never-started = le worker du modèle n'a pas démarré : { $attempts } workers de suite n'ont jamais chargé worker.js ; rechargez la page
# $reason: the runtime's message when it stopped (English).
error-page-worker-crashed = le moteur du modèle s'est arrêté sur ce fichier, probablement endommagé ({ $reason }) ; il a été redémarré avec le modèle précédent
error-page-worker-restarted = le worker du modèle s'est arrêté et a été redémarré : chargez à nouveau le fichier
# $reason: the browser's message.
error-page-worker-unreachable = impossible de joindre le worker du modèle : { $reason }

## What an importer skipped in a file, or why a file cannot be read on (after "byte 120: " and the like)
# Where in the file: a text line, a byte offset, a stream by its quoted name.
error-import-line = ligne { $line }
error-import-byte = octet { $offset }
error-import-stream = flux { $stream }
# A warning: where ("line 3"), then what was wrong and what was done about it.
error-import-warning = { $location } : { $message }
# A problem in one file of a directory; $file is the file's name (emg.csv).
error-import-in-file = { $message } (dans { $file })
# Handscope's own recordings (.hsrec): the file is a header and "chunks" of data.
error-import-no-end = pas de bloc de fin : l'enregistreur n'a pas fermé le fichier
# $problem is one of the next three messages.
error-import-torn = { $problem } ; l'enregistrement s'arrête avant
error-import-header-cut = en-tête de bloc coupé après { $n } octets sur 5
error-import-chunk-cut = bloc coupé après { $n } octets sur { $len }
error-import-last-checksum = le dernier bloc échoue au contrôle d'intégrité
error-import-checksum = le bloc échoue au contrôle d'intégrité
error-import-chunk-too-long = le bloc annonce { $len } octets, au-delà de la limite de { $limit }
# $reason is the JSON reader's own message (English).
error-import-metadata-skipped = métadonnées ignorées : { $reason }
error-import-modality-short = bloc de modalité de moins de 9 octets
error-import-unknown-modality = code de modalité inconnu { $code } : segment sans étiquette
error-import-marker-short = bloc de marqueur de moins de 8 octets
error-import-unknown-tag = type de bloc inconnu { $tag } ignoré
error-import-samples-short = bloc d'échantillons plus court que son en-tête de 6 octets
error-import-unknown-stream = échantillons du flux inconnu { $code } ignorés
# $kind is a stream's name in the file: emg, exo or tracker.
error-import-channel-count = les échantillons { $kind } ont { $found } canaux, { $expected } attendus
error-import-samples-size = le bloc { $kind } de { $n_samples } échantillons a { $bytes } octets
# $error says why the sample cannot join its stream.
error-import-sample-skipped = échantillon ignoré : { $error }
# CSV files: $problem is what is wrong with the row.
error-import-row-skipped = { $problem } ; ligne ignorée
error-import-not-listed = { $count } autres problèmes à partir d'ici ne sont pas listés
# $header is the header the file must have (time_s,start_s,…).
error-import-field-count = { $found } champs, { $expected } attendus ({ $header })
# $counts is the previous message.
error-import-cut-short = la dernière ligne est coupée (pas de fin de ligne) : { $counts }
# $column is a column's name in the file (time_s, modality…).
error-import-not-utf8 = { $column } n'est pas du texte UTF-8
error-import-field-not-utf8 = un champ n'est pas du texte UTF-8
error-import-row-empty = la ligne est vide
error-import-empty = { $column } est vide
# $text is the field's text, in quotes.
error-import-not-finite = { $column } vaut { $text }, pas un nombre fini
# helping, passive, opposing: the modalities' names as the file writes them.
error-import-modality = { $column } vaut { $text }, attendu helping, passive ou opposing
error-import-segment-backwards = le segment finit à { $end } s, pas après son début à { $start } s
error-import-segment-overlap = le segment commence à { $start } s, avant la fin du précédent à { $previous } s
error-import-label-empty = l'étiquette est vide
error-import-marker-backwards = le marqueur à { $time } s est antérieur au précédent à { $previous } s
# The long table (one value per row): $segment and $marker are the words "segment" and "marker" as the file writes them.
error-import-marker-value = les lignes de marqueur laissent value vide, trouvé { $value }
error-import-long-stream = stream vaut { $name }, pas emg, exo, tracker, { $segment } ou { $marker }
# $channels lists the stream's channel names.
error-import-long-channel = channel vaut { $channel }, attendu un des canaux de { $kind } : { $channels }
error-import-sample-lacks = il manque { $channels } à l'échantillon { $kind } à { $time } s
# $problem says why the sample cannot be kept.
error-import-sample-dropped = { $problem } ; échantillon ignoré
# session.csv: $key and $value are quoted from the file; YYYY-MM-DD, "day N", left and right are how the file must write them.
error-import-key-twice = { $key } est donné une seconde fois
error-import-session-date = date vaut { $value }, attendu YYYY-MM-DD (une date qui existe) ou "day N"
error-import-session-hand = hand vaut { $value }, attendu left ou right
error-import-session-key = clé inconnue { $key } ; les clés sont { $keys }
# XDF files: $type is the stream's type in quotes, $format its value type (float32, string…).
error-import-xdf-no-rule = aucune règle de la correspondance ne s'applique au type { $type } ; ignoré ({ $n_channels } canaux de { $format })
error-import-xdf-untimed = { $count } échantillons n'ont pas d'horodatage ; ignorés
# $target is emg, exo, tracker or markers.
error-import-xdf-no-samples = n'a pas d'échantillons ; pas de données { $target }
error-import-xdf-lacks-channel = il manque un canal à l'échantillon à { $time } s
# $first is the first skipped sample's problem.
error-import-xdf-samples-skipped = { $n_skipped } échantillons sur { $n_samples } ignorés ; le premier : { $first }
error-import-xdf-markers-skipped = { $n_skipped } marqueurs sur { $n_samples } ignorés : pas de temps fini ou pas d'étiquette
# $modality is helping, passive or opposing.
error-import-xdf-no-duration = le segment { $modality } à { $start } s n'a pas de durée ; écarté
# (helping, passive, opposing, none): the names a modality marker may give.
error-import-xdf-no-modality = le marqueur { $label } à { $time } s ne nomme aucune modalité (helping, passive, opposing, none)
error-import-xdf-cut = le bloc ici est coupé ou sa longueur est mal formée ; { $bytes } octets ignorés
error-import-xdf-clock-short = le bloc de correction d'horloge ici est trop court ; ignoré

## The trainer's evaluation (Calibrate, handscope evaluate): why a recording, a fold or a table is left out.
# $patient is a pseudonym.
error-eval-no-truth = pas de vérité terrain (un flux du tracker et des segments de modalité)
error-eval-nothing-to-cross-validate = { $patient } n'a aucune séquence de calibration à valider de façon croisée
# $count is 0 or 1; $modality is helping, passive or opposing.
error-eval-too-few-sequences = { $patient } a { $count } séquence de calibration { $modality } : la validation croisée en demande au moins 2 par modalité
error-eval-no-other-patient = aucun autre patient sur lequel entraîner
error-eval-nothing-to-test = { $patient } n'a aucune séquence de calibration sur laquelle tester
error-eval-no-online-run = { $patient } n'a pas de séance en ligne
error-eval-nothing-to-train = { $patient } n'a aucune séquence de calibration sur laquelle entraîner
error-eval-training-failed = l'entraînement a échoué : { $error }
error-eval-predicting = estimation de { $name } : { $error }
error-eval-diverged = les estimations du modèle pour { $name } ne sont pas des nombres finis (l'ajustement a divergé)
# $target is y_o or y_c.
error-eval-no-score = pas de score pour { $target } : { $error }
error-eval-no-later-day = { $patient } n'a pas de séquences d'un jour ultérieur
error-eval-fold-failed = un pli de la validation croisée a échoué
# One fit: $kind is lstm, mlp, linear…; $used of $total frames.
train-fit-summary = { $kind } entraîné sur { $used } de { $total } trames
# A model: $kind, its $seed, its $features (f, f_emg, f_exo), its frame $rate, and the patients' pseudonyms.
train-summary = { $kind } (graine { $seed }) sur les caractéristiques { $features } à { $rate } Hz : { $n_recordings } enregistrements, { $n_frames } trames des patients { $patients }
