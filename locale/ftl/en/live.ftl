# Handscope: live texts (en). docs/translating.md says how to edit this file.

## The page

live-heading = Live session
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-streamed = export the last { $minutes } minutes streamed (.hsrec)
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-estimates = export the last { $minutes } minutes' estimates (.csv)
# The model in use: its name and what it was trained on.
live-model-in-use = model: { $name } ({ $summary }).
live-use-demo-model = use the demo model
live-play-demo = play the demo: the demo model on a recorded session
# Before a choice of 10, 30 or 60 s: how much of the past the chart shows.
live-window = window
# What a screen reader says for the chart of the estimates.
live-chart-label = live hand-state chart
# What a screen reader says for the chart of the devices' signals.
live-inputs-chart-label = live EMG and motor chart

## The model's live run

live-run-no-model = no model: load one on Review, or use the demo model
live-run-starting = starting the model…
# $devices: the devices below (live-run-waiting-armband…), joined by live-run-waiting-and.
live-run-waiting = waiting for { $devices }
# Between two devices the run waits for.
live-run-waiting-and = and
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-armband = the armband
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-exo = the exoskeleton
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-tracker = the hand tracker
live-run-running = estimating live
# $message: why (the model's own error, or live-run-mismatched).
live-run-failed = the live estimates stopped: { $message }
live-run-mismatched = the model worker answered other frames than were sent

## The readouts

live-readout-opening = opening
live-readout-compliance = compliance
live-readout-delay = delay, sample to estimate
# $opening: an angle ("35.2°"); $closed: how closed the hand is, in percent.
live-readout-opening-value = { $opening } ({ $closed } % closed)
# The median delay, and the delay 99 % of estimates stay under.
live-delay-value = { $median } ms (99 %: { $p99 } ms)
# Said by a screen reader when the compliance changes: $word is stiff, neutral or compliant; $opening an angle.
live-announcement = compliance now { $word }, hand opening { $opening }

## Replaying a recording

# Before a list of the loaded recordings.
live-replay-label = replay a loaded recording as if it were live:
live-replay-choose = choose…
live-replay-start = replay
# $name: a recording's file name.
live-replay-gone = { $name } is no longer loaded

## A device's connection

live-connection-idle = not connected
live-connection-connecting = connecting…
# The connected device's name and its firmware's version.
live-connection-firmware = { $name }, firmware { $firmware }
live-connection-reconnecting = connection lost: reconnecting (attempt { $attempt } of { $of })…
live-connection-lost = connection lost: the samples so far are kept
# $reason: the browser's message (often English), or one of the live-lost-… texts.
live-connection-lost-because = connection lost ({ $reason }): the samples so far are kept
live-lost-armband-silent = the armband did not answer: connect it again
live-lost-port-gone = the port did not come back: connect it again
# $reason: the browser's message (often English).
live-lost-port-gone-after = { $reason }; the port did not come back: connect it again
# The name of an armband that gives none.
live-armband-unnamed = armband
# The simulated armband's name, once connected.
live-armband-simulated = simulated armband
# The simulated exoskeleton's name, once connected.
live-exo-simulated = simulated exoskeleton

## The diagnostics strips

live-strip-connection = connection
live-strip-battery = battery
# The armband's battery level, in percent.
live-battery-level = { $level } %
live-strip-samples = samples
live-strip-rate = rate
# The rate samples arrive at.
live-rate-hz = { $rate } Hz
# The armband's Bluetooth packets that were not EMG.
live-strip-malformed-packets = malformed packets
# The exoskeleton's lines that could not be read.
live-strip-malformed-lines = lines not understood
# Samples missing by the device's numbering.
live-strip-lost = lost
# Samples refused because their time went back.
live-strip-clock-back = clock went back

## The armband

live-armband-heading = Armband (Myo, Bluetooth)
live-armband-no-bluetooth = This browser has no Web Bluetooth: open Handscope in Chrome or Edge to connect the armband.
# An EMG mode, after "EMG".
live-emg-filtered = filtered, 50 Hz
# An EMG mode, after "EMG".
live-emg-raw = raw, 200 Hz (research)
live-armband-connect = connect armband
# A button beside each device.
live-disconnect = disconnect
# A button: connects the simulated armband.
live-armband-simulate = simulated armband

## The exoskeleton

