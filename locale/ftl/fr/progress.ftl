# Handscope: progress texts (fr). docs/translating.md says how to edit this file.

## The Progress page

progress-heading = Progrès au fil des séances
progress-hint = Amplitude de mouvement et engagement, séance après séance.
progress-patient = patient
progress-no-pseudonym = (sans pseudonyme)
progress-from = du
progress-to = au
progress-export-csv = exportez en CSV
progress-print = imprimez le rapport
progress-delete = supprimez les données de ce patient…
progress-undated-kept = { $count ->
    [one] { $count } séance sans date de calendrier est listée quelles que soient les dates choisies.
   *[other] { $count } séances sans date de calendrier sont listées quelles que soient les dates choisies.
}
progress-no-sessions = Aucune séance estimée pour l'instant : chargez des enregistrements et un modèle sur la page Revue.
progress-chart-label = graphique des progrès

## Deleting a patient's data

progress-delete-question = Supprimer de cet ordinateur toutes les données de { $patient } : { $data } ?
progress-delete-no-pseudonym = les séances sans pseudonyme
progress-delete-filter-note = Le filtre de dates ne limite pas cette suppression : toutes les séances sont supprimées.
progress-delete-confirm = supprimez
progress-delete-cancel = annulez
progress-data-recordings = { $count ->
    [one] { $count } enregistrement
   *[other] { $count } enregistrements
}
progress-data-recordings-between = { $recordings }, du { $first } au { $last }
progress-data-recordings-on = { $recordings }, du { $date }
progress-data-models = { $count ->
    [one] { $count } modèle calibré
   *[other] { $count } modèles calibrés
}
progress-data-and-models = { $recordings } et { $models }

## The report's table

progress-column-date = date
progress-column-session = séance
progress-column-cycles = cycles
progress-column-rom = amplitude de mouvement, estimée
progress-column-rom-spread = par cycle, la plus faible–la plus large (estimée)
progress-column-true-rom = amplitude de mouvement, suivi (référence)
progress-column-agreement = estimation par rapport au suivi
progress-column-stiff = temps raide (estimé)
progress-column-neutral = neutre
progress-column-compliant = coopérante

## The printed report

progress-print-heading = Patient { $patient } · séances : { $from } – { $to }
progress-print-first = la première
progress-print-last = la dernière
