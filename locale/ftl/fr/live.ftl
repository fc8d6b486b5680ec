# Handscope: live texts (fr). docs/translating.md says how to edit this file.

## The page

live-heading = Séance en direct
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-streamed = exportez les { $minutes } dernières minutes transmises (.hsrec)
# A button: $minutes is how much of the recent past the page keeps (2).
live-export-estimates = exportez les estimations des { $minutes } dernières minutes (.csv)
# The model in use: its name and what it was trained on.
live-model-in-use = modèle : { $name } ({ $summary }).
live-use-demo-model = utilisez le modèle de démonstration
live-play-demo = lancez la démo : le modèle de démonstration sur une séance enregistrée
# Before a choice of 10, 30 or 60 s: how much of the past the chart shows.
live-window = fenêtre
# What a screen reader says for the chart of the estimates.
live-chart-label = graphique en direct de l'état de la main
# What a screen reader says for the chart of the devices' signals.
live-inputs-chart-label = graphique en direct de l'EMG et du moteur

## The model's live run

live-run-no-model = aucun modèle : chargez-en un dans Revue, ou utilisez le modèle de démonstration
live-run-starting = démarrage du modèle…
# $devices: the devices below (live-run-waiting-armband…), joined by live-run-waiting-and.
live-run-waiting = en attente { $devices }
# Between two devices the run waits for.
live-run-waiting-and = et
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-armband = du brassard
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-exo = de l'exosquelette
# A device as it follows "waiting for" (live-run-waiting).
live-run-waiting-tracker = du suivi de la main
live-run-running = estimation en direct
# $message: why (the model's own error, or live-run-mismatched).
live-run-failed = les estimations en direct se sont arrêtées : { $message }
live-run-mismatched = le worker du modèle a répondu pour d'autres trames que celles envoyées

## The readouts

live-readout-opening = ouverture
live-readout-compliance = compliance
live-readout-delay = délai, de l'échantillon à l'estimation
# $opening: an angle ("35.2°"); $closed: how closed the hand is, in percent.
live-readout-opening-value = { $opening } (fermée à { $closed } %)
# The median delay, and the delay 99 % of estimates stay under.
live-delay-value = { $median } ms (99 % : { $p99 } ms)
# Said by a screen reader when the compliance changes: $word is stiff, neutral or compliant; $opening an angle.
live-announcement = compliance maintenant { $word }, ouverture de la main { $opening }

## Replaying a recording

# Before a list of the loaded recordings.
live-replay-label = rejouez un enregistrement chargé comme s'il était en direct :
live-replay-choose = choisissez…
live-replay-start = rejouez
# $name: a recording's file name.
live-replay-gone = { $name } n'est plus chargé

## A device's connection

live-connection-idle = non connecté
live-connection-connecting = connexion…
# The connected device's name and its firmware's version.
live-connection-firmware = { $name }, micrologiciel { $firmware }
live-connection-reconnecting = connexion perdue : reconnexion (tentative { $attempt } sur { $of })…
live-connection-lost = connexion perdue : les échantillons reçus jusqu'ici sont conservés
# $reason: the browser's message (often English), or one of the live-lost-… texts.
live-connection-lost-because = connexion perdue ({ $reason }) : les échantillons reçus jusqu'ici sont conservés
live-lost-armband-silent = le brassard n'a pas répondu : connectez-le à nouveau
live-lost-port-gone = le port n'est pas revenu : connectez-le à nouveau
# $reason: the browser's message (often English).
live-lost-port-gone-after = { $reason } ; le port n'est pas revenu : connectez-le à nouveau
# The name of an armband that gives none.
live-armband-unnamed = brassard
# The simulated armband's name, once connected.
live-armband-simulated = brassard simulé
# The simulated exoskeleton's name, once connected.
live-exo-simulated = exosquelette simulé

## The diagnostics strips

live-strip-connection = connexion
live-strip-battery = batterie
# The armband's battery level, in percent.
live-battery-level = { $level } %
live-strip-samples = échantillons
live-strip-rate = fréquence
# The rate samples arrive at.
live-rate-hz = { $rate } Hz
# The armband's Bluetooth packets that were not EMG.
live-strip-malformed-packets = paquets mal formés
# The exoskeleton's lines that could not be read.
live-strip-malformed-lines = lignes non comprises
# Samples missing by the device's numbering.
live-strip-lost = perdus
# Samples refused because their time went back.
live-strip-clock-back = horloge revenue en arrière

