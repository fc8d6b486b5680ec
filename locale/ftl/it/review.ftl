# Handscope: review texts (it). docs/translating.md says how to edit this file.

## The Review page

review-heading = Revisione di una registrazione
review-hint = I log delle sessioni che apri qui restano su questo computer: non viene caricato nulla.
review-warnings = { $count ->
    [one] { $count } avviso durante la lettura
   *[other] { $count } avvisi durante la lettura
}

## Where files come in (the drop zone)

review-drop-lead = Trascina qui i log delle sessioni (.hsrec, .xdf, .csv, o i file CSV per flusso di una cartella) e un modello (.onnx, con il suo file .onnx.data se ne ha uno), oppure
review-drop-choose-files = scegli i file
review-drop-choose-folder = scegli una cartella
review-drop-or = oppure
review-drop-demo-model = usa il modello dimostrativo
review-drop-hint = Non viene caricato nulla: i file restano in questo browser.
review-problems-dismiss = chiudi

## Problems with a file, each shown after the file's name

review-problem-model-worker = worker del modello
review-problem-rest-read-without = { $error }; il resto di { $folder } viene letto senza questo file
review-problem-no-stream = nessun flusso leggibile: { $files } mancanti o illeggibili
review-problem-recovered-in-part = recuperata in parte: { $warning }
review-problem-not-recovered = impossibile recuperarla: { $error }
review-problem-unknown-kind = non è una registrazione né un modello: atteso .hsrec, .xdf, .csv o .onnx
review-problem-weights-alone = contiene i pesi di un modello: sceglilo o trascinalo insieme al suo file .onnx
review-problem-stored-unknown = un file salvato di tipo sconosciuto
review-problem-no-samples = il file non contiene campioni
review-problem-read-in-part = { $count ->
    [one] letta in parte, { $count } problema, il primo: { $first }
   *[other] letta in parte, { $count } problemi, il primo: { $first }
}

## A tracker's ground truth added to a recording ($name: the recording's file name)

review-truth-not-loaded = { $name } non è più caricata
review-truth-not-written = impossibile scrivere { $name } con il suo riferimento: { $error }
review-truth-not-read-back = impossibile rileggere { $name }

## Files that cannot be read ($detail: the browser's own message, in its words)

review-file-unreadable = il browser non è riuscito a leggerlo ({ $detail }); una cartella si apre con “{ $folder }”, o trascinando i file che contiene
review-file-fetch-failed = download di { $path } non riuscito: { $detail }
review-file-fetch-refused = download di { $path } non riuscito: il server ha risposto { $status }
review-file-not-kept = impossibile conservare la registrazione: { $detail }

## Keeping files on this computer (IndexedDB, the browser's storage)

review-storage-memory-only = { $error }: i file restano solo in memoria
review-storage-not-open = non aperto
review-storage-unavailable = IndexedDB non è disponibile: { $detail }
review-storage-not-opened = impossibile aprire IndexedDB: { $detail }
review-storage-full = IndexedDB è pieno (QuotaExceededError: { $detail })
review-storage-write-failed = scrittura in IndexedDB non riuscita: { $detail }
review-storage-not-built = impossibile preparare il valore da salvare
review-storage-aborted = la transazione è stata interrotta
review-storage-read-failed = lettura dei file salvati non riuscita: { $detail }

## The recordings list and the model in use

review-model-loaded = Modello: { $name } ({ $summary })
review-model-none = Nessun modello caricato: trascina un file .onnx o usa il modello dimostrativo.
review-status-waiting = in attesa di un modello
review-status-estimating-percent = stima in corso, { $percent }%
review-status-estimating = stima in corso
review-status-estimated = stimata
review-facts-no-patient = nessun paziente indicato
review-facts-no-date = nessuna data indicata
review-facts-give = indica paziente e data
review-facts-change = modifica paziente o data
review-facts-patient = paziente (pseudonimo)
review-facts-date = data
review-facts-date-hint = { $pattern } o { $day }
review-facts-save = salva
review-facts-cancel = annulla
review-angles-in = angoli in

## The scores table and its guide

review-scores-whole = intera registrazione
review-scores-segment = { $start }–{ $end } s { $modality }
review-scores-over = calcolato su
review-scores-opening-r2 = apertura della mano: R²
review-scores-opening-rmse = apertura della mano: errore tipico ({ $unit })
review-scores-compliance-r2 = compliance: R²
review-scores-compliance-rmse = compliance: errore tipico
review-guide-label = come leggere questi punteggi
review-guide-heading = Come leggere questi punteggi
review-guide-r2 = R² dice quanto del movimento segue la stima: 1 è perfetto, 0 non è meglio che indovinare sempre la media, sotto 0 è peggio. Non è definito dove il riferimento non varia (un segmento ha una sola etichetta di compliance).
review-guide-rmse = L'errore tipico (RMSE) è l'entità di uno scarto abituale nell'unità della grandezza: l'apertura della mano in { $unit } (0 aperta, { $closed } chiusa), la compliance sulla sua scala da −1 (si oppone) a 1 (aiuta).
review-guide-reference = Come riferimento, il modello dell'articolo sui suoi cinque utenti: apertura della mano R² { $cv-opening-r2 }, errore tipico { $cv-opening-rmse }; compliance R² { $cv-compliance-r2 }, errore tipico { $cv-compliance-rmse } (escludendo a turno le sessioni di ciascun utente). In una prova dal vivo: { $online-opening-r2 }, { $online-opening-rmse }; { $online-compliance-r2 }, { $online-compliance-rmse }.

## The review chart's controls

review-chart-play = riproduci
review-chart-pause = pausa
review-chart-speed = velocità
review-chart-zoom-in = ingrandisci
review-chart-zoom-out = riduci
review-chart-whole = intera registrazione
review-chart-clock-title = il cursore di riproduzione sull'orologio della registrazione
review-chart-label = grafico della registrazione: le frecce scorrono, + e − ingrandiscono e riducono, spazio avvia la riproduzione
review-chart-as-text = il grafico come testo e tabella
review-chart-hide-text = nascondi il grafico come testo
review-chart-text-label = il grafico come testo
review-chart-time = tempo
