# Handscope: review texts (fr). docs/translating.md says how to edit this file.

## The Review page

review-heading = Revue d'un enregistrement
review-hint = Les journaux de séance que vous ouvrez ici restent sur cet ordinateur : rien n'est envoyé.
review-warnings = { $count ->
    [one] { $count } avertissement à la lecture
   *[other] { $count } avertissements à la lecture
}

## Where files come in (the drop zone)

review-drop-lead = Déposez ici des journaux de séance (.hsrec, .xdf, .csv, ou les fichiers CSV par flux d'un dossier) et un modèle (.onnx, avec son fichier .onnx.data s'il en a un), ou
review-drop-choose-files = choisissez des fichiers
review-drop-choose-folder = choisissez un dossier
review-drop-or = ou
review-drop-demo-model = utilisez le modèle de démonstration
review-drop-hint = Rien n'est envoyé : les fichiers restent dans ce navigateur.
review-problems-dismiss = fermez

## Problems with a file, each shown after the file's name

review-problem-model-worker = processus du modèle
review-problem-rest-read-without = { $error } ; le reste de { $folder } est lu sans ce fichier
review-problem-no-stream = aucun flux n'a pu être lu : { $files } manquants ou illisibles
review-problem-recovered-in-part = récupéré en partie : { $warning }
review-problem-not-recovered = n'a pas pu être récupéré : { $error }
review-problem-unknown-kind = ni un enregistrement ni un modèle : .hsrec, .xdf, .csv ou .onnx attendu
review-problem-weights-alone = contient les poids d'un modèle : choisissez-le ou déposez-le avec son fichier .onnx
review-problem-stored-unknown = un fichier conservé d'un type inconnu
review-problem-no-samples = le fichier ne contient aucun échantillon
review-problem-read-in-part = { $count ->
    [one] lu en partie, { $count } problème, le premier : { $first }
   *[other] lu en partie, { $count } problèmes, le premier : { $first }
}

## A tracker's ground truth added to a recording ($name: the recording's file name)

review-truth-not-loaded = { $name } n'est plus chargé
review-truth-not-written = { $name } n'a pas pu être écrit avec sa référence : { $error }
review-truth-not-read-back = { $name } n'a pas pu être relu

## Files that cannot be read ($detail: the browser's own message, in its words)

review-file-unreadable = le navigateur n'a pas pu le lire ({ $detail }) ; un dossier s'ouvre avec « { $folder } », ou en déposant les fichiers qu'il contient
review-file-fetch-failed = le téléchargement de { $path } a échoué : { $detail }
review-file-fetch-refused = le téléchargement de { $path } a échoué : le serveur a répondu { $status }
review-file-not-kept = impossible de conserver l'enregistrement : { $detail }

## Keeping files on this computer (IndexedDB, the browser's storage)

review-storage-memory-only = { $error } : les fichiers sont gardés en mémoire seulement
review-storage-not-open = non ouvert
review-storage-unavailable = IndexedDB n'est pas disponible : { $detail }
review-storage-not-opened = IndexedDB n'a pas pu être ouvert : { $detail }
review-storage-full = IndexedDB est plein (QuotaExceededError: { $detail })
review-storage-write-failed = l'écriture dans IndexedDB a échoué : { $detail }
review-storage-not-built = la valeur à conserver n'a pas pu être préparée
review-storage-aborted = la transaction a été interrompue
review-storage-read-failed = la lecture des fichiers conservés a échoué : { $detail }

## The recordings list and the model in use

review-model-loaded = Modèle : { $name } ({ $summary })
review-model-none = Aucun modèle chargé : déposez un fichier .onnx ou utilisez le modèle de démonstration.
review-status-waiting = en attente d'un modèle
review-status-estimating-percent = estimation { $percent } %
review-status-estimating = estimation en cours
review-status-estimated = estimé
review-facts-no-patient = aucun patient indiqué
review-facts-no-date = aucune date indiquée
review-facts-give = indiquez le patient et la date
review-facts-change = modifiez le patient ou la date
review-facts-patient = patient (pseudonyme)
review-facts-date = date
review-facts-date-hint = { $pattern } ou { $day }
review-facts-save = enregistrez
review-facts-cancel = annulez
review-angles-in = angles en

## The scores table and its guide

review-scores-whole = enregistrement entier
review-scores-segment = { $start }–{ $end } s { $modality }
review-scores-over = calculé sur
review-scores-opening-r2 = ouverture de la main : R²
review-scores-opening-rmse = ouverture de la main : erreur type ({ $unit })
review-scores-compliance-r2 = compliance : R²
review-scores-compliance-rmse = compliance : erreur type
review-guide-label = comment lire ces scores
review-guide-heading = Comment lire ces scores
review-guide-r2 = R² dit quelle part du mouvement l'estimation suit : 1 est parfait, 0 ne fait pas mieux que deviner toujours la moyenne, en dessous de 0 c'est pire. Il n'est pas défini là où la référence ne varie pas (un segment n'a qu'une étiquette de compliance).
review-guide-rmse = L'erreur type (RMSE) est la taille d'un écart habituel dans l'unité de la cible : l'ouverture de la main en { $unit } (0 ouverte, { $closed } fermée), la compliance sur son échelle de −1 (s'oppose) à 1 (aide).
review-guide-reference = Pour comparaison, le modèle de l'article sur ses cinq utilisateurs : ouverture de la main R² { $cv-opening-r2 }, erreur type { $cv-opening-rmse } ; compliance R² { $cv-compliance-r2 }, erreur type { $cv-compliance-rmse } (les séances de chaque utilisateur mises de côté à tour de rôle). En direct : { $online-opening-r2 }, { $online-opening-rmse } ; { $online-compliance-r2 }, { $online-compliance-rmse }.

## The review chart's controls

review-chart-play = lecture
review-chart-pause = pause
review-chart-speed = vitesse
review-chart-zoom-in = zoom avant
review-chart-zoom-out = zoom arrière
review-chart-whole = enregistrement entier
review-chart-clock-title = la tête de lecture sur l'horloge de l'enregistrement
review-chart-label = graphique de l'enregistrement : les flèches le déplacent, + et − zooment, espace lance la lecture
review-chart-as-text = le graphique en texte et en tableau
review-chart-hide-text = masquez le graphique en texte
review-chart-text-label = le graphique en texte
review-chart-time = temps
