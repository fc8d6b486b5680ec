# Handscope: progress texts (en). docs/translating.md says how to edit this file.

## The Progress page

progress-heading = Progress over sessions
progress-hint = Range of motion and engagement, session after session.
# Label of the choice of patient.
progress-patient = patient
# In the choice of patient, for the sessions that have no pseudonym.
progress-no-pseudonym = (no pseudonym)
# Labels of the date filter's two fields: sessions "from" one date "to" another.
progress-from = from
progress-to = to
progress-export-csv = export CSV
progress-print = print report
progress-delete = delete this patient's data…
# $count: sessions with a study day rather than a calendar date. (English says "session(s)".)
progress-undated-kept = { $count } session(s) without a calendar date are listed whatever the dates chosen.
progress-no-sessions = No estimated sessions yet: load recordings and a model on the Review page.
progress-chart-label = progress chart

## Deleting a patient's data

# $patient: the pseudonym, or progress-delete-no-pseudonym; $data: what goes, e.g.
# "2 recordings, 2026-03-04 to 2026-03-11 and 1 calibrated model".
progress-delete-question = Delete all of { $patient }'s data from this computer: { $data }?
progress-delete-no-pseudonym = the sessions without a pseudonym
# Added after the question while the date filter is set.
progress-delete-filter-note = The date filter does not limit this: every session goes.
progress-delete-confirm = delete
progress-delete-cancel = cancel
progress-data-recordings = { $count ->
    [one] { $count } recording
   *[other] { $count } recordings
}
# $recordings: progress-data-recordings; $first, $last: the first and last session's dates.
progress-data-recordings-between = { $recordings }, { $first } to { $last }
# $recordings: progress-data-recordings; $date: the one date they all have.
progress-data-recordings-on = { $recordings }, { $date }
progress-data-models = { $count ->
    [one] { $count } calibrated model
   *[other] { $count } calibrated models
}
# $recordings: the recordings as above; $models: progress-data-models.
progress-data-and-models = { $recordings } and { $models }

## The report's table

progress-column-date = date
progress-column-session = session
progress-column-cycles = cycles
progress-column-rom = range of motion, estimated
progress-column-rom-spread = per cycle, narrowest–widest (estimated)
progress-column-true-rom = range of motion, tracker (truth)
progress-column-agreement = estimate against the tracker
progress-column-stiff = time stiff (estimated)
progress-column-neutral = neutral
progress-column-compliant = compliant

## The printed report

# $patient: the pseudonym; $from and $to: the filter's dates, or progress-print-first/-last.
progress-print-heading = Patient { $patient } · sessions { $from } to { $to }
progress-print-first = first
progress-print-last = last
