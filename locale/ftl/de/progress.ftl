# Handscope: progress texts (de). docs/translating.md says how to edit this file.

## The Progress page

progress-heading = Verlauf über die Sitzungen
progress-hint = Bewegungsumfang und Beteiligung, Sitzung für Sitzung.
progress-patient = Patient
progress-no-pseudonym = (kein Pseudonym)
progress-from = von
progress-to = bis
progress-export-csv = CSV exportieren
progress-print = Bericht drucken
progress-delete = Daten dieses Patienten löschen…
progress-undated-kept = { $count ->
    [one] { $count } Sitzung ohne Kalenderdatum wird unabhängig von den gewählten Daten aufgeführt.
   *[other] { $count } Sitzungen ohne Kalenderdatum werden unabhängig von den gewählten Daten aufgeführt.
}
progress-no-sessions = Noch keine geschätzten Sitzungen: Laden Sie auf der Seite Auswertung Aufzeichnungen und ein Modell.
progress-chart-label = Verlaufsdiagramm

## Deleting a patient's data

progress-delete-question = Alle Daten von { $patient } von diesem Computer löschen: { $data }?
progress-delete-no-pseudonym = den Sitzungen ohne Pseudonym
progress-delete-filter-note = Der Datumsfilter schränkt dies nicht ein: Alle Sitzungen werden gelöscht.
progress-delete-confirm = löschen
progress-delete-cancel = abbrechen
progress-data-recordings = { $count ->
    [one] { $count } Aufzeichnung
   *[other] { $count } Aufzeichnungen
}
progress-data-recordings-between = { $recordings }, { $first } bis { $last }
progress-data-recordings-on = { $recordings }, { $date }
progress-data-models = { $count ->
    [one] { $count } kalibriertes Modell
   *[other] { $count } kalibrierte Modelle
}
progress-data-and-models = { $recordings } und { $models }

## The report's table

progress-column-date = Datum
progress-column-session = Sitzung
progress-column-cycles = Zyklen
progress-column-rom = Bewegungsumfang, geschätzt
progress-column-rom-spread = je Zyklus, kleinster–größter (geschätzt)
progress-column-true-rom = Bewegungsumfang, Tracker (Referenz)
progress-column-agreement = Schätzung im Vergleich zum Tracker
progress-column-stiff = Zeit steif (geschätzt)
progress-column-neutral = neutral
progress-column-compliant = mithelfend

## The printed report

progress-print-heading = Patient { $patient } · Sitzungen { $from } bis { $to }
progress-print-first = erste
progress-print-last = letzte
