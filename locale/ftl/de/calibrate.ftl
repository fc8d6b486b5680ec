# Handscope: calibrate texts (de). docs/translating.md says how to edit this file.


## The Calibrate page: what to calibrate

calibrate-heading = Das Modell eines Patienten kalibrieren
calibrate-intro = Ein Modell funktioniert für den Patienten, mit dessen Daten es trainiert wurde. Laden Sie die Kalibrierungsaufzeichnungen des Patienten (je 3 Sequenzen, in denen er hilft, passiv bleibt und sich widersetzt, mit einem Hand-Tracker aufgezeichnet) unter Auswertung, dann trainieren und validieren Sie hier: Die Seite bleibt benutzbar, und die Live-Schätzungen laufen währenddessen weiter.
calibrate-empty = Es sind noch keine Aufzeichnungen eines Patienten mit Pseudonym geladen.
calibrate-patient = Patient
calibrate-model = Modell
calibrate-features = Merkmale
calibrate-model-lstm = LSTM (das des Artikels)
calibrate-model-mlp = MLP
calibrate-model-linear = linear
calibrate-features-all = Exoskelett und EMG (f)
calibrate-features-exo = nur Exoskelett (f_exo)
calibrate-features-emg = nur EMG (f_emg)
calibrate-quick = schnell (kurze Anpassungen, für einen ersten Eindruck)
calibrate-recording = { $name } ({ $date }, { $segments })
calibrate-recording-no-truth = { $name } ({ $date }, { $segments }; noch ohne Referenz)
calibrate-segments-none = keine Modalitätsabschnitte
calibrate-segments-then = dann
calibrate-start = Trainieren und validieren
calibrate-cancel = Abbrechen

## The calibration's progress

calibrate-status-training = Training von { $fit } des Patientenmodells: Epoche { $epoch } von höchstens { $max }
calibrate-status-reading = Die Aufzeichnungen werden gelesen…
calibrate-status-done = fertig: Prüfen Sie die Validierung unten und verwenden Sie das Modell dann oder nicht
calibrate-status-failed = die Kalibrierung lief nicht: { $reason }
calibrate-status-cancelled = abgebrochen: nichts wurde behalten
calibrate-time-left = noch etwa { $secs } s
calibrate-losses-label = Trainings- und Validierungsverlust pro Epoche
# The loss chart as a table: its column titles (a fit is a fold's model or the final model).
calibrate-losses-fit = Anpassung
calibrate-losses-epochs = Epochen
calibrate-losses-train = letzter Trainingsverlust
calibrate-losses-best = bester Validierungsverlust

## Why a calibration did not run ($detail is the browser's or the worker's message)

calibrate-error-no-model = der Kalibrierungs-Worker hat kein Modell gesendet
calibrate-error-not-started = der Kalibrierungs-Worker ist nicht gestartet: { $detail }
calibrate-error-request = die Kalibrierungsanfrage konnte nicht erstellt werden
calibrate-error-not-sent = die Aufzeichnungen konnten nicht an den Kalibrierungs-Worker gesendet werden: { $detail }
calibrate-error-crashed = das Training wurde beendet ({ $detail }): Versuchen Sie es erneut oder mit anderen Aufzeichnungen
calibrate-error-unreadable = die Nachricht des Kalibrierungs-Workers konnte nicht gelesen werden ({ $detail }); laden Sie die Seite neu
calibrate-error-no-reply = keine Antwort

## The validation's results

calibrate-validation-heading = Validierung mit den eigenen Daten des Patienten
calibrate-validation-cross = Kreuzvalidierung: Das Modell jedes Folds schätzt die Sequenzen, mit denen es nicht trainiert wurde (eine je Modalität).
calibrate-validation-later = Späterer Tag: die Fold-Modelle auf den Sequenzen einer späteren Sitzung. R² ist 1 bei perfekter Anpassung und 0, wenn es nicht besser als der Mittelwert ist.
calibrate-column-validated-on = validiert mit
calibrate-column-opening-r2 = Handöffnung: R²
calibrate-column-opening-error = Handöffnung: typischer Fehler ({ $unit })
calibrate-column-compliance-r2 = Compliance: R²
calibrate-column-compliance-error = Compliance: typischer Fehler
calibrate-model-to-use = Das zu verwendende Modell: { $summary }.
calibrate-held-out = zurückgehaltene Sequenz
calibrate-held-out-label = eine zurückgehaltene Sequenz: Referenz und Schätzung
calibrate-accept = Dieses Modell verwenden
calibrate-download = Modell herunterladen (.onnx)
calibrate-accepted = in Verwendung unter Live und Auswertung als { $name }
calibrate-note-row = { $table } R² { $opening } (Öffnung) / { $compliance } (Compliance)

## The patients' calibrated models (also on Live and Review)

calibrate-model-choice = Kalibriertes Modell eines Patienten:
calibrate-model-choice-none = eines wählen…
calibrate-models-heading = Kalibrierte Modelle dieses Patienten
calibrate-models-use = verwenden
calibrate-models-download = herunterladen

## Ground truth from a hand tracker's file

calibrate-tracker-summary = Referenz aus der Datei eines Hand-Trackers
calibrate-tracker-hint-format = Für eine Aufzeichnung ohne Tracker-Datenstrom: eine CSV-Datei mit Zeit und Öffnungsgrad oder mit den Fingergelenkrotationen von OpenXR (docs/tracker.md).
calibrate-tracker-hint-align = Sie wird anhand der Zeit und ihrer Korrelation mit der Motorposition an der Aufzeichnung ausgerichtet.
calibrate-tracker-recording = Aufzeichnung
calibrate-tracker-has-truth = { $name } (hat eine Referenz)
calibrate-tracker-chart-label = der Motor und die Öffnung laut Tracker, ausgerichtet
calibrate-tracker-offset = Versatz (s)
calibrate-tracker-apply = Auf die Aufzeichnung anwenden
calibrate-tracker-source-column = ihren Öffnungsgrad
calibrate-tracker-source-joints = den Öffnungsgrad aus ihren Fingergelenken
calibrate-tracker-same-clock = auf der Uhr der Aufzeichnung
calibrate-tracker-other-clock = auf einer anderen Uhr, ihr Beginn auf den der Aufzeichnung gesetzt
calibrate-tracker-aligned = { $file }: { $samples ->
        [one] { $samples } Messwert
       *[other] { $samples } Messwerte
    } für { $source }, { $clock }; { $skipped ->
        [one] { $skipped } Zeile übersprungen
       *[other] { $skipped } Zeilen übersprungen
    }. Versatz { $offset } s aus der Kreuzkorrelation mit der Motorposition (Korrelation { $correlation }).
calibrate-tracker-aligned-low = { $file }: { $samples ->
        [one] { $samples } Messwert
       *[other] { $samples } Messwerte
    } für { $source }, { $clock }; { $skipped ->
        [one] { $skipped } Zeile übersprungen
       *[other] { $skipped } Zeilen übersprungen
    }. Versatz { $offset } s aus der Kreuzkorrelation mit der Motorposition (Korrelation { $correlation }: niedrig, prüfen Sie den Versatz).
calibrate-tracker-offset-not-number = der Versatz muss eine Zahl in Sekunden sein
calibrate-tracker-applied = { $name } hat jetzt eine Referenz, Versatz { $offset } s

## Ways of validating a model (the paper's protocols)

calibrate-table-cross-validation = Kreuzvalidierung
calibrate-table-across-users = über Nutzer hinweg
calibrate-table-online = Online-Lauf
