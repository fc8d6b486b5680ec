# Handscope: live texts (it). docs/translating.md says how to edit this file.

## The page

live-heading = Sessione dal vivo
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-streamed = esporta gli ultimi { $minutes } minuti trasmessi (.hsrec)
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-estimates = esporta le stime degli ultimi { $minutes } minuti (.csv)
# The model in use: its name and what it was trained on.
live-model-in-use = modello: { $name } ({ $summary }).
live-use-demo-model = usa il modello dimostrativo
live-play-demo = avvia la demo: il modello dimostrativo su una sessione registrata
# Before a choice of 10, 30 or 60 s: how much of the past the chart shows.
live-window = finestra
# What a screen reader says for the chart of the estimates.
live-chart-label = grafico dal vivo dello stato della mano
# What a screen reader says for the chart of the devices' signals.
live-inputs-chart-label = grafico dal vivo di EMG e motore

## The model's live run

live-run-no-model = nessun modello: caricane uno in Revisione, o usa il modello dimostrativo
live-run-starting = avvio del modello…
# $devices: the devices below (live-run-waiting-armband…), joined by live-run-waiting-and.
live-run-waiting = in attesa { $devices }
# Between two devices the run waits for.
live-run-waiting-and = e
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-armband = del bracciale
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-exo = dell'esoscheletro
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-tracker = del tracker della mano
live-run-running = stima dal vivo in corso
# $message: why (the model's own error, or live-run-mismatched).
live-run-failed = le stime dal vivo si sono interrotte: { $message }
live-run-mismatched = il worker del modello ha risposto su frame diversi da quelli inviati

## The readouts

live-readout-opening = apertura
live-readout-compliance = compliance
live-readout-delay = ritardo, dal campione alla stima
# $opening: an angle ("35.2°"); $closed: how closed the hand is, in percent.
live-readout-opening-value = { $opening } (chiusa al { $closed }%)
# The median delay, and the delay 99 % of estimates stay under.
live-delay-value = { $median } ms (99%: { $p99 } ms)
# Said by a screen reader when the compliance changes: $word is stiff, neutral or compliant; $opening an angle.
live-announcement = compliance ora { $word }, apertura della mano { $opening }

## Replaying a recording

# Before a list of the loaded recordings.
live-replay-label = riproduci una registrazione caricata come se fosse dal vivo:
live-replay-choose = scegli…
live-replay-start = riproduci
# $name: a recording's file name.
live-replay-gone = { $name } non è più caricata

## A device's connection

live-connection-idle = non connesso
live-connection-connecting = connessione in corso…
# The connected device's name and its firmware's version.
live-connection-firmware = { $name }, firmware { $firmware }
live-connection-reconnecting = connessione persa: nuovo tentativo di connessione ({ $attempt } di { $of })…
live-connection-lost = connessione persa: i campioni ricevuti finora sono conservati
# $reason: the browser's message (often English), or one of the live-lost-… texts.
live-connection-lost-because = connessione persa ({ $reason }): i campioni ricevuti finora sono conservati
live-lost-armband-silent = il bracciale non ha risposto: collegalo di nuovo
live-lost-port-gone = la porta non è tornata disponibile: collegala di nuovo
# $reason: the browser's message (often English).
live-lost-port-gone-after = { $reason }; la porta non è tornata disponibile: collegala di nuovo
# The name of an armband that gives none.
live-armband-unnamed = bracciale
# The simulated armband's name, once connected.
live-armband-simulated = bracciale simulato
# The simulated exoskeleton's name, once connected.
live-exo-simulated = esoscheletro simulato

## The diagnostics strips

live-strip-connection = connessione
live-strip-battery = batteria
# The armband's battery level, in percent.
live-battery-level = { $level }%
live-strip-samples = campioni
live-strip-rate = frequenza
# The rate samples arrive at.
live-rate-hz = { $rate } Hz
# The armband's Bluetooth packets that were not EMG.
live-strip-malformed-packets = pacchetti malformati
# The exoskeleton's lines that could not be read.
live-strip-malformed-lines = righe non comprese
# Samples missing by the device's numbering.
live-strip-lost = persi
# Samples refused because their time went back.
live-strip-clock-back = orologio tornato indietro

## The armband

