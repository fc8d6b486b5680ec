# Handscope: chart texts (en): titles, axes, legends, read-outs and the charts' text summaries,
# in the app and in the CLI's reports. docs/translating.md says how to edit this file.

## What a chart's lines and bands stand for (legends)

# The hand tracker's measurement, the ground truth.
chart-tracker-truth = tracker (truth)
# The compliance the patient was asked for, the ground truth of compliance.
chart-label-truth = label (truth)
# The model's estimate.
chart-estimate = estimate
# Shading where a device's connection was lost.
chart-device-lost = device lost
# A band where the patient was asked to help, stay passive or oppose; $modality is one of the
# chart-modality-* texts.
chart-asked = asked: { $modality }
chart-modality-helping = helping
chart-modality-passive = passive
chart-modality-opposing = opposing
# One of the armband's 8 EMG channels.
chart-emg-channel = EMG { $channel }
# The exoskeleton's motor, the one series of the motor panels.
chart-motor = motor
chart-estimated = estimated

## Panels and axis titles ($unit is ° or rad)

chart-hand-opening = hand opening
chart-hand-opening-axis = hand opening ({ $unit }), 0 = open
chart-compliance = compliance
chart-compliance-axis = compliance, −1 opposing … 1 helping
chart-emg-envelope = EMG envelope
chart-emg-envelope-axis = EMG envelope (armband units)
chart-motor-position = motor position
chart-motor-position-axis = motor position ({ $unit })
chart-motor-current = motor current
chart-motor-current-axis = motor current (A)
chart-time-axis = time (s)

## Units a reader chooses

chart-unit-degrees = degrees ({ $symbol })
chart-unit-radians = radians ({ $symbol })
# The unit in a sentence ("hand opening in degrees").
chart-unit-degrees-word = degrees
chart-unit-radians-word = radians

## Read-outs and summaries

# A cursor read-out where a series has no value at that time.
chart-no-value = no value here
# A series named with its panel: "hand opening, estimate".
chart-reading = { $panel }, { $series }
# $start and $end are times in the recording, as mm:ss.s.
chart-summary-window = From { $start } to { $end } of the recording.
# $modalities lists chart-summary-asked-count texts.
chart-summary-asked = Asked: { $modalities }.
chart-summary-asked-count = { $modality } { $count }×
chart-summary-range = { $series } { $low } to { $high }
chart-summary-panel = { $panel }: { $ranges }.
# An R² where the truth is constant, so that R² has no meaning.
chart-r2-not-defined = not defined (the truth does not vary)

## The training chart (Calibrate)

chart-losses-title = loss per epoch: validation (thick), training (thin)
chart-epoch-axis = epoch
chart-mse-axis = mean squared error

## The progress chart

chart-rom-per-cycle = range of motion per cycle (mean)
chart-rom-axis = range of motion ({ $unit })
chart-shares = share of time stiff · neutral · compliant
chart-shares-axis = share of the session (%)
# "est." marks these as the model's estimates, not measurements.
chart-share-stiff = stiff (est.)
chart-share-neutral = neutral (est.)
chart-share-compliant = compliant (est.)

## The progress report's table

# The estimated range of motion is far from the tracker's: $gap is an angle, $side is
# "above" or "below".
chart-rom-far = estimate { $gap } { $side ->
        [above] above
       *[below] below
    } the tracker's
# The estimate agrees with the tracker's within $limit (an angle).
chart-rom-within = within { $limit }
chart-no-tracker = no tracker