## The armband

live-armband-heading = Brassard (Myo, Bluetooth)
live-armband-no-bluetooth = Ce navigateur n'a pas Web Bluetooth : ouvrez Handscope dans Chrome ou Edge pour connecter le brassard.
# An EMG mode, after "EMG".
live-emg-filtered = filtré, 50 Hz
# An EMG mode, after "EMG".
live-emg-raw = brut, 200 Hz (recherche)
live-armband-connect = connectez le brassard
# A button beside each device.
live-disconnect = déconnectez
# A button: connects the simulated armband.
live-armband-simulate = brassard simulé

## The exoskeleton

live-exo-heading = Exosquelette (série USB)
live-exo-no-serial = Ce navigateur n'a pas Web Serial : ouvrez Handscope dans Chrome ou Edge pour connecter l'exosquelette.
# Before the choice of the port's baud rate.
live-exo-baud = bauds
live-exo-connect = connectez l'exosquelette
# A button: connects the simulated exoskeleton.
live-exo-simulate = exosquelette simulé
live-exo-start-cycle = lancez le cycle
live-exo-stop-after-cycle = arrêtez après ce cycle
live-exo-stop-motor = arrêtez le moteur
live-exo-note-simulated = l'exosquelette simulé exécute son cycle tout seul
live-exo-note-connect-first = connectez d'abord l'exosquelette
# $command: what the command sent does ("stop the motor").
live-exo-note-sent = envoyé : { $command }
live-exo-mapping = format des lignes (pour les lignes d'un autre appareil)
# A button: reads the lines as Handscope's exoskeleton writes them.
live-exo-mapping-reset = protocole propre à Handscope

## Recording

live-record-patient = patient (pseudonyme)
live-record-start = démarrez l'enregistrement
live-record-stop = arrêtez l'enregistrement
# A button; (m) is its key, which stays m.
live-record-mark = marqueur (m)
# Before the modality buttons: what the patient is asked to do.
live-record-asked-for = demandé :
# A modality button; (1) is its key.
live-record-helping = aide (1)
# A modality button; (2) is its key.
live-record-passive = passif (2)
# A modality button; (3) is its key.
live-record-opposing = s'oppose (3)
# A button: no modality asked for; (0) is its key.
live-record-no-label = sans étiquette (0)
# $name: the recording's file name; $secs its length; $samples and $markers what it holds.
live-record-status = enregistrement { $name } : { $secs } s, { $samples ->
        [one] { $samples } échantillon
       *[other] { $samples } échantillons
    }, { $markers ->
        [one] { $markers } marqueur
       *[other] { $markers } marqueurs
    }
live-record-export = exportez l'enregistrement en cours
# A marker's label in the recording, numbered from 1.
live-marker-label = marqueur { $number }
# The notes of a recording made on this page, stored in its file.
live-recorded-notes = enregistré en direct dans Handscope
# $name: the recording's file name. A button live-unfinished-recover follows.
live-unfinished = « { $name } » était en cours d'enregistrement à la fermeture de la page ; ce qui avait été stocké est conservé.
live-unfinished-recover = récupérez-le

## Recording's problems

live-record-export-failed = l'enregistrement en cours n'a pas pu être exporté : { $problem }
live-record-finish-failed = l'enregistrement n'a pas pu être terminé : { $error }
live-record-assemble-failed = l'enregistrement n'a pas pu être terminé : { $problem } ; ses parties stockées seront proposées pour récupération au prochain chargement
# $error: why the browser's storage failed ("IndexedDB is full").
live-record-in-memory = { $error } : l'enregistrement continue en mémoire seulement ; exportez-le avant de fermer l'onglet (l'arrêter le propose aussi)
# Why a recording could not be put together: one of its stored parts, numbered from 0.
live-record-part-missing = sa partie { $part } manque
live-export-estimates-failed = les estimations n'ont pas pu être écrites : { $error }
live-export-recording-failed = l'enregistrement n'a pas pu être écrit : { $error }

## The guided calibration

# The paper: the study Handscope's model comes from.
live-protocol-summary = Calibrage guidé : les 3 séquences de l'article pour chaque modalité (aide, passive, s'oppose)
live-protocol-hint = Chaque séquence est un enregistrement à part avec sa modalité, pour la page Calibrage. Saisissez ci-dessus le pseudonyme du patient et connectez (ou simulez) les deux appareils ; le fichier du suivi de la main peut être ajouté sur la page Calibrage (les appareils simulés enregistrent eux-mêmes le suivi de leur patient).
live-protocol-secs = secondes par séquence
live-protocol-begin = commencez
# What the patient is asked to do, a verb phrase that completes live-protocol-ready and live-protocol-running.
live-instruction-helping = participer au mouvement : ouvrir et fermer la main avec l'exosquelette
live-instruction-passive = se détendre et laisser l'exosquelette bouger la main
live-instruction-opposing = résister : s'opposer au mouvement de l'exosquelette
# $modality: helping, passive or opposing; $instruction: what the patient does ("help the exoskeleton: open and close the hand with it").
live-protocol-ready = Séquence { $number } sur { $total }, { $modality } : demandez au patient de { $instruction }, puis démarrez-la.
# $left: the seconds left in the sequence.
live-protocol-running = Enregistrement de la séquence { $number } sur { $total }, { $modality } : le patient doit { $instruction }. Encore { $left } s.
live-protocol-finished = Les { $total } séquences sont enregistrées (dans Revue) : calibrez le modèle du patient sur la page Calibrage.
live-protocol-start = démarrez cette séquence
live-protocol-end = terminez le calibrage guidé

## The armband's Bluetooth problems

# --enable-features=WebBluetooth is a command-line option: keep it as it is.
live-bluetooth-unsupported = ce navigateur n'a pas Web Bluetooth : utilisez Chrome ou Edge (sous Linux, lancez-le avec --enable-features=WebBluetooth), ou le brassard simulé
# $detail: the browser's message (often English).
live-bluetooth-not-chosen = aucun brassard n'a été choisi ({ $detail })
live-bluetooth-no-gatt-server = échec de la connexion : l'appareil n'a pas de serveur GATT
# $detail, here and below: the browser's message (often English).
live-bluetooth-connecting-failed = échec de la connexion : { $detail }
live-bluetooth-service-failed = échec de la recherche d'un service : { $detail }
live-bluetooth-characteristic-failed = échec de la recherche d'une caractéristique : { $detail }
live-bluetooth-read-failed = échec de la lecture d'une caractéristique : { $detail }
live-bluetooth-awake-failed = échec du maintien en éveil du brassard : { $detail }
live-bluetooth-mode-failed = échec du réglage du mode EMG : { $detail }
live-bluetooth-subscribe-failed = échec de l'abonnement aux notifications : { $detail }

## The exoskeleton's serial port

live-serial-unsupported = ce navigateur n'a pas Web Serial : utilisez Chrome ou Edge pour connecter l'exosquelette, ou l'exosquelette simulé
# $detail, here and below: the browser's message (often English).
live-serial-not-chosen = aucun port série n'a été choisi ({ $detail })
live-serial-open-failed = échec de l'ouverture du port : { $detail }
live-serial-writer-failed = échec de l'ouverture du port en écriture : { $detail }
live-serial-send-failed = échec de l'envoi d'une commande : { $detail }
# A port's name: $vendor and $product its USB ids in hexadecimal ("2341:0043"), $baud its rate.
live-serial-usb = série USB { $vendor }:{ $product }, { $baud } bauds
# A port's name when it is not a USB one.
live-serial-port = port série, { $baud } bauds

## Le format des lignes de l'exosquelette

live-mapping-tag = premier champ d'une ligne d'échantillon (vide : chaque ligne)
live-mapping-separator = séparateur
live-mapping-seq-column = colonne du numéro de séquence (vide : aucune)
live-mapping-time-column = colonne du temps de l'appareil (ms) (vide : aucune)
live-mapping-position-column = colonne de la position du moteur
live-mapping-position-scale = radians par unité de position
live-mapping-current-column = colonne du courant du moteur
live-mapping-current-scale = ampères par unité de courant
live-mapping-not-column = { $text } n'est pas un numéro de colonne (0 est la première colonne)
live-mapping-not-scale = { $text } n'est pas une échelle (un nombre autre que 0)
live-mapping-not-separator = { $text } n'est pas un seul caractère de séparation

## Les commandes de l'exosquelette

live-command-start-cycle = démarrer le cycle ouverture–fermeture
live-command-stop-cycle = s'arrêter après ce cycle
live-command-stop = arrêter le moteur

## The armband's firmware ($version is like 1.5.1970)

live-firmware = { $version } (révision matérielle { $revision })
