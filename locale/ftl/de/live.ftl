# Handscope: live texts (de). docs/translating.md says how to edit this file.

## The page

live-heading = Live-Sitzung
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-streamed = Datenströme der letzten { $minutes } Minuten exportieren (.hsrec)
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-estimates = Schätzungen der letzten { $minutes } Minuten exportieren (.csv)
# The model in use: its name and what it was trained on.
live-model-in-use = Modell: { $name } ({ $summary }).
live-use-demo-model = Demo-Modell verwenden
live-play-demo = Demo abspielen: das Demo-Modell auf einer aufgezeichneten Sitzung
# Before a choice of 10, 30 or 60 s: how much of the past the chart shows.
live-window = Fenster
# What a screen reader says for the chart of the estimates.
live-chart-label = Live-Diagramm des Handzustands
# What a screen reader says for the chart of the devices' signals.
live-inputs-chart-label = Live-Diagramm von EMG und Motor

## The model's live run

live-run-no-model = kein Modell: Laden Sie eines auf der Seite Auswertung oder verwenden Sie das Demo-Modell
live-run-starting = Modell wird gestartet…
# $devices: the devices below (live-run-waiting-armband…), joined by live-run-waiting-and.
live-run-waiting = warte auf { $devices }
# Between two devices the run waits for.
live-run-waiting-and = und
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-armband = das Armband
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-exo = das Exoskelett
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-tracker = den Hand-Tracker
live-run-running = Live-Schätzung läuft
# $message: why (the model's own error, or live-run-mismatched).
live-run-failed = die Live-Schätzungen wurden beendet: { $message }
live-run-mismatched = der Modell-Worker hat auf andere Frames geantwortet als gesendet

## The readouts

live-readout-opening = Öffnung
live-readout-compliance = Compliance
live-readout-delay = Verzögerung, Messwert bis Schätzung
# $opening: an angle ("35.2°"); $closed: how closed the hand is, in percent.
live-readout-opening-value = { $opening } ({ $closed } % geschlossen)
# The median delay, and the delay 99 % of estimates stay under.
live-delay-value = { $median } ms (99 %: { $p99 } ms)
# Said by a screen reader when the compliance changes: $word is stiff, neutral or compliant; $opening an angle.
live-announcement = Compliance jetzt { $word }, Handöffnung { $opening }

## Replaying a recording

# Before a list of the loaded recordings.
live-replay-label = eine geladene Aufzeichnung wie live abspielen:
live-replay-choose = auswählen…
live-replay-start = abspielen
# $name: a recording's file name.
live-replay-gone = { $name } ist nicht mehr geladen

## A device's connection

live-connection-idle = nicht verbunden
live-connection-connecting = wird verbunden…
# The connected device's name and its firmware's version.
live-connection-firmware = { $name }, Firmware { $firmware }
live-connection-reconnecting = Verbindung verloren: neuer Verbindungsversuch ({ $attempt } von { $of })…
live-connection-lost = Verbindung verloren: die bisherigen Messwerte bleiben erhalten
# $reason: the browser's message (often English), or one of the live-lost-… texts.
live-connection-lost-because = Verbindung verloren ({ $reason }): die bisherigen Messwerte bleiben erhalten
live-lost-armband-silent = das Armband hat nicht geantwortet: Verbinden Sie es erneut
live-lost-port-gone = der Anschluss ist nicht zurückgekehrt: Verbinden Sie ihn erneut
# $reason: the browser's message (often English).
live-lost-port-gone-after = { $reason }; der Anschluss ist nicht zurückgekehrt: Verbinden Sie ihn erneut
# The name of an armband that gives none.
live-armband-unnamed = Armband
# The simulated armband's name, once connected.
live-armband-simulated = simuliertes Armband
# The simulated exoskeleton's name, once connected.
live-exo-simulated = simuliertes Exoskelett

## The diagnostics strips

live-strip-connection = Verbindung
live-strip-battery = Akku
# The armband's battery level, in percent.
live-battery-level = { $level } %
live-strip-samples = Messwerte
live-strip-rate = Rate
# The rate samples arrive at.
live-rate-hz = { $rate } Hz
# The armband's Bluetooth packets that were not EMG.
live-strip-malformed-packets = fehlerhafte Pakete
# The exoskeleton's lines that could not be read.
live-strip-malformed-lines = unverständliche Zeilen
# Samples missing by the device's numbering.
live-strip-lost = verloren
# Samples refused because their time went back.
live-strip-clock-back = Uhr zurückgesprungen

## The armband

