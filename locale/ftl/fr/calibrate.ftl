# Handscope: calibrate texts (fr). docs/translating.md says how to edit this file.


## The Calibrate page: what to calibrate

calibrate-heading = Calibrer le modèle d'un patient
calibrate-intro = Un modèle fonctionne pour le patient sur lequel il a été entraîné. Chargez dans Revue les enregistrements de calibrage du patient (3 séquences de chaque : il aide, passive, il s'oppose, enregistrées avec un suivi de la main), puis entraînez et validez ici : la page reste utilisable et les estimations en direct continuent pendant ce temps.
calibrate-empty = Aucun enregistrement d'un patient nommé n'est encore chargé.
calibrate-patient = patient
calibrate-model = modèle
calibrate-features = caractéristiques
calibrate-model-lstm = LSTM (celui de l'article)
calibrate-model-mlp = MLP
calibrate-model-linear = linéaire
calibrate-features-all = exosquelette et EMG (f)
calibrate-features-exo = exosquelette seul (f_exo)
calibrate-features-emg = EMG seul (f_emg)
calibrate-quick = rapide (ajustements courts, pour un premier aperçu)
calibrate-recording = { $name } ({ $date }, { $segments })
calibrate-recording-no-truth = { $name } ({ $date }, { $segments } ; pas encore de référence)
calibrate-segments-none = aucun segment de modalité
calibrate-segments-then = puis
calibrate-start = entraînez et validez
calibrate-cancel = annulez

## The calibration's progress

calibrate-status-training = entraînement de { $fit } du modèle du patient : époque { $epoch } sur { $max } au plus
calibrate-status-reading = lecture des enregistrements…
calibrate-status-done = terminé : vérifiez la validation ci-dessous, puis utilisez le modèle ou non
calibrate-status-failed = le calibrage n'a pas pu s'exécuter : { $reason }
calibrate-status-cancelled = annulé : rien n'a été conservé
calibrate-time-left = environ { $secs } s restantes
calibrate-losses-label = perte d'entraînement et de validation par époque
# The loss chart as a table: its column titles (a fit is a fold's model or the final model).
calibrate-losses-fit = ajustement
calibrate-losses-epochs = époques
calibrate-losses-train = dernière perte d'entraînement
calibrate-losses-best = meilleure perte de validation

## Why a calibration did not run ($detail is the browser's or the worker's message)

calibrate-error-no-model = le worker de calibrage n'a envoyé aucun modèle
calibrate-error-not-started = le worker de calibrage n'a pas démarré : { $detail }
calibrate-error-request = la demande de calibrage n'a pas pu être préparée
calibrate-error-not-sent = les enregistrements n'ont pas pu être envoyés au worker de calibrage : { $detail }
calibrate-error-crashed = l'entraînement s'est arrêté ({ $detail }) : réessayez, ou avec d'autres enregistrements
calibrate-error-unreadable = le message du worker de calibrage n'a pas pu être lu ({ $detail }) ; rechargez la page
calibrate-error-no-reply = aucune réponse

## The validation's results

calibrate-validation-heading = Validation sur les propres données du patient
calibrate-validation-cross = Validation croisée : le modèle de chaque pli estime les séquences sur lesquelles il n'a pas été entraîné (une de chaque modalité).
calibrate-validation-later = Jour ultérieur : les modèles des plis sur les séquences d'une séance ultérieure. R² vaut 1 pour un ajustement parfait et 0 s'il ne fait pas mieux que la moyenne.
calibrate-column-validated-on = validé sur
calibrate-column-opening-r2 = ouverture de la main : R²
calibrate-column-opening-error = ouverture de la main : erreur typique ({ $unit })
calibrate-column-compliance-r2 = compliance : R²
calibrate-column-compliance-error = compliance : erreur typique
calibrate-model-to-use = Le modèle à utiliser : { $summary }.
calibrate-held-out = séquence mise de côté
calibrate-held-out-label = une séquence mise de côté : référence et estimation
calibrate-accept = utilisez ce modèle
calibrate-download = téléchargez le modèle (.onnx)
calibrate-accepted = utilisé dans En direct et Revue sous le nom { $name }
calibrate-note-row = { $table } R² { $opening } (ouverture) / { $compliance } (compliance)

## The patients' calibrated models (also on Live and Review)

calibrate-model-choice = modèle calibré d'un patient :
calibrate-model-choice-none = choisissez-en un…
calibrate-models-heading = Modèles calibrés de ce patient
calibrate-models-use = utilisez
calibrate-models-download = téléchargez

## Ground truth from a hand tracker's file

calibrate-tracker-summary = Référence à partir du fichier d'un suivi de la main
calibrate-tracker-hint-format = Pour un enregistrement sans flux de suivi : un CSV du temps et du degré d'ouverture, ou des rotations des articulations des doigts d'OpenXR (docs/tracker.md).
calibrate-tracker-hint-align = Il est aligné sur l'enregistrement par le temps et par sa corrélation avec la position du moteur.
calibrate-tracker-recording = enregistrement
calibrate-tracker-has-truth = { $name } (a sa référence)
calibrate-tracker-chart-label = le moteur et l'ouverture selon le suivi, alignés
calibrate-tracker-offset = décalage (s)
calibrate-tracker-apply = appliquez à l'enregistrement
calibrate-tracker-source-column = de son degré d'ouverture
calibrate-tracker-source-joints = du degré d'ouverture tiré des articulations des doigts
calibrate-tracker-same-clock = sur l'horloge de l'enregistrement
calibrate-tracker-other-clock = sur une autre horloge, son début placé à celui de l'enregistrement
calibrate-tracker-aligned = { $file } : { $samples ->
        [one] { $samples } échantillon
       *[other] { $samples } échantillons
    } { $source }, { $clock } ; { $skipped ->
        [one] { $skipped } ligne ignorée
       *[other] { $skipped } lignes ignorées
    }. Décalage de { $offset } s d'après la corrélation croisée avec la position du moteur (corrélation { $correlation }).
calibrate-tracker-aligned-low = { $file } : { $samples ->
        [one] { $samples } échantillon
       *[other] { $samples } échantillons
    } { $source }, { $clock } ; { $skipped ->
        [one] { $skipped } ligne ignorée
       *[other] { $skipped } lignes ignorées
    }. Décalage de { $offset } s d'après la corrélation croisée avec la position du moteur (corrélation { $correlation } : faible, vérifiez le décalage).
calibrate-tracker-offset-not-number = le décalage doit être un nombre de secondes
calibrate-tracker-applied = { $name } a sa référence, décalage { $offset } s

## Ways of validating a model (the paper's protocols)

calibrate-table-cross-validation = validation croisée
calibrate-table-across-users = entre utilisateurs
calibrate-table-online = séance en ligne
