<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>neurohand::app::DeviceDiscovery</name>
    <message>
        <source>Emotiv EPOC dongle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated EPOC+ (demo)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (USB dongle)</source>
        <extracomment>%1 product name reported by the USB dongle, %2 its serial number</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (USB dongle %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emotiv Cortex service (needs the Emotiv app running on this computer)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::app::HandTest</name>
    <message>
        <source>The hand did not finish the movement within %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No exoskeleton answered on %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton disconnected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton reported a fault (0x%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand closed to %1 % and opened again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand controller restarted during the test (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton refused a command: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton&apos;s servos are unpowered. Check that the hand is open and relaxed and confirm it to power them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The test was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped (STOP): the hand relaxes. Check the patient&apos;s hand; the next test releases the stop after you confirm that the hand is open.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::app::SessionController</name>
    <message>
        <source>Imagine closing your hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cancelled at the electrode check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ended by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting the exoskeleton…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check the electrode contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting the calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapy: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Get ready (%1 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done: movement detected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done: relaxed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No movement detected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement detected during rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ended early</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s motors are off. Check that the patient&apos;s hand is open and relaxed in the exoskeleton, then switch them on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand is open: switch on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand was stopped (STOP). It stays stopped until you check that the patient&apos;s hand is open and relaxed and release it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand stopped because of a fault. Check that the patient&apos;s hand is open and relaxed, then release it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand is open: release</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Switching the hand on…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton is not connected. Check its cable and power.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand reports an earlier stop or fault. It must be released before the session can start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s stop button was pressed. The session is paused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand stopped because of a fault. The session is paused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand controller restarted. The session is paused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand refused a command. The session is paused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton was disconnected. The session is paused; the hand relaxes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exoskeleton is connected again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand was released.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The headset stopped. The session is paused; the hand relaxes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The records could not be saved. The session is paused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Some decisions came too late to move the hand.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The screen froze; the cue is repeated.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session was paused by a fault for too long and has ended.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session could not start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No decision: the signal was not clean enough</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision: %1, movement intent %2 %</source>
        <extracomment>%1 &quot;move&quot; or &quot;rest&quot;, %2 how sure the decoder is of a movement, in percent</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision: rest, the first %1 s after each cue are not used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand refused the release: what stopped it is still there (its stop button still pressed, or its power supply still low). Remove the cause, check the hand, then release it again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another program took over this session&apos;s records. The session has ended.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s controller restarted while the fingers were closed to %1°. They may still be closed: open the patient&apos;s hand fully, check that it is relaxed, then switch the motors on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient&apos;s newest calibration cannot be used: an earlier one decodes. Calibrate again when there is time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the patient&apos;s calibrations can be used: the default model decodes. Calibrate again when there is time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ended at the calibration</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::app::Workstation</name>
    <message>
        <source>%1 on %2 channels, trained %3 on %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the therapist logged out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your account was deactivated by an administrator, so you have been logged out.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The result is not in the audit log: the records are not open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The result is not in the audit log: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo patient (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated patient of the demo and training mode.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::AboutDialog</name>
    <message>
        <source>&lt;h2&gt;NeuroHand %1&lt;/h2&gt;&lt;p&gt;Brain-computer interface for stroke hand rehabilitation: decodes the intention to close the hand from EEG and drives a hand exoskeleton.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Not a certified medical device.&lt;/b&gt; Use under the supervision of a therapist.&lt;/p&gt;&lt;h3&gt;Licence&lt;/h3&gt;&lt;p&gt;NeuroHand is free software: GNU General Public License, version 3 or any later version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;&lt;p&gt;It uses Qt (LGPL-3.0), QCustomPlot by Emanuel Eichhammer (GPL-3.0), OpenCV (Apache-2.0), Eigen (MPL-2.0), BioSig (GPL-3.0), SQLite (public domain) and libsodium (ISC).&lt;/p&gt;&lt;h3&gt;Data sets&lt;/h3&gt;&lt;p&gt;Default model trained on the PhysioNet EEG Motor Movement/Imagery Dataset (ODC-By 1.0): G. Schalk, D. J. McFarland, T. Hinterberger, N. Birbaumer, J. R. Wolpaw, &amp;ldquo;BCI2000: A General-Purpose Brain-Computer Interface (BCI) System&amp;rdquo;, IEEE Trans. Biomed. Eng. 51(6):1034&amp;ndash;1043, 2004; and A. L. Goldberger et al., &amp;ldquo;PhysioBank, PhysioToolkit, and PhysioNet&amp;rdquo;, Circulation 101(23):e215&amp;ndash;e220, 2000.&lt;/p&gt;&lt;p&gt;Method and WAY-EEG-GAL support: M. D. Luciw, E. Jarocka, B. B. Edin, &amp;ldquo;Multi-channel EEG recordings during 3,936 grasp and lift trials with varying weight and friction&amp;rdquo;, Scientific Data 1:140047, 2014; F. M. Omar et al., &amp;ldquo;A Real-Time BCI for Stroke Hand Rehabilitation Using Latent EEG Features from Healthy Subjects&amp;rdquo;.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About NeuroHand</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::AdverseEventForm</name>
    <message>
        <source>Describe what happened (required for &quot;Other&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The time of the event is in the future.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What happened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action taken</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. redness under the index finger strap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. strap padded, session continued</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::BandPowerWidget</name>
    <message>
        <source>Mu 8–12 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Beta 13–30 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Power (µV²)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::CalibrationPage</name>
    <message>
        <source>%1 % [%2, %3]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration for this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This takes a few seconds. The patient can relax.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated for this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default model, same trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accuracy, cross-validated, with its 95 % confidence interval.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Roll back to previous calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reject</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s) of each: rest and imagine closing the hand.</source>
        <translation>
            <numerusform>%Ln trial of each: rest and imagine closing the hand.</numerusform>
            <numerusform>%Ln trials of each: rest and imagine closing the hand.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration is clearly better than the default model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The default model is clearly better on these trials.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The difference is within the uncertainty of so few trials.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cleaning the signal and fitting the decoder to this patient…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: nothing to remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Details</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Decoder: the best of %Ln compared on these trials</source>
        <translation>
            <numerusform>Decoder: the best of %Ln compared on these trials</numerusform>
            <numerusform>Decoder: the best of %Ln compared on these trials</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoder: fitted to this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip: therapy with the current model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tap again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask the patient to look at the screen and follow each cue without moving. Afterwards the decoders are fitted to this patient&apos;s EEG and compared with the current model; you choose which one the therapy uses.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration cancelled: its recording was discarded and nothing of it is used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: fitted, not used by the chosen decoder</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ClinicalFormat</name>
    <message>
        <source>Fugl-Meyer UE (FMA-UE)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action Research Arm Test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Box and Block Test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FMA-UE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ARAT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BBT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A. Shoulder, elbow, forearm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D. Coordination and speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected hand (blocks in 60 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unaffected hand (blocks in 60 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 blocks/min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <extracomment>An outcome score out of its maximum, e.g. &quot;48 / 66&quot;.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin redness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin abrasion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discomfort</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headache</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dizziness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Muscle spasm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device malfunction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mild</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moderate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severe</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ClinicalPage</name>
    <message>
        <source>Clinical record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outcome measures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adverse events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assessed on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Starts on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions per week</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs per session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minutes per run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions in the course</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What happened / action taken</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record adverse event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (0–%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Total: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 is outside 0–%3; nothing was stored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No therapy plan yet. Enter the prescribed dose on the right.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan from %1: %2 sessions per week, %3 runs of %4 min each, %5 sessions in the course.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand closures driven by the patient: %1; by the assist or the device: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delivered: sessions %1, runs %2, practice %3 min.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Due by today under the plan: sessions %1, runs %2, %3 min.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::EegTraceWidget</name>
    <message>
        <source>seconds</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ElectrodeCheckPage</name>
    <message>
        <source>Electrode check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Good contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fair contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bad contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thick ring: used by the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dashed ring: not used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reason (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a reason to start anyway.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confirm and start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start anyway…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: bad contact — add saline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no contact — press the electrode onto the scalp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All model electrodes have contact. You can continue.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 model electrodes need attention:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (reference): bad contact — add saline behind the ear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (reference): no contact — press it onto the skin behind the ear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): not reported by this headset. Check that both touch the skin behind the ears.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): poor contact. Fix the reference first: no electrode can read well without it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): fair contact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): good contact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only the reference needs attention:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start with poor contact on %1? The reason is stored with the session.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::FirstRunPage</name>
    <message>
        <source>Set up this station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the headset and the exoskeleton this station uses. You can change them later for each session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Welcome, %1. Choose the headset and the exoskeleton this station uses. You can change them later for each session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test the hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not tested yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand closes and opens slowly once…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand moved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand did not move.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before the test, place the exoskeleton on a table or on a relaxed hand. The movement is slow and ends by itself.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s motors are off. Check that the hand (or the patient&apos;s hand in it) is open and relaxed before they are switched on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand is open: switch on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The motors are off: the hand moves once they are switched on.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::LiveSessionPage</name>
    <message>
        <source>Live traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smaller traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Larger traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 µV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOPPED</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not this time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Success: none yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trials yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mixed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band power</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move %1/%2 · rest %3/%4</source>
        <extracomment>%1 of %2 move cues succeeded (the hand closed), %3 of %4 rest cues (it stayed open)</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tap again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last known position</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::LoginPage</name>
    <message>
        <source>This account is deactivated. Ask an administrator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrong username or password. After too many failed attempts the account is locked until %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The account is locked after too many failed logins until %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrong username or password.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This username exists already.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The username may hold only letters, digits, &apos;.&apos;, &apos;-&apos; and &apos;_&apos; (at most 64).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the name to show (at most 200 characters).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password must differ from the username.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password must have %1 to %2 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The records database cannot be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening the records…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter your username and password.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checking the password…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a username and the name to show.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password must have at least %1 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Creating the administrator account…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NeuroHand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log in to start working</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create the administrator account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Username</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Try again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is the first start of NeuroHand on this station. The administrator manages the therapists&apos; accounts. Choose a password of at least %1 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name to show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeat the password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. admin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. Dr. Jane Doe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create and log in</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::MainWindow</name>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Records</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient, or create one, to start working.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Electrode check, calibration and therapy for the chosen patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every session and trial stored for the chosen patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The course of the therapy over time, as plots and PDF.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NeuroHand — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NeuroHand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist&apos;s guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The therapist&apos;s guide was not found (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DEMO: simulated headset and hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outcome measures, the therapy plan and adverse events of the chosen patient.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::PatientView</name>
    <message>
        <source>STOPPED</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NeuroHand: patient view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist (hold)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to return to the therapy screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand has stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session is over. Thank you!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please wait: your therapist is getting the session ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imagine closing your hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Short break: please wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done! Please wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done — the hand closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done — you stayed relaxed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Good effort — let&apos;s try the next one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Let&apos;s try the next one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::PatientsPage</name>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Born</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading the patients…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patients could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patients yet. Create the first one with &quot;New patient&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search by code or name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit patient %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Birth year</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudonymous, e.g. P-0042</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. 1956</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ProbabilityTraceWidget</name>
    <message>
        <source>p(move)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::RecordFormat</name>
    <message>
        <source>Active BCI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passive assist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>artifact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flat channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>poor contact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dropped packets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>headset stalled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>low confidence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <extracomment>A percentage; %1 is the number.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % (95 % CI %2–%3 %)</source>
        <extracomment>Rate with its 95 % confidence interval, e.g. &quot;72 % (95 % CI 61–81 %)&quot;.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file could not be written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Invalid input: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Riemannian minimum distance to mean (MDM)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Riemannian tangent space + %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSP + %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assist as needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the station&apos;s model, re-fitted to this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the station&apos;s model, re-fitted without the eye-blink and muscle cleaning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>filter-bank CSP + %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>filter-bank Riemannian tangent space + %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ended early</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP was pressed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A device, the decoder or the records failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The program was closed during the session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>logistic regression</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shrinkage LDA</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The therapist ended the session early.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::RecordsPage</name>
    <message>
        <source>No database is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page to see their records.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the records of %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sessions yet for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s)</source>
        <translation>
            <numerusform>%Ln trial</numerusform>
            <numerusform>%Ln trials</numerusform>
        </translation>
    </message>
    <message>
        <source>Correct</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Incorrect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trials were recorded in this session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration was run in this session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrations (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Records</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions of %1 · %2</source>
        <extracomment>%1 patient code, %2 patient name</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reload</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accuracy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decoded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decoder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stayed open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed by the patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed by the assist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moved by the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stored before version 6 of the records: an assist-as-needed session shows as Active BCI.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move cues %1, rest cues %2; decoder accuracy %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fatigue %1 → %2, pain %3 → %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n adverse event(s) (see Clinical)</source>
        <translation>
            <numerusform>%n adverse event (see Clinical)</numerusform>
            <numerusform>%n adverse events (see Clinical)</numerusform>
        </translation>
    </message>
    <message>
        <source>nothing removed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on, %1 removed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Success (balanced)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement intent (0–1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signal problems</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blink and muscle cleaning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session of %1 (%2): %3; decoder: %4 correct, %5 incorrect, %6 without decision</source>
        <extracomment>%1 start time, %2 mode, %3 &quot;N trials&quot;, %4 correct, %5 incorrect, %6 without decision</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cue to decision (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 removed, not used by this decoder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted: STOP, a device fault, or the program closed during the session (not recorded which).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · </source>
        <extracomment>Between the parts of a session&apos;s documentation (Arabic: its comma; &quot;·&quot; beside the Arabic-Indic zero reads as two dots).</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ReportsPage</name>
    <message>
        <source>No database is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report has not been read yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The folder %1 could not be created.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page to see their progress.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the progress of %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%Ln session(s)</source>
        <translation>
            <numerusform>%Ln session</numerusform>
            <numerusform>%Ln sessions</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s)</source>
        <translation>
            <numerusform>%Ln trial</numerusform>
            <numerusform>%Ln trials</numerusform>
        </translation>
    </message>
    <message>
        <source>No sessions yet for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % CI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>active BCI: %1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>passive assist: %1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minutes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reload</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2, %3, balanced success %4, decoder accuracy %5</source>
        <extracomment>%1 patient code, %2 &quot;N sessions&quot;, %3 &quot;N trials&quot;, %4 balanced success with its interval, %5 the decoder&apos;s accuracy with its interval</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>balanced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move cues: closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rest cues: open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (of %2)</source>
        <extracomment>legend of the outcome plot, e.g. &quot;FMA-UE (of 66)&quot;</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>% of maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assist as needed: %1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient-driven success per session (95 % CI)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outcome measures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minutes of practice per day</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>d MMM</source>
        <extracomment>The day ticks of the report plots, as a Qt date format (d day, MMM month name): German writes the day with a point, &quot;17. Dez.&quot;</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionSetupPage</name>
    <message>
        <source>Choose the model bundle folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1: %2, born %3, affected hand: %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapy trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials per class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan: %1 runs of %2 min a session; today&apos;s are done (this is run %3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan: run %1 of %2 today, %3 min (%4 trials).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why it cannot be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This model cannot be used: choose another one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fatigue now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain now</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionSummaryPage</name>
    <message>
        <source>Session summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Records</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1 · %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session interrupted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trials were completed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>NOT SAVED: %n trial(s) missing from the records</source>
        <translation>
            <numerusform>NOT SAVED: %n trial missing from the records</numerusform>
            <numerusform>NOT SAVED: %n trials missing from the records</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n write(s) failed</source>
        <translation>
            <numerusform>%n write failed</numerusform>
            <numerusform>%n writes failed</numerusform>
        </translation>
    </message>
    <message>
        <source>Fatigue before / after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain before / after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0 = none, 10 = worst imaginable; — = not asked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes on this session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adverse event…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adverse event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record adverse event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adverse event recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move cues: the patient closed the hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest cues: the hand stayed open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Balanced success (both kinds of cue)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move cues decoded as move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest cues decoded as rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Balanced accuracy of the decoder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand closures by the patient (by the assist or device: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No such cue in this session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 · 95 % CI %3–%4 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % CI %1–%2 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Needs both move and rest cues.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Every trial is saved, but %n other write(s) to the records failed (hand events or the session&apos;s end)</source>
        <translation>
            <numerusform>Every trial is saved, but %n other write to the records failed (hand events or the session&apos;s end)</numerusform>
            <numerusform>Every trial is saved, but %n other writes to the records failed (hand events or the session&apos;s end)</numerusform>
        </translation>
    </message>
    <message>
        <source>The session did not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 µs</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Not stored yet: tried again every %n second(s).</source>
        <translation>
            <numerusform>Not stored yet: tried again every second.</numerusform>
            <numerusform>Not stored yet: tried again every %n seconds.</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoding delay per window (median)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session ended early</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>of it therapy %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no therapy ran</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionTypes</name>
    <message>
        <source>Active BCI</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passive assist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assist as needed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SettingsPage</name>
    <message>
        <source>Choose the model bundle folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the path of a SQLite file or a PostgreSQL URL.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A database URL must start with postgresql:// or postgres://.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The PostgreSQL URL has no valid server name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The PostgreSQL URL names no database (…/database at the end).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the full path of the SQLite file (starting with /).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checking…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: only an administrator can change where the records are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: the change could not be recorded in the records (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved. NeuroHand uses it from the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model bundle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language and folders</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Headsets found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial ports (exoskeleton)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No headset found: plug in the EPOC+ dongle or use the simulated headset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No serial port found: connect the exoskeleton by USB, or use the simulated hand.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model bundle in use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database in use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database location (SQLite file or PostgreSQL URL)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>/home/therapist/neurohand.sqlite or postgresql://user@server/neurohand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new location takes effect at the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measuring… the therapy screen appears for a few seconds with simulated signals; the hand does not move.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>too slow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signal processing: %1 ms of computing per second of EEG (limit %2 ms): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signal processing: could not be measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision time: %1 ms typically, %2 ms or less for 95 % of decisions (limit %3 ms): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision time: could not be measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saving a trial: %1 ms typically, %2 ms or less for 95 % of trials (limit %3 ms): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saving a trial: could not be measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s reply: %1 ms typically, %2 ms or less for 95 % of commands (limit %3 ms): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s reply: not tested, no hand is connected to this station.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapy screen: %1 % of one processor core, %2 ms per picture (limit %3 %): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapy screen: not measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This station meets every limit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This station does not meet every limit: therapy may stutter or react late. Close other programs or use a faster station.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Self-test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the self-test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cue sounds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Volume of the cue sounds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sound off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test sound</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also say the cue&apos;s words (when a voice is installed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s safety signal: %1 ms late typically, %2 ms at worst (limit %3 ms; the hand relaxes after 250 ms without it): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hand&apos;s safety signal: could not be measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checks that this station is fast enough for therapy: signal processing, decision time, saving a trial, the hand&apos;s reply (when one is connected), the hand&apos;s safety signal and the therapy screen, which is shown with simulated signals for a few seconds. The result is kept in the log and the audit log.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SignalCheckWidget</name>
    <message>
        <source>Too few trials to judge the brain response (%1 rest, %2 move).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The reference sensors (%1) had poor contact: no electrode can be trusted. Fix the reference first, then calibrate again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contact poor on %1: fix the electrodes first, then calibrate again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear decrease over the motor area (%1): the brain responds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear decrease at %1, away from the motor area: the brain responds, but check that the patient imagines the hand movement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Power rises instead of falling at %1 during move: unusual. Check that the patient imagines the movement without tensing up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No consistent change between move and rest: the decoder has little to work with. Check the instructions and the patient&apos;s attention.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brain response (move against rest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bars: change in band power from rest to move. A fall (below 0) is what the decoder uses. * = significant, ! = poor contact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mu 8–12 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Beta 13–30 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>neurohand::ui::TherapyScreenProbe</name>
    <message>
        <source>Self-test: the therapy screen with simulated signals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imagine closing your hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision: %1, p(move) %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rest</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
