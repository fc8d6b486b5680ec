# Handscope: testi dei grafici (it): titoli, assi, legende, letture e riassunti testuali dei
# grafici, nell'app e nei rapporti della CLI. docs/translating.md spiega come modificare il file.

## Che cosa rappresentano linee e bande (legende)

chart-tracker-truth = tracker (riferimento)
chart-label-truth = etichetta (riferimento)
chart-estimate = stima
chart-device-lost = dispositivo perso
chart-asked = richiesto: { $modality }
chart-modality-helping = aiutare
chart-modality-passive = passivo
chart-modality-opposing = opporsi
chart-emg-channel = EMG { $channel }
chart-motor = motore
chart-estimated = stimata

## Pannelli e titoli degli assi

chart-hand-opening = apertura della mano
chart-hand-opening-axis = apertura della mano ({ $unit }), 0 = aperta
chart-compliance = compliance
chart-compliance-axis = compliance, −1 si oppone … 1 aiuta
chart-emg-envelope = inviluppo EMG
chart-emg-envelope-axis = inviluppo EMG (unità del bracciale)
chart-motor-position = posizione del motore
chart-motor-position-axis = posizione del motore ({ $unit })
chart-motor-current = corrente del motore
chart-motor-current-axis = corrente del motore (A)
chart-time-axis = tempo (s)

## Unità scelte dal lettore

chart-unit-degrees = gradi ({ $symbol })
chart-unit-radians = radianti ({ $symbol })
# The unit in a sentence ("hand opening in degrees").
chart-unit-degrees-word = gradi
chart-unit-radians-word = radianti

## Letture e riassunti

chart-no-value = nessun valore qui
chart-reading = { $panel }, { $series }
chart-summary-window = Da { $start } a { $end } della registrazione.
chart-summary-asked = Richiesto: { $modalities }.
chart-summary-asked-count = { $modality } { $count }×
chart-summary-range = { $series } da { $low } a { $high }
chart-summary-panel = { $panel }: { $ranges }.
chart-r2-not-defined = non definito (il riferimento non varia)

## Il grafico dell'addestramento (Calibrazione)

chart-losses-title = errore per epoca: validazione (spessa), addestramento (sottile)
chart-epoch-axis = epoca
chart-mse-axis = errore quadratico medio

## Il grafico dei progressi

chart-rom-per-cycle = ampiezza di movimento per ciclo (media)
chart-rom-axis = ampiezza di movimento ({ $unit })
chart-shares = quota di tempo rigida · neutra · collaborante
chart-shares-axis = quota della sessione (%)
chart-share-stiff = rigida (stima)
chart-share-neutral = neutra (stima)
chart-share-compliant = collaborante (stima)

## La tabella del rapporto dei progressi

chart-rom-far = stima { $gap } { $side ->
        [above] sopra
       *[below] sotto
    } quella del tracker
chart-rom-within = entro { $limit }
chart-no-tracker = nessun tracker