live-armband-heading = Armband (Myo, Bluetooth)
live-armband-no-bluetooth = Dieser Browser hat kein Web Bluetooth: Öffnen Sie Handscope in Chrome oder Edge, um das Armband zu verbinden.
# An EMG mode, after "EMG".
live-emg-filtered = gefiltert, 50 Hz
# An EMG mode, after "EMG".
live-emg-raw = roh, 200 Hz (Forschung)
live-armband-connect = Armband verbinden
# A button beside each device.
live-disconnect = trennen
# A button: connects the simulated armband.
live-armband-simulate = simuliertes Armband

## The exoskeleton

live-exo-heading = Exoskelett (USB, seriell)
live-exo-no-serial = Dieser Browser hat kein Web Serial: Öffnen Sie Handscope in Chrome oder Edge, um das Exoskelett zu verbinden.
# Before the choice of the port's baud rate.
live-exo-baud = Baud
live-exo-connect = Exoskelett verbinden
# A button: connects the simulated exoskeleton.
live-exo-simulate = simuliertes Exoskelett
live-exo-start-cycle = Zyklus starten
live-exo-stop-after-cycle = nach diesem Zyklus anhalten
live-exo-stop-motor = Motor anhalten
live-exo-note-simulated = das simulierte Exoskelett fährt seinen Zyklus von selbst
live-exo-note-connect-first = Verbinden Sie zuerst das Exoskelett
# $command: what the command sent does ("stop the motor").
live-exo-note-sent = gesendet: { $command }
live-exo-mapping = Zeilenformat (für die Zeilen eines anderen Geräts)
# A button: reads the lines as Handscope's exoskeleton writes them.
live-exo-mapping-reset = Handscopes eigenes Protokoll

## Recording

live-record-patient = Patient (Pseudonym)
live-record-start = Aufzeichnung starten
live-record-stop = Aufzeichnung beenden
# A button; (m) is its key, which stays m.
live-record-mark = Markierung (m)
# Before the modality buttons: what the patient is asked to do.
live-record-asked-for = gefordert:
# A modality button; (1) is its key.
live-record-helping = hilft (1)
# A modality button; (2) is its key.
live-record-passive = passiv (2)
# A modality button; (3) is its key.
live-record-opposing = widersetzt sich (3)
# A button: no modality asked for; (0) is its key.
live-record-no-label = keine Vorgabe (0)
# $name: the recording's file name; $secs its length; $samples and $markers what it holds.
live-record-status = Aufzeichnung { $name }: { $secs } s, { $samples ->
        [one] { $samples } Messwert
       *[other] { $samples } Messwerte
    }, { $markers ->
        [one] { $markers } Markierung
       *[other] { $markers } Markierungen
    }
live-record-export = bisherige Aufzeichnung exportieren
# A marker's label in the recording, numbered from 1.
live-marker-label = Markierung { $number }
# The notes of a recording made on this page, stored in its file.
live-recorded-notes = live in Handscope aufgezeichnet
# $name: the recording's file name. A button live-unfinished-recover follows.
live-unfinished = „{ $name }“ wurde gerade aufgezeichnet, als die Seite geschlossen wurde; das Gespeicherte bleibt erhalten.
live-unfinished-recover = wiederherstellen

## Recording's problems

live-record-export-failed = die bisherige Aufzeichnung konnte nicht exportiert werden: { $problem }
live-record-finish-failed = die Aufzeichnung konnte nicht abgeschlossen werden: { $error }
live-record-assemble-failed = die Aufzeichnung konnte nicht abgeschlossen werden: { $problem }; ihre gespeicherten Teile werden beim nächsten Laden zur Wiederherstellung angeboten
# $error: why the browser's storage failed ("IndexedDB is full").
live-record-in-memory = { $error }: die Aufzeichnung läuft nur im Arbeitsspeicher weiter; exportieren Sie sie vor dem Schließen des Tabs (auch beim Beenden wird sie angeboten)
# Why a recording could not be put together: one of its stored parts, numbered from 0.
live-record-part-missing = Teil { $part } davon fehlt
live-export-estimates-failed = die Schätzungen konnten nicht geschrieben werden: { $error }
live-export-recording-failed = die Aufzeichnung konnte nicht geschrieben werden: { $error }

## The guided calibration