live-armband-heading = Bracciale (Myo, Bluetooth)
live-armband-no-bluetooth = Questo browser non ha Web Bluetooth: apri Handscope in Chrome o Edge per collegare il bracciale.
# An EMG mode, after "EMG".
live-emg-filtered = filtrato, 50 Hz
# An EMG mode, after "EMG".
live-emg-raw = grezzo, 200 Hz (ricerca)
live-armband-connect = collega il bracciale
# A button beside each device.
live-disconnect = scollega
# A button: connects the simulated armband.
live-armband-simulate = bracciale simulato

## The exoskeleton

live-exo-heading = Esoscheletro (seriale USB)
live-exo-no-serial = Questo browser non ha Web Serial: apri Handscope in Chrome o Edge per collegare l'esoscheletro.
# Before the choice of the port's baud rate.
live-exo-baud = baud
live-exo-connect = collega l'esoscheletro
# A button: connects the simulated exoskeleton.
live-exo-simulate = esoscheletro simulato
live-exo-start-cycle = avvia il ciclo
live-exo-stop-after-cycle = ferma dopo questo ciclo
live-exo-stop-motor = ferma il motore
live-exo-note-simulated = l'esoscheletro simulato esegue il ciclo da solo
live-exo-note-connect-first = collega prima l'esoscheletro
# $command: what the command sent does ("stop the motor").
live-exo-note-sent = inviato: { $command }
live-exo-mapping = formato delle righe (per le righe di un altro dispositivo)
# A button: reads the lines as Handscope's exoskeleton writes them.
live-exo-mapping-reset = protocollo di Handscope

## Recording

live-record-patient = paziente (pseudonimo)
live-record-start = avvia la registrazione
live-record-stop = ferma la registrazione
# A button; (m) is its key, which stays m.
live-record-mark = marcatore (m)
# Before the modality buttons: what the patient is asked to do.
live-record-asked-for = richiesto:
# A modality button; (1) is its key.
live-record-helping = aiuta (1)
# A modality button; (2) is its key.
live-record-passive = passiva (2)
# A modality button; (3) is its key.
live-record-opposing = si oppone (3)
# A button: no modality asked for; (0) is its key.
live-record-no-label = nessuna etichetta (0)
# $name: the recording's file name; $secs its length; $samples and $markers what it holds.
live-record-status = registrazione { $name }: { $secs } s, { $samples ->
        [one] { $samples } campione
       *[other] { $samples } campioni
    }, { $markers ->
        [one] { $markers } marcatore
       *[other] { $markers } marcatori
    }
live-record-export = esporta la registrazione fatta finora
# A marker's label in the recording, numbered from 1.
live-marker-label = marcatore { $number }
# The notes of a recording made on this page, stored in its file.
live-recorded-notes = registrato dal vivo in Handscope
# $name: the recording's file name. A button live-unfinished-recover follows.
live-unfinished = «{ $name }» era in registrazione quando la pagina si è chiusa; ciò che era stato salvato è conservato.
live-unfinished-recover = recuperala

## Recording's problems

live-record-export-failed = non è stato possibile esportare la registrazione fatta finora: { $problem }
live-record-finish-failed = non è stato possibile completare la registrazione: { $error }
live-record-assemble-failed = non è stato possibile completare la registrazione: { $problem }; le parti salvate saranno proposte per il recupero al prossimo caricamento
# $error: why the browser's storage failed ("IndexedDB is full").
live-record-in-memory = { $error }: la registrazione continua solo in memoria; esportala prima di chiudere la scheda (fermarla la propone comunque)
# Why a recording could not be put together: one of its stored parts, numbered from 0.
live-record-part-missing = ne manca la parte { $part }
live-export-estimates-failed = non è stato possibile scrivere le stime: { $error }
live-export-recording-failed = non è stato possibile scrivere la registrazione: { $error }

## The guided calibration

