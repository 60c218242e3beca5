<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>neurohand::app::DeviceDiscovery</name>
    <message>
        <source>Emotiv EPOC dongle</source>
        <translation>Emotiv-EPOC-USB-Empfänger</translation>
    </message>
    <message>
        <source>Simulated EPOC+ (demo)</source>
        <translation>Simuliertes EPOC+ (Demo)</translation>
    </message>
    <message>
        <source>%1 (USB dongle)</source>
        <extracomment>%1 product name reported by the USB dongle, %2 its serial number</extracomment>
        <translation>%1 (USB-Empfänger)</translation>
    </message>
    <message>
        <source>%1 (USB dongle %2)</source>
        <translation>%1 (USB-Empfänger %2)</translation>
    </message>
    <message>
        <source>Emotiv Cortex service (needs the Emotiv app running on this computer)</source>
        <translation>Emotiv-Cortex-Dienst (die Emotiv-App muss auf diesem Computer laufen)</translation>
    </message>
</context>
<context>
    <name>neurohand::app::HandTest</name>
    <message>
        <source>The hand did not finish the movement within %1 s.</source>
        <translation>Die Hand hat die Bewegung nicht innerhalb von %1 s abgeschlossen.</translation>
    </message>
    <message>
        <source>No exoskeleton answered on %1: %2</source>
        <translation>Auf %1 hat kein Exoskelett geantwortet: %2</translation>
    </message>
    <message>
        <source>The exoskeleton disconnected: %1</source>
        <translation>Die Verbindung zum Exoskelett wurde getrennt: %1</translation>
    </message>
    <message>
        <source>The exoskeleton reported a fault (0x%1).</source>
        <translation>Das Exoskelett hat einen Fehler gemeldet (0x%1).</translation>
    </message>
    <message>
        <source>The hand closed to %1 % and opened again.</source>
        <translation>Die Hand hat sich bis %1 % geschlossen und wieder geöffnet.</translation>
    </message>
    <message>
        <source>The hand controller restarted during the test (%1).</source>
        <translation>Die Handsteuerung wurde während des Tests neu gestartet (%1).</translation>
    </message>
    <message>
        <source>The exoskeleton refused a command: %1</source>
        <translation>Das Exoskelett hat einen Befehl abgelehnt: %1</translation>
    </message>
    <message>
        <source>The exoskeleton&apos;s servos are unpowered. Check that the hand is open and relaxed and confirm it to power them.</source>
        <translation>Die Servos des Exoskeletts sind ausgeschaltet. Prüfen Sie, dass die Hand offen und entspannt ist, und bestätigen Sie es, um sie einzuschalten.</translation>
    </message>
    <message>
        <source>The test was cancelled.</source>
        <translation>Der Test wurde abgebrochen.</translation>
    </message>
    <message>
        <source>Stopped (STOP): the hand relaxes. Check the patient&apos;s hand; the next test releases the stop after you confirm that the hand is open.</source>
        <translation>Gestoppt (STOPP): Die Hand entspannt sich. Prüfen Sie die Hand des Patienten; der nächste Test hebt den Stopp auf, nachdem Sie bestätigt haben, dass die Hand offen ist.</translation>
    </message>
</context>
<context>
    <name>neurohand::app::SessionController</name>
    <message>
        <source>Imagine closing your hand</source>
        <translation>Stellen Sie sich vor, die Hand zu schließen</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Entspannen Sie sich</translation>
    </message>
    <message>
        <source>cancelled at the electrode check</source>
        <translation>bei der Elektrodenprüfung abgebrochen</translation>
    </message>
    <message>
        <source>ended by the therapist</source>
        <translation>vom Therapeuten beendet</translation>
    </message>
    <message>
        <source>Connecting the exoskeleton…</source>
        <translation>Exoskelett wird verbunden…</translation>
    </message>
    <message>
        <source>Check the electrode contact</source>
        <translation>Prüfen Sie den Elektrodenkontakt</translation>
    </message>
    <message>
        <source>move</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>Ruhe</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation>Machen Sie sich bereit</translation>
    </message>
    <message>
        <source>Fitting the calibration…</source>
        <translation>Kalibrierung wird berechnet…</translation>
    </message>
    <message>
        <source>Therapy: %1</source>
        <translation>Therapie: %1</translation>
    </message>
    <message>
        <source>Get ready (%1 s)</source>
        <translation>Machen Sie sich bereit (%1 s)</translation>
    </message>
    <message>
        <source>Well done: movement detected</source>
        <translation>Gut gemacht: Bewegung erkannt</translation>
    </message>
    <message>
        <source>Well done: relaxed</source>
        <translation>Gut gemacht: entspannt</translation>
    </message>
    <message>
        <source>No movement detected</source>
        <translation>Keine Bewegung erkannt</translation>
    </message>
    <message>
        <source>Movement detected during rest</source>
        <translation>Bewegung während der Ruhephase erkannt</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>ended early</source>
        <translation>vorzeitig beendet</translation>
    </message>
    <message>
        <source>The hand&apos;s motors are off. Check that the patient&apos;s hand is open and relaxed in the exoskeleton, then switch them on.</source>
        <translation>Die Motoren der Hand sind aus. Prüfen Sie, dass die Hand des Patienten im Exoskelett offen und entspannt ist, und schalten Sie sie dann ein.</translation>
    </message>
    <message>
        <source>Hand is open: switch on</source>
        <translation>Hand ist offen: einschalten</translation>
    </message>
    <message>
        <source>The hand was stopped (STOP). It stays stopped until you check that the patient&apos;s hand is open and relaxed and release it.</source>
        <translation>Die Hand wurde gestoppt (STOPP). Sie bleibt gestoppt, bis Sie prüfen, dass die Hand des Patienten offen und entspannt ist, und sie freigeben.</translation>
    </message>
    <message>
        <source>The hand stopped because of a fault. Check that the patient&apos;s hand is open and relaxed, then release it.</source>
        <translation>Die Hand hat wegen eines Fehlers angehalten. Prüfen Sie, dass die Hand des Patienten offen und entspannt ist, und geben Sie sie dann frei.</translation>
    </message>
    <message>
        <source>Hand is open: release</source>
        <translation>Hand ist offen: freigeben</translation>
    </message>
    <message>
        <source>Switching the hand on…</source>
        <translation>Die Hand wird eingeschaltet…</translation>
    </message>
    <message>
        <source>The exoskeleton is not connected. Check its cable and power.</source>
        <translation>Das Exoskelett ist nicht verbunden. Prüfen Sie Kabel und Stromversorgung.</translation>
    </message>
    <message>
        <source>The hand reports an earlier stop or fault. It must be released before the session can start.</source>
        <translation>Die Hand meldet einen früheren Stopp oder Fehler. Sie muss freigegeben werden, bevor die Sitzung beginnen kann.</translation>
    </message>
    <message>
        <source>The hand&apos;s stop button was pressed. The session is paused.</source>
        <translation>Der Stopp-Taster der Hand wurde gedrückt. Die Sitzung ist pausiert.</translation>
    </message>
    <message>
        <source>The hand stopped because of a fault. The session is paused.</source>
        <translation>Die Hand hat wegen eines Fehlers angehalten. Die Sitzung ist pausiert.</translation>
    </message>
    <message>
        <source>The hand controller restarted. The session is paused.</source>
        <translation>Die Handsteuerung wurde neu gestartet. Die Sitzung ist pausiert.</translation>
    </message>
    <message>
        <source>The hand refused a command. The session is paused.</source>
        <translation>Die Hand hat einen Befehl abgelehnt. Die Sitzung ist pausiert.</translation>
    </message>
    <message>
        <source>The exoskeleton was disconnected. The session is paused; the hand relaxes.</source>
        <translation>Die Verbindung zum Exoskelett ist getrennt. Die Sitzung ist pausiert; die Hand entspannt sich.</translation>
    </message>
    <message>
        <source>The exoskeleton is connected again.</source>
        <translation>Das Exoskelett ist wieder verbunden.</translation>
    </message>
    <message>
        <source>The hand was released.</source>
        <translation>Die Hand wurde freigegeben.</translation>
    </message>
    <message>
        <source>The headset stopped. The session is paused; the hand relaxes.</source>
        <translation>Das EEG-Headset hat aufgehört. Die Sitzung ist pausiert; die Hand entspannt sich.</translation>
    </message>
    <message>
        <source>The records could not be saved. The session is paused.</source>
        <translation>Die Daten konnten nicht gespeichert werden. Die Sitzung ist pausiert.</translation>
    </message>
    <message>
        <source>Some decisions came too late to move the hand.</source>
        <translation>Einige Entscheidungen kamen zu spät, um die Hand zu bewegen.</translation>
    </message>
    <message>
        <source>The screen froze; the cue is repeated.</source>
        <translation>Der Bildschirm war eingefroren; die Aufgabe wird wiederholt.</translation>
    </message>
    <message>
        <source>The session was paused by a fault for too long and has ended.</source>
        <translation>Die Sitzung war zu lange wegen eines Fehlers pausiert und wurde beendet.</translation>
    </message>
    <message>
        <source>The session could not start.</source>
        <translation>Die Sitzung konnte nicht beginnen.</translation>
    </message>
    <message>
        <source>No decision: the signal was not clean enough</source>
        <translation>Keine Entscheidung: das Signal war nicht sauber genug</translation>
    </message>
    <message>
        <source>Decision: %1, movement intent %2 %</source>
        <extracomment>%1 &quot;move&quot; or &quot;rest&quot;, %2 how sure the decoder is of a movement, in percent</extracomment>
        <translation>Entscheidung: %1, Bewegungsabsicht %2&#xa0;%</translation>
    </message>
    <message>
        <source>Decision: rest, the first %1 s after each cue are not used</source>
        <translation>Entscheidung: Ruhe, die ersten %1 s nach jeder Aufforderung werden nicht verwendet</translation>
    </message>
    <message>
        <source>The hand refused the release: what stopped it is still there (its stop button still pressed, or its power supply still low). Remove the cause, check the hand, then release it again.</source>
        <translation>Die Hand hat die Freigabe abgelehnt: Was sie gestoppt hat, besteht noch (ihr Stopp-Knopf ist noch gedrückt oder ihre Stromversorgung noch zu schwach). Beheben Sie die Ursache, prüfen Sie die Hand und geben Sie sie dann erneut frei.</translation>
    </message>
    <message>
        <source>Another program took over this session&apos;s records. The session has ended.</source>
        <translation>Ein anderes Programm hat die Daten dieser Sitzung übernommen. Die Sitzung ist beendet.</translation>
    </message>
    <message>
        <source>The hand&apos;s controller restarted while the fingers were closed to %1°. They may still be closed: open the patient&apos;s hand fully, check that it is relaxed, then switch the motors on.</source>
        <translation>Die Steuerung der Hand wurde neu gestartet, als die Finger bis %1° geschlossen waren. Sie können noch geschlossen sein: Öffnen Sie die Hand des Patienten vollständig, prüfen Sie, dass sie entspannt ist, und schalten Sie dann die Motoren ein.</translation>
    </message>
    <message>
        <source>The patient&apos;s newest calibration cannot be used: an earlier one decodes. Calibrate again when there is time.</source>
        <translation>Die neueste Kalibrierung des Patienten kann nicht verwendet werden: Eine frühere dekodiert. Kalibrieren Sie erneut, wenn Zeit ist.</translation>
    </message>
    <message>
        <source>None of the patient&apos;s calibrations can be used: the default model decodes. Calibrate again when there is time.</source>
        <translation>Keine Kalibrierung des Patienten kann verwendet werden: Das Standardmodell dekodiert. Kalibrieren Sie erneut, wenn Zeit ist.</translation>
    </message>
    <message>
        <source>STOP pressed</source>
        <translation>STOPP gedrückt</translation>
    </message>
    <message>
        <source>ended at the calibration</source>
        <translation>bei der Kalibrierung beendet</translation>
    </message>
