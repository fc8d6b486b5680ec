# Handscope: progress texts (it). docs/translating.md says how to edit this file.

## The Progress page

progress-heading = Progressi nelle sessioni
progress-hint = Ampiezza di movimento e partecipazione, sessione dopo sessione.
progress-patient = paziente
progress-no-pseudonym = (nessuno pseudonimo)
progress-from = dal
progress-to = al
progress-export-csv = esporta CSV
progress-print = stampa il resoconto
progress-delete = elimina i dati di questo paziente…
progress-undated-kept = { $count ->
    [one] { $count } sessione senza data di calendario è elencata qualunque siano le date scelte.
   *[other] { $count } sessioni senza data di calendario sono elencate qualunque siano le date scelte.
}
progress-no-sessions = Ancora nessuna sessione stimata: carica registrazioni e un modello nella pagina Revisione.
progress-chart-label = grafico dei progressi

## Deleting a patient's data

progress-delete-question = Eliminare da questo computer tutti i dati di { $patient }: { $data }?
progress-delete-no-pseudonym = le sessioni senza pseudonimo
progress-delete-filter-note = Il filtro per data non limita l'eliminazione: vengono eliminate tutte le sessioni.
progress-delete-confirm = elimina
progress-delete-cancel = annulla
progress-data-recordings = { $count ->
    [one] { $count } registrazione
   *[other] { $count } registrazioni
}
progress-data-recordings-between = { $recordings }, dal { $first } al { $last }
progress-data-recordings-on = { $recordings }, del { $date }
progress-data-models = { $count ->
    [one] { $count } modello calibrato
   *[other] { $count } modelli calibrati
}
progress-data-and-models = { $recordings } e { $models }

## The report's table

progress-column-date = data
progress-column-session = sessione
progress-column-cycles = cicli
progress-column-rom = ampiezza di movimento, stimata
progress-column-rom-spread = per ciclo, minima–massima (stimata)
progress-column-true-rom = ampiezza di movimento, tracker (riferimento)
progress-column-agreement = stima rispetto al tracker
progress-column-stiff = tempo rigida (stimato)
progress-column-neutral = neutra
progress-column-compliant = collaborante

## The printed report

progress-print-heading = Paziente { $patient } · sessioni: { $from } – { $to }
progress-print-first = la prima
progress-print-last = l'ultima