# The paper: the study Handscope's model comes from.
live-protocol-summary = Calibrazione guidata: le 3 sequenze dell'articolo per ciascuna modalità (aiuta, passiva, si oppone)
live-protocol-hint = Ogni sequenza è una registrazione a sé con la sua modalità, per la pagina Calibrazione. Scrivi sopra lo pseudonimo del paziente e collega (o simula) entrambi i dispositivi; il file del tracker della mano si può aggiungere nella pagina Calibrazione (i dispositivi simulati registrano da sé il tracker del loro paziente).
live-protocol-secs = secondi per sequenza
live-protocol-begin = inizia
# What the patient is asked to do, a verb phrase that completes live-protocol-ready and live-protocol-running.
live-instruction-helping = aiutare l'esoscheletro: aprire e chiudere la mano insieme a lui
live-instruction-passive = rilassarsi e lasciare che l'esoscheletro muova la mano
live-instruction-opposing = resistere: opporsi al movimento dell'esoscheletro
# $modality: helping, passive or opposing; $instruction: what the patient does ("help the exoskeleton: open and close the hand with it").
live-protocol-ready = Sequenza { $number } di { $total }, { $modality }: chiedi al paziente di { $instruction }, poi avviala.
# $left: the seconds left in the sequence.
live-protocol-running = Registrazione della sequenza { $number } di { $total }, { $modality }: il paziente deve { $instruction }. Mancano { $left } s.
live-protocol-finished = Tutte le { $total } sequenze sono registrate (in Revisione): calibra il modello del paziente nella pagina Calibrazione.
live-protocol-start = avvia questa sequenza
live-protocol-end = termina la calibrazione guidata

## The armband's Bluetooth problems

# --enable-features=WebBluetooth is a command-line option: keep it as it is.
live-bluetooth-unsupported = questo browser non ha Web Bluetooth: usa Chrome o Edge (su Linux, avvialo con --enable-features=WebBluetooth), o il bracciale simulato
# $detail: the browser's message (often English).
live-bluetooth-not-chosen = nessun bracciale scelto ({ $detail })
live-bluetooth-no-gatt-server = connessione non riuscita: il dispositivo non ha un server GATT
# $detail, here and below: the browser's message (often English).
live-bluetooth-connecting-failed = connessione non riuscita: { $detail }
live-bluetooth-service-failed = ricerca di un servizio non riuscita: { $detail }
live-bluetooth-characteristic-failed = ricerca di una caratteristica non riuscita: { $detail }
live-bluetooth-read-failed = lettura di una caratteristica non riuscita: { $detail }
live-bluetooth-awake-failed = impossibile tenere attivo il bracciale: { $detail }
live-bluetooth-mode-failed = impostazione della modalità EMG non riuscita: { $detail }
live-bluetooth-subscribe-failed = iscrizione alle notifiche non riuscita: { $detail }

## The exoskeleton's serial port

live-serial-unsupported = questo browser non ha Web Serial: usa Chrome o Edge per collegare l'esoscheletro, o l'esoscheletro simulato
# $detail, here and below: the browser's message (often English).
live-serial-not-chosen = nessuna porta seriale scelta ({ $detail })
live-serial-open-failed = apertura della porta non riuscita: { $detail }
live-serial-writer-failed = apertura della porta in scrittura non riuscita: { $detail }
live-serial-send-failed = invio di un comando non riuscito: { $detail }
# A port's name: $vendor and $product its USB ids in hexadecimal ("2341:0043"), $baud its rate.
live-serial-usb = seriale USB { $vendor }:{ $product }, { $baud } baud
# A port's name when it is not a USB one.
live-serial-port = porta seriale, { $baud } baud

## Il formato delle righe dell'esoscheletro

live-mapping-tag = primo campo di una riga di campioni (vuoto: ogni riga)
live-mapping-separator = separatore
live-mapping-seq-column = colonna del numero di sequenza (vuoto: nessuna)
live-mapping-time-column = colonna del tempo del dispositivo (ms) (vuoto: nessuna)
live-mapping-position-column = colonna della posizione del motore
live-mapping-position-scale = radianti per unità di posizione
live-mapping-current-column = colonna della corrente del motore
live-mapping-current-scale = ampere per unità di corrente
live-mapping-not-column = { $text } non è un numero di colonna (0 è la prima colonna)
live-mapping-not-scale = { $text } non è una scala (un numero diverso da 0)
live-mapping-not-separator = { $text } non è un solo carattere separatore

## I comandi dell'esoscheletro

live-command-start-cycle = avvia il ciclo apertura–chiusura
live-command-stop-cycle = fermati dopo questo ciclo
live-command-stop = ferma il motore

## The armband's firmware ($version is like 1.5.1970)

live-firmware = { $version } (revisione hardware { $revision })
