# Handscope : textes des graphiques (fr) : titres, axes, légendes, lectures et résumés textuels
# des graphiques, dans l'application et les rapports de la CLI. docs/translating.md explique
# comment modifier ce fichier.

## Ce que représentent les lignes et les bandes (légendes)

chart-tracker-truth = suivi (référence)
chart-label-truth = étiquette (référence)
chart-estimate = estimation
chart-device-lost = appareil perdu
chart-asked = demandé : { $modality }
chart-modality-helping = aider
chart-modality-passive = passif
chart-modality-opposing = s'opposer
chart-emg-channel = EMG { $channel }
chart-motor = moteur
chart-estimated = estimée

## Panneaux et titres des axes

chart-hand-opening = ouverture de la main
chart-hand-opening-axis = ouverture de la main ({ $unit }), 0 = ouverte
chart-compliance = compliance
chart-compliance-axis = compliance, −1 s'oppose … 1 aide
chart-emg-envelope = enveloppe EMG
chart-emg-envelope-axis = enveloppe EMG (unités du brassard)
chart-motor-position = position du moteur
chart-motor-position-axis = position du moteur ({ $unit })
chart-motor-current = courant du moteur
chart-motor-current-axis = courant du moteur (A)
chart-time-axis = temps (s)

## Unités choisies par le lecteur

chart-unit-degrees = degrés ({ $symbol })
chart-unit-radians = radians ({ $symbol })
# The unit in a sentence ("hand opening in degrees").
chart-unit-degrees-word = degrés
chart-unit-radians-word = radians

## Lectures et résumés

chart-no-value = aucune valeur ici
chart-reading = { $panel }, { $series }
chart-summary-window = De { $start } à { $end } de l'enregistrement.
chart-summary-asked = Demandé : { $modalities }.
chart-summary-asked-count = { $modality } { $count }×
chart-summary-range = { $series } de { $low } à { $high }
chart-summary-panel = { $panel } : { $ranges }.
chart-r2-not-defined = non défini (la référence ne varie pas)

## Le graphique de l'entraînement (Calibrage)

chart-losses-title = perte par époque : validation (épaisse), entraînement (fine)
chart-epoch-axis = époque
chart-mse-axis = erreur quadratique moyenne

## Le graphique des progrès

chart-rom-per-cycle = amplitude de mouvement par cycle (moyenne)
chart-rom-axis = amplitude de mouvement ({ $unit })
chart-shares = part du temps raide · neutre · coopérante
chart-shares-axis = part de la séance (%)
chart-share-stiff = raide (estim.)
chart-share-neutral = neutre (estim.)
chart-share-compliant = coopérante (estim.)

## Le tableau du rapport de progrès

chart-rom-far = estimation { $gap } { $side ->
        [above] au-dessus de
       *[below] en dessous de
    } celle du suivi
chart-rom-within = à moins de { $limit }
chart-no-tracker = pas de suivi
