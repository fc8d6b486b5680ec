# Handscope: Texte der Diagramme (de): Titel, Achsen, Legenden, Ablesungen und Textzusammen-
# fassungen, in der App und in den Berichten der CLI. docs/translating.md erklärt, wie man diese
# Datei bearbeitet.

## Wofür Linien und Bänder stehen (Legenden)

chart-tracker-truth = Tracker (Referenz)
chart-label-truth = Vorgabe (Referenz)
chart-estimate = Schätzung
chart-device-lost = Gerät getrennt
chart-asked = verlangt: { $modality }
chart-modality-helping = helfen
chart-modality-passive = passiv
chart-modality-opposing = widersetzen
chart-emg-channel = EMG { $channel }
chart-motor = Motor
chart-estimated = geschätzt

## Felder und Achsentitel

chart-hand-opening = Handöffnung
chart-hand-opening-axis = Handöffnung ({ $unit }), 0 = offen
chart-compliance = Compliance
chart-compliance-axis = Compliance, −1 widersetzt sich … 1 hilft
chart-emg-envelope = EMG-Hüllkurve
chart-emg-envelope-axis = EMG-Hüllkurve (Armband-Einheiten)
chart-motor-position = Motorposition
chart-motor-position-axis = Motorposition ({ $unit })
chart-motor-current = Motorstrom
chart-motor-current-axis = Motorstrom (A)
chart-time-axis = Zeit (s)

## Einheiten, die der Leser wählt

chart-unit-degrees = Grad ({ $symbol })
chart-unit-radians = Radiant ({ $symbol })
# The unit in a sentence ("hand opening in degrees").
chart-unit-degrees-word = Grad
chart-unit-radians-word = Radiant

## Ablesungen und Zusammenfassungen

chart-no-value = hier kein Wert
chart-reading = { $panel }, { $series }
chart-summary-window = Von { $start } bis { $end } der Aufzeichnung.
chart-summary-asked = Verlangt: { $modalities }.
chart-summary-asked-count = { $modality } { $count }×
chart-summary-range = { $series } { $low } bis { $high }
chart-summary-panel = { $panel }: { $ranges }.
chart-r2-not-defined = nicht definiert (die Referenz ändert sich nicht)

## Das Trainingsdiagramm (Kalibrierung)

chart-losses-title = Fehler je Epoche: Validierung (dick), Training (dünn)
chart-epoch-axis = Epoche
chart-mse-axis = mittlerer quadratischer Fehler

## Das Verlaufsdiagramm

chart-rom-per-cycle = Bewegungsumfang je Zyklus (Mittel)
chart-rom-axis = Bewegungsumfang ({ $unit })
chart-shares = Zeitanteil steif · neutral · mithelfend
chart-shares-axis = Anteil der Sitzung (%)
chart-share-stiff = steif (geschätzt)
chart-share-neutral = neutral (geschätzt)
chart-share-compliant = mithelfend (geschätzt)

## Die Tabelle des Verlaufsberichts

chart-rom-far = Schätzung { $gap } { $side ->
        [above] über
       *[below] unter
    } der des Trackers
chart-rom-within = innerhalb { $limit }
chart-no-tracker = kein Tracker
