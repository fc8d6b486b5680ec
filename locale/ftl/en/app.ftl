# Handscope: app texts (en). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

# A field's hint: how a date is typed in this language.
date-pattern = YYYY-MM-DD
# A study's day number, when a session has no calendar date.
date-study-day = day { $day }
# The word typed before a study's day number ("day 3").
date-study-day-word = day

## The language switch

language-label = Language

## The navigation: each page's entry in the header

app-nav-live = Live
app-nav-review = Review
app-nav-calibrate = Calibrate
app-nav-progress = Progress

## The header's "this computer" panel: the offline copy and deleting everything

# The header's button that opens the panel.
app-computer-button = this computer
# The panel's name for screen readers.
app-computer-panel-label = This computer
app-offline-saving = Saving the app on this computer for use without a network…
app-offline-ready = Works without a network: this version of the app is kept on this computer.
# Also shown as a notice under the header.
app-offline-update-ready = A new version of Handscope is ready: it is used the next time Handscope loads with no other Handscope tab open.
# $reason is one of the app-offline-no-service-workers, app-offline-not-registered, app-offline-not-saved texts.
app-offline-unavailable = Needs the network to open: { $reason }.
app-offline-no-service-workers = this browser keeps no offline copy here (no service workers: the page must come from https or from this computer)
# $detail is the browser's message (in the browser's language).
app-offline-not-registered = the service worker could not be registered: { $detail }
app-offline-not-saved = saving the app for offline use failed (a file could not be fetched)
app-computer-privacy = Recordings, models and settings stay in this browser on this computer; nothing is sent anywhere.
app-erase-start = delete everything Handscope keeps on this computer…
# Above the list of what goes (the app-goes-* lines).
app-erase-question = This deletes from this computer, for good:
app-erase-untouched = Files you exported or downloaded elsewhere are not touched. Another Handscope tab must be closed for the deletion to finish.
app-erase-confirm = delete everything
app-erase-cancel = cancel

## What deleting everything removes, one line each in the confirmation

app-goes-recordings = { $count ->
    [one] { $count } recording
   *[other] { $count } recordings
}
app-goes-patients = { $count ->
    [one] { $count } patient
   *[other] { $count } patients
}
# $recordings is an app-goes-recordings text, $patients an app-goes-patients text, $names the patients' pseudonyms.
app-goes-recordings-of-patients = { $recordings } of { $patients } ({ $names })
app-goes-calibrated-models = { $count ->
    [one] { $count } calibrated model
   *[other] { $count } calibrated models
}
# $model is the model's file name.
app-goes-model-in-use = the model in use ({ $model })
app-goes-unfinished = { $count ->
    [one] { $count } unfinished recording offered for recovery
   *[other] { $count } unfinished recordings offered for recovery
}
# $name is the recording's file name.
app-goes-recording-now = the recording in progress ({ $name }), which stops
app-goes-settings = the settings (patient pseudonym, exoskeleton columns and the like)
app-goes-offline-copy = the offline copy of the app

## The page that replaces the app while and after everything is deleted

app-erased-erasing = Deleting everything Handscope keeps on this computer…
app-erased-blocked = Waiting for Handscope's other tabs to close: they hold its database open. Close them and the deletion finishes.
app-erased-done = Everything Handscope kept on this computer is deleted: its database of recordings and models, its settings and its offline copy. Nothing of it is left. Close this tab; opening Handscope again starts empty.
# $reason is one of the app-erase-no-window … app-erase-settings texts.
app-erased-failed = Not everything could be deleted: { $reason }. Delete this site's data in the browser's settings (Privacy, Site data) to finish.

## What could not be deleted ($detail is the browser's message)

app-erase-no-window = the database could not be deleted: no window
app-erase-database = the database could not be deleted: { $detail }
app-erase-caches = the offline copy could not be deleted: { $detail }
app-erase-service-worker = the service worker could not be removed: { $detail }
app-erase-settings = the settings could not be deleted: { $detail }
