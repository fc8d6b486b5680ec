# Handscope: calibrate texts (en). docs/translating.md says how to edit this file.


## The Calibrate page: what to calibrate

calibrate-heading = Calibrate a patient's model
calibrate-intro = A model works for the patient it was trained on. Load the patient's calibration recordings (3 sequences each of helping, passive and opposing, recorded with a hand tracker) on Review, then train and validate here: the page stays usable, and the live estimates go on meanwhile.
calibrate-empty = No recordings of a named patient are loaded yet.
# Labels in front of the choices of patient, model and features.
calibrate-patient = patient
calibrate-model = model
calibrate-features = features
# The models offered: the paper's LSTM, a multilayer perceptron, a linear model.
calibrate-model-lstm = LSTM (the paper's)
calibrate-model-mlp = MLP
calibrate-model-linear = linear
# The feature sets offered; f, f_exo and f_emg are the paper's names for them.
calibrate-features-all = exoskeleton and EMG (f)
calibrate-features-exo = exoskeleton only (f_exo)
calibrate-features-emg = EMG only (f_emg)
# A checkbox.
calibrate-quick = quick (short fits, for a first look)
# A recording of the patient, listed: $name its file, $date its date, $segments its modalities in order ("helping then passive").
calibrate-recording = { $name } ({ $date }, { $segments })
calibrate-recording-no-truth = { $name } ({ $date }, { $segments }; no ground truth yet)
calibrate-segments-none = no modality segments
# Between two modalities in a recording's list ("helping then passive").
calibrate-segments-then = then
calibrate-start = train and validate
calibrate-cancel = cancel

## The calibration's progress

# $fit is the trainer's name for the fit (e.g. "fold 1"), $epoch and $max numbers of epochs.
calibrate-status-training = training { $fit } of the patient's model: epoch { $epoch } of at most { $max }
calibrate-status-reading = reading the recordings…
calibrate-status-done = done: check the validation below, then use the model or not
# $reason is one of the calibrate-error-* texts, or the trainer's message.
calibrate-status-failed = the calibration did not run: { $reason }
calibrate-status-cancelled = cancelled: nothing was kept
# After the status; $secs is a whole number of seconds.
calibrate-time-left = about { $secs } s left
# The loss chart, for screen readers.
calibrate-losses-label = training and validation loss per epoch
# The loss chart as a table: its column titles (a fit is a fold's model or the final model).
calibrate-losses-fit = fit
calibrate-losses-epochs = epochs
calibrate-losses-train = last training loss
calibrate-losses-best = best validation loss

## Why a calibration did not run ($detail is the browser's or the worker's message)

calibrate-error-no-model = the calibration worker sent no model
calibrate-error-not-started = the calibration worker did not start: { $detail }
calibrate-error-request = the calibration request could not be built
calibrate-error-not-sent = the recordings could not be sent to the calibration worker: { $detail }
calibrate-error-crashed = the trainer stopped ({ $detail }): try again, or with other recordings
calibrate-error-unreadable = the calibration worker's message could not be read ({ $detail }); reload the page
# The $detail of calibrate-error-unreadable when the message held nothing.
calibrate-error-no-reply = no reply

## The validation's results

calibrate-validation-heading = Validation on the patient's own data
calibrate-validation-cross = Cross-validation: each fold's model estimates the sequences it was not trained on (one of each modality).
calibrate-validation-later = Later day: the fold models on a later session's sequences. R² is 1 for a perfect fit and 0 for no better than the mean.
# The scores table's column heads.
calibrate-column-validated-on = validated on
calibrate-column-opening-r2 = hand opening: R²
# $unit is the angle unit's symbol (° or rad).
calibrate-column-opening-error = hand opening: typical error ({ $unit })
calibrate-column-compliance-r2 = compliance: R²
calibrate-column-compliance-error = compliance: typical error
# $summary is what the model was trained on, as the trainer names it.
calibrate-model-to-use = The model to use: { $summary }.
calibrate-held-out = held-out sequence
# The held-out sequence's chart, for screen readers.
calibrate-held-out-label = a held-out sequence: ground truth and estimate
calibrate-accept = use this model
calibrate-download = download the model (.onnx)
# $name is the model's file name.
calibrate-accepted = in use on Live and Review as { $name }
# The validation kept beside a model, one per way of validating: $table is its name ("cross-validation"), $opening and $compliance R² scores.
calibrate-note-row = { $table } R² { $opening } (opening) / { $compliance } (compliance)

## The patients' calibrated models (also on Live and Review)

calibrate-model-choice = a patient's calibrated model:
calibrate-model-choice-none = choose one…
calibrate-models-heading = This patient's calibrated models
calibrate-models-use = use
calibrate-models-download = download

## Ground truth from a hand tracker's file

calibrate-tracker-summary = Ground truth from a hand tracker's file
calibrate-tracker-hint-format = For a recording without a tracker stream: a CSV of time and opening degree, or of OpenXR's finger joint rotations (docs/tracker.md).
calibrate-tracker-hint-align = It is aligned with the recording by time and by its correlation with the motor position.
calibrate-tracker-recording = recording
# A recording in the list, $name its file name.
calibrate-tracker-has-truth = { $name } (has ground truth)
# The alignment's chart, for screen readers.
calibrate-tracker-chart-label = the motor and the tracker's opening, aligned
calibrate-tracker-offset = offset (s)
calibrate-tracker-apply = apply to the recording
# What the file gave ($source in calibrate-tracker-aligned, after "samples of"; a translation may put its preposition here).
calibrate-tracker-source-column = its opening degree
calibrate-tracker-source-joints = the opening degree from its finger joints
# Which clock the file's times are on ($clock in calibrate-tracker-aligned).
calibrate-tracker-same-clock = on the recording's clock
calibrate-tracker-other-clock = on another clock, its start put at the recording's
# A tracker file read: $file its name, $samples and $skipped counts, $offset seconds with a sign (+0.120), $correlation a number from -1 to 1.
calibrate-tracker-aligned = { $file }: { $samples } samples of { $source }, { $clock }; { $skipped } rows skipped. Offset { $offset } s from the cross-correlation with the motor position (correlation { $correlation }).
# The same, when the correlation is low.
calibrate-tracker-aligned-low = { $file }: { $samples } samples of { $source }, { $clock }; { $skipped } rows skipped. Offset { $offset } s from the cross-correlation with the motor position (correlation { $correlation }: low, check the offset).
calibrate-tracker-offset-not-number = the offset must be a number of seconds
# $name is the recording's file name, $offset seconds with a sign.
calibrate-tracker-applied = { $name } has its ground truth, offset { $offset } s

## Ways of validating a model (the paper's protocols)

# Each user's sessions held out in turn.
calibrate-table-cross-validation = cross-validation
# Trained on the other users, tested on this one.
calibrate-table-across-users = across users
# The sequence recorded after calibration.
calibrate-table-online = online