</context>
<context>
    <name>neurohand::app::Workstation</name>
    <message>
        <source>%1 on %2 channels, trained %3 on %4</source>
        <translation>%1 mit %2 Kanälen, trainiert am %3 mit %4</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page first.</source>
        <translation>Wählen Sie zuerst auf der Seite „Patienten“ einen Patienten.</translation>
    </message>
    <message>
        <source>the therapist logged out</source>
        <translation>der Therapeut hat sich abgemeldet</translation>
    </message>
    <message>
        <source>Your account was deactivated by an administrator, so you have been logged out.</source>
        <translation>Ihr Konto wurde von einem Administrator deaktiviert; Sie wurden abgemeldet.</translation>
    </message>
    <message>
        <source>The result is not in the audit log: the records are not open.</source>
        <translation>Das Ergebnis steht nicht im Prüfprotokoll: Die Aufzeichnungen sind nicht geöffnet.</translation>
    </message>
    <message>
        <source>The result is not in the audit log: %1</source>
        <translation>Das Ergebnis steht nicht im Prüfprotokoll: %1</translation>
    </message>
    <message>
        <source>Demo therapist</source>
        <translation>Demo-Therapeut(in)</translation>
    </message>
    <message>
        <source>Demo patient (simulated)</source>
        <translation>Demo-Patient (simuliert)</translation>
    </message>
    <message>
        <source>Simulated patient of the demo and training mode.</source>
        <translation>Simulierter Patient des Demo- und Schulungsmodus.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::AboutDialog</name>
    <message>
        <source>&lt;h2&gt;NeuroHand %1&lt;/h2&gt;&lt;p&gt;Brain-computer interface for stroke hand rehabilitation: decodes the intention to close the hand from EEG and drives a hand exoskeleton.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Not a certified medical device.&lt;/b&gt; Use under the supervision of a therapist.&lt;/p&gt;&lt;h3&gt;Licence&lt;/h3&gt;&lt;p&gt;NeuroHand is free software: GNU General Public License, version 3 or any later version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;&lt;p&gt;It uses Qt (LGPL-3.0), QCustomPlot by Emanuel Eichhammer (GPL-3.0), OpenCV (Apache-2.0), Eigen (MPL-2.0), BioSig (GPL-3.0), SQLite (public domain) and libsodium (ISC).&lt;/p&gt;&lt;h3&gt;Data sets&lt;/h3&gt;&lt;p&gt;Default model trained on the PhysioNet EEG Motor Movement/Imagery Dataset (ODC-By 1.0): G. Schalk, D. J. McFarland, T. Hinterberger, N. Birbaumer, J. R. Wolpaw, &amp;ldquo;BCI2000: A General-Purpose Brain-Computer Interface (BCI) System&amp;rdquo;, IEEE Trans. Biomed. Eng. 51(6):1034&amp;ndash;1043, 2004; and A. L. Goldberger et al., &amp;ldquo;PhysioBank, PhysioToolkit, and PhysioNet&amp;rdquo;, Circulation 101(23):e215&amp;ndash;e220, 2000.&lt;/p&gt;&lt;p&gt;Method and WAY-EEG-GAL support: M. D. Luciw, E. Jarocka, B. B. Edin, &amp;ldquo;Multi-channel EEG recordings during 3,936 grasp and lift trials with varying weight and friction&amp;rdquo;, Scientific Data 1:140047, 2014; F. M. Omar et al., &amp;ldquo;A Real-Time BCI for Stroke Hand Rehabilitation Using Latent EEG Features from Healthy Subjects&amp;rdquo;.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;NeuroHand %1&lt;/h2&gt;&lt;p&gt;Gehirn-Computer-Schnittstelle (BCI) für die Handrehabilitation nach Schlaganfall: dekodiert aus dem EEG die Absicht, die Hand zu schließen, und steuert ein Hand-Exoskelett.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Kein zertifiziertes Medizinprodukt.&lt;/b&gt; Nur unter therapeutischer Aufsicht verwenden.&lt;/p&gt;&lt;h3&gt;Lizenz&lt;/h3&gt;&lt;p&gt;NeuroHand ist freie Software: GNU General Public License, Version 3 oder jede spätere Version (GPL-3.0-or-later). Es wird OHNE JEDE GEWÄHRLEISTUNG bereitgestellt.&lt;/p&gt;&lt;p&gt;Verwendet werden Qt (LGPL-3.0), QCustomPlot von Emanuel Eichhammer (GPL-3.0), OpenCV (Apache-2.0), Eigen (MPL-2.0), BioSig (GPL-3.0), SQLite (gemeinfrei) und libsodium (ISC).&lt;/p&gt;&lt;h3&gt;Datensätze&lt;/h3&gt;&lt;p&gt;Das Standardmodell wurde mit dem PhysioNet EEG Motor Movement/Imagery Dataset (ODC-By 1.0) trainiert: G. Schalk, D. J. McFarland, T. Hinterberger, N. Birbaumer, J. R. Wolpaw, &amp;ldquo;BCI2000: A General-Purpose Brain-Computer Interface (BCI) System&amp;rdquo;, IEEE Trans. Biomed. Eng. 51(6):1034&amp;ndash;1043, 2004; und A. L. Goldberger et al., &amp;ldquo;PhysioBank, PhysioToolkit, and PhysioNet&amp;rdquo;, Circulation 101(23):e215&amp;ndash;e220, 2000.&lt;/p&gt;&lt;p&gt;Methode und Unterstützung für WAY-EEG-GAL: M. D. Luciw, E. Jarocka, B. B. Edin, &amp;ldquo;Multi-channel EEG recordings during 3,936 grasp and lift trials with varying weight and friction&amp;rdquo;, Scientific Data 1:140047, 2014; F. M. Omar et al., &amp;ldquo;A Real-Time BCI for Stroke Hand Rehabilitation Using Latent EEG Features from Healthy Subjects&amp;rdquo;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About NeuroHand</source>
        <translation>Über NeuroHand</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::AdverseEventForm</name>
    <message>
        <source>Describe what happened (required for &quot;Other&quot;).</source>
        <translation>Beschreiben Sie, was geschah (bei „Sonstiges“ erforderlich).</translation>
    </message>
    <message>
        <source>The time of the event is in the future.</source>
        <translation>Der Zeitpunkt des Ereignisses liegt in der Zukunft.</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schweregrad</translation>
    </message>
    <message>
        <source>What happened</source>
        <translation>Was geschah</translation>
    </message>
    <message>
        <source>Action taken</source>
        <translation>Ergriffene Maßnahme</translation>
    </message>
    <message>
        <source>e.g. redness under the index finger strap</source>
        <translation>z. B. Rötung unter dem Zeigefingergurt</translation>
    </message>
    <message>
        <source>e.g. strap padded, session continued</source>
        <translation>z. B. Gurt gepolstert, Sitzung fortgesetzt</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::BandPowerWidget</name>
    <message>
        <source>Mu 8–12 Hz</source>
        <translation>Mu 8–12 Hz</translation>
    </message>
    <message>
        <source>Beta 13–30 Hz</source>
        <translation>Beta 13–30 Hz</translation>
    </message>
    <message>
        <source>Power (µV²)</source>
        <translation>Leistung (µV²)</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::CalibrationPage</name>
    <message>
        <source>%1 % [%2, %3]</source>
        <translation>%1 % [%2; %3]</translation>
    </message>
    <message>
        <source>Calibration for this patient</source>
        <translation>Kalibrierung für diesen Patienten</translation>
    </message>
    <message>
        <source>Start calibration</source>
        <translation>Kalibrierung starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>This takes a few seconds. The patient can relax.</source>
        <translation>Das dauert einige Sekunden. Der Patient kann sich entspannen.</translation>
    </message>
    <message>
        <source>Calibration result</source>
        <translation>Ergebnis der Kalibrierung</translation>
    </message>
    <message>
        <source>Calibrated for this patient</source>
        <translation>Für diesen Patienten kalibriert</translation>
    </message>
    <message>
        <source>Default model, same trials</source>
        <translation>Standardmodell, gleiche Durchgänge</translation>
    </message>
    <message>
        <source>Accuracy, cross-validated, with its 95 % confidence interval.</source>
        <translation>Genauigkeit, kreuzvalidiert, mit 95-%-Konfidenzintervall.</translation>
    </message>
    <message>
        <source>Roll back to previous calibration</source>
        <translation>Zurück zur vorherigen Kalibrierung</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Calibration failed</source>
        <translation>Kalibrierung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation>Durchgang %1 von %2</translation>
    </message>
    <message>
        <source>The calibration is clearly better than the default model.</source>
        <translation>Die Kalibrierung ist deutlich besser als das Standardmodell.</translation>
    </message>
    <message>
        <source>The default model is clearly better on these trials.</source>
        <translation>Das Standardmodell ist bei diesen Durchgängen deutlich besser.</translation>
    </message>
    <message>
        <source>The difference is within the uncertainty of so few trials.</source>
        <translation>Der Unterschied liegt bei so wenigen Durchgängen innerhalb der Unsicherheit.</translation>
    </message>
    <message>
        <source>Trials: %1</source>
        <translation>Durchgänge: %1</translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s) of each: rest and imagine closing the hand.</source>
        <translation>
            <numerusform>Je %Ln Durchgang: Entspannen und Vorstellen, die Hand zu schließen.</numerusform>
            <numerusform>Je %Ln Durchgänge: Entspannen und Vorstellen, die Hand zu schließen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cleaning the signal and fitting the decoder to this patient…</source>
        <translation>Das Signal wird bereinigt und der Decoder an diesen Patienten angepasst…</translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: nothing to remove</source>
        <translation>Bereinigung von Lidschlag und Muskelaktivität: nichts zu entfernen</translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: on</source>
        <translation>Bereinigung von Lidschlag und Muskelaktivität: ein</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message numerus="yes">
        <source>Decoder: the best of %Ln compared on these trials</source>
        <translation>
            <numerusform>Decoder: der beste von %Ln, verglichen an diesen Durchgängen</numerusform>
            <numerusform>Decoder: der beste von %Ln, verglichen an diesen Durchgängen</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoder: fitted to this patient</source>
        <translation>Decoder: an diesen Patienten angepasst</translation>
    </message>
    <message>
        <source>Skip: therapy with the current model</source>
        <translation>Überspringen: Therapie mit dem aktuellen Modell</translation>
    </message>
    <message>
        <source>End session</source>
        <translation>Sitzung beenden</translation>
    </message>
    <message>
        <source>Tap again</source>
        <translation>Nochmals tippen</translation>
    </message>
    <message>
        <source>Ask the patient to look at the screen and follow each cue without moving. Afterwards the decoders are fitted to this patient&apos;s EEG and compared with the current model; you choose which one the therapy uses.</source>
        <translation>Bitten Sie den Patienten, auf den Bildschirm zu schauen und jedem Signal zu folgen, ohne sich zu bewegen. Danach werden die Decoder an das EEG dieses Patienten angepasst und mit dem aktuellen Modell verglichen; Sie wählen, welcher in der Therapie verwendet wird.</translation>
    </message>
    <message>
        <source>Calibration cancelled: its recording was discarded and nothing of it is used.</source>
        <translation>Kalibrierung abgebrochen: Die Aufzeichnung wurde verworfen, nichts davon wird verwendet.</translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: fitted, not used by the chosen decoder</source>
        <translation>Bereinigung von Lidschlag und Muskelaktivität: angepasst, vom gewählten Decoder nicht verwendet</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ClinicalFormat</name>
    <message>
        <source>Fugl-Meyer UE (FMA-UE)</source>
        <translation>Fugl-Meyer OE (FMA-UE)</translation>
    </message>
    <message>
        <source>Action Research Arm Test</source>
        <translation>Action Research Arm Test</translation>
    </message>
    <message>
        <source>Box and Block Test</source>
        <translation>Box-and-Block-Test</translation>
    </message>
    <message>
        <source>FMA-UE</source>
        <translation>FMA-UE</translation>
    </message>
    <message>
        <source>ARAT</source>
        <translation>ARAT</translation>
    </message>
    <message>
        <source>BBT</source>
        <translation>BBT</translation>
    </message>
    <message>
        <source>A. Shoulder, elbow, forearm</source>
        <translation>A. Schulter, Ellenbogen, Unterarm</translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation>B. Handgelenk</translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation>C. Hand</translation>
    </message>
    <message>
        <source>D. Coordination and speed</source>
        <translation>D. Koordination und Geschwindigkeit</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>Greifen</translation>
    </message>
    <message>
        <source>Grip</source>
        <translation>Griff</translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation>Pinzettengriff</translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation>Grobmotorik</translation>
    </message>
    <message>
        <source>Affected hand (blocks in 60 s)</source>
        <translation>Betroffene Hand (Würfel in 60 s)</translation>
    </message>
    <message>
        <source>Unaffected hand (blocks in 60 s)</source>
        <translation>Nicht betroffene Hand (Würfel in 60 s)</translation>
    </message>
    <message>
        <source>%1 blocks/min</source>
        <translation>%1 Würfel/min</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <extracomment>An outcome score out of its maximum, e.g. &quot;48 / 66&quot;.</extracomment>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Skin redness</source>
        <translation>Hautrötung</translation>
    </message>
    <message>
        <source>Skin abrasion</source>
        <translation>Hautabschürfung</translation>
    </message>
    <message>
        <source>Pain</source>
        <translation>Schmerz</translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation>Ermüdung</translation>
    </message>
    <message>
        <source>Discomfort</source>
        <translation>Unbehagen</translation>
    </message>
    <message>
        <source>Headache</source>
        <translation>Kopfschmerz</translation>
    </message>
    <message>
        <source>Dizziness</source>
        <translation>Schwindel</translation>
    </message>
    <message>
        <source>Muscle spasm</source>
        <translation>Muskelkrampf</translation>
    </message>
    <message>
        <source>Device malfunction</source>
        <translation>Gerätestörung</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Sonstiges</translation>
    </message>
    <message>
        <source>Mild</source>
        <translation>Leicht</translation>
    </message>
    <message>
        <source>Moderate</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <source>Severe</source>
        <translation>Schwer</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ClinicalPage</name>
    <message>
        <source>Clinical record</source>
        <translation>Klinische Akte</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page first.</source>
        <translation>Wählen Sie zuerst auf der Seite „Patienten“ einen Patienten.</translation>
    </message>
    <message>
        <source>Outcome measures</source>
        <translation>Outcome-Messungen</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>Therapieplan</translation>
    </message>
    <message>
        <source>Adverse events</source>
        <translation>Unerwünschte Ereignisse</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Skala</translation>
    </message>
    <message>
        <source>Score</source>
        <translation>Punktzahl</translation>
    </message>
    <message>
        <source>Delete the selected entry</source>
        <translation>Ausgewählten Eintrag löschen</translation>
    </message>
    <message>
        <source>Assessed on</source>
        <translation>Bewertet am</translation>
    </message>
    <message>
        <source>Add assessment</source>
        <translation>Bewertung hinzufügen</translation>
    </message>
    <message>
        <source>Starts on</source>
        <translation>Beginnt am</translation>
    </message>
    <message>
        <source>Sessions per week</source>
        <translation>Sitzungen pro Woche</translation>
    </message>
    <message>
        <source>Runs per session</source>
        <translation>Durchläufe pro Sitzung</translation>
    </message>
    <message>
        <source>Minutes per run</source>
        <translation>Minuten pro Durchlauf</translation>
    </message>
    <message>
        <source>Sessions in the course</source>
        <translation>Sitzungen im Kurs</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>Plan speichern</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schweregrad</translation>
    </message>
    <message>
        <source>What happened / action taken</source>
        <translation>Was geschah / Maßnahme</translation>
    </message>
    <message>
        <source>Record adverse event</source>
        <translation>Unerwünschtes Ereignis erfassen</translation>
    </message>
    <message>
        <source>%1 (0–%2)</source>
        <translation>%1 (0–%2)</translation>
    </message>
    <message>
        <source>Total: %1</source>
        <translation>Summe: %1</translation>
    </message>
    <message>
        <source>%1: %2 is outside 0–%3; nothing was stored.</source>
        <translation>%1: %2 liegt außerhalb von 0–%3; nichts wurde gespeichert.</translation>
    </message>
    <message>
        <source>No therapy plan yet. Enter the prescribed dose on the right.</source>
        <translation>Noch kein Therapieplan. Geben Sie die verordnete Dosis rechts ein.</translation>
    </message>
    <message>
        <source>Plan from %1: %2 sessions per week, %3 runs of %4 min each, %5 sessions in the course.</source>
        <translation>Plan ab %1: %2 Sitzungen pro Woche, %3 Durchläufe zu je %4 min, %5 Sitzungen im Kurs.</translation>
    </message>
    <message>
        <source>Hand closures driven by the patient: %1; by the assist or the device: %2.</source>
        <translation>Handschlüsse durch den Patienten: %1; durch Assistenz oder Gerät: %2.</translation>
    </message>
    <message>
        <source>Delivered: sessions %1, runs %2, practice %3 min.</source>
        <translation>Geleistet: Sitzungen %1, Durchläufe %2, Übung %3 min.</translation>
    </message>
    <message>
        <source>Due by today under the plan: sessions %1, runs %2, %3 min.</source>
        <translation>Laut Plan bis heute fällig: Sitzungen %1, Durchläufe %2, %3 min.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::EegTraceWidget</name>
    <message>
        <source>seconds</source>
        <translation>Sekunden</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ElectrodeCheckPage</name>
    <message>
        <source>Electrode check</source>
        <translation>Elektrodenprüfung</translation>
    </message>
    <message>
        <source>Good contact</source>
        <translation>Guter Kontakt</translation>
    </message>
    <message>
        <source>Fair contact</source>
        <translation>Mäßiger Kontakt</translation>
    </message>
    <message>
        <source>Bad contact</source>
        <translation>Schlechter Kontakt</translation>
    </message>
    <message>
        <source>No contact</source>
        <translation>Kein Kontakt</translation>
    </message>
    <message>
        <source>Thick ring: used by the model</source>
        <translation>Dicker Ring: vom Modell genutzt</translation>
    </message>
    <message>
        <source>Dashed ring: not used</source>
        <translation>Gestrichelter Ring: nicht genutzt</translation>
    </message>
    <message>
        <source>Reason (required)</source>
        <translation>Grund (erforderlich)</translation>
    </message>
    <message>
        <source>Enter a reason to start anyway.</source>
        <translation>Geben Sie einen Grund an, um trotzdem zu starten.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Confirm and start</source>
        <translation>Bestätigen und starten</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Start anyway…</source>
        <translation>Trotzdem starten…</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>%1: bad contact — add saline</source>
        <translation>%1: schlechter Kontakt – Kochsalzlösung nachgeben</translation>
    </message>
    <message>
        <source>%1: no contact — press the electrode onto the scalp</source>
        <translation>%1: kein Kontakt – Elektrode auf die Kopfhaut drücken</translation>
    </message>
    <message>
        <source>All model electrodes have contact. You can continue.</source>
        <translation>Alle Modellelektroden haben Kontakt. Sie können fortfahren.</translation>
    </message>
    <message>
        <source>%1 of %2 model electrodes need attention:</source>
        <translation>Bei %1 von %2 Modellelektroden besteht Handlungsbedarf:</translation>
    </message>
    <message>
        <source>%1 (reference): bad contact — add saline behind the ear</source>
        <translation>%1 (Referenz): schlechter Kontakt — Kochsalzlösung hinter dem Ohr auftragen</translation>
    </message>
    <message>
        <source>%1 (reference): no contact — press it onto the skin behind the ear</source>
        <translation>%1 (Referenz): kein Kontakt — hinter dem Ohr auf die Haut drücken</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): not reported by this headset. Check that both touch the skin behind the ears.</source>
        <translation>Referenz (CMS/DRL): von diesem Headset nicht gemeldet. Prüfen Sie, ob beide hinter den Ohren die Haut berühren.</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): poor contact. Fix the reference first: no electrode can read well without it.</source>
        <translation>Referenz (CMS/DRL): schlechter Kontakt. Zuerst die Referenz richten: ohne sie misst keine Elektrode gut.</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): fair contact.</source>
        <translation>Referenz (CMS/DRL): mäßiger Kontakt.</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): good contact.</source>
        <translation>Referenz (CMS/DRL): guter Kontakt.</translation>
    </message>
    <message>
        <source>Only the reference needs attention:</source>
        <translation>Nur die Referenz braucht Aufmerksamkeit:</translation>
    </message>
    <message>
        <source>Start with poor contact on %1? The reason is stored with the session.</source>
        <translation>Mit schlechtem Kontakt an %1 starten? Der Grund wird mit der Sitzung gespeichert.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::FirstRunPage</name>
    <message>
        <source>Set up this station</source>
        <translation>Diesen Arbeitsplatz einrichten</translation>
    </message>
    <message>
        <source>Choose the headset and the exoskeleton this station uses. You can change them later for each session.</source>
        <translation>Wählen Sie das Headset und das Exoskelett dieses Arbeitsplatzes. Sie können beide später für jede Sitzung ändern.</translation>
    </message>
    <message>
        <source>Welcome, %1. Choose the headset and the exoskeleton this station uses. You can change them later for each session.</source>
        <translation>Willkommen, %1. Wählen Sie das Headset und das Exoskelett dieses Arbeitsplatzes. Sie können beide später für jede Sitzung ändern.</translation>
    </message>
    <message>
        <source>Headset</source>
        <translation>Headset</translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation>Exoskelett</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>Simulierte Hand</translation>
    </message>
    <message>
        <source>Refresh devices</source>
        <translation>Geräte aktualisieren</translation>
    </message>
    <message>
        <source>Test the hand</source>
        <translation>Hand testen</translation>
    </message>
    <message>
        <source>Not tested yet</source>
        <translation>Noch nicht getestet</translation>
    </message>
    <message>
        <source>The hand closes and opens slowly once…</source>
        <translation>Die Hand schließt und öffnet sich einmal langsam…</translation>
    </message>
    <message>
        <source>The hand moved.</source>
        <translation>Die Hand hat sich bewegt.</translation>
    </message>
    <message>
        <source>The hand did not move.</source>
        <translation>Die Hand hat sich nicht bewegt.</translation>
    </message>
    <message>
        <source>Before the test, place the exoskeleton on a table or on a relaxed hand. The movement is slow and ends by itself.</source>
        <translation>Legen Sie das Exoskelett vor dem Test auf einen Tisch oder an eine entspannte Hand. Die Bewegung ist langsam und endet von selbst.</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Abschließen</translation>
    </message>
    <message>
        <source>The hand&apos;s motors are off. Check that the hand (or the patient&apos;s hand in it) is open and relaxed before they are switched on.</source>
        <translation>Die Motoren der Hand sind aus. Prüfen Sie, dass die Hand (oder die Hand des Patienten darin) offen und entspannt ist, bevor sie eingeschaltet werden.</translation>
    </message>
    <message>
        <source>Hand is open: switch on</source>
        <translation>Hand ist offen: einschalten</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>The motors are off: the hand moves once they are switched on.</source>
        <translation>Die Motoren sind aus: Die Hand bewegt sich erst, wenn sie eingeschaltet sind.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::LiveSessionPage</name>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>End session</source>
        <translation>Sitzung beenden</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Skalierung</translation>
    </message>
    <message>
        <source>All channels</source>
        <translation>Alle Kanäle</translation>
    </message>
    <message>
        <source>Smaller traces</source>
        <translation>Kurven verkleinern</translation>
    </message>
    <message>
        <source>%1 µV</source>
        <translation>%1 µV</translation>
    </message>
    <message>
        <source>Larger traces</source>
        <translation>Kurven vergrößern</translation>
    </message>
    <message>
        <source>Freeze traces</source>
        <translation>Einfrieren</translation>
    </message>
    <message>
        <source>Live traces</source>
        <translation>Live-Kurven</translation>
    </message>
    <message>
        <source>mixed</source>
        <translation>gemischt</translation>
    </message>
    <message>
        <source>Success: none yet</source>
        <translation>Erfolg: noch keiner</translation>
    </message>
    <message>
        <source>STOPPED</source>
        <translation>GESTOPPT</translation>
    </message>
    <message>
        <source>No trials yet</source>
        <translation>Noch keine Durchgänge</translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation>Durchgang %1 von %2</translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation>Gut gemacht!</translation>
    </message>
    <message>
        <source>Not this time</source>
        <translation>Diesmal nicht</translation>
    </message>
    <message>
        <source>Tap again</source>
        <translation>Nochmals tippen</translation>
    </message>
    <message>
        <source>Traces</source>
        <translation>Kurven</translation>
    </message>
    <message>
        <source>Band power</source>
        <translation>Bandleistung</translation>
    </message>
    <message>
        <source>Patient view</source>
        <translation>Patientenansicht</translation>
    </message>
    <message>
        <source>Move %1/%2 · rest %3/%4</source>
        <extracomment>%1 of %2 move cues succeeded (the hand closed), %3 of %4 rest cues (it stayed open)</extracomment>
        <translation>Bewegung %1/%2 · Ruhe %3/%4</translation>
    </message>
    <message>
        <source>Last known position</source>
        <translation>Letzte bekannte Stellung</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::LoginPage</name>
    <message>
        <source>This account is deactivated. Ask an administrator.</source>
        <translation>Dieses Konto ist deaktiviert. Wenden Sie sich an einen Administrator.</translation>
    </message>
    <message>
        <source>Wrong username or password. After too many failed attempts the account is locked until %1.</source>
        <translation>Falscher Benutzername oder falsches Passwort. Nach zu vielen Fehlversuchen wird das Konto bis %1 gesperrt.</translation>
    </message>
    <message>
        <source>The account is locked after too many failed logins until %1.</source>
        <translation>Das Konto ist nach zu vielen fehlgeschlagenen Anmeldungen bis %1 gesperrt.</translation>
    </message>
    <message>
        <source>Wrong username or password.</source>
        <translation>Falscher Benutzername oder falsches Passwort.</translation>
    </message>
    <message>
        <source>This username exists already.</source>
        <translation>Dieser Benutzername existiert bereits.</translation>
    </message>
    <message>
        <source>The username may hold only letters, digits, &apos;.&apos;, &apos;-&apos; and &apos;_&apos; (at most 64).</source>
        <translation>Der Benutzername darf nur Buchstaben, Ziffern, &apos;.&apos;, &apos;-&apos; und &apos;_&apos; enthalten (höchstens 64).</translation>
    </message>
    <message>
        <source>Enter the name to show (at most 200 characters).</source>
        <translation>Geben Sie den Anzeigenamen ein (höchstens 200 Zeichen).</translation>
    </message>
    <message>
        <source>The password must differ from the username.</source>
        <translation>Das Passwort muss sich vom Benutzernamen unterscheiden.</translation>
    </message>
    <message>
        <source>The password must have %1 to %2 characters.</source>
        <translation>Das Passwort muss %1 bis %2 Zeichen lang sein.</translation>
    </message>
    <message>
        <source>The records database cannot be used: %1</source>
        <translation>Die Datenbank der Aufzeichnungen kann nicht verwendet werden: %1</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>Es ist keine Datenbank der Aufzeichnungen geöffnet.</translation>
    </message>
    <message>
        <source>Opening the records…</source>
        <translation>Aufzeichnungen werden geöffnet…</translation>
    </message>
    <message>
        <source>Enter your username and password.</source>
        <translation>Geben Sie Ihren Benutzernamen und Ihr Passwort ein.</translation>
    </message>
    <message>
        <source>Checking the password…</source>
        <translation>Passwort wird geprüft…</translation>
    </message>
    <message>
        <source>Enter a username and the name to show.</source>
        <translation>Geben Sie einen Benutzernamen und den Anzeigenamen ein.</translation>
    </message>
    <message>
        <source>The password must have at least %1 characters.</source>
        <translation>Das Passwort muss mindestens %1 Zeichen lang sein.</translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation>Die beiden Passwörter stimmen nicht überein. Geben Sie zweimal dasselbe Passwort ein.</translation>
    </message>
    <message>
        <source>Creating the administrator account…</source>
        <translation>Administratorkonto wird angelegt…</translation>
    </message>
    <message>
        <source>NeuroHand</source>
        <translation>NeuroHand</translation>
    </message>
    <message>
        <source>Log in to start working</source>
        <translation>Melden Sie sich an, um zu beginnen</translation>
    </message>
    <message>
        <source>Create the administrator account</source>
        <translation>Administratorkonto anlegen</translation>
    </message>
    <message>
        <source>Username</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Log in</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <source>Try again</source>
        <translation>Erneut versuchen</translation>
    </message>
    <message>
        <source>This is the first start of NeuroHand on this station. The administrator manages the therapists&apos; accounts. Choose a password of at least %1 characters.</source>
        <translation>NeuroHand wird an diesem Arbeitsplatz zum ersten Mal gestartet. Der Administrator verwaltet die Konten der Therapeuten. Wählen Sie ein Passwort mit mindestens %1 Zeichen.</translation>
    </message>
    <message>
        <source>Name to show</source>
        <translation>Anzeigename</translation>
    </message>
    <message>
        <source>Repeat the password</source>
        <translation>Passwort wiederholen</translation>
    </message>
    <message>
        <source>e.g. admin</source>
        <translation>z. B. admin</translation>
    </message>
    <message>
        <source>e.g. Dr. Jane Doe</source>
        <translation>z. B. Dr. Erika Mustermann</translation>
    </message>
    <message>
        <source>Create and log in</source>
        <translation>Anlegen und anmelden</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::MainWindow</name>
    <message>
        <source>Patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Aufzeichnungen</translation>
    </message>
    <message>
        <source>Reports</source>
        <translation>Berichte</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Choose a patient, or create one, to start working.</source>
        <translation>Wählen Sie einen Patienten aus oder legen Sie einen an, um zu beginnen.</translation>
    </message>
    <message>
        <source>Electrode check, calibration and therapy for the chosen patient.</source>
        <translation>Elektrodenprüfung, Kalibrierung und Therapie für den gewählten Patienten.</translation>
    </message>
    <message>
        <source>Every session and trial stored for the chosen patient.</source>
        <translation>Alle gespeicherten Sitzungen und Durchgänge des gewählten Patienten.</translation>
    </message>
    <message>
        <source>The course of the therapy over time, as plots and PDF.</source>
        <translation>Der Therapieverlauf über die Zeit, als Diagramme und PDF.</translation>
    </message>
    <message>
        <source>NeuroHand — %1</source>
        <translation>NeuroHand — %1</translation>
    </message>
    <message>
        <source>NeuroHand</source>
        <translation>NeuroHand</translation>
    </message>
    <message>
        <source>Therapist&apos;s guide</source>
        <translation>Handbuch für Therapeuten</translation>
    </message>
    <message>
        <source>The therapist&apos;s guide was not found (%1).</source>
        <translation>Das Handbuch für Therapeuten wurde nicht gefunden (%1).</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>DEMO: simulated headset and hand</source>
        <translation>DEMO: simuliertes Headset und simulierte Hand</translation>
    </message>
    <message>
        <source>Log out</source>
        <translation>Abmelden</translation>
    </message>
    <message>
        <source>Exit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Hilfe</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Clinical</source>
        <translation>Klinisch</translation>
    </message>
    <message>
        <source>Outcome measures, the therapy plan and adverse events of the chosen patient.</source>
        <translation>Outcome-Messungen, Therapieplan und unerwünschte Ereignisse des gewählten Patienten.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::PatientView</name>
    <message>
        <source>STOPPED</source>
        <translation>GESTOPPT</translation>
    </message>
    <message>
        <source>NeuroHand: patient view</source>
        <translation>NeuroHand: Patientenansicht</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Therapist (hold)</source>
        <translation>Therapeut (gedrückt halten)</translation>
    </message>
    <message>
        <source>Hold to return to the therapy screen</source>
        <translation>Gedrückt halten, um zum Therapiebildschirm zurückzukehren</translation>
    </message>
    <message>
        <source>The hand has stopped</source>
        <translation>Die Hand wurde angehalten</translation>
    </message>
    <message>
        <source>The session is over. Thank you!</source>
        <translation>Die Sitzung ist zu Ende. Vielen Dank!</translation>
    </message>
    <message>
        <source>Please wait: your therapist is getting the session ready</source>
        <translation>Bitte warten: Ihre Therapeutin oder Ihr Therapeut bereitet die Sitzung vor</translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation>Machen Sie sich bereit</translation>
    </message>
    <message>
        <source>Imagine closing your hand</source>
        <translation>Stellen Sie sich vor, die Hand zu schließen</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Entspannen Sie sich</translation>
    </message>
    <message>
        <source>Short break: please wait</source>
        <translation>Kurze Unterbrechung: bitte warten</translation>
    </message>
    <message>
        <source>Well done! Please wait</source>
        <translation>Gut gemacht! Bitte warten</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>Well done — the hand closed</source>
        <translation>Gut gemacht – die Hand hat sich geschlossen</translation>
    </message>
    <message>
        <source>Well done — you stayed relaxed</source>
        <translation>Gut gemacht – Sie sind entspannt geblieben</translation>
    </message>
    <message>
        <source>Good effort — let&apos;s try the next one</source>
        <translation>Gut versucht – weiter mit der nächsten</translation>
    </message>
    <message>
        <source>Let&apos;s try the next one</source>
        <translation>Weiter mit der nächsten</translation>
    </message>
    <message>
        <source>Well done</source>
        <translation>Gut gemacht</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::PatientsPage</name>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>Beide</translation>
    </message>
    <message>
        <source>Code</source>
        <translation>Kennung</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>Geboren</translation>
    </message>
    <message>
        <source>Affected hand</source>
        <translation>Betroffene Hand</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>Schlaganfall</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>Es ist keine Datenbank der Aufzeichnungen geöffnet.</translation>
    </message>
    <message>
        <source>Loading the patients…</source>
        <translation>Patienten werden geladen…</translation>
    </message>
    <message>
        <source>The patients could not be read: %1</source>
        <translation>Die Patienten konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>No patients yet. Create the first one with &quot;New patient&quot;.</source>
        <translation>Noch keine Patienten. Legen Sie den ersten mit „Neuer Patient“ an.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation>Wird gespeichert…</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>Search by code or name</source>
        <translation>Nach Kennung oder Name suchen</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Neuer Patient</translation>
    </message>
    <message>
        <source>Edit</source>
        <translation>Bearbeiten</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>Sitzung starten</translation>
    </message>
    <message>
        <source>Edit patient %1</source>
        <translation>Patient %1 bearbeiten</translation>
    </message>
    <message>
        <source>Birth year</source>
        <translation>Geburtsjahr</translation>
    </message>
    <message>
        <source>Stroke date</source>
        <translation>Datum des Schlaganfalls</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Pseudonymous, e.g. P-0042</source>
        <translation>Pseudonym, z. B. P-0042</translation>
    </message>
    <message>
        <source>e.g. 1956</source>
        <translation>z. B. 1956</translation>
    </message>
    <message>
        <source>known</source>
        <translation>bekannt</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ProbabilityTraceWidget</name>
    <message>
        <source>p(move)</source>
        <translation>p(Bew.)</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::RecordFormat</name>
    <message>
        <source>artifact</source>
        <translation>Artefakt</translation>
    </message>
    <message>
        <source>flat channel</source>
        <translation>flacher Kanal</translation>
    </message>
    <message>
        <source>invalid samples</source>
        <translation>ungültige Abtastwerte</translation>
    </message>
    <message>
        <source>poor contact</source>
        <translation>schlechter Kontakt</translation>
    </message>
    <message>
        <source>dropped packets</source>
        <translation>verlorene Pakete</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>Aufwärmphase</translation>
    </message>
    <message>
        <source>headset stalled</source>
        <translation>Headset hängt</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>model error</source>
        <translation>Modellfehler</translation>
    </message>
    <message>
        <source>low confidence</source>
        <translation>geringe Konfidenz</translation>
    </message>
    <message>
        <source>Active BCI</source>
        <translation>Aktives BCI</translation>
    </message>
    <message>
        <source>Passive assist</source>
        <translation>Passive Hilfe</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>Abgeschlossen</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>Unterbrochen</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Ruhe</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>No decision</source>
        <translation>Keine Entscheidung</translation>
    </message>
    <message>
        <source>%1 %</source>
        <extracomment>A percentage; %1 is the number.</extracomment>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 % (95 % CI %2–%3 %)</source>
        <extracomment>Rate with its 95 % confidence interval, e.g. &quot;72 % (95 % CI 61–81 %)&quot;.</extracomment>
        <translation>%1 % (95-%-KI %2–%3 %)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation>Die Datenbank konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The file could not be written: %1</source>
        <translation>Die Datei konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>Invalid input: %1</source>
        <translation>Ungültige Eingabe: %1</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Riemannian minimum distance to mean (MDM)</source>
        <translation>Riemannscher minimaler Abstand zum Mittelwert (MDM)</translation>
    </message>
    <message>
        <source>Riemannian tangent space + %1</source>
        <translation>Riemannscher Tangentialraum + %1</translation>
    </message>
    <message>
        <source>CSP + %1</source>
        <translation>CSP + %1</translation>
    </message>
    <message>
        <source>Assist as needed</source>
        <translation>Hilfe bei Bedarf</translation>
    </message>
    <message>
        <source>the station&apos;s model, re-fitted to this patient</source>
        <translation>das Modell der Station, an diesen Patienten angepasst</translation>
    </message>
    <message>
        <source>the station&apos;s model, re-fitted without the eye-blink and muscle cleaning</source>
        <translation>das Modell der Station, ohne die Blinzel- und Muskelbereinigung angepasst</translation>
    </message>
    <message>
        <source>filter-bank CSP + %1</source>
        <translation>Filterbank-CSP + %1</translation>
    </message>
    <message>
        <source>filter-bank Riemannian tangent space + %1</source>
        <translation>Riemannscher Filterbank-Tangentialraum + %1</translation>
    </message>
    <message>
        <source>Ended early</source>
        <translation>Vorzeitig beendet</translation>
    </message>
    <message>
        <source>STOP was pressed.</source>
        <translation>STOPP wurde gedrückt.</translation>
    </message>
    <message>
        <source>A device, the decoder or the records failed.</source>
        <translation>Ein Gerät, der Decoder oder die Datenbank ist ausgefallen.</translation>
    </message>
    <message>
        <source>The program was closed during the session.</source>
        <translation>Das Programm wurde während der Sitzung geschlossen.</translation>
    </message>
    <message>
        <source>logistic regression</source>
        <translation>logistische Regression</translation>
    </message>
    <message>
        <source>shrinkage LDA</source>
        <translation>Shrinkage-LDA</translation>
    </message>
    <message>
        <source>The therapist ended the session early.</source>
        <translation>Die Therapeutin oder der Therapeut hat die Sitzung vorzeitig beendet.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::RecordsPage</name>
    <message>
        <source>No database is open.</source>
        <translation>Es ist keine Datenbank geöffnet.</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page to see their records.</source>
        <translation>Wählen Sie auf der Seite „Patienten“ einen Patienten, um seine Aufzeichnungen zu sehen.</translation>
    </message>
    <message>
        <source>Reading the records of %1…</source>
        <translation>Aufzeichnungen von %1 werden gelesen…</translation>
    </message>
    <message>
        <source>No sessions yet for %1</source>
        <translation>Noch keine Sitzungen für %1</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>Correct</source>
        <translation>Richtig</translation>
    </message>
    <message>
        <source>Incorrect</source>
        <translation>Falsch</translation>
    </message>
    <message>
        <source>No trials were recorded in this session.</source>
        <translation>In dieser Sitzung wurden keine Durchgänge aufgezeichnet.</translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation>Übernommen</translation>
    </message>
    <message>
        <source>Not accepted</source>
        <translation>Nicht übernommen</translation>
    </message>
    <message>
        <source>No calibration was run in this session.</source>
        <translation>In dieser Sitzung wurde keine Kalibrierung durchgeführt.</translation>
    </message>
    <message>
        <source>Trials (%1)</source>
        <translation>Durchgänge (%1)</translation>
    </message>
    <message>
        <source>Calibrations (%1)</source>
        <translation>Kalibrierungen (%1)</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Aufzeichnungen</translation>
    </message>
    <message>
        <source>Sessions of %1 · %2</source>
        <extracomment>%1 patient code, %2 patient name</extracomment>
        <translation>Sitzungen von %1 · %2</translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation>Kein Patient gewählt</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Neu laden</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <source>Accuracy</source>
        <translation>Genauigkeit</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>#</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Cue</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Decoded</source>
        <translation>Dekodiert</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Session of %1 (%2): %3; decoder: %4 correct, %5 incorrect, %6 without decision</source>
        <extracomment>%1 start time, %2 mode, %3 &quot;N trials&quot;, %4 correct, %5 incorrect, %6 without decision</extracomment>
        <translation>Sitzung vom %1 (%2): %3; Decoder: %4 richtig, %5 falsch, %6 ohne Entscheidung</translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s)</source>
        <translation>
            <numerusform>%Ln Durchgang</numerusform>
            <numerusform>%Ln Durchgänge</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoder</source>
        <translation>Decoder</translation>
    </message>
    <message>
        <source>Stayed open</source>
        <translation>Blieb offen</translation>
    </message>
    <message>
        <source>Closed by the patient</source>
        <translation>Vom Patienten geschlossen</translation>
    </message>
    <message>
        <source>Closed by the assist</source>
        <translation>Von der Assistenz geschlossen</translation>
    </message>
    <message>
        <source>Moved by the device</source>
        <translation>Vom Gerät bewegt</translation>
    </message>
    <message>
        <source>Stored before version 6 of the records: an assist-as-needed session shows as Active BCI.</source>
        <translation>Vor Version 6 der Akten gespeichert: eine Sitzung mit Hilfe bei Bedarf erscheint als aktive BCI.</translation>
    </message>
    <message>
        <source>Move cues %1, rest cues %2; decoder accuracy %3</source>
        <translation>Bewegungssignale %1, Ruhesignale %2; Decoder-Genauigkeit %3</translation>
    </message>
    <message>
        <source>Fatigue %1 → %2, pain %3 → %4</source>
        <translation>Ermüdung %1 → %2, Schmerz %3 → %4</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>Notizen: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n adverse event(s) (see Clinical)</source>
        <translation>
            <numerusform>%n unerwünschtes Ereignis (siehe Klinisch)</numerusform>
            <numerusform>%n unerwünschte Ereignisse (siehe Klinisch)</numerusform>
        </translation>
    </message>
    <message>
        <source>nothing removed</source>
        <translation>nichts entfernt</translation>
    </message>
    <message>
        <source>on, %1 removed</source>
        <translation>ein, %1 entfernt</translation>
    </message>
    <message>
        <source>Success (balanced)</source>
        <translation>Erfolg (ausgewogen)</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Hand</translation>
    </message>
    <message>
        <source>Movement intent (0–1)</source>
        <translation>Bewegungsabsicht (0–1)</translation>
    </message>
    <message>
        <source>Signal problems</source>
        <translation>Signalprobleme</translation>
    </message>
    <message>
        <source>Blink and muscle cleaning</source>
        <translation>Bereinigung Lidschlag und Muskeln</translation>
    </message>
    <message>
        <source>Cue to decision (ms)</source>
        <translation>Signal bis Entscheidung (ms)</translation>
    </message>
    <message>
        <source>%1 removed, not used by this decoder</source>
        <translation>%1 entfernt, von diesem Decoder nicht verwendet</translation>
    </message>
    <message>
        <source>Interrupted: STOP, a device fault, or the program closed during the session (not recorded which).</source>
        <translation>Unterbrochen: STOPP, ein Gerätefehler oder das Schließen des Programms während der Sitzung (nicht erfasst, was davon).</translation>
    </message>
    <message>
        <source> · </source>
        <extracomment>Between the parts of a session&apos;s documentation (Arabic: its comma; &quot;·&quot; beside the Arabic-Indic zero reads as two dots).</extracomment>
        <translation> · </translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ReportsPage</name>
    <message>
        <source>No database is open.</source>
        <translation>Es ist keine Datenbank geöffnet.</translation>
    </message>
    <message>
        <source>The report has not been read yet.</source>
        <translation>Der Bericht ist noch nicht geladen.</translation>
    </message>
    <message>
        <source>The folder %1 could not be created.</source>
        <translation>Der Ordner %1 konnte nicht angelegt werden.</translation>
    </message>
    <message>
        <source>Saved: %1</source>
        <translation>Gespeichert: %1</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page to see their progress.</source>
        <translation>Wählen Sie auf der Seite „Patienten“ einen Patienten, um seinen Verlauf zu sehen.</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>Verlauf von %1</translation>
    </message>
    <message>
        <source>Reading the progress of %1…</source>
        <translation>Verlauf von %1 wird gelesen…</translation>
    </message>
    <message>
        <source>No sessions yet for %1</source>
        <translation>Noch keine Sitzungen für %1</translation>
    </message>
    <message>
        <source>95 % CI</source>
        <translation>95-%-KI</translation>
    </message>
    <message>
        <source>active BCI: %1 min</source>
        <translation>aktives BCI: %1 min</translation>
    </message>
    <message>
        <source>passive assist: %1 min</source>
        <translation>passive Hilfe: %1 min</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>Minuten</translation>
    </message>
    <message>
        <source>Reports</source>
        <translation>Berichte</translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation>PDF exportieren</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Neu laden</translation>
    </message>
    <message numerus="yes">
        <source>%Ln session(s)</source>
        <translation>
            <numerusform>%Ln Sitzung</numerusform>
            <numerusform>%Ln Sitzungen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s)</source>
        <translation>
            <numerusform>%Ln Durchgang</numerusform>
            <numerusform>%Ln Durchgänge</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: %2, %3, balanced success %4, decoder accuracy %5</source>
        <extracomment>%1 patient code, %2 &quot;N sessions&quot;, %3 &quot;N trials&quot;, %4 balanced success with its interval, %5 the decoder&apos;s accuracy with its interval</extracomment>
        <translation>%1: %2, %3, ausgewogener Erfolg %4, Decoder-Genauigkeit %5</translation>
    </message>
    <message>
        <source>balanced</source>
        <translation>ausgewogen</translation>
    </message>
    <message>
        <source>move cues: closed</source>
        <translation>Bewegungssignale: geschlossen</translation>
    </message>
    <message>
        <source>rest cues: open</source>
        <translation>Ruhesignale: offen</translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation>Erfolg (%)</translation>
    </message>
    <message>
        <source>%1 (of %2)</source>
        <extracomment>legend of the outcome plot, e.g. &quot;FMA-UE (of 66)&quot;</extracomment>
        <translation>%1 (von %2)</translation>
    </message>
    <message>
        <source>% of maximum</source>
        <translation>% des Maximums</translation>
    </message>
    <message>
        <source>assist as needed: %1 min</source>
        <translation>Hilfe bei Bedarf: %1 min</translation>
    </message>
    <message>
        <source>Patient-driven success per session (95 % CI)</source>
        <translation>Vom Patienten gesteuerter Erfolg je Sitzung (95-%-KI)</translation>
    </message>
    <message>
        <source>Outcome measures</source>
        <translation>Outcome-Messungen</translation>
    </message>
    <message>
        <source>Minutes of practice per day</source>
        <translation>Übungsminuten pro Tag</translation>
    </message>
    <message>
        <source>d MMM</source>
        <extracomment>The day ticks of the report plots, as a Qt date format (d day, MMM month name): German writes the day with a point, &quot;17. Dez.&quot;</extracomment>
        <translation>d. MMM</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionSetupPage</name>
    <message>
        <source>Choose the model bundle folder</source>
        <translation>Ordner des Modellpakets wählen</translation>
    </message>
    <message>
        <source>Session setup</source>
        <translation>Sitzung einrichten</translation>
    </message>
    <message>
        <source>Patient %1: %2, born %3, affected hand: %4</source>
        <translation>Patient %1: %2, geboren %3, betroffene Hand: %4</translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation>Kein Patient gewählt</translation>
    </message>
    <message>
        <source>Headset</source>
        <translation>Headset</translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation>Exoskelett</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>Simulierte Hand</translation>
    </message>
    <message>
        <source>Refresh devices</source>
        <translation>Geräte aktualisieren</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Auswählen…</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Therapy trials</source>
        <translation>Therapie-Durchgänge</translation>
    </message>
    <message>
        <source>Calibrate first</source>
        <translation>Zuerst kalibrieren</translation>
    </message>
    <message>
        <source>Trials per class</source>
        <translation>Durchgänge je Klasse</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Plan: %1 runs of %2 min a session; today&apos;s are done (this is run %3).</source>
        <translation>Plan: %1 Durchläufe zu %2 min je Sitzung; die heutigen sind erledigt (dies ist Durchlauf %3).</translation>
    </message>
    <message>
        <source>Plan: run %1 of %2 today, %3 min (%4 trials).</source>
        <translation>Plan: Durchlauf %1 von %2 heute, %3 min (%4 Durchgänge).</translation>
    </message>
    <message>
        <source>Why it cannot be used: %1</source>
        <translation>Warum es nicht verwendbar ist: %1</translation>
    </message>
    <message>
        <source>Folder: %1</source>
        <translation>Ordner: %1</translation>
    </message>
    <message>
        <source>Model details</source>
        <translation>Modelldetails</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>This model cannot be used: choose another one.</source>
        <translation>Dieses Modell ist nicht verwendbar: wählen Sie ein anderes.</translation>
    </message>
    <message>
        <source>No model chosen</source>
        <translation>Kein Modell gewählt</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <source>Fatigue now</source>
        <translation>Ermüdung jetzt</translation>
    </message>
    <message>
        <source>Pain now</source>
        <translation>Schmerz jetzt</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionSummaryPage</name>
    <message>
        <source>Session summary</source>
        <translation>Zusammenfassung der Sitzung</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Aufzeichnungen</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Neue Sitzung</translation>
    </message>
    <message>
        <source>Patient %1 · %2</source>
        <translation>Patient %1 · %2</translation>
    </message>
    <message>
        <source>Session interrupted</source>
        <translation>Sitzung unterbrochen</translation>
    </message>
    <message>
        <source>Session interrupted: %1</source>
        <translation>Sitzung unterbrochen: %1</translation>
    </message>
    <message>
        <source>Session completed</source>
        <translation>Sitzung abgeschlossen</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>No trials were completed.</source>
        <translation>Es wurden keine Durchgänge abgeschlossen.</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message numerus="yes">
        <source>NOT SAVED: %n trial(s) missing from the records</source>
        <translation>
            <numerusform>NICHT GESPEICHERT: %n Durchgang fehlt in den Daten</numerusform>
            <numerusform>NICHT GESPEICHERT: %n Durchgänge fehlen in den Daten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n write(s) failed</source>
        <translation>
            <numerusform>%n Schreibvorgang fehlgeschlagen</numerusform>
            <numerusform>%n Schreibvorgänge fehlgeschlagen</numerusform>
        </translation>
    </message>
    <message>
        <source>Fatigue before / after</source>
        <translation>Ermüdung vor / nach</translation>
    </message>
    <message>
        <source>Pain before / after</source>
        <translation>Schmerz vor / nach</translation>
    </message>
    <message>
        <source>0 = none, 10 = worst imaginable; — = not asked</source>
        <translation>0 = keiner, 10 = schlimmster vorstellbarer; — = nicht gefragt</translation>
    </message>
    <message>
        <source>Notes on this session</source>
        <translation>Notizen zu dieser Sitzung</translation>
    </message>
    <message>
        <source>Save notes</source>
        <translation>Notizen speichern</translation>
    </message>
    <message>
        <source>Adverse event…</source>
        <translation>Unerwünschtes Ereignis…</translation>
    </message>
    <message>
        <source>Adverse event</source>
        <translation>Unerwünschtes Ereignis</translation>
    </message>
    <message>
        <source>Record adverse event</source>
        <translation>Unerwünschtes Ereignis erfassen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Adverse event recorded.</source>
        <translation>Unerwünschtes Ereignis erfasst.</translation>
    </message>
    <message>
        <source>Move cues: the patient closed the hand</source>
        <translation>Bewegungssignale: Patient schloss die Hand</translation>
    </message>
    <message>
        <source>Rest cues: the hand stayed open</source>
        <translation>Ruhesignale: Hand blieb offen</translation>
    </message>
    <message>
        <source>Balanced success (both kinds of cue)</source>
        <translation>Ausgewogener Erfolg (beide Signalarten)</translation>
    </message>
    <message>
        <source>Move cues decoded as move</source>
        <translation>Bewegungssignale als Bewegung erkannt</translation>
    </message>
    <message>
        <source>Rest cues decoded as rest</source>
        <translation>Ruhesignale als Ruhe erkannt</translation>
    </message>
    <message>
        <source>Balanced accuracy of the decoder</source>
        <translation>Ausgewogene Genauigkeit des Decoders</translation>
    </message>
    <message>
        <source>Hand closures by the patient (by the assist or device: %1)</source>
        <translation>Handschlüsse durch den Patienten (durch Assistenz oder Gerät: %1)</translation>
    </message>
    <message>
        <source>No such cue in this session.</source>
        <translation>Kein solches Signal in dieser Sitzung.</translation>
    </message>
    <message>
        <source>%1 of %2 · 95 % CI %3–%4 %</source>
        <translation>%1 von %2 · 95-%-KI %3–%4 %</translation>
    </message>
    <message>
        <source>95 % CI %1–%2 %</source>
        <translation>95-%-KI %1–%2 %</translation>
    </message>
    <message>
        <source>Needs both move and rest cues.</source>
        <translation>Benötigt Bewegungs- und Ruhesignale.</translation>
    </message>
    <message numerus="yes">
        <source>Every trial is saved, but %n other write(s) to the records failed (hand events or the session&apos;s end)</source>
        <translation>
            <numerusform>Alle Durchgänge sind gespeichert, aber %n weiterer Schreibvorgang in die Daten ist fehlgeschlagen (Ereignisse der Hand oder das Sitzungsende)</numerusform>
            <numerusform>Alle Durchgänge sind gespeichert, aber %n weitere Schreibvorgänge in die Daten sind fehlgeschlagen (Ereignisse der Hand oder das Sitzungsende)</numerusform>
        </translation>
    </message>
    <message>
        <source>The session did not start: %1</source>
        <translation>Die Sitzung hat nicht begonnen: %1</translation>
    </message>
    <message>
        <source>%1 µs</source>
        <translation>%1 µs</translation>
    </message>
    <message numerus="yes">
        <source>Not stored yet: tried again every %n second(s).</source>
        <translation>
            <numerusform>Noch nicht gespeichert: wird jede Sekunde erneut versucht.</numerusform>
            <numerusform>Noch nicht gespeichert: wird alle %n Sekunden erneut versucht.</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoding delay per window (median)</source>
        <translation>Dekodierverzögerung je Fenster (Median)</translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation>Gespeichert.</translation>
    </message>
    <message>
        <source>Session ended early</source>
        <translation>Sitzung vorzeitig beendet</translation>
    </message>
    <message>
        <source>Session duration</source>
        <translation>Sitzungsdauer</translation>
    </message>
    <message>
        <source>of it therapy %1</source>
        <translation>davon Therapie %1</translation>
    </message>
    <message>
        <source>no therapy ran</source>
        <translation>keine Therapie gelaufen</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionTypes</name>
    <message>
        <source>Active BCI</source>
        <translation>Aktives BCI</translation>
    </message>
    <message>
        <source>Passive assist</source>
        <translation>Passive Hilfe</translation>
    </message>
    <message>
        <source>Assist as needed</source>
        <translation>Hilfe bei Bedarf</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SettingsPage</name>
    <message>
        <source>Choose the model bundle folder</source>
        <translation>Ordner des Modellpakets wählen</translation>
    </message>
    <message>
        <source>Enter the path of a SQLite file or a PostgreSQL URL.</source>
        <translation>Geben Sie den Pfad einer SQLite-Datei oder eine PostgreSQL-URL ein.</translation>
    </message>
    <message>
        <source>A database URL must start with postgresql:// or postgres://.</source>
        <translation>Eine Datenbank-URL muss mit postgresql:// oder postgres:// beginnen.</translation>
    </message>
    <message>
        <source>The PostgreSQL URL has no valid server name.</source>
        <translation>Die PostgreSQL-URL enthält keinen gültigen Servernamen.</translation>
    </message>
    <message>
        <source>The PostgreSQL URL names no database (…/database at the end).</source>
        <translation>Die PostgreSQL-URL nennt keine Datenbank (…/database am Ende).</translation>
    </message>
    <message>
        <source>Give the full path of the SQLite file (starting with /).</source>
        <translation>Geben Sie den vollständigen Pfad der SQLite-Datei an (beginnend mit /).</translation>
    </message>
    <message>
        <source>Checking…</source>
        <translation>Wird geprüft…</translation>
    </message>
    <message>
        <source>Not saved: only an administrator can change where the records are kept.</source>
        <translation>Nicht gespeichert: Nur eine Administratorin oder ein Administrator kann ändern, wo die Daten liegen.</translation>
    </message>
    <message>
        <source>Not saved: the change could not be recorded in the records (%1).</source>
        <translation>Nicht gespeichert: Die Änderung konnte nicht in den Daten vermerkt werden (%1).</translation>
    </message>
    <message>
        <source>Saved. NeuroHand uses it from the next start.</source>
        <translation>Gespeichert. NeuroHand verwendet die Einstellung ab dem nächsten Start.</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Model bundle</source>
        <translation>Modellpaket</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>Language and folders</source>
        <translation>Sprache und Ordner</translation>
    </message>
    <message>
        <source>Headsets found</source>
        <translation>Gefundene Headsets</translation>
    </message>
    <message>
        <source>Serial ports (exoskeleton)</source>
        <translation>Serielle Schnittstellen (Exoskelett)</translation>
    </message>
    <message>
        <source>No headset found: plug in the EPOC+ dongle or use the simulated headset</source>
        <translation>Kein Headset gefunden: Stecken Sie den EPOC+-Empfänger ein oder verwenden Sie das simulierte Headset</translation>
    </message>
    <message>
        <source>No serial port found: connect the exoskeleton by USB, or use the simulated hand.</source>
        <translation>Keine serielle Schnittstelle gefunden: Schließen Sie das Exoskelett per USB an oder verwenden Sie die simulierte Hand.</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Model bundle in use</source>
        <translation>Verwendetes Modellpaket</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Auswählen…</translation>
    </message>
    <message>
        <source>Database in use</source>
        <translation>Verwendete Datenbank</translation>
    </message>
    <message>
        <source>Database location (SQLite file or PostgreSQL URL)</source>
        <translation>Speicherort der Datenbank (SQLite-Datei oder PostgreSQL-URL)</translation>
    </message>
    <message>
        <source>/home/therapist/neurohand.sqlite or postgresql://user@server/neurohand</source>
        <translation>/home/therapist/neurohand.sqlite oder postgresql://user@server/neurohand</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>A new location takes effect at the next start.</source>
        <translation>Ein neuer Speicherort gilt ab dem nächsten Start.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>Data folder</source>
        <translation>Datenordner</translation>
    </message>
    <message>
        <source>Log file</source>
        <translation>Protokolldatei</translation>
    </message>
    <message>
        <source>Measuring… the therapy screen appears for a few seconds with simulated signals; the hand does not move.</source>
        <translation>Messung läuft … der Therapiebildschirm erscheint einige Sekunden lang mit simulierten Signalen; die Hand bewegt sich nicht.</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>in Ordnung</translation>
    </message>
    <message>
        <source>too slow</source>
        <translation>zu langsam</translation>
    </message>
    <message>
        <source>Signal processing: %1 ms of computing per second of EEG (limit %2 ms): %3</source>
        <translation>Signalverarbeitung: %1 ms Rechenzeit pro Sekunde EEG (Grenze %2 ms): %3</translation>
    </message>
    <message>
        <source>Signal processing: could not be measured.</source>
        <translation>Signalverarbeitung: konnte nicht gemessen werden.</translation>
    </message>
    <message>
        <source>Decision time: %1 ms typically, %2 ms or less for 95 % of decisions (limit %3 ms): %4</source>
        <translation>Entscheidungszeit: meist %1 ms, %2 ms oder weniger bei 95 % der Entscheidungen (Grenze %3 ms): %4</translation>
    </message>
    <message>
        <source>Decision time: could not be measured.</source>
        <translation>Entscheidungszeit: konnte nicht gemessen werden.</translation>
    </message>
    <message>
        <source>Saving a trial: %1 ms typically, %2 ms or less for 95 % of trials (limit %3 ms): %4</source>
        <translation>Speichern eines Durchgangs: meist %1 ms, %2 ms oder weniger bei 95 % der Durchgänge (Grenze %3 ms): %4</translation>
    </message>
    <message>
        <source>Saving a trial: could not be measured.</source>
        <translation>Speichern eines Durchgangs: konnte nicht gemessen werden.</translation>
    </message>
    <message>
        <source>The hand&apos;s reply: %1 ms typically, %2 ms or less for 95 % of commands (limit %3 ms): %4</source>
        <translation>Antwort der Hand: meist %1 ms, %2 ms oder weniger bei 95 % der Befehle (Grenze %3 ms): %4</translation>
    </message>
    <message>
        <source>The hand&apos;s reply: not tested, no hand is connected to this station.</source>
        <translation>Antwort der Hand: nicht geprüft, an dieser Station ist keine Hand angeschlossen.</translation>
    </message>
    <message>
        <source>Therapy screen: %1 % of one processor core, %2 ms per picture (limit %3 %): %4</source>
        <translation>Therapiebildschirm: %1 % eines Prozessorkerns, %2 ms pro Bild (Grenze %3 %): %4</translation>
    </message>
    <message>
        <source>Therapy screen: not measured.</source>
        <translation>Therapiebildschirm: nicht gemessen.</translation>
    </message>
    <message>
        <source>This station meets every limit.</source>
        <translation>Diese Station hält jede Grenze ein.</translation>
    </message>
    <message>
        <source>This station does not meet every limit: therapy may stutter or react late. Close other programs or use a faster station.</source>
        <translation>Diese Station hält nicht jede Grenze ein: Die Therapie kann stocken oder verspätet reagieren. Schließen Sie andere Programme oder verwenden Sie eine schnellere Station.</translation>
    </message>
    <message>
        <source>Self-test</source>
        <translation>Selbsttest</translation>
    </message>
    <message>
        <source>Run the self-test</source>
        <translation>Selbsttest starten</translation>
    </message>
    <message>
        <source>Cue sounds</source>
        <translation>Signaltöne</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Volume of the cue sounds</source>
        <translation>Lautstärke der Signaltöne</translation>
    </message>
    <message>
        <source>Sound off</source>
        <translation>Ton aus</translation>
    </message>
    <message>
        <source>Test sound</source>
        <translation>Ton testen</translation>
    </message>
    <message>
        <source>Also say the cue&apos;s words (when a voice is installed)</source>
        <translation>Auch die Worte des Signals sprechen (wenn eine Stimme installiert ist)</translation>
    </message>
    <message>
        <source>The hand&apos;s safety signal: %1 ms late typically, %2 ms at worst (limit %3 ms; the hand relaxes after 250 ms without it): %4</source>
        <translation>Sicherheitssignal der Hand: typischerweise %1 ms verspätet, höchstens %2 ms (Grenze %3 ms; ohne das Signal entspannt sich die Hand nach 250 ms): %4</translation>
    </message>
    <message>
        <source>The hand&apos;s safety signal: could not be measured.</source>
        <translation>Sicherheitssignal der Hand: konnte nicht gemessen werden.</translation>
    </message>
    <message>
        <source>Checks that this station is fast enough for therapy: signal processing, decision time, saving a trial, the hand&apos;s reply (when one is connected), the hand&apos;s safety signal and the therapy screen, which is shown with simulated signals for a few seconds. The result is kept in the log and the audit log.</source>
        <translation>Prüft, ob diese Station schnell genug für die Therapie ist: Signalverarbeitung, Entscheidungszeit, Speichern eines Durchgangs, die Antwort der Hand (wenn eine angeschlossen ist), das Sicherheitssignal der Hand und der Therapiebildschirm, der einige Sekunden lang mit simulierten Signalen gezeigt wird. Das Ergebnis wird im Protokoll und im Prüfprotokoll festgehalten.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SignalCheckWidget</name>
    <message>
        <source>Too few trials to judge the brain response (%1 rest, %2 move).</source>
        <translation>Zu wenige Durchgänge, um die Hirnantwort zu beurteilen (%1 Ruhe, %2 Bewegung).</translation>
    </message>
    <message>
        <source>The reference sensors (%1) had poor contact: no electrode can be trusted. Fix the reference first, then calibrate again.</source>
        <translation>Die Referenzsensoren (%1) hatten schlechten Kontakt: keiner Elektrode ist zu trauen. Zuerst die Referenz richten, dann neu kalibrieren.</translation>
    </message>
    <message>
        <source>Contact poor on %1: fix the electrodes first, then calibrate again.</source>
        <translation>Schlechter Kontakt an %1: zuerst die Elektroden richten, dann neu kalibrieren.</translation>
    </message>
    <message>
        <source>Clear decrease over the motor area (%1): the brain responds.</source>
        <translation>Deutliche Abnahme über dem motorischen Areal (%1): das Gehirn reagiert.</translation>
    </message>
    <message>
        <source>Clear decrease at %1, away from the motor area: the brain responds, but check that the patient imagines the hand movement.</source>
        <translation>Deutliche Abnahme an %1, abseits des motorischen Areals: das Gehirn reagiert, aber prüfen Sie, ob sich der Patient die Handbewegung vorstellt.</translation>
    </message>
    <message>
        <source>Power rises instead of falling at %1 during move: unusual. Check that the patient imagines the movement without tensing up.</source>
        <translation>Die Leistung steigt an %1 bei Bewegung, statt zu fallen: ungewöhnlich. Prüfen Sie, ob sich der Patient die Bewegung vorstellt, ohne sich anzuspannen.</translation>
    </message>
    <message>
        <source>No consistent change between move and rest: the decoder has little to work with. Check the instructions and the patient&apos;s attention.</source>
        <translation>Keine beständige Änderung zwischen Bewegung und Ruhe: der Decoder hat wenig, womit er arbeiten kann. Prüfen Sie die Anleitung und die Aufmerksamkeit des Patienten.</translation>
    </message>
    <message>
        <source>Brain response (move against rest)</source>
        <translation>Hirnantwort (Bewegung gegenüber Ruhe)</translation>
    </message>
    <message>
        <source>Bars: change in band power from rest to move. A fall (below 0) is what the decoder uses. * = significant, ! = poor contact.</source>
        <translation>Balken: Änderung der Bandleistung von Ruhe zu Bewegung. Eine Abnahme (unter 0) nutzt der Decoder. * = signifikant, ! = schlechter Kontakt.</translation>
    </message>
    <message>
        <source>Mu 8–12 Hz</source>
        <translation>Mu 8–12 Hz</translation>
    </message>
    <message>
        <source>Beta 13–30 Hz</source>
        <translation>Beta 13–30 Hz</translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation>Änderung (%)</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::TherapyScreenProbe</name>
    <message>
        <source>Self-test: the therapy screen with simulated signals</source>
        <translation>Selbsttest: der Therapiebildschirm mit simulierten Signalen</translation>
    </message>
    <message>
        <source>Imagine closing your hand</source>
        <translation>Stellen Sie sich vor, die Hand zu schließen</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Entspannen Sie sich</translation>
    </message>
    <message>
        <source>Decision: %1, p(move) %2</source>
        <translation>Entscheidung: %1, p(Bewegung) %2</translation>
    </message>
    <message>
        <source>move</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>Ruhe</translation>
    </message>
</context>
</TS>