live-exo-heading = Exoskeleton (USB serial)
live-exo-no-serial = This browser has no Web Serial: open Handscope in Chrome or Edge to connect the exoskeleton.
# Before the choice of the port's baud rate.
live-exo-baud = baud
live-exo-connect = connect exoskeleton
# A button: connects the simulated exoskeleton.
live-exo-simulate = simulated exoskeleton
live-exo-start-cycle = start cycle
live-exo-stop-after-cycle = stop after this cycle
live-exo-stop-motor = stop motor
live-exo-note-simulated = the simulated exoskeleton runs its cycle by itself
live-exo-note-connect-first = connect the exoskeleton first
# $command: what the command sent does ("stop the motor").
live-exo-note-sent = sent: { $command }
live-exo-mapping = line format (for another device's lines)
# A button: reads the lines as Handscope's exoskeleton writes them.
live-exo-mapping-reset = Handscope's own protocol

## Recording

live-record-patient = patient (pseudonym)
live-record-start = start recording
live-record-stop = stop recording
# A button; (m) is its key, which stays m.
live-record-mark = marker (m)
# Before the modality buttons: what the patient is asked to do.
live-record-asked-for = asked for:
# A modality button; (1) is its key.
live-record-helping = helping (1)
# A modality button; (2) is its key.
live-record-passive = passive (2)
# A modality button; (3) is its key.
live-record-opposing = opposing (3)
# A button: no modality asked for; (0) is its key.
live-record-no-label = no label (0)
# $name: the recording's file name; $secs its length; $samples and $markers what it holds.
live-record-status = recording { $name }: { $secs } s, { $samples } samples, { $markers } marker(s)
live-record-export = export the recording so far
# A marker's label in the recording, numbered from 1.
live-marker-label = marker { $number }
# The notes of a recording made on this page, stored in its file.
live-recorded-notes = recorded live in Handscope
# $name: the recording's file name. A button live-unfinished-recover follows.
live-unfinished = “{ $name }” was being recorded when the page closed; what was stored is kept.
live-unfinished-recover = recover it

## Recording's problems

live-record-export-failed = the recording so far could not be exported: { $problem }
live-record-finish-failed = the recording could not be finished: { $error }
live-record-assemble-failed = the recording could not be finished: { $problem }; its stored parts are offered for recovery on the next load
# $error: why the browser's storage failed ("IndexedDB is full").
live-record-in-memory = { $error }: the recording goes on in memory only; export it before closing the tab (stopping offers it too)
# Why a recording could not be put together: one of its stored parts, numbered from 0.
live-record-part-missing = part { $part } of it is missing
live-export-estimates-failed = the estimates could not be written: { $error }
live-export-recording-failed = the recording could not be written: { $error }

## The guided calibration

# The paper: the study Handscope's model comes from.
live-protocol-summary = Guided calibration: the paper's 3 sequences each of helping, passive and opposing
live-protocol-hint = Each sequence is its own recording with its modality, for the Calibrate page. Type the patient's pseudonym above and connect (or simulate) both devices; the hand tracker's file can be added on the Calibrate page (simulated devices record their patient's tracker themselves).
live-protocol-secs = seconds per sequence
live-protocol-begin = begin
# What the patient is asked to do, a verb phrase that completes live-protocol-ready and live-protocol-running.
live-instruction-helping = help the exoskeleton: open and close the hand with it
live-instruction-passive = relax and let the exoskeleton move the hand
live-instruction-opposing = resist: hold against the exoskeleton's movement
# $modality: helping, passive or opposing; $instruction: what the patient does ("help the exoskeleton: open and close the hand with it").
live-protocol-ready = Sequence { $number } of { $total }, { $modality }: ask the patient to { $instruction }, then start it.
# $left: the seconds left in the sequence.
live-protocol-running = Recording sequence { $number } of { $total }, { $modality }: the patient should { $instruction }. { $left } s left.
live-protocol-finished = All { $total } sequences are recorded (on Review): calibrate the patient's model on the Calibrate page.
live-protocol-start = start this sequence
live-protocol-end = end the guided calibration

## The armband's Bluetooth problems

# --enable-features=WebBluetooth is a command-line option: keep it as it is.
live-bluetooth-unsupported = this browser has no Web Bluetooth: use Chrome or Edge (on Linux, start it with --enable-features=WebBluetooth), or the simulated armband
# $detail: the browser's message (often English).
live-bluetooth-not-chosen = no armband was chosen ({ $detail })
live-bluetooth-no-gatt-server = connecting failed: the device has no GATT server
# $detail, here and below: the browser's message (often English).
live-bluetooth-connecting-failed = connecting failed: { $detail }
live-bluetooth-service-failed = finding a service failed: { $detail }
live-bluetooth-characteristic-failed = finding a characteristic failed: { $detail }
live-bluetooth-read-failed = reading a characteristic failed: { $detail }
live-bluetooth-awake-failed = keeping the armband awake failed: { $detail }
live-bluetooth-mode-failed = setting the EMG mode failed: { $detail }
live-bluetooth-subscribe-failed = subscribing to notifications failed: { $detail }

## The exoskeleton's serial port

live-serial-unsupported = this browser has no Web Serial: use Chrome or Edge to connect the exoskeleton, or the simulated exoskeleton
# $detail, here and below: the browser's message (often English).
live-serial-not-chosen = no serial port was chosen ({ $detail })
live-serial-open-failed = opening the port failed: { $detail }
live-serial-writer-failed = opening the port for writing failed: { $detail }
live-serial-send-failed = sending a command failed: { $detail }
# A port's name: $vendor and $product its USB ids in hexadecimal ("2341:0043"), $baud its rate.
live-serial-usb = USB serial { $vendor }:{ $product }, { $baud } baud
# A port's name when it is not a USB one.
live-serial-port = serial port, { $baud } baud

## The exoskeleton's line format (its settings' labels and what they refuse)

live-mapping-tag = first field of a sample line (empty: every line)
live-mapping-separator = separator
live-mapping-seq-column = sequence number column (empty: none)
live-mapping-time-column = device time (ms) column (empty: none)
live-mapping-position-column = motor position column
live-mapping-position-scale = radians per position unit
live-mapping-current-column = motor current column
live-mapping-current-scale = amperes per current unit
# $text is what was typed, in quotes.
live-mapping-not-column = { $text } is not a column number (0 is the first column)
live-mapping-not-scale = { $text } is not a scale (a number other than 0)
live-mapping-not-separator = { $text } is not one separator character

## The exoskeleton's commands, in words

live-command-start-cycle = start the open–close cycle
live-command-stop-cycle = stop after this cycle
live-command-stop = stop the motor

## The armband's firmware ($version is like 1.5.1970)

live-firmware = { $version } (hardware rev. { $revision })
