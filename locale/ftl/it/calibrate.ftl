# Handscope: calibrate texts (it). docs/translating.md says how to edit this file.


## The Calibrate page: what to calibrate

calibrate-heading = Calibrazione del modello di un paziente
calibrate-intro = Un modello funziona per il paziente su cui è stato addestrato. Carica in Revisione le registrazioni di calibrazione del paziente (3 sequenze ciascuna in cui aiuta, passive e in cui si oppone, registrate con un tracker della mano), poi addestra e valida qui: la pagina resta utilizzabile e le stime dal vivo continuano nel frattempo.
calibrate-empty = Non è ancora caricata alcuna registrazione di un paziente con pseudonimo.
calibrate-patient = paziente
calibrate-model = modello
calibrate-features = caratteristiche
calibrate-model-lstm = LSTM (quello dell'articolo)
calibrate-model-mlp = MLP
calibrate-model-linear = lineare
calibrate-features-all = esoscheletro ed EMG (f)
calibrate-features-exo = solo esoscheletro (f_exo)
calibrate-features-emg = solo EMG (f_emg)
calibrate-quick = rapido (addestramenti brevi, per una prima occhiata)
calibrate-recording = { $name } ({ $date }, { $segments })
calibrate-recording-no-truth = { $name } ({ $date }, { $segments }; ancora senza riferimento)
calibrate-segments-none = nessun segmento di modalità
calibrate-segments-then = poi
calibrate-start = addestra e valida
calibrate-cancel = annulla

## The calibration's progress

calibrate-status-training = addestramento di { $fit } del modello del paziente: epoca { $epoch } di al massimo { $max }
calibrate-status-reading = lettura delle registrazioni…
calibrate-status-done = fatto: controlla la validazione qui sotto, poi usa il modello oppure no
calibrate-status-failed = la calibrazione non è stata eseguita: { $reason }
calibrate-status-cancelled = annullata: non è stato conservato nulla
calibrate-time-left = circa { $secs } s rimanenti
calibrate-losses-label = perdita di addestramento e di validazione per epoca
# The loss chart as a table: its column titles (a fit is a fold's model or the final model).
calibrate-losses-fit = addestramento
calibrate-losses-epochs = epoche
calibrate-losses-train = ultima perdita di addestramento
calibrate-losses-best = migliore perdita di validazione

## Why a calibration did not run ($detail is the browser's or the worker's message)

calibrate-error-no-model = il worker di calibrazione non ha inviato alcun modello
calibrate-error-not-started = il worker di calibrazione non si è avviato: { $detail }
calibrate-error-request = non è stato possibile preparare la richiesta di calibrazione
calibrate-error-not-sent = non è stato possibile inviare le registrazioni al worker di calibrazione: { $detail }
calibrate-error-crashed = l'addestramento si è interrotto ({ $detail }): riprova, oppure con altre registrazioni
calibrate-error-unreadable = non è stato possibile leggere il messaggio del worker di calibrazione ({ $detail }); ricarica la pagina
calibrate-error-no-reply = nessuna risposta

## The validation's results

calibrate-validation-heading = Validazione sui dati del paziente stesso
calibrate-validation-cross = Validazione incrociata: il modello di ogni fold stima le sequenze su cui non è stato addestrato (una per modalità).
calibrate-validation-later = Giorno successivo: i modelli dei fold sulle sequenze di una sessione successiva. R² vale 1 per un adattamento perfetto e 0 se non fa meglio della media.
calibrate-column-validated-on = validato su
calibrate-column-opening-r2 = apertura della mano: R²
calibrate-column-opening-error = apertura della mano: errore tipico ({ $unit })
calibrate-column-compliance-r2 = compliance: R²
calibrate-column-compliance-error = compliance: errore tipico
calibrate-model-to-use = Il modello da usare: { $summary }.
calibrate-held-out = sequenza esclusa
calibrate-held-out-label = una sequenza esclusa: riferimento e stima
calibrate-accept = usa questo modello
calibrate-download = scarica il modello (.onnx)
calibrate-accepted = in uso in Dal vivo e Revisione come { $name }
calibrate-note-row = { $table } R² { $opening } (apertura) / { $compliance } (compliance)

## The patients' calibrated models (also on Live and Review)

calibrate-model-choice = modello calibrato di un paziente:
calibrate-model-choice-none = scegline uno…
calibrate-models-heading = Modelli calibrati di questo paziente
calibrate-models-use = usa
calibrate-models-download = scarica

## Ground truth from a hand tracker's file

calibrate-tracker-summary = Riferimento dal file di un tracker della mano
calibrate-tracker-hint-format = Per una registrazione senza flusso del tracker: un CSV di tempo e grado di apertura, oppure delle rotazioni delle articolazioni delle dita di OpenXR (docs/tracker.md).
calibrate-tracker-hint-align = Viene allineato alla registrazione in base al tempo e alla sua correlazione con la posizione del motore.
calibrate-tracker-recording = registrazione
calibrate-tracker-has-truth = { $name } (ha il riferimento)
calibrate-tracker-chart-label = il motore e l'apertura del tracker, allineati
calibrate-tracker-offset = sfasamento (s)
calibrate-tracker-apply = applica alla registrazione
calibrate-tracker-source-column = del suo grado di apertura
calibrate-tracker-source-joints = del grado di apertura ricavato dalle articolazioni delle dita
calibrate-tracker-same-clock = sull'orologio della registrazione
calibrate-tracker-other-clock = su un altro orologio, con l'inizio posto su quello della registrazione
calibrate-tracker-aligned = { $file }: { $samples ->
        [one] { $samples } campione
       *[other] { $samples } campioni
    } { $source }, { $clock }; { $skipped ->
        [one] { $skipped } riga saltata
       *[other] { $skipped } righe saltate
    }. Sfasamento di { $offset } s dalla correlazione incrociata con la posizione del motore (correlazione { $correlation }).
calibrate-tracker-aligned-low = { $file }: { $samples ->
        [one] { $samples } campione
       *[other] { $samples } campioni
    } { $source }, { $clock }; { $skipped ->
        [one] { $skipped } riga saltata
       *[other] { $skipped } righe saltate
    }. Sfasamento di { $offset } s dalla correlazione incrociata con la posizione del motore (correlazione { $correlation }: bassa, controlla lo sfasamento).
calibrate-tracker-offset-not-number = lo sfasamento deve essere un numero di secondi
calibrate-tracker-applied = { $name } ha il suo riferimento, sfasamento { $offset } s

## Ways of validating a model (the paper's protocols)

calibrate-table-cross-validation = validazione incrociata
calibrate-table-across-users = tra utenti
calibrate-table-online = sessione online
