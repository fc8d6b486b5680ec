# Handscope: app texts (fr). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

date-pattern = JJ/MM/AAAA
date-study-day = jour { $day }
date-study-day-word = jour

## The language switch

language-label = Langue

## The navigation: each page's entry in the header

app-nav-live = En direct
app-nav-review = Revue
app-nav-calibrate = Calibrage
app-nav-progress = Progrès

## The header's "this computer" panel: the offline copy and deleting everything

app-computer-button = cet ordinateur
app-computer-panel-label = Cet ordinateur
app-offline-saving = Enregistrement de l'application sur cet ordinateur pour une utilisation sans réseau…
app-offline-ready = Fonctionne sans réseau : cette version de l'application est conservée sur cet ordinateur.
app-offline-update-ready = Une nouvelle version de Handscope est prête : elle sera utilisée au prochain chargement de Handscope sans autre onglet Handscope ouvert.
app-offline-unavailable = Le réseau est nécessaire pour l'ouvrir : { $reason }.
app-offline-no-service-workers = ce navigateur ne conserve pas de copie hors ligne ici (pas de service workers : la page doit venir de https ou de cet ordinateur)
app-offline-not-registered = le service worker n'a pas pu être enregistré : { $detail }
app-offline-not-saved = l'enregistrement de l'application pour une utilisation hors ligne a échoué (un fichier n'a pas pu être récupéré)
app-computer-privacy = Les enregistrements, modèles et réglages restent dans ce navigateur sur cet ordinateur ; rien n'est envoyé ailleurs.
app-erase-start = supprimez tout ce que Handscope conserve sur cet ordinateur…
app-erase-question = Ceci supprime de cet ordinateur, définitivement :
app-erase-untouched = Les fichiers que vous avez exportés ou téléchargés ailleurs ne sont pas touchés. Tout autre onglet Handscope doit être fermé pour que la suppression se termine.
app-erase-confirm = supprimez tout
app-erase-cancel = annulez

## What deleting everything removes, one line each in the confirmation

app-goes-recordings = { $count ->
    [one] { $count } enregistrement
   *[other] { $count } enregistrements
}
app-goes-patients = { $count ->
    [one] { $count } patient
   *[other] { $count } patients
}
app-goes-recordings-of-patients = { $recordings } de { $patients } ({ $names })
app-goes-calibrated-models = { $count ->
    [one] { $count } modèle calibré
   *[other] { $count } modèles calibrés
}
app-goes-model-in-use = le modèle utilisé ({ $model })
app-goes-unfinished = { $count ->
    [one] { $count } enregistrement inachevé proposé à la récupération
   *[other] { $count } enregistrements inachevés proposés à la récupération
}
app-goes-recording-now = l'enregistrement en cours ({ $name }), qui s'arrête
app-goes-settings = les réglages (pseudonyme du patient, colonnes de l'exosquelette, etc.)
app-goes-offline-copy = la copie hors ligne de l'application

## The page that replaces the app while and after everything is deleted

app-erased-erasing = Suppression de tout ce que Handscope conserve sur cet ordinateur…
app-erased-blocked = En attente de la fermeture des autres onglets Handscope : ils gardent sa base de données ouverte. Fermez-les et la suppression se termine.
app-erased-done = Tout ce que Handscope conservait sur cet ordinateur est supprimé : sa base de données d'enregistrements et de modèles, ses réglages et sa copie hors ligne. Il n'en reste rien. Fermez cet onglet ; en rouvrant Handscope, tout repart de zéro.
app-erased-failed = Tout n'a pas pu être supprimé : { $reason }. Supprimez les données de ce site dans les réglages du navigateur (Confidentialité, Données des sites) pour terminer.

## What could not be deleted ($detail is the browser's message)

app-erase-no-window = la base de données n'a pas pu être supprimée : pas de fenêtre
app-erase-database = la base de données n'a pas pu être supprimée : { $detail }
app-erase-caches = la copie hors ligne n'a pas pu être supprimée : { $detail }
app-erase-service-worker = le service worker n'a pas pu être supprimé : { $detail }
app-erase-settings = les réglages n'ont pas pu être supprimés : { $detail }
