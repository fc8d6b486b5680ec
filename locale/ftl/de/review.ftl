# Handscope: review texts (de). docs/translating.md says how to edit this file.

## The Review page

review-heading = Aufzeichnung auswerten
review-hint = Sitzungsprotokolle, die Sie hier öffnen, bleiben auf diesem Computer: Es wird nichts hochgeladen.
review-warnings = { $count ->
    [one] { $count } Warnung beim Lesen
   *[other] { $count } Warnungen beim Lesen
}

## Where files come in (the drop zone)

review-drop-lead = Legen Sie hier Sitzungsprotokolle (.hsrec, .xdf, .csv oder die CSV-Dateien je Datenstrom eines Ordners) und ein Modell (.onnx, mit seiner .onnx.data-Datei, falls es eine hat) ab, oder
review-drop-choose-files = Dateien auswählen
review-drop-choose-folder = Ordner auswählen
review-drop-or = oder
review-drop-demo-model = Demo-Modell verwenden
review-drop-hint = Es wird nichts hochgeladen: Die Dateien bleiben in diesem Browser.
review-problems-dismiss = schließen

## Problems with a file, each shown after the file's name

review-problem-model-worker = Modell-Worker
review-problem-rest-read-without = { $error }; der Rest von { $folder } wird ohne diese Datei gelesen
review-problem-no-stream = kein Datenstrom lesbar: { $files } fehlen oder sind unlesbar
review-problem-recovered-in-part = teilweise wiederhergestellt: { $warning }
review-problem-not-recovered = konnte nicht wiederhergestellt werden: { $error }
review-problem-unknown-kind = weder Aufzeichnung noch Modell: erwartet wird .hsrec, .xdf, .csv oder .onnx
review-problem-weights-alone = enthält die Gewichte eines Modells: Wählen Sie sie zusammen mit ihrer .onnx-Datei aus oder legen Sie beide zusammen ab
review-problem-stored-unknown = eine gespeicherte Datei unbekannter Art
review-problem-no-samples = die Datei enthält keine Messwerte
review-problem-read-in-part = { $count ->
    [one] teilweise gelesen, { $count } Problem, das erste: { $first }
   *[other] teilweise gelesen, { $count } Probleme, das erste: { $first }
}

## A tracker's ground truth added to a recording ($name: the recording's file name)

review-truth-not-loaded = { $name } ist nicht mehr geladen
review-truth-not-written = { $name } konnte nicht mit seiner Referenz geschrieben werden: { $error }
review-truth-not-read-back = { $name } konnte nicht zurückgelesen werden

## Files that cannot be read ($detail: the browser's own message, in its words)

review-file-unreadable = der Browser konnte sie nicht lesen ({ $detail }); ein Ordner wird mit „{ $folder }“ geöffnet oder indem Sie die Dateien darin ablegen
review-file-fetch-failed = Abrufen von { $path } fehlgeschlagen: { $detail }
review-file-fetch-refused = Abrufen von { $path } fehlgeschlagen: Der Server antwortete { $status }
review-file-not-kept = die Aufzeichnung konnte nicht gespeichert werden: { $detail }

## Keeping files on this computer (IndexedDB, the browser's storage)

review-storage-memory-only = { $error }: Dateien werden nur im Arbeitsspeicher gehalten
review-storage-not-open = nicht geöffnet
review-storage-unavailable = IndexedDB ist nicht verfügbar: { $detail }
review-storage-not-opened = IndexedDB konnte nicht geöffnet werden: { $detail }
review-storage-full = IndexedDB ist voll (QuotaExceededError: { $detail })
review-storage-write-failed = Schreiben in IndexedDB fehlgeschlagen: { $detail }
review-storage-not-built = der zu speichernde Wert konnte nicht erstellt werden
review-storage-aborted = die Transaktion wurde abgebrochen
review-storage-read-failed = Lesen der gespeicherten Dateien fehlgeschlagen: { $detail }

## The recordings list and the model in use

review-model-loaded = Modell: { $name } ({ $summary })
review-model-none = Kein Modell geladen: Legen Sie eine .onnx-Datei ab oder verwenden Sie das Demo-Modell.
review-status-waiting = wartet auf ein Modell
review-status-estimating-percent = Schätzung { $percent } %
review-status-estimating = Schätzung läuft
review-status-estimated = geschätzt
review-facts-no-patient = kein Patient angegeben
review-facts-no-date = kein Datum angegeben
review-facts-give = Patient und Datum angeben
review-facts-change = Patient oder Datum ändern
review-facts-patient = Patient (Pseudonym)
review-facts-date = Datum
review-facts-date-hint = { $pattern } oder { $day }
review-facts-save = speichern
review-facts-cancel = abbrechen
review-angles-in = Winkel in

## The scores table and its guide

review-scores-whole = ganze Aufzeichnung
review-scores-segment = { $start }–{ $end } s { $modality }
review-scores-over = bewertet über
review-scores-opening-r2 = Handöffnung: R²
review-scores-opening-rmse = Handöffnung: typischer Fehler ({ $unit })
review-scores-compliance-r2 = Compliance: R²
review-scores-compliance-rmse = Compliance: typischer Fehler
review-guide-label = wie diese Werte zu lesen sind
review-guide-heading = Wie diese Werte zu lesen sind
review-guide-r2 = R² sagt, wie viel der Bewegung die Schätzung folgt: 1 ist perfekt, 0 nicht besser, als immer den Mittelwert zu raten, unter 0 schlechter als das. Es ist nicht definiert, wo die Referenz nicht schwankt (ein Abschnitt hat nur eine Compliance-Vorgabe).
review-guide-rmse = Der typische Fehler (RMSE) ist die Größe einer üblichen Abweichung in der Einheit der Zielgröße: Handöffnung in { $unit } (0 offen, { $closed } geschlossen), Compliance auf ihrer Skala von −1 (widersetzt sich) bis 1 (hilft).
review-guide-reference = Zum Vergleich das Modell der Veröffentlichung bei ihren fünf Nutzern: Handöffnung R² { $cv-opening-r2 }, typischer Fehler { $cv-opening-rmse }; Compliance R² { $cv-compliance-r2 }, typischer Fehler { $cv-compliance-rmse } (die Sitzungen jedes Nutzers der Reihe nach zurückgehalten). In einem Live-Durchlauf: { $online-opening-r2 }, { $online-opening-rmse }; { $online-compliance-r2 }, { $online-compliance-rmse }.

## The review chart's controls

review-chart-play = abspielen
review-chart-pause = anhalten
review-chart-speed = Geschwindigkeit
review-chart-zoom-in = vergrößern
review-chart-zoom-out = verkleinern
review-chart-whole = ganze Aufzeichnung
review-chart-clock-title = die Abspielposition auf der Uhr der Aufzeichnung
review-chart-label = Diagramm der Aufzeichnung: Pfeiltasten verschieben, + und − zoomen, Leertaste spielt ab
review-chart-as-text = Diagramm als Text und Tabelle
review-chart-hide-text = Diagramm als Text ausblenden
review-chart-text-label = das Diagramm als Text
review-chart-time = Zeit
