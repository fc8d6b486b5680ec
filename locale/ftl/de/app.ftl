# Handscope: app texts (de). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

date-pattern = TT.MM.JJJJ
date-study-day = Tag { $day }
date-study-day-word = Tag

## The language switch

language-label = Sprache

## The navigation: each page's entry in the header

app-nav-live = Live
app-nav-review = Auswertung
app-nav-calibrate = Kalibrierung
app-nav-progress = Verlauf

## The header's "this computer" panel: the offline copy and deleting everything

app-computer-button = dieser Computer
app-computer-panel-label = Dieser Computer
app-offline-saving = Die App wird für die Nutzung ohne Netzwerk auf diesem Computer gespeichert…
app-offline-ready = Funktioniert ohne Netzwerk: Diese Version der App ist auf diesem Computer gespeichert.
app-offline-update-ready = Eine neue Version von Handscope ist bereit: Sie wird verwendet, wenn Handscope das nächste Mal ohne einen anderen offenen Handscope-Tab geladen wird.
app-offline-unavailable = Zum Öffnen wird das Netzwerk benötigt: { $reason }.
app-offline-no-service-workers = dieser Browser speichert hier keine Offline-Kopie (keine Service Worker: Die Seite muss über https oder von diesem Computer kommen)
app-offline-not-registered = der Service Worker konnte nicht registriert werden: { $detail }
app-offline-not-saved = das Speichern der App für die Offline-Nutzung ist fehlgeschlagen (eine Datei konnte nicht abgerufen werden)
app-computer-privacy = Aufzeichnungen, Modelle und Einstellungen bleiben in diesem Browser auf diesem Computer; nichts wird irgendwohin gesendet.
app-erase-start = Alles löschen, was Handscope auf diesem Computer speichert…
app-erase-question = Dies löscht endgültig von diesem Computer:
app-erase-untouched = Dateien, die Sie anderswo exportiert oder heruntergeladen haben, bleiben unberührt. Ein anderer Handscope-Tab muss geschlossen werden, damit das Löschen abgeschlossen wird.
app-erase-confirm = Alles löschen
app-erase-cancel = Abbrechen

## What deleting everything removes, one line each in the confirmation

app-goes-recordings = { $count ->
    [one] { $count } Aufzeichnung
   *[other] { $count } Aufzeichnungen
}
app-goes-patients = { $count ->
    [one] { $count } Patient
   *[other] { $count } Patienten
}
app-goes-recordings-of-patients = { $recordings } von { $patients } ({ $names })
app-goes-calibrated-models = { $count ->
    [one] { $count } kalibriertes Modell
   *[other] { $count } kalibrierte Modelle
}
app-goes-model-in-use = das verwendete Modell ({ $model })
app-goes-unfinished = { $count ->
    [one] { $count } unvollständige Aufzeichnung, zur Wiederherstellung angeboten
   *[other] { $count } unvollständige Aufzeichnungen, zur Wiederherstellung angeboten
}
app-goes-recording-now = die laufende Aufzeichnung ({ $name }), die beendet wird
app-goes-settings = die Einstellungen (Pseudonym des Patienten, Spalten des Exoskeletts und Ähnliches)
app-goes-offline-copy = die Offline-Kopie der App

## The page that replaces the app while and after everything is deleted

app-erased-erasing = Alles, was Handscope auf diesem Computer speichert, wird gelöscht…
app-erased-blocked = Warten, bis die anderen Handscope-Tabs geschlossen sind: Sie halten die Datenbank offen. Schließen Sie sie, dann wird das Löschen abgeschlossen.
app-erased-done = Alles, was Handscope auf diesem Computer gespeichert hatte, ist gelöscht: die Datenbank mit Aufzeichnungen und Modellen, die Einstellungen und die Offline-Kopie. Nichts davon ist übrig. Schließen Sie diesen Tab; wird Handscope erneut geöffnet, beginnt es leer.
app-erased-failed = Nicht alles konnte gelöscht werden: { $reason }. Löschen Sie die Daten dieser Website in den Einstellungen des Browsers (Datenschutz, Websitedaten), um den Vorgang abzuschließen.

## What could not be deleted ($detail is the browser's message)

app-erase-no-window = die Datenbank konnte nicht gelöscht werden: kein Fenster
app-erase-database = die Datenbank konnte nicht gelöscht werden: { $detail }
app-erase-caches = die Offline-Kopie konnte nicht gelöscht werden: { $detail }
app-erase-service-worker = der Service Worker konnte nicht entfernt werden: { $detail }
app-erase-settings = die Einstellungen konnten nicht gelöscht werden: { $detail }