# The paper: the study Handscope's model comes from.
live-protocol-summary = Geführte Kalibrierung: die 3 Sequenzen der Studie je Modalität (hilft, passiv, widersetzt sich)
live-protocol-hint = Jede Sequenz ist eine eigene Aufzeichnung mit ihrer Modalität, für die Seite Kalibrierung. Geben Sie oben das Pseudonym des Patienten ein und verbinden (oder simulieren) Sie beide Geräte; die Datei des Hand-Trackers kann auf der Seite Kalibrierung hinzugefügt werden (simulierte Geräte zeichnen den Tracker ihres Patienten selbst auf).
live-protocol-secs = Sekunden pro Sequenz
live-protocol-begin = beginnen
# What the patient is asked to do, a verb phrase that completes live-protocol-ready and live-protocol-running.
live-instruction-helping = dem Exoskelett zu helfen und die Hand mit ihm zu öffnen und zu schließen
live-instruction-passive = sich zu entspannen und das Exoskelett die Hand bewegen zu lassen
live-instruction-opposing = Widerstand zu leisten und gegen die Bewegung des Exoskeletts zu halten
# $modality: helping, passive or opposing; $instruction: what the patient does ("help the exoskeleton: open and close the hand with it").
live-protocol-ready = Sequenz { $number } von { $total }, { $modality }: Bitten Sie den Patienten, { $instruction }, und starten Sie sie dann.
# $left: the seconds left in the sequence.
live-protocol-running = Sequenz { $number } von { $total } wird aufgezeichnet, { $modality }: Der Patient soll versuchen, { $instruction }. Noch { $left } s.
live-protocol-finished = Alle { $total } Sequenzen sind aufgezeichnet (in Auswertung): Kalibrieren Sie das Modell des Patienten auf der Seite Kalibrierung.
live-protocol-start = diese Sequenz starten
live-protocol-end = geführte Kalibrierung beenden

## The armband's Bluetooth problems

# --enable-features=WebBluetooth is a command-line option: keep it as it is.
live-bluetooth-unsupported = dieser Browser hat kein Web Bluetooth: Verwenden Sie Chrome oder Edge (unter Linux mit --enable-features=WebBluetooth gestartet) oder das simulierte Armband
# $detail: the browser's message (often English).
live-bluetooth-not-chosen = kein Armband ausgewählt ({ $detail })
live-bluetooth-no-gatt-server = Verbinden fehlgeschlagen: das Gerät hat keinen GATT-Server
# $detail, here and below: the browser's message (often English).
live-bluetooth-connecting-failed = Verbinden fehlgeschlagen: { $detail }
live-bluetooth-service-failed = Suche nach einem Dienst fehlgeschlagen: { $detail }
live-bluetooth-characteristic-failed = Suche nach einer Charakteristik fehlgeschlagen: { $detail }
live-bluetooth-read-failed = Lesen einer Charakteristik fehlgeschlagen: { $detail }
live-bluetooth-awake-failed = Wachhalten des Armbands fehlgeschlagen: { $detail }
live-bluetooth-mode-failed = Einstellen des EMG-Modus fehlgeschlagen: { $detail }
live-bluetooth-subscribe-failed = Abonnieren der Benachrichtigungen fehlgeschlagen: { $detail }

## The exoskeleton's serial port

live-serial-unsupported = dieser Browser hat kein Web Serial: Verwenden Sie Chrome oder Edge, um das Exoskelett zu verbinden, oder das simulierte Exoskelett
# $detail, here and below: the browser's message (often English).
live-serial-not-chosen = kein serieller Anschluss ausgewählt ({ $detail })
live-serial-open-failed = Öffnen des Anschlusses fehlgeschlagen: { $detail }
live-serial-writer-failed = Öffnen des Anschlusses zum Schreiben fehlgeschlagen: { $detail }
live-serial-send-failed = Senden eines Befehls fehlgeschlagen: { $detail }
# A port's name: $vendor and $product its USB ids in hexadecimal ("2341:0043"), $baud its rate.
live-serial-usb = USB-seriell { $vendor }:{ $product }, { $baud } Baud
# A port's name when it is not a USB one.
live-serial-port = serieller Anschluss, { $baud } Baud

## Das Zeilenformat des Exoskeletts

live-mapping-tag = erstes Feld einer Messzeile (leer: jede Zeile)
live-mapping-separator = Trennzeichen
live-mapping-seq-column = Spalte der Sequenznummer (leer: keine)
live-mapping-time-column = Spalte der Gerätezeit (ms) (leer: keine)
live-mapping-position-column = Spalte der Motorposition
live-mapping-position-scale = Radiant je Positionseinheit
live-mapping-current-column = Spalte des Motorstroms
live-mapping-current-scale = Ampere je Stromeinheit
live-mapping-not-column = { $text } ist keine Spaltennummer (0 ist die erste Spalte)
live-mapping-not-scale = { $text } ist kein Maßstab (eine Zahl ungleich 0)
live-mapping-not-separator = { $text } ist nicht genau ein Trennzeichen

## Die Befehle des Exoskeletts

live-command-start-cycle = den Öffnen–Schließen-Zyklus starten
live-command-stop-cycle = nach diesem Zyklus anhalten
live-command-stop = den Motor anhalten

## The armband's firmware ($version is like 1.5.1970)

live-firmware = { $version } (Hardware-Revision { $revision })
