# Handscope: app texts (it). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

date-pattern = GG/MM/AAAA
date-study-day = giorno { $day }
date-study-day-word = giorno

## The language switch

language-label = Lingua

## The navigation: each page's entry in the header

app-nav-live = Dal vivo
app-nav-review = Revisione
app-nav-calibrate = Calibrazione
app-nav-progress = Progressi

## The header's "this computer" panel: the offline copy and deleting everything

app-computer-button = questo computer
app-computer-panel-label = Questo computer
app-offline-saving = Salvataggio dell'app su questo computer per l'uso senza rete…
app-offline-ready = Funziona senza rete: questa versione dell'app è conservata su questo computer.
app-offline-update-ready = È pronta una nuova versione di Handscope: verrà usata la prossima volta che Handscope si apre senza altre schede di Handscope aperte.
app-offline-unavailable = Serve la rete per aprirla: { $reason }.
app-offline-no-service-workers = questo browser non conserva qui una copia offline (nessun service worker: la pagina deve provenire da https o da questo computer)
app-offline-not-registered = non è stato possibile registrare il service worker: { $detail }
app-offline-not-saved = il salvataggio dell'app per l'uso offline non è riuscito (non è stato possibile scaricare un file)
app-computer-privacy = Registrazioni, modelli e impostazioni restano in questo browser su questo computer; nulla viene inviato altrove.
app-erase-start = elimina tutto ciò che Handscope conserva su questo computer…
app-erase-question = Questo elimina da questo computer, definitivamente:
app-erase-untouched = I file esportati o scaricati altrove non vengono toccati. Un'altra scheda di Handscope deve essere chiusa perché l'eliminazione si completi.
app-erase-confirm = elimina tutto
app-erase-cancel = annulla

## What deleting everything removes, one line each in the confirmation

app-goes-recordings = { $count ->
    [one] { $count } registrazione
   *[other] { $count } registrazioni
}
app-goes-patients = { $count ->
    [one] { $count } paziente
   *[other] { $count } pazienti
}
app-goes-recordings-of-patients = { $recordings } di { $patients } ({ $names })
app-goes-calibrated-models = { $count ->
    [one] { $count } modello calibrato
   *[other] { $count } modelli calibrati
}
app-goes-model-in-use = il modello in uso ({ $model })
app-goes-unfinished = { $count ->
    [one] { $count } registrazione incompleta proposta per il recupero
   *[other] { $count } registrazioni incomplete proposte per il recupero
}
app-goes-recording-now = la registrazione in corso ({ $name }), che si interrompe
app-goes-settings = le impostazioni (pseudonimo del paziente, colonne dell'esoscheletro e simili)
app-goes-offline-copy = la copia offline dell'app

## The page that replaces the app while and after everything is deleted

app-erased-erasing = Eliminazione di tutto ciò che Handscope conserva su questo computer…
app-erased-blocked = In attesa che le altre schede di Handscope si chiudano: tengono aperto il suo database. Chiudile e l'eliminazione si completa.
app-erased-done = Tutto ciò che Handscope conservava su questo computer è stato eliminato: il database di registrazioni e modelli, le impostazioni e la copia offline. Non ne resta nulla. Chiudi questa scheda; riaprendo Handscope si parte da zero.
app-erased-failed = Non è stato possibile eliminare tutto: { $reason }. Per completare, elimina i dati di questo sito nelle impostazioni del browser (Privacy, Dati dei siti).

## What could not be deleted ($detail is the browser's message)

app-erase-no-window = non è stato possibile eliminare il database: nessuna finestra
app-erase-database = non è stato possibile eliminare il database: { $detail }
app-erase-caches = non è stato possibile eliminare la copia offline: { $detail }
app-erase-service-worker = non è stato possibile rimuovere il service worker: { $detail }
app-erase-settings = non è stato possibile eliminare le impostazioni: { $detail }
