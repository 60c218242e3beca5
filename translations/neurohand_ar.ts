<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ar" sourcelanguage="en">
<context>
    <name>neurohand::app::DeviceDiscovery</name>
    <message>
        <source>Emotiv EPOC dongle</source>
        <translation>مستقبِل Emotiv EPOC</translation>
    </message>
    <message>
        <source>Simulated EPOC+ (demo)</source>
        <translation>جهاز ‪EPOC+‬ مُحاكى (عرض تجريبي)</translation>
    </message>
    <message>
        <source>%1 (USB dongle)</source>
        <extracomment>%1 product name reported by the USB dongle, %2 its serial number</extracomment>
        <translation>‏%1 (مستقبِل USB)</translation>
    </message>
    <message>
        <source>%1 (USB dongle %2)</source>
        <translation>‏%1 (مستقبِل USB %2)</translation>
    </message>
    <message>
        <source>Emotiv Cortex service (needs the Emotiv app running on this computer)</source>
        <translation>خدمة Emotiv Cortex (تتطلب تشغيل تطبيق Emotiv على هذا الحاسوب)</translation>
    </message>
</context>
<context>
    <name>neurohand::app::HandTest</name>
    <message>
        <source>The hand did not finish the movement within %1 s.</source>
        <translation>لم تُكمل اليد الحركة خلال %1 ث.</translation>
    </message>
    <message>
        <source>No exoskeleton answered on %1: %2</source>
        <translation>لم يستجب أي هيكل خارجي على %1: %2</translation>
    </message>
    <message>
        <source>The exoskeleton disconnected: %1</source>
        <translation>انقطع اتصال الهيكل الخارجي: %1</translation>
    </message>
    <message>
        <source>The exoskeleton reported a fault (0x%1).</source>
        <translation>أبلغ الهيكل الخارجي عن عطل (0x%1).</translation>
    </message>
    <message>
        <source>The hand closed to %1 % and opened again.</source>
        <translation>انغلقت اليد حتى %1 % ثم انفتحت مجددًا.</translation>
    </message>
    <message>
        <source>The hand controller restarted during the test (%1).</source>
        <translation>أُعيد تشغيل وحدة التحكم في اليد أثناء الاختبار (%1).</translation>
    </message>
    <message>
        <source>The exoskeleton refused a command: %1</source>
        <translation>رفض الهيكل الخارجي أمرًا: %1</translation>
    </message>
    <message>
        <source>The exoskeleton&apos;s servos are unpowered. Check that the hand is open and relaxed and confirm it to power them.</source>
        <translation>محركات الهيكل الخارجي غير مشغّلة. تحقّق من أن اليد مفتوحة ومسترخية ثم أكّد ذلك لتشغيلها.</translation>
    </message>
    <message>
        <source>The test was cancelled.</source>
        <translation>أُلغي الاختبار.</translation>
    </message>
    <message>
        <source>Stopped (STOP): the hand relaxes. Check the patient&apos;s hand; the next test releases the stop after you confirm that the hand is open.</source>
        <translation>توقف (توقف طارئ): تسترخي اليد. افحص يد المريض؛ يُلغي الاختبار التالي التوقف بعد أن تؤكد أن اليد مفتوحة.</translation>
    </message>
</context>
<context>
    <name>neurohand::app::SessionController</name>
    <message>
        <source>Imagine closing your hand</source>
        <translation>تخيّل أنك تُغلق يدك</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>استرخِ</translation>
    </message>
    <message>
        <source>cancelled at the electrode check</source>
        <translation>أُلغيت عند فحص الأقطاب</translation>
    </message>
    <message>
        <source>ended by the therapist</source>
        <translation>أنهاها المعالج</translation>
    </message>
    <message>
        <source>Connecting the exoskeleton…</source>
        <translation>جارٍ توصيل الهيكل الخارجي…</translation>
    </message>
    <message>
        <source>Check the electrode contact</source>
        <translation>افحص تلامس الأقطاب</translation>
    </message>
    <message>
        <source>move</source>
        <translation>حركة</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>راحة</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>المعايرة</translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation>استعد</translation>
    </message>
    <message>
        <source>Fitting the calibration…</source>
        <translation>جارٍ حساب المعايرة…</translation>
    </message>
    <message>
        <source>Therapy: %1</source>
        <translation>العلاج: %1</translation>
    </message>
    <message>
        <source>Get ready (%1 s)</source>
        <translation>استعد (%1 ث)</translation>
    </message>
    <message>
        <source>Well done: movement detected</source>
        <translation>أحسنت: رُصدت الحركة</translation>
    </message>
    <message>
        <source>Well done: relaxed</source>
        <translation>أحسنت: استرخاء ناجح</translation>
    </message>
    <message>
        <source>No movement detected</source>
        <translation>لم تُرصد أي حركة</translation>
    </message>
    <message>
        <source>Movement detected during rest</source>
        <translation>رُصدت حركة أثناء الراحة</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>متوقف مؤقتًا</translation>
    </message>
    <message>
        <source>ended early</source>
        <translation>انتهت مبكرًا</translation>
    </message>
    <message>
        <source>The hand&apos;s motors are off. Check that the patient&apos;s hand is open and relaxed in the exoskeleton, then switch them on.</source>
        <translation>محركات اليد متوقفة. تحقّق من أن يد المريض مفتوحة ومسترخية داخل الهيكل الخارجي، ثم شغّلها.</translation>
    </message>
    <message>
        <source>Hand is open: switch on</source>
        <translation>اليد مفتوحة: تشغيل</translation>
    </message>
    <message>
        <source>The hand was stopped (STOP). It stays stopped until you check that the patient&apos;s hand is open and relaxed and release it.</source>
        <translation>أُوقفت اليد (زر توقف). تبقى متوقفة حتى تتحقق من أن يد المريض مفتوحة ومسترخية وتحرّرها.</translation>
    </message>
    <message>
        <source>The hand stopped because of a fault. Check that the patient&apos;s hand is open and relaxed, then release it.</source>
        <translation>توقفت اليد بسبب عطل. تحقّق من أن يد المريض مفتوحة ومسترخية، ثم حرّرها.</translation>
    </message>
    <message>
        <source>Hand is open: release</source>
        <translation>اليد مفتوحة: تحرير</translation>
    </message>
    <message>
        <source>Switching the hand on…</source>
        <translation>جارٍ تشغيل اليد…</translation>
    </message>
    <message>
        <source>The exoskeleton is not connected. Check its cable and power.</source>
        <translation>الهيكل الخارجي غير متصل. افحص الكابل والتغذية الكهربائية.</translation>
    </message>
    <message>
        <source>The hand reports an earlier stop or fault. It must be released before the session can start.</source>
        <translation>تُبلغ اليد عن توقف أو عطل سابق. يجب تحريرها قبل أن تبدأ الجلسة.</translation>
    </message>
    <message>
        <source>The hand&apos;s stop button was pressed. The session is paused.</source>
        <translation>ضُغط زر التوقف في اليد. الجلسة متوقفة مؤقتًا.</translation>
    </message>
    <message>
        <source>The hand stopped because of a fault. The session is paused.</source>
        <translation>توقفت اليد بسبب عطل. الجلسة متوقفة مؤقتًا.</translation>
    </message>
    <message>
        <source>The hand controller restarted. The session is paused.</source>
        <translation>أُعيد تشغيل وحدة التحكم في اليد. الجلسة متوقفة مؤقتًا.</translation>
    </message>
    <message>
        <source>The hand refused a command. The session is paused.</source>
        <translation>رفضت اليد أمرًا. الجلسة متوقفة مؤقتًا.</translation>
    </message>
    <message>
        <source>The exoskeleton was disconnected. The session is paused; the hand relaxes.</source>
        <translation>انقطع اتصال الهيكل الخارجي. الجلسة متوقفة مؤقتًا، واليد تسترخي.</translation>
    </message>
    <message>
        <source>The exoskeleton is connected again.</source>
        <translation>عاد اتصال الهيكل الخارجي.</translation>
    </message>
    <message>
        <source>The hand was released.</source>
        <translation>حُرّرت اليد.</translation>
    </message>
    <message>
        <source>The headset stopped. The session is paused; the hand relaxes.</source>
        <translation>توقف جهاز EEG. الجلسة متوقفة مؤقتًا، واليد تسترخي.</translation>
    </message>
    <message>
        <source>The records could not be saved. The session is paused.</source>
        <translation>تعذّر حفظ السجلات. الجلسة متوقفة مؤقتًا.</translation>
    </message>
    <message>
        <source>Some decisions came too late to move the hand.</source>
        <translation>وصلت بعض القرارات متأخرة جدًا لتحريك اليد.</translation>
    </message>
    <message>
        <source>The screen froze; the cue is repeated.</source>
        <translation>تجمّدت الشاشة؛ تُعاد التعليمة.</translation>
    </message>
    <message>
        <source>The session was paused by a fault for too long and has ended.</source>
        <translation>توقفت الجلسة مؤقتًا بسبب عطل لمدة طويلة جدًا وانتهت.</translation>
    </message>
    <message>
        <source>The session could not start.</source>
        <translation>تعذّر بدء الجلسة.</translation>
    </message>
    <message>
        <source>No decision: the signal was not clean enough</source>
        <translation>لا قرار: لم تكن الإشارة نقية بما يكفي</translation>
    </message>
    <message>
        <source>Decision: %1, movement intent %2 %</source>
        <extracomment>%1 &quot;move&quot; or &quot;rest&quot;, %2 how sure the decoder is of a movement, in percent</extracomment>
        <translation>القرار: %1، نيّة الحركة %2 %</translation>
    </message>
    <message>
        <source>Decision: rest, the first %1 s after each cue are not used</source>
        <translation>القرار: راحة، لا تُستخدم أول %1 ث بعد كل تعليمة</translation>
    </message>
    <message>
        <source>The hand refused the release: what stopped it is still there (its stop button still pressed, or its power supply still low). Remove the cause, check the hand, then release it again.</source>
        <translation>رفضت اليد التحرير: ما أوقفها لا يزال قائماً (زر الإيقاف لا يزال مضغوطاً، أو مصدر الطاقة لا يزال منخفضاً). أزل السبب، وافحص اليد، ثم حرّرها مرة أخرى.</translation>
    </message>
    <message>
        <source>Another program took over this session&apos;s records. The session has ended.</source>
        <translation>تولّى برنامج آخر سجلات هذه الجلسة. انتهت الجلسة.</translation>
    </message>
    <message>
        <source>The hand&apos;s controller restarted while the fingers were closed to %1°. They may still be closed: open the patient&apos;s hand fully, check that it is relaxed, then switch the motors on.</source>
        <translation>أُعيد تشغيل وحدة التحكم في اليد بينما كانت الأصابع مغلقة حتى %1°. قد تكون ما زالت مغلقة: افتح يد المريض بالكامل، وتحقق من أنها مسترخية، ثم شغّل المحركات.</translation>
    </message>
    <message>
        <source>The patient&apos;s newest calibration cannot be used: an earlier one decodes. Calibrate again when there is time.</source>
        <translation>لا يمكن استخدام أحدث معايرة للمريض: تُستخدم معايرة سابقة لفك الترميز. أعد المعايرة عندما يتوفر الوقت.</translation>
    </message>
    <message>
        <source>None of the patient&apos;s calibrations can be used: the default model decodes. Calibrate again when there is time.</source>
        <translation>لا يمكن استخدام أيٍّ من معايرات المريض: يُستخدم النموذج الافتراضي لفك الترميز. أعد المعايرة عندما يتوفر الوقت.</translation>
    </message>
    <message>
        <source>STOP pressed</source>
        <translation>ضُغط زر التوقف</translation>
    </message>
    <message>
        <source>ended at the calibration</source>
        <translation>أُنهيت عند المعايرة</translation>
    </message>
</context>
<context>
    <name>neurohand::app::Workstation</name>
    <message>
        <source>%1 on %2 channels, trained %3 on %4</source>
        <translation>‏%1، عدد القنوات %2، دُرِّب في %3 على %4</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page first.</source>
        <translation>اختر مريضًا في صفحة «المرضى» أولًا.</translation>
    </message>
    <message>
        <source>the therapist logged out</source>
        <translation>سجّل المعالج خروجه</translation>
    </message>
    <message>
        <source>Your account was deactivated by an administrator, so you have been logged out.</source>
        <translation>عُطّل حسابك من قِبل مسؤول، لذا سُجّل خروجك.</translation>
    </message>
    <message>
        <source>The result is not in the audit log: the records are not open.</source>
        <translation>النتيجة ليست في سجل التدقيق: السجلات غير مفتوحة.</translation>
    </message>
    <message>
        <source>The result is not in the audit log: %1</source>
        <translation>النتيجة ليست في سجل التدقيق: %1</translation>
    </message>
    <message>
        <source>Demo therapist</source>
        <translation>معالج العرض التجريبي</translation>
    </message>
    <message>
        <source>Demo patient (simulated)</source>
        <translation>مريض العرض التجريبي (مُحاكى)</translation>
    </message>
    <message>
        <source>Simulated patient of the demo and training mode.</source>
        <translation>مريض مُحاكى لوضع العرض التجريبي والتدريب.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::AboutDialog</name>
    <message>
        <source>&lt;h2&gt;NeuroHand %1&lt;/h2&gt;&lt;p&gt;Brain-computer interface for stroke hand rehabilitation: decodes the intention to close the hand from EEG and drives a hand exoskeleton.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Not a certified medical device.&lt;/b&gt; Use under the supervision of a therapist.&lt;/p&gt;&lt;h3&gt;Licence&lt;/h3&gt;&lt;p&gt;NeuroHand is free software: GNU General Public License, version 3 or any later version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.&lt;/p&gt;&lt;p&gt;It uses Qt (LGPL-3.0), QCustomPlot by Emanuel Eichhammer (GPL-3.0), OpenCV (Apache-2.0), Eigen (MPL-2.0), BioSig (GPL-3.0), SQLite (public domain) and libsodium (ISC).&lt;/p&gt;&lt;h3&gt;Data sets&lt;/h3&gt;&lt;p&gt;Default model trained on the PhysioNet EEG Motor Movement/Imagery Dataset (ODC-By 1.0): G. Schalk, D. J. McFarland, T. Hinterberger, N. Birbaumer, J. R. Wolpaw, &amp;ldquo;BCI2000: A General-Purpose Brain-Computer Interface (BCI) System&amp;rdquo;, IEEE Trans. Biomed. Eng. 51(6):1034&amp;ndash;1043, 2004; and A. L. Goldberger et al., &amp;ldquo;PhysioBank, PhysioToolkit, and PhysioNet&amp;rdquo;, Circulation 101(23):e215&amp;ndash;e220, 2000.&lt;/p&gt;&lt;p&gt;Method and WAY-EEG-GAL support: M. D. Luciw, E. Jarocka, B. B. Edin, &amp;ldquo;Multi-channel EEG recordings during 3,936 grasp and lift trials with varying weight and friction&amp;rdquo;, Scientific Data 1:140047, 2014; F. M. Omar et al., &amp;ldquo;A Real-Time BCI for Stroke Hand Rehabilitation Using Latent EEG Features from Healthy Subjects&amp;rdquo;.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;NeuroHand %1&lt;/h2&gt;&lt;p&gt;واجهة الدماغ والحاسوب (BCI) لإعادة تأهيل اليد بعد السكتة الدماغية: تفك ترميز نية إغلاق اليد من تخطيط كهربية الدماغ (EEG) وتحرّك هيكلًا خارجيًا لليد.&lt;/p&gt;&lt;p&gt;&lt;b&gt;ليس جهازًا طبيًا معتمدًا.&lt;/b&gt; يُستخدم تحت إشراف معالج.&lt;/p&gt;&lt;h3&gt;الترخيص&lt;/h3&gt;&lt;p dir=&quot;rtl&quot;&gt;NeuroHand برنامج حر بموجب رخصة جنو العمومية العامة، الإصدار ٣ أو أي إصدار لاحق:&lt;/p&gt;&lt;p dir=&quot;ltr&quot;&gt;GNU General Public License, version 3 or any later version (GPL-3.0-or-later)&lt;/p&gt;&lt;p&gt;يأتي دون أي ضمان على الإطلاق. ويستخدم المكتبات التالية بتراخيصها:&lt;/p&gt;&lt;p dir=&quot;ltr&quot;&gt;Qt (LGPL-3.0), QCustomPlot by Emanuel Eichhammer (GPL-3.0), OpenCV (Apache-2.0), Eigen (MPL-2.0), BioSig (GPL-3.0), SQLite (public domain), libsodium (ISC).&lt;/p&gt;&lt;h3&gt;مجموعات البيانات&lt;/h3&gt;&lt;p&gt;النموذج الافتراضي مدرَّب على مجموعة البيانات التالية (ODC-By 1.0):&lt;/p&gt;&lt;p dir=&quot;ltr&quot;&gt;PhysioNet EEG Motor Movement/Imagery Dataset: G. Schalk, D. J. McFarland, T. Hinterberger, N. Birbaumer, J. R. Wolpaw, &amp;ldquo;BCI2000: A General-Purpose Brain-Computer Interface (BCI) System&amp;rdquo;, IEEE Trans. Biomed. Eng. 51(6):1034&amp;ndash;1043, 2004; and A. L. Goldberger et al., &amp;ldquo;PhysioBank, PhysioToolkit, and PhysioNet&amp;rdquo;, Circulation 101(23):e215&amp;ndash;e220, 2000.&lt;/p&gt;&lt;p&gt;المنهجية ودعم WAY-EEG-GAL:&lt;/p&gt;&lt;p dir=&quot;ltr&quot;&gt;M. D. Luciw, E. Jarocka, B. B. Edin, &amp;ldquo;Multi-channel EEG recordings during 3,936 grasp and lift trials with varying weight and friction&amp;rdquo;, Scientific Data 1:140047, 2014; F. M. Omar et al., &amp;ldquo;A Real-Time BCI for Stroke Hand Rehabilitation Using Latent EEG Features from Healthy Subjects&amp;rdquo;.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About NeuroHand</source>
        <translation>حول NeuroHand</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::AdverseEventForm</name>
    <message>
        <source>Describe what happened (required for &quot;Other&quot;).</source>
        <translation>صف ما حدث (مطلوب عند اختيار «أخرى»).</translation>
    </message>
    <message>
        <source>The time of the event is in the future.</source>
        <translation>وقت الحدث في المستقبل.</translation>
    </message>
    <message>
        <source>When</source>
        <translation>متى</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>النوع</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>الشدة</translation>
    </message>
    <message>
        <source>What happened</source>
        <translation>ما الذي حدث</translation>
    </message>
    <message>
        <source>Action taken</source>
        <translation>الإجراء المتخذ</translation>
    </message>
    <message>
        <source>e.g. redness under the index finger strap</source>
        <translation>مثلاً: احمرار تحت حزام السبابة</translation>
    </message>
    <message>
        <source>e.g. strap padded, session continued</source>
        <translation>مثلاً: بُطّن الحزام واستمرت الجلسة</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::BandPowerWidget</name>
    <message>
        <source>Mu 8–12 Hz</source>
        <translation>ميو 8–12 هرتز</translation>
    </message>
    <message>
        <source>Beta 13–30 Hz</source>
        <translation>بيتا 13–30 هرتز</translation>
    </message>
    <message>
        <source>Power (µV²)</source>
        <translation>القدرة (ميكروفولت²)</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::CalibrationPage</name>
    <message>
        <source>%1 % [%2, %3]</source>
        <translation>‏%1 % [%2، %3]</translation>
    </message>
    <message>
        <source>Calibration for this patient</source>
        <translation>معايرة لهذا المريض</translation>
    </message>
    <message>
        <source>Start calibration</source>
        <translation>بدء المعايرة</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <source>This takes a few seconds. The patient can relax.</source>
        <translation>يستغرق ذلك بضع ثوانٍ. يمكن للمريض أن يسترخي.</translation>
    </message>
    <message>
        <source>Calibration result</source>
        <translation>نتيجة المعايرة</translation>
    </message>
    <message>
        <source>Calibrated for this patient</source>
        <translation>معايَر لهذا المريض</translation>
    </message>
    <message>
        <source>Default model, same trials</source>
        <translation>النموذج الافتراضي، المحاولات نفسها</translation>
    </message>
    <message>
        <source>Accuracy, cross-validated, with its 95 % confidence interval.</source>
        <translation>الدقة بالتحقق المتقاطع، مع فاصل الثقة ٩٥ %.</translation>
    </message>
    <message>
        <source>Roll back to previous calibration</source>
        <translation>العودة إلى المعايرة السابقة</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>رفض</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>قبول</translation>
    </message>
    <message>
        <source>Calibration failed</source>
        <translation>فشلت المعايرة</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>إعادة المحاولة</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>‏%1 ث</translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation>المحاولة %1 من %2</translation>
    </message>
    <message>
        <source>The calibration is clearly better than the default model.</source>
        <translation>المعايرة أفضل بوضوح من النموذج الافتراضي.</translation>
    </message>
    <message>
        <source>The default model is clearly better on these trials.</source>
        <translation>النموذج الافتراضي أفضل بوضوح في هذه المحاولات.</translation>
    </message>
    <message>
        <source>The difference is within the uncertainty of so few trials.</source>
        <translation>الفرق ضمن هامش عدم اليقين لهذا العدد القليل من المحاولات.</translation>
    </message>
    <message>
        <source>Trials: %1</source>
        <translation>المحاولات: %1</translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s) of each: rest and imagine closing the hand.</source>
        <translation>
            <numerusform>عدد المحاولات لكلٍّ من الراحة وتخيّل إغلاق اليد: %Ln.</numerusform>
            <numerusform>محاولة واحدة لكلٍّ من الراحة وتخيّل إغلاق اليد.</numerusform>
            <numerusform>محاولتان لكلٍّ من الراحة وتخيّل إغلاق اليد.</numerusform>
            <numerusform>%Ln محاولات لكلٍّ من الراحة وتخيّل إغلاق اليد.</numerusform>
            <numerusform>%Ln محاولة لكلٍّ من الراحة وتخيّل إغلاق اليد.</numerusform>
            <numerusform>%Ln محاولة لكلٍّ من الراحة وتخيّل إغلاق اليد.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cleaning the signal and fitting the decoder to this patient…</source>
        <translation>تنقية الإشارة ومواءمة أداة فك الترميز مع هذا المريض…</translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: nothing to remove</source>
        <translation>تنقية رمش العين وحركة العضلات: لا شيء لإزالته</translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: on</source>
        <translation>تنقية رمش العين وحركة العضلات: مفعّلة</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>التفاصيل</translation>
    </message>
    <message numerus="yes">
        <source>Decoder: the best of %Ln compared on these trials</source>
        <translation>
            <numerusform>المفكك: الأفضل من بين %Ln قورنت على هذه المحاولات</numerusform>
            <numerusform>المفكك: الأفضل من بين %Ln قورنت على هذه المحاولات</numerusform>
            <numerusform>المفكك: الأفضل من بين %Ln قورنت على هذه المحاولات</numerusform>
            <numerusform>المفكك: الأفضل من بين %Ln قورنت على هذه المحاولات</numerusform>
            <numerusform>المفكك: الأفضل من بين %Ln قورنت على هذه المحاولات</numerusform>
            <numerusform>المفكك: الأفضل من بين %Ln قورنت على هذه المحاولات</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoder: fitted to this patient</source>
        <translation>المفكك: مُكيَّف لهذا المريض</translation>
    </message>
    <message>
        <source>Skip: therapy with the current model</source>
        <translation>تخطٍّ: العلاج بالنموذج الحالي</translation>
    </message>
    <message>
        <source>End session</source>
        <translation>إنهاء الجلسة</translation>
    </message>
    <message>
        <source>Tap again</source>
        <translation>انقر ثانيةً</translation>
    </message>
    <message>
        <source>Ask the patient to look at the screen and follow each cue without moving. Afterwards the decoders are fitted to this patient&apos;s EEG and compared with the current model; you choose which one the therapy uses.</source>
        <translation>اطلب من المريض أن ينظر إلى الشاشة وأن يتبع كل تعليمة دون أن يتحرك. بعد ذلك تُضبط المفككات على تخطيط دماغ هذا المريض وتُقارن بالنموذج الحالي، وتختار أنت أيّها يُستخدم في العلاج.</translation>
    </message>
    <message>
        <source>Calibration cancelled: its recording was discarded and nothing of it is used.</source>
        <translation>أُلغيت المعايرة: حُذف تسجيلها ولن يُستخدم أي شيء منه.</translation>
    </message>
    <message>
        <source>Eye-blink and muscle cleaning: fitted, not used by the chosen decoder</source>
        <translation>تنقية رمش العين وحركة العضلات: ضُبطت، ولا يستخدمها المفكك المختار</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ClinicalFormat</name>
    <message>
        <source>Fugl-Meyer UE (FMA-UE)</source>
        <translation>فوغل-ماير للطرف العلوي (FMA-UE)</translation>
    </message>
    <message>
        <source>Action Research Arm Test</source>
        <translation>اختبار أبحاث حركة الذراع (ARAT)</translation>
    </message>
    <message>
        <source>Box and Block Test</source>
        <translation>اختبار الصندوق والمكعبات</translation>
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
        <translation>أ. الكتف والمرفق والساعد</translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation>ب. الرسغ</translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation>ج. اليد</translation>
    </message>
    <message>
        <source>D. Coordination and speed</source>
        <translation>د. التناسق والسرعة</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>القبض</translation>
    </message>
    <message>
        <source>Grip</source>
        <translation>الإمساك</translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation>الالتقاط</translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation>الحركة الإجمالية</translation>
    </message>
    <message>
        <source>Affected hand (blocks in 60 s)</source>
        <translation>اليد المصابة (مكعبات في ٦٠ ث)</translation>
    </message>
    <message>
        <source>Unaffected hand (blocks in 60 s)</source>
        <translation>اليد السليمة (مكعبات في ٦٠ ث)</translation>
    </message>
    <message>
        <source>%1 blocks/min</source>
        <translation>%1 مكعب/دقيقة</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <extracomment>An outcome score out of its maximum, e.g. &quot;48 / 66&quot;.</extracomment>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Skin redness</source>
        <translation>احمرار الجلد</translation>
    </message>
    <message>
        <source>Skin abrasion</source>
        <translation>سحجة جلدية</translation>
    </message>
    <message>
        <source>Pain</source>
        <translation>ألم</translation>
    </message>
    <message>
        <source>Fatigue</source>
        <translation>إرهاق</translation>
    </message>
    <message>
        <source>Discomfort</source>
        <translation>انزعاج</translation>
    </message>
    <message>
        <source>Headache</source>
        <translation>صداع</translation>
    </message>
    <message>
        <source>Dizziness</source>
        <translation>دوخة</translation>
    </message>
    <message>
        <source>Muscle spasm</source>
        <translation>تشنج عضلي</translation>
    </message>
    <message>
        <source>Device malfunction</source>
        <translation>عطل في الجهاز</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>أخرى</translation>
    </message>
    <message>
        <source>Mild</source>
        <translation>خفيف</translation>
    </message>
    <message>
        <source>Moderate</source>
        <translation>متوسط</translation>
    </message>
    <message>
        <source>Severe</source>
        <translation>شديد</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ClinicalPage</name>
    <message>
        <source>Clinical record</source>
        <translation>السجل السريري</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>المريض %1</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page first.</source>
        <translation>اختر مريضاً في صفحة المرضى أولاً.</translation>
    </message>
    <message>
        <source>Outcome measures</source>
        <translation>مقاييس النتائج</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>خطة العلاج</translation>
    </message>
    <message>
        <source>Adverse events</source>
        <translation>الأحداث الضائرة</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>التاريخ</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>المقياس</translation>
    </message>
    <message>
        <source>Score</source>
        <translation>الدرجة</translation>
    </message>
    <message>
        <source>Delete the selected entry</source>
        <translation>احذف الإدخال المحدد</translation>
    </message>
    <message>
        <source>Assessed on</source>
        <translation>تاريخ التقييم</translation>
    </message>
    <message>
        <source>Add assessment</source>
        <translation>أضف تقييماً</translation>
    </message>
    <message>
        <source>Starts on</source>
        <translation>يبدأ في</translation>
    </message>
    <message>
        <source>Sessions per week</source>
        <translation>جلسات في الأسبوع</translation>
    </message>
    <message>
        <source>Runs per session</source>
        <translation>جولات في الجلسة</translation>
    </message>
    <message>
        <source>Minutes per run</source>
        <translation>دقائق للجولة</translation>
    </message>
    <message>
        <source>Sessions in the course</source>
        <translation>جلسات البرنامج</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>احفظ الخطة</translation>
    </message>
    <message>
        <source>When</source>
        <translation>متى</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>النوع</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>الشدة</translation>
    </message>
    <message>
        <source>What happened / action taken</source>
        <translation>ما حدث / الإجراء المتخذ</translation>
    </message>
    <message>
        <source>Record adverse event</source>
        <translation>سجّل حدثاً ضائراً</translation>
    </message>
    <message>
        <source>%1 (0–%2)</source>
        <translation>%1 (٠–%2)</translation>
    </message>
    <message>
        <source>Total: %1</source>
        <translation>المجموع: %1</translation>
    </message>
    <message>
        <source>%1: %2 is outside 0–%3; nothing was stored.</source>
        <translation>%1: القيمة %2 خارج المدى ٠–%3؛ لم يُحفظ شيء.</translation>
    </message>
    <message>
        <source>No therapy plan yet. Enter the prescribed dose on the right.</source>
        <translation>لا توجد خطة علاج بعد. أدخل الجرعة الموصوفة على الجانب الآخر.</translation>
    </message>
    <message>
        <source>Plan from %1: %2 sessions per week, %3 runs of %4 min each, %5 sessions in the course.</source>
        <translation>الخطة منذ %1: %2 جلسات في الأسبوع، %3 جولات مدة كل منها %4 دقيقة، %5 جلسة في البرنامج.</translation>
    </message>
    <message>
        <source>Hand closures driven by the patient: %1; by the assist or the device: %2.</source>
        <translation>إغلاقات اليد بقيادة المريض: %1؛ بالمساعدة أو الجهاز: %2.</translation>
    </message>
    <message>
        <source>Delivered: sessions %1, runs %2, practice %3 min.</source>
        <translation>المُنجَز: الجلسات %1، الجولات %2، التمرين %3 دقيقة.</translation>
    </message>
    <message>
        <source>Due by today under the plan: sessions %1, runs %2, %3 min.</source>
        <translation>المستحق حتى اليوم وفق الخطة: الجلسات %1، الجولات %2، %3 دقيقة.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::EegTraceWidget</name>
    <message>
        <source>seconds</source>
        <translation>ثانية</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ElectrodeCheckPage</name>
    <message>
        <source>Electrode check</source>
        <translation>فحص الأقطاب</translation>
    </message>
    <message>
        <source>Good contact</source>
        <translation>تلامس جيد</translation>
    </message>
    <message>
        <source>Fair contact</source>
        <translation>تلامس مقبول</translation>
    </message>
    <message>
        <source>Bad contact</source>
        <translation>تلامس سيئ</translation>
    </message>
    <message>
        <source>No contact</source>
        <translation>لا تلامس</translation>
    </message>
    <message>
        <source>Thick ring: used by the model</source>
        <translation>حلقة سميكة: يستخدمه النموذج</translation>
    </message>
    <message>
        <source>Dashed ring: not used</source>
        <translation>حلقة متقطعة: غير مستخدم</translation>
    </message>
    <message>
        <source>Reason (required)</source>
        <translation>السبب (مطلوب)</translation>
    </message>
    <message>
        <source>Enter a reason to start anyway.</source>
        <translation>أدخل سببًا للبدء رغم ذلك.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <source>Confirm and start</source>
        <translation>تأكيد وبدء</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>رجوع</translation>
    </message>
    <message>
        <source>Start anyway…</source>
        <translation>البدء رغم ذلك…</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>متابعة</translation>
    </message>
    <message>
        <source>%1: bad contact — add saline</source>
        <translation>‏%1: تلامس سيئ — أضف محلولًا ملحيًا</translation>
    </message>
    <message>
        <source>%1: no contact — press the electrode onto the scalp</source>
        <translation>‏%1: لا تلامس — اضغط القطب على فروة الرأس</translation>
    </message>
    <message>
        <source>All model electrodes have contact. You can continue.</source>
        <translation>جميع أقطاب النموذج متلامسة. يمكنك المتابعة.</translation>
    </message>
    <message>
        <source>%1 of %2 model electrodes need attention:</source>
        <translation>يحتاج %1 من أصل %2 من أقطاب النموذج إلى مراجعة:</translation>
    </message>
    <message>
        <source>%1 (reference): bad contact — add saline behind the ear</source>
        <translation>%1 (مرجع): تلامس سيئ — أضف محلولًا ملحيًا خلف الأذن</translation>
    </message>
    <message>
        <source>%1 (reference): no contact — press it onto the skin behind the ear</source>
        <translation>%1 (مرجع): لا تلامس — اضغطه على الجلد خلف الأذن</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): not reported by this headset. Check that both touch the skin behind the ears.</source>
        <translation>المرجع (CMS/DRL): لا تبلّغ عنه هذه السماعة. تحقّق من أن كليهما يلامس الجلد خلف الأذنين.</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): poor contact. Fix the reference first: no electrode can read well without it.</source>
        <translation>المرجع (CMS/DRL): تلامس ضعيف. أصلح المرجع أولًا: لا يمكن لأي قطب أن يقرأ جيدًا بدونه.</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): fair contact.</source>
        <translation>المرجع (CMS/DRL): تلامس مقبول.</translation>
    </message>
    <message>
        <source>Reference (CMS/DRL): good contact.</source>
        <translation>المرجع (CMS/DRL): تلامس جيد.</translation>
    </message>
    <message>
        <source>Only the reference needs attention:</source>
        <translation>المرجع وحده يحتاج إلى عناية:</translation>
    </message>
    <message>
        <source>Start with poor contact on %1? The reason is stored with the session.</source>
        <translation>هل تريد البدء رغم ضعف التلامس في %1؟ يُحفظ السبب مع الجلسة.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::FirstRunPage</name>
    <message>
        <source>Set up this station</source>
        <translation>إعداد محطة العمل هذه</translation>
    </message>
    <message>
        <source>Choose the headset and the exoskeleton this station uses. You can change them later for each session.</source>
        <translation>اختر جهاز EEG والهيكل الخارجي اللذين تستخدمهما محطة العمل هذه. يمكنك تغييرهما لاحقًا لكل جلسة.</translation>
    </message>
    <message>
        <source>Welcome, %1. Choose the headset and the exoskeleton this station uses. You can change them later for each session.</source>
        <translation>مرحبًا، %1. اختر جهاز EEG والهيكل الخارجي اللذين تستخدمهما محطة العمل هذه. يمكنك تغييرهما لاحقًا لكل جلسة.</translation>
    </message>
    <message>
        <source>Headset</source>
        <translation>جهاز EEG</translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation>الهيكل الخارجي</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>يد مُحاكاة</translation>
    </message>
    <message>
        <source>Refresh devices</source>
        <translation>تحديث الأجهزة</translation>
    </message>
    <message>
        <source>Test the hand</source>
        <translation>اختبار اليد</translation>
    </message>
    <message>
        <source>Not tested yet</source>
        <translation>لم يُختبر بعد</translation>
    </message>
    <message>
        <source>The hand closes and opens slowly once…</source>
        <translation>تنغلق اليد وتنفتح ببطء مرة واحدة…</translation>
    </message>
    <message>
        <source>The hand moved.</source>
        <translation>تحركت اليد.</translation>
    </message>
    <message>
        <source>The hand did not move.</source>
        <translation>لم تتحرك اليد.</translation>
    </message>
    <message>
        <source>Before the test, place the exoskeleton on a table or on a relaxed hand. The movement is slow and ends by itself.</source>
        <translation>قبل الاختبار، ضع الهيكل الخارجي على طاولة أو على يد مسترخية. الحركة بطيئة وتتوقف من تلقاء نفسها.</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>إنهاء</translation>
    </message>
    <message>
        <source>The hand&apos;s motors are off. Check that the hand (or the patient&apos;s hand in it) is open and relaxed before they are switched on.</source>
        <translation>محركات اليد متوقفة. تحقّق من أن اليد (أو يد المريض داخلها) مفتوحة ومسترخية قبل تشغيلها.</translation>
    </message>
    <message>
        <source>Hand is open: switch on</source>
        <translation>اليد مفتوحة: تشغيل</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>توقف</translation>
    </message>
    <message>
        <source>The motors are off: the hand moves once they are switched on.</source>
        <translation>المحركات متوقفة: تتحرك اليد بعد تشغيلها.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::LiveSessionPage</name>
    <message>
        <source>Start</source>
        <translation>بدء</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>توقف</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>متوقف مؤقتًا</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>إيقاف مؤقت</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>استئناف</translation>
    </message>
    <message>
        <source>End session</source>
        <translation>إنهاء الجلسة</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>المقياس</translation>
    </message>
    <message>
        <source>All channels</source>
        <translation>كل القنوات</translation>
    </message>
    <message>
        <source>Smaller traces</source>
        <translation>تصغير المنحنيات</translation>
    </message>
    <message>
        <source>%1 µV</source>
        <translation>‏%1 µV</translation>
    </message>
    <message>
        <source>Larger traces</source>
        <translation>تكبير المنحنيات</translation>
    </message>
    <message>
        <source>Freeze traces</source>
        <translation>تجميد المنحنيات</translation>
    </message>
    <message>
        <source>Live traces</source>
        <translation>منحنيات مباشرة</translation>
    </message>
    <message>
        <source>mixed</source>
        <translation>مختلط</translation>
    </message>
    <message>
        <source>Success: none yet</source>
        <translation>النجاح: لا شيء بعد</translation>
    </message>
    <message>
        <source>STOPPED</source>
        <translation>توقف طارئ</translation>
    </message>
    <message>
        <source>No trials yet</source>
        <translation>لا محاولات بعد</translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation>المحاولة %1 من %2</translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation>أحسنت!</translation>
    </message>
    <message>
        <source>Not this time</source>
        <translation>ليس هذه المرة</translation>
    </message>
    <message>
        <source>Tap again</source>
        <translation>انقر ثانيةً</translation>
    </message>
    <message>
        <source>Traces</source>
        <translation>الإشارات</translation>
    </message>
    <message>
        <source>Band power</source>
        <translation>قدرة النطاقات</translation>
    </message>
    <message>
        <source>Patient view</source>
        <translation>شاشة المريض</translation>
    </message>
    <message>
        <source>Move %1/%2 · rest %3/%4</source>
        <extracomment>%1 of %2 move cues succeeded (the hand closed), %3 of %4 rest cues (it stayed open)</extracomment>
        <translation>الحركة %1/%2، الراحة %3/%4</translation>
    </message>
    <message>
        <source>Last known position</source>
        <translation>آخر وضع معروف</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::LoginPage</name>
    <message>
        <source>This account is deactivated. Ask an administrator.</source>
        <translation>هذا الحساب معطَّل. راجع أحد المسؤولين.</translation>
    </message>
    <message>
        <source>Wrong username or password. After too many failed attempts the account is locked until %1.</source>
        <translation>اسم المستخدم أو كلمة المرور غير صحيحة. بعد محاولات فاشلة كثيرة يُقفَل الحساب حتى %1.</translation>
    </message>
    <message>
        <source>The account is locked after too many failed logins until %1.</source>
        <translation>الحساب مقفل بسبب كثرة محاولات الدخول الفاشلة حتى %1.</translation>
    </message>
    <message>
        <source>Wrong username or password.</source>
        <translation>اسم المستخدم أو كلمة المرور غير صحيحة.</translation>
    </message>
    <message>
        <source>This username exists already.</source>
        <translation>اسم المستخدم هذا موجود مسبقًا.</translation>
    </message>
    <message>
        <source>The username may hold only letters, digits, &apos;.&apos;, &apos;-&apos; and &apos;_&apos; (at most 64).</source>
        <translation>لا يجوز أن يحتوي اسم المستخدم إلا على الحروف والأرقام والرموز &apos;.&apos; و&apos;-&apos; و&apos;_&apos; (٦٤ على الأكثر).</translation>
    </message>
    <message>
        <source>Enter the name to show (at most 200 characters).</source>
        <translation>أدخل الاسم المعروض (٢٠٠ حرف على الأكثر).</translation>
    </message>
    <message>
        <source>The password must differ from the username.</source>
        <translation>يجب أن تختلف كلمة المرور عن اسم المستخدم.</translation>
    </message>
    <message>
        <source>The password must have %1 to %2 characters.</source>
        <translation>يجب أن يكون عدد أحرف كلمة المرور بين %1 و%2.</translation>
    </message>
    <message>
        <source>The records database cannot be used: %1</source>
        <translation>لا يمكن استخدام قاعدة بيانات السجلات: %1</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>لا توجد قاعدة بيانات سجلات مفتوحة.</translation>
    </message>
    <message>
        <source>Opening the records…</source>
        <translation>جارٍ فتح السجلات…</translation>
    </message>
    <message>
        <source>Enter your username and password.</source>
        <translation>أدخل اسم المستخدم وكلمة المرور.</translation>
    </message>
    <message>
        <source>Checking the password…</source>
        <translation>جارٍ التحقق من كلمة المرور…</translation>
    </message>
    <message>
        <source>Enter a username and the name to show.</source>
        <translation>أدخل اسم مستخدم والاسم المعروض.</translation>
    </message>
    <message>
        <source>The password must have at least %1 characters.</source>
        <translation>يجب ألا يقل عدد أحرف كلمة المرور عن %1.</translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation>كلمتا المرور مختلفتان. اكتب كلمة المرور نفسها مرتين.</translation>
    </message>
    <message>
        <source>Creating the administrator account…</source>
        <translation>جارٍ إنشاء حساب المسؤول…</translation>
    </message>
    <message>
        <source>NeuroHand</source>
        <translation>NeuroHand</translation>
    </message>
    <message>
        <source>Log in to start working</source>
        <translation>سجّل الدخول لبدء العمل</translation>
    </message>
    <message>
        <source>Create the administrator account</source>
        <translation>إنشاء حساب المسؤول</translation>
    </message>
    <message>
        <source>Username</source>
        <translation>اسم المستخدم</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>كلمة المرور</translation>
    </message>
    <message>
        <source>Log in</source>
        <translation>تسجيل الدخول</translation>
    </message>
    <message>
        <source>Try again</source>
        <translation>حاول مجددًا</translation>
    </message>
    <message>
        <source>This is the first start of NeuroHand on this station. The administrator manages the therapists&apos; accounts. Choose a password of at least %1 characters.</source>
        <translation>هذا أول تشغيل لـ NeuroHand على محطة العمل هذه. يدير المسؤول حسابات المعالجين. اختر كلمة مرور لا يقل عدد أحرفها عن %1.</translation>
    </message>
    <message>
        <source>Name to show</source>
        <translation>الاسم المعروض</translation>
    </message>
    <message>
        <source>Repeat the password</source>
        <translation>أعد كتابة كلمة المرور</translation>
    </message>
    <message>
        <source>e.g. admin</source>
        <translation>مثال: admin</translation>
    </message>
    <message>
        <source>e.g. Dr. Jane Doe</source>
        <translation>مثال: د. سارة أحمد</translation>
    </message>
    <message>
        <source>Create and log in</source>
        <translation>إنشاء وتسجيل الدخول</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::MainWindow</name>
    <message>
        <source>Patients</source>
        <translation>المرضى</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>الجلسة</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>السجلات</translation>
    </message>
    <message>
        <source>Reports</source>
        <translation>التقارير</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>الإعدادات</translation>
    </message>
    <message>
        <source>Choose a patient, or create one, to start working.</source>
        <translation>اختر مريضًا أو أنشئ مريضًا جديدًا لبدء العمل.</translation>
    </message>
    <message>
        <source>Electrode check, calibration and therapy for the chosen patient.</source>
        <translation>فحص الأقطاب والمعايرة والعلاج للمريض المختار.</translation>
    </message>
    <message>
        <source>Every session and trial stored for the chosen patient.</source>
        <translation>كل الجلسات والمحاولات المحفوظة للمريض المختار.</translation>
    </message>
    <message>
        <source>The course of the therapy over time, as plots and PDF.</source>
        <translation>مسار العلاج عبر الزمن، في رسوم بيانية وملف PDF.</translation>
    </message>
    <message>
        <source>NeuroHand — %1</source>
        <translation>‏NeuroHand — %1</translation>
    </message>
    <message>
        <source>NeuroHand</source>
        <translation>NeuroHand</translation>
    </message>
    <message>
        <source>Therapist&apos;s guide</source>
        <translation>دليل المعالج</translation>
    </message>
    <message>
        <source>The therapist&apos;s guide was not found (%1).</source>
        <translation>لم يُعثر على دليل المعالج (%1).</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>إغلاق</translation>
    </message>
    <message>
        <source>DEMO: simulated headset and hand</source>
        <translation>عرض تجريبي: جهاز EEG ويد مُحاكَيان</translation>
    </message>
    <message>
        <source>Log out</source>
        <translation>تسجيل الخروج</translation>
    </message>
    <message>
        <source>Exit</source>
        <translation>خروج</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>مساعدة</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>توقف</translation>
    </message>
    <message>
        <source>Clinical</source>
        <translation>السريري</translation>
    </message>
    <message>
        <source>Outcome measures, the therapy plan and adverse events of the chosen patient.</source>
        <translation>مقاييس النتائج وخطة العلاج والأحداث الضائرة للمريض المختار.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::PatientView</name>
    <message>
        <source>STOPPED</source>
        <translation>متوقفة</translation>
    </message>
    <message>
        <source>NeuroHand: patient view</source>
        <translation>NeuroHand: شاشة المريض</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>توقف</translation>
    </message>
    <message>
        <source>Therapist (hold)</source>
        <translation>المعالج (اضغط مطوّلًا)</translation>
    </message>
    <message>
        <source>Hold to return to the therapy screen</source>
        <translation>اضغط مطوّلًا للعودة إلى شاشة العلاج</translation>
    </message>
    <message>
        <source>The hand has stopped</source>
        <translation>توقفت اليد</translation>
    </message>
    <message>
        <source>The session is over. Thank you!</source>
        <translation>انتهت الجلسة. شكرًا لك!</translation>
    </message>
    <message>
        <source>Please wait: your therapist is getting the session ready</source>
        <translation>يُرجى الانتظار: المعالج يُجهّز الجلسة</translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation>استعد</translation>
    </message>
    <message>
        <source>Imagine closing your hand</source>
        <translation>تخيّل أنك تُغلق يدك</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>استرخِ</translation>
    </message>
    <message>
        <source>Short break: please wait</source>
        <translation>استراحة قصيرة: يُرجى الانتظار</translation>
    </message>
    <message>
        <source>Well done! Please wait</source>
        <translation>أحسنت! يُرجى الانتظار</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 ث</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 من %2</translation>
    </message>
    <message>
        <source>Well done — the hand closed</source>
        <translation>أحسنت — أُغلقت اليد</translation>
    </message>
    <message>
        <source>Well done — you stayed relaxed</source>
        <translation>أحسنت — بقيت مسترخيًا</translation>
    </message>
    <message>
        <source>Good effort — let&apos;s try the next one</source>
        <translation>محاولة جيدة — لنجرّب المرة التالية</translation>
    </message>
    <message>
        <source>Let&apos;s try the next one</source>
        <translation>لنجرّب المرة التالية</translation>
    </message>
    <message>
        <source>Well done</source>
        <translation>أحسنت</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::PatientsPage</name>
    <message>
        <source>unknown</source>
        <translation>غير معروف</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>اليسرى</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>اليمنى</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>كلتاهما</translation>
    </message>
    <message>
        <source>Code</source>
        <translation>الرمز</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>الاسم</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>سنة الميلاد</translation>
    </message>
    <message>
        <source>Affected hand</source>
        <translation>اليد المصابة</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>السكتة</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>لا توجد قاعدة بيانات سجلات مفتوحة.</translation>
    </message>
    <message>
        <source>Loading the patients…</source>
        <translation>جارٍ تحميل المرضى…</translation>
    </message>
    <message>
        <source>The patients could not be read: %1</source>
        <translation>تعذّرت قراءة بيانات المرضى: %1</translation>
    </message>
    <message>
        <source>No patients yet. Create the first one with &quot;New patient&quot;.</source>
        <translation>لا يوجد مرضى بعد. أنشئ أول مريض بزر «مريض جديد».</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>‏%1: %2</translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation>جارٍ الحفظ…</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>المرضى</translation>
    </message>
    <message>
        <source>Search by code or name</source>
        <translation>ابحث بالرمز أو الاسم</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>مريض جديد</translation>
    </message>
    <message>
        <source>Edit</source>
        <translation>تعديل</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>بدء جلسة</translation>
    </message>
    <message>
        <source>Edit patient %1</source>
        <translation>تعديل المريض %1</translation>
    </message>
    <message>
        <source>Birth year</source>
        <translation>سنة الميلاد</translation>
    </message>
    <message>
        <source>Stroke date</source>
        <translation>تاريخ السكتة</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>ملاحظات</translation>
    </message>
    <message>
        <source>Pseudonymous, e.g. P-0042</source>
        <translation>رمز مستعار، مثال: P-0042</translation>
    </message>
    <message>
        <source>e.g. 1956</source>
        <translation>مثال: 1956</translation>
    </message>
    <message>
        <source>known</source>
        <translation>معروف</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>حفظ</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ProbabilityTraceWidget</name>
    <message>
        <source>p(move)</source>
        <translation>p(حركة)</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::RecordFormat</name>
    <message>
        <source>artifact</source>
        <translation>تشويش</translation>
    </message>
    <message>
        <source>flat channel</source>
        <translation>قناة مسطّحة</translation>
    </message>
    <message>
        <source>invalid samples</source>
        <translation>عينات غير صالحة</translation>
    </message>
    <message>
        <source>poor contact</source>
        <translation>تلامس ضعيف</translation>
    </message>
    <message>
        <source>dropped packets</source>
        <translation>حزم مفقودة</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>فترة الإحماء</translation>
    </message>
    <message>
        <source>headset stalled</source>
        <translation>توقف بث جهاز EEG</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>غير متصل</translation>
    </message>
    <message>
        <source>model error</source>
        <translation>خطأ في النموذج</translation>
    </message>
    <message>
        <source>low confidence</source>
        <translation>ثقة منخفضة</translation>
    </message>
    <message>
        <source>Active BCI</source>
        <translation>وضع BCI النشط</translation>
    </message>
    <message>
        <source>Passive assist</source>
        <translation>مساعدة سلبية</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>المعايرة</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>جارية</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>مكتملة</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>منقطعة</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>راحة</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>حركة</translation>
    </message>
    <message>
        <source>No decision</source>
        <translation>بلا قرار</translation>
    </message>
    <message>
        <source>%1 %</source>
        <extracomment>A percentage; %1 is the number.</extracomment>
        <translation>‏%1 %</translation>
    </message>
    <message>
        <source>%1 % (95 % CI %2–%3 %)</source>
        <extracomment>Rate with its 95 % confidence interval, e.g. &quot;72 % (95 % CI 61–81 %)&quot;.</extracomment>
        <translation>‏%1 % (فاصل ثقة ٩٥ %: %2–%3 %)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>‏%1 ث</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>‏%1 د %2 ث</translation>
    </message>
    <message>
        <source>The database could not be read: %1</source>
        <translation>تعذّرت قراءة قاعدة البيانات: %1</translation>
    </message>
    <message>
        <source>The file could not be written: %1</source>
        <translation>تعذّرت كتابة الملف: %1</translation>
    </message>
    <message>
        <source>Invalid input: %1</source>
        <translation>إدخال غير صالح: %1</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>فشل: %1</translation>
    </message>
    <message>
        <source>Riemannian minimum distance to mean (MDM)</source>
        <translation>أدنى مسافة ريمانية إلى المتوسط (MDM)</translation>
    </message>
    <message>
        <source>Riemannian tangent space + %1</source>
        <translation>الفضاء المماسي الريماني + %1</translation>
    </message>
    <message>
        <source>CSP + %1</source>
        <translation>CSP + %1</translation>
    </message>
    <message>
        <source>Assist as needed</source>
        <translation>مساعدة حسب الحاجة</translation>
    </message>
    <message>
        <source>the station&apos;s model, re-fitted to this patient</source>
        <translation>نموذج المحطة، مُعاد ضبطه لهذا المريض</translation>
    </message>
    <message>
        <source>the station&apos;s model, re-fitted without the eye-blink and muscle cleaning</source>
        <translation>نموذج المحطة، مُعاد ضبطه دون تنظيف الرمش والعضلات</translation>
    </message>
    <message>
        <source>filter-bank CSP + %1</source>
        <translation>CSP بنك المرشحات + %1</translation>
    </message>
    <message>
        <source>filter-bank Riemannian tangent space + %1</source>
        <translation>الفضاء المماسي الريماني لبنك المرشحات + %1</translation>
    </message>
    <message>
        <source>Ended early</source>
        <translation>أُنهيت مبكرًا</translation>
    </message>
    <message>
        <source>STOP was pressed.</source>
        <translation>ضُغط زر توقف.</translation>
    </message>
    <message>
        <source>A device, the decoder or the records failed.</source>
        <translation>تعطّل جهاز أو المفكك أو السجلات.</translation>
    </message>
    <message>
        <source>The program was closed during the session.</source>
        <translation>أُغلق البرنامج أثناء الجلسة.</translation>
    </message>
    <message>
        <source>logistic regression</source>
        <translation>الانحدار اللوجستي</translation>
    </message>
    <message>
        <source>shrinkage LDA</source>
        <translation>LDA بالانكماش</translation>
    </message>
    <message>
        <source>The therapist ended the session early.</source>
        <translation>أنهى المعالج الجلسة مبكرًا.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::RecordsPage</name>
    <message>
        <source>No database is open.</source>
        <translation>لا توجد قاعدة بيانات مفتوحة.</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page to see their records.</source>
        <translation>اختر مريضًا في صفحة «المرضى» لعرض سجلاته.</translation>
    </message>
    <message>
        <source>Reading the records of %1…</source>
        <translation>جارٍ قراءة سجلات %1…</translation>
    </message>
    <message>
        <source>No sessions yet for %1</source>
        <translation>لا توجد جلسات بعد للمريض %1</translation>
    </message>
    <message>
        <source>running</source>
        <translation>جارية</translation>
    </message>
    <message>
        <source>Correct</source>
        <translation>صحيحة</translation>
    </message>
    <message>
        <source>Incorrect</source>
        <translation>خاطئة</translation>
    </message>
    <message>
        <source>No trials were recorded in this session.</source>
        <translation>لم تُسجَّل أي محاولات في هذه الجلسة.</translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation>مقبولة</translation>
    </message>
    <message>
        <source>Not accepted</source>
        <translation>غير مقبولة</translation>
    </message>
    <message>
        <source>No calibration was run in this session.</source>
        <translation>لم تُجرَ أي معايرة في هذه الجلسة.</translation>
    </message>
    <message>
        <source>Trials (%1)</source>
        <translation>المحاولات (%1)</translation>
    </message>
    <message>
        <source>Calibrations (%1)</source>
        <translation>المعايرات (%1)</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>السجلات</translation>
    </message>
    <message>
        <source>Sessions of %1 · %2</source>
        <extracomment>%1 patient code, %2 patient name</extracomment>
        <translation>جلسات %1، %2</translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation>لم يُختر أي مريض</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>إعادة التحميل</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>البدء</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>الوضع</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>الحالة</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>المحاولات</translation>
    </message>
    <message>
        <source>Accuracy</source>
        <translation>الدقة</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>المدة</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Cue</source>
        <translation>المهمة</translation>
    </message>
    <message>
        <source>Decoded</source>
        <translation>القرار</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>النتيجة</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>الوقت</translation>
    </message>
    <message>
        <source>Session of %1 (%2): %3; decoder: %4 correct, %5 incorrect, %6 without decision</source>
        <extracomment>%1 start time, %2 mode, %3 &quot;N trials&quot;, %4 correct, %5 incorrect, %6 without decision</extracomment>
        <translation>جلسة %1 (%2): %3؛ فك الترميز: الصحيحة %4، الخاطئة %5، بلا قرار %6</translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s)</source>
        <translation>
            <numerusform>لا محاولات</numerusform>
            <numerusform>محاولة واحدة</numerusform>
            <numerusform>محاولتان</numerusform>
            <numerusform>%Ln محاولات</numerusform>
            <numerusform>%Ln محاولة</numerusform>
            <numerusform>%Ln محاولة</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoder</source>
        <translation>أداة فك الترميز</translation>
    </message>
    <message>
        <source>Stayed open</source>
        <translation>بقيت مفتوحة</translation>
    </message>
    <message>
        <source>Closed by the patient</source>
        <translation>أغلقها المريض</translation>
    </message>
    <message>
        <source>Closed by the assist</source>
        <translation>أغلقتها المساعدة</translation>
    </message>
    <message>
        <source>Moved by the device</source>
        <translation>حرّكها الجهاز</translation>
    </message>
    <message>
        <source>Stored before version 6 of the records: an assist-as-needed session shows as Active BCI.</source>
        <translation>حُفظت قبل الإصدار ٦ من السجلات: تظهر جلسة المساعدة حسب الحاجة على أنها واجهة دماغية نشطة.</translation>
    </message>
    <message>
        <source>Move cues %1, rest cues %2; decoder accuracy %3</source>
        <translation>إشارات الحركة %1، إشارات الراحة %2؛ دقة المفكك %3</translation>
    </message>
    <message>
        <source>Fatigue %1 → %2, pain %3 → %4</source>
        <translation>الإرهاق %1 ← %2، الألم %3 ← %4</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>ملاحظات: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n adverse event(s) (see Clinical)</source>
        <translation>
            <numerusform>لا أحداث ضائرة (انظر السريري)</numerusform>
            <numerusform>حدث ضائر واحد (انظر السريري)</numerusform>
            <numerusform>حدثان ضائران (انظر السريري)</numerusform>
            <numerusform>%n أحداث ضائرة (انظر السريري)</numerusform>
            <numerusform>%n حدثًا ضائرًا (انظر السريري)</numerusform>
            <numerusform>%n حدث ضائر (انظر السريري)</numerusform>
        </translation>
    </message>
    <message>
        <source>nothing removed</source>
        <translation>لم يُحذف شيء</translation>
    </message>
    <message>
        <source>on, %1 removed</source>
        <translation>مفعّلة، حُذف %1</translation>
    </message>
    <message>
        <source>Success (balanced)</source>
        <translation>النجاح (متوازن)</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>اليد</translation>
    </message>
    <message>
        <source>Movement intent (0–1)</source>
        <translation>نيّة الحركة (٠–١)</translation>
    </message>
    <message>
        <source>Signal problems</source>
        <translation>مشكلات الإشارة</translation>
    </message>
    <message>
        <source>Blink and muscle cleaning</source>
        <translation>تنقية الرمش والعضلات</translation>
    </message>
    <message>
        <source>Cue to decision (ms)</source>
        <translation>من التعليمة إلى القرار (ms)</translation>
    </message>
    <message>
        <source>%1 removed, not used by this decoder</source>
        <translation>حُذف %1، ولا يستخدمها هذا المفكك</translation>
    </message>
    <message>
        <source>Interrupted: STOP, a device fault, or the program closed during the session (not recorded which).</source>
        <translation>منقطعة: زر توقف، أو عطل في جهاز، أو إغلاق البرنامج أثناء الجلسة (لم يُسجَّل أيّها).</translation>
    </message>
    <message>
        <source> · </source>
        <extracomment>Between the parts of a session&apos;s documentation (Arabic: its comma; &quot;·&quot; beside the Arabic-Indic zero reads as two dots).</extracomment>
        <translation>، </translation>
    </message>
</context>
<context>
    <name>neurohand::ui::ReportsPage</name>
    <message>
        <source>No database is open.</source>
        <translation>لا توجد قاعدة بيانات مفتوحة.</translation>
    </message>
    <message>
        <source>The report has not been read yet.</source>
        <translation>لم تُقرأ بيانات التقرير بعد.</translation>
    </message>
    <message>
        <source>The folder %1 could not be created.</source>
        <translation>تعذّر إنشاء المجلد %1.</translation>
    </message>
    <message>
        <source>Saved: %1</source>
        <translation>حُفظ: %1</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page to see their progress.</source>
        <translation>اختر مريضًا في صفحة «المرضى» لعرض تقدّمه.</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>تقدّم %1</translation>
    </message>
    <message>
        <source>Reading the progress of %1…</source>
        <translation>جارٍ قراءة تقدّم %1…</translation>
    </message>
    <message>
        <source>No sessions yet for %1</source>
        <translation>لا توجد جلسات بعد للمريض %1</translation>
    </message>
    <message>
        <source>95 % CI</source>
        <translation>فاصل ثقة ٩٥ %</translation>
    </message>
    <message>
        <source>active BCI: %1 min</source>
        <translation>وضع BCI النشط: %1 دقيقة</translation>
    </message>
    <message>
        <source>passive assist: %1 min</source>
        <translation>مساعدة سلبية: %1 دقيقة</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>دقائق</translation>
    </message>
    <message>
        <source>Reports</source>
        <translation>التقارير</translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation>تصدير PDF</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>تصدير CSV</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>إعادة التحميل</translation>
    </message>
    <message numerus="yes">
        <source>%Ln session(s)</source>
        <translation>
            <numerusform>لا جلسات</numerusform>
            <numerusform>جلسة واحدة</numerusform>
            <numerusform>جلستان</numerusform>
            <numerusform>%Ln جلسات</numerusform>
            <numerusform>%Ln جلسة</numerusform>
            <numerusform>%Ln جلسة</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln trial(s)</source>
        <translation>
            <numerusform>لا محاولات</numerusform>
            <numerusform>محاولة واحدة</numerusform>
            <numerusform>محاولتان</numerusform>
            <numerusform>%Ln محاولات</numerusform>
            <numerusform>%Ln محاولة</numerusform>
            <numerusform>%Ln محاولة</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: %2, %3, balanced success %4, decoder accuracy %5</source>
        <extracomment>%1 patient code, %2 &quot;N sessions&quot;, %3 &quot;N trials&quot;, %4 balanced success with its interval, %5 the decoder&apos;s accuracy with its interval</extracomment>
        <translation>%1: %2، %3، النجاح المتوازن %4، دقة المفكك %5</translation>
    </message>
    <message>
        <source>balanced</source>
        <translation>متوازن</translation>
    </message>
    <message>
        <source>move cues: closed</source>
        <translation>إشارات الحركة: أُغلقت</translation>
    </message>
    <message>
        <source>rest cues: open</source>
        <translation>إشارات الراحة: مفتوحة</translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation>النجاح (%)</translation>
    </message>
    <message>
        <source>%1 (of %2)</source>
        <extracomment>legend of the outcome plot, e.g. &quot;FMA-UE (of 66)&quot;</extracomment>
        <translation>%1 (من %2)</translation>
    </message>
    <message>
        <source>% of maximum</source>
        <translation>% من الحد الأقصى</translation>
    </message>
    <message>
        <source>assist as needed: %1 min</source>
        <translation>مساعدة حسب الحاجة: %1 دقيقة</translation>
    </message>
    <message>
        <source>Patient-driven success per session (95 % CI)</source>
        <translation>النجاح بقيادة المريض لكل جلسة (فاصل ثقة ٩٥ %)</translation>
    </message>
    <message>
        <source>Outcome measures</source>
        <translation>مقاييس النتائج</translation>
    </message>
    <message>
        <source>Minutes of practice per day</source>
        <translation>دقائق التمرين في اليوم</translation>
    </message>
    <message>
        <source>d MMM</source>
        <extracomment>The day ticks of the report plots, as a Qt date format (d day, MMM month name): German writes the day with a point, &quot;17. Dez.&quot;</extracomment>
        <translation>d MMM</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionSetupPage</name>
    <message>
        <source>Choose the model bundle folder</source>
        <translation>اختر مجلد حزمة النموذج</translation>
    </message>
    <message>
        <source>Session setup</source>
        <translation>إعداد الجلسة</translation>
    </message>
    <message>
        <source>Patient %1: %2, born %3, affected hand: %4</source>
        <translation>المريض %1: %2، مواليد %3، اليد المصابة: %4</translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation>لم يُختر أي مريض</translation>
    </message>
    <message>
        <source>Headset</source>
        <translation>جهاز EEG</translation>
    </message>
    <message>
        <source>Exoskeleton</source>
        <translation>الهيكل الخارجي</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>يد مُحاكاة</translation>
    </message>
    <message>
        <source>Refresh devices</source>
        <translation>تحديث الأجهزة</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>اختيار…</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>الوضع</translation>
    </message>
    <message>
        <source>Therapy trials</source>
        <translation>محاولات العلاج</translation>
    </message>
    <message>
        <source>Calibrate first</source>
        <translation>المعايرة أولًا</translation>
    </message>
    <message>
        <source>Trials per class</source>
        <translation>المحاولات لكل فئة</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>رجوع</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>متابعة</translation>
    </message>
    <message>
        <source>Plan: %1 runs of %2 min a session; today&apos;s are done (this is run %3).</source>
        <translation>الخطة: %1 جولات مدة كل منها %2 دقيقة في الجلسة؛ اكتملت جولات اليوم (هذه الجولة %3).</translation>
    </message>
    <message>
        <source>Plan: run %1 of %2 today, %3 min (%4 trials).</source>
        <translation>الخطة: الجولة %1 من %2 اليوم، %3 دقيقة (%4 محاولة).</translation>
    </message>
    <message>
        <source>Why it cannot be used: %1</source>
        <translation>سبب تعذّر استخدامه: %1</translation>
    </message>
    <message>
        <source>Folder: %1</source>
        <translation>المجلد: %1</translation>
    </message>
    <message>
        <source>Model details</source>
        <translation>تفاصيل النموذج</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>إغلاق</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>النموذج</translation>
    </message>
    <message>
        <source>This model cannot be used: choose another one.</source>
        <translation>لا يمكن استخدام هذا النموذج: اختر نموذجًا آخر.</translation>
    </message>
    <message>
        <source>No model chosen</source>
        <translation>لم يُختر نموذج</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>جاهز</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>التفاصيل</translation>
    </message>
    <message>
        <source>Fatigue now</source>
        <translation>الإرهاق الآن</translation>
    </message>
    <message>
        <source>Pain now</source>
        <translation>الألم الآن</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionSummaryPage</name>
    <message>
        <source>Session summary</source>
        <translation>ملخص الجلسة</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>المحاولات</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>السجلات</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>جلسة جديدة</translation>
    </message>
    <message>
        <source>Patient %1 · %2</source>
        <translation>المريض %1، %2</translation>
    </message>
    <message>
        <source>Session interrupted</source>
        <translation>انقطعت الجلسة</translation>
    </message>
    <message>
        <source>Session interrupted: %1</source>
        <translation>انقطعت الجلسة: %1</translation>
    </message>
    <message>
        <source>Session completed</source>
        <translation>اكتملت الجلسة</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>‏%1 %</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>No trials were completed.</source>
        <translation>لم تكتمل أي محاولة.</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>‏%1 ms</translation>
    </message>
    <message numerus="yes">
        <source>NOT SAVED: %n trial(s) missing from the records</source>
        <translation>
            <numerusform>غير محفوظ: لا محاولات مفقودة من السجلات</numerusform>
            <numerusform>غير محفوظ: محاولة واحدة مفقودة من السجلات</numerusform>
            <numerusform>غير محفوظ: محاولتان مفقودتان من السجلات</numerusform>
            <numerusform>غير محفوظ: %n محاولات مفقودة من السجلات</numerusform>
            <numerusform>غير محفوظ: %n محاولة مفقودة من السجلات</numerusform>
            <numerusform>غير محفوظ: %n محاولة مفقودة من السجلات</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n write(s) failed</source>
        <translation>
            <numerusform>لم تفشل أي كتابة</numerusform>
            <numerusform>فشلت كتابة واحدة</numerusform>
            <numerusform>فشلت كتابتان</numerusform>
            <numerusform>فشلت %n كتابات</numerusform>
            <numerusform>فشلت %n كتابة</numerusform>
            <numerusform>فشلت %n كتابة</numerusform>
        </translation>
    </message>
    <message>
        <source>Fatigue before / after</source>
        <translation>الإرهاق قبل / بعد</translation>
    </message>
    <message>
        <source>Pain before / after</source>
        <translation>الألم قبل / بعد</translation>
    </message>
    <message>
        <source>0 = none, 10 = worst imaginable; — = not asked</source>
        <translation>٠ = لا شيء، ١٠ = أسوأ ما يمكن تخيله؛ — = لم يُسأل</translation>
    </message>
    <message>
        <source>Notes on this session</source>
        <translation>ملاحظات عن هذه الجلسة</translation>
    </message>
    <message>
        <source>Save notes</source>
        <translation>احفظ الملاحظات</translation>
    </message>
    <message>
        <source>Adverse event…</source>
        <translation>حدث ضائر…</translation>
    </message>
    <message>
        <source>Adverse event</source>
        <translation>حدث ضائر</translation>
    </message>
    <message>
        <source>Record adverse event</source>
        <translation>سجّل حدثاً ضائراً</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>إلغاء</translation>
    </message>
    <message>
        <source>Adverse event recorded.</source>
        <translation>سُجّل الحدث الضائر.</translation>
    </message>
    <message>
        <source>Move cues: the patient closed the hand</source>
        <translation>إشارات الحركة: أغلق المريض اليد</translation>
    </message>
    <message>
        <source>Rest cues: the hand stayed open</source>
        <translation>إشارات الراحة: بقيت اليد مفتوحة</translation>
    </message>
    <message>
        <source>Balanced success (both kinds of cue)</source>
        <translation>النجاح المتوازن (نوعا الإشارات)</translation>
    </message>
    <message>
        <source>Move cues decoded as move</source>
        <translation>إشارات الحركة المفككة كحركة</translation>
    </message>
    <message>
        <source>Rest cues decoded as rest</source>
        <translation>إشارات الراحة المفككة كراحة</translation>
    </message>
    <message>
        <source>Balanced accuracy of the decoder</source>
        <translation>الدقة المتوازنة للمفكك</translation>
    </message>
    <message>
        <source>Hand closures by the patient (by the assist or device: %1)</source>
        <translation>إغلاقات اليد من المريض (بالمساعدة أو الجهاز: %1)</translation>
    </message>
    <message>
        <source>No such cue in this session.</source>
        <translation>لا توجد إشارة من هذا النوع في هذه الجلسة.</translation>
    </message>
    <message>
        <source>%1 of %2 · 95 % CI %3–%4 %</source>
        <translation>%1 من %2، فاصل ثقة ٩٥ %: %3–%4 %</translation>
    </message>
    <message>
        <source>95 % CI %1–%2 %</source>
        <translation>فاصل ثقة ٩٥ %: %1–%2 %</translation>
    </message>
    <message>
        <source>Needs both move and rest cues.</source>
        <translation>يحتاج إلى إشارات حركة وراحة معاً.</translation>
    </message>
    <message numerus="yes">
        <source>Every trial is saved, but %n other write(s) to the records failed (hand events or the session&apos;s end)</source>
        <translation>
            <numerusform>كل المحاولات محفوظة، لكن لم تفشل أي كتابة أخرى في السجلات</numerusform>
            <numerusform>كل المحاولات محفوظة، لكن فشلت كتابة أخرى واحدة في السجلات (أحداث اليد أو نهاية الجلسة)</numerusform>
            <numerusform>كل المحاولات محفوظة، لكن فشلت كتابتان أخريان في السجلات (أحداث اليد أو نهاية الجلسة)</numerusform>
            <numerusform>كل المحاولات محفوظة، لكن فشلت %n كتابات أخرى في السجلات (أحداث اليد أو نهاية الجلسة)</numerusform>
            <numerusform>كل المحاولات محفوظة، لكن فشلت %n كتابة أخرى في السجلات (أحداث اليد أو نهاية الجلسة)</numerusform>
            <numerusform>كل المحاولات محفوظة، لكن فشلت %n كتابة أخرى في السجلات (أحداث اليد أو نهاية الجلسة)</numerusform>
        </translation>
    </message>
    <message>
        <source>The session did not start: %1</source>
        <translation>لم تبدأ الجلسة: %1</translation>
    </message>
    <message>
        <source>%1 µs</source>
        <translation>‏%1 µs</translation>
    </message>
    <message numerus="yes">
        <source>Not stored yet: tried again every %n second(s).</source>
        <translation>
            <numerusform>لم يُحفظ بعد: تُعاد المحاولة كل %Ln ثانية.</numerusform>
            <numerusform>لم يُحفظ بعد: تُعاد المحاولة كل ثانية.</numerusform>
            <numerusform>لم يُحفظ بعد: تُعاد المحاولة كل ثانيتين.</numerusform>
            <numerusform>لم يُحفظ بعد: تُعاد المحاولة كل %Ln ثوانٍ.</numerusform>
            <numerusform>لم يُحفظ بعد: تُعاد المحاولة كل %Ln ثانية.</numerusform>
            <numerusform>لم يُحفظ بعد: تُعاد المحاولة كل %Ln ثانية.</numerusform>
        </translation>
    </message>
    <message>
        <source>Decoding delay per window (median)</source>
        <translation>تأخّر فك الترميز لكل نافذة (الوسيط)</translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation>حُفظ.</translation>
    </message>
    <message>
        <source>Session ended early</source>
        <translation>أُنهيت الجلسة مبكرًا</translation>
    </message>
    <message>
        <source>Session duration</source>
        <translation>مدة الجلسة</translation>
    </message>
    <message>
        <source>of it therapy %1</source>
        <translation>منها العلاج %1</translation>
    </message>
    <message>
        <source>no therapy ran</source>
        <translation>لم يُجرَ أي علاج</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SessionTypes</name>
    <message>
        <source>Active BCI</source>
        <translation>وضع BCI النشط</translation>
    </message>
    <message>
        <source>Passive assist</source>
        <translation>مساعدة سلبية</translation>
    </message>
    <message>
        <source>Assist as needed</source>
        <translation>مساعدة حسب الحاجة</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SettingsPage</name>
    <message>
        <source>Choose the model bundle folder</source>
        <translation>اختر مجلد حزمة النموذج</translation>
    </message>
    <message>
        <source>Enter the path of a SQLite file or a PostgreSQL URL.</source>
        <translation>أدخل مسار ملف SQLite أو عنوان URL لـ PostgreSQL.</translation>
    </message>
    <message>
        <source>A database URL must start with postgresql:// or postgres://.</source>
        <translation>يجب أن يبدأ عنوان URL لقاعدة البيانات بـ postgresql:// أو postgres://.</translation>
    </message>
    <message>
        <source>The PostgreSQL URL has no valid server name.</source>
        <translation>لا يحتوي عنوان URL لـ PostgreSQL على اسم خادم صالح.</translation>
    </message>
    <message>
        <source>The PostgreSQL URL names no database (…/database at the end).</source>
        <translation>لا يحدد عنوان URL لـ PostgreSQL أي قاعدة بيانات (…/database في النهاية).</translation>
    </message>
    <message>
        <source>Give the full path of the SQLite file (starting with /).</source>
        <translation>أدخل المسار الكامل لملف SQLite (يبدأ بـ /).</translation>
    </message>
    <message>
        <source>Checking…</source>
        <translation>جارٍ التحقق…</translation>
    </message>
    <message>
        <source>Not saved: only an administrator can change where the records are kept.</source>
        <translation>لم يُحفظ: لا يغيّر مكان حفظ السجلات إلا المسؤول.</translation>
    </message>
    <message>
        <source>Not saved: the change could not be recorded in the records (%1).</source>
        <translation>لم يُحفظ: تعذّر تسجيل التغيير في السجلات (%1).</translation>
    </message>
    <message>
        <source>Saved. NeuroHand uses it from the next start.</source>
        <translation>حُفظ. يستخدمه NeuroHand بدءًا من التشغيل التالي.</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>الإعدادات</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>الأجهزة</translation>
    </message>
    <message>
        <source>Model bundle</source>
        <translation>حزمة النموذج</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>قاعدة البيانات</translation>
    </message>
    <message>
        <source>Language and folders</source>
        <translation>اللغة والمجلدات</translation>
    </message>
    <message>
        <source>Headsets found</source>
        <translation>أجهزة EEG المكتشفة</translation>
    </message>
    <message>
        <source>Serial ports (exoskeleton)</source>
        <translation>المنافذ التسلسلية (الهيكل الخارجي)</translation>
    </message>
    <message>
        <source>No headset found: plug in the EPOC+ dongle or use the simulated headset</source>
        <translation>لم يُعثر على جهاز EEG: صِل مستقبِل ‪EPOC+‬ أو استخدم جهاز EEG المُحاكى</translation>
    </message>
    <message>
        <source>No serial port found: connect the exoskeleton by USB, or use the simulated hand.</source>
        <translation>لم يُعثر على منفذ تسلسلي: صِل الهيكل الخارجي عبر USB، أو استخدم اليد المُحاكاة.</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>تحديث</translation>
    </message>
    <message>
        <source>Model bundle in use</source>
        <translation>حزمة النموذج المستخدمة</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>اختيار…</translation>
    </message>
    <message>
        <source>Database in use</source>
        <translation>قاعدة البيانات المستخدمة</translation>
    </message>
    <message>
        <source>Database location (SQLite file or PostgreSQL URL)</source>
        <translation>موقع قاعدة البيانات (ملف SQLite أو عنوان URL لـ PostgreSQL)</translation>
    </message>
    <message>
        <source>/home/therapist/neurohand.sqlite or postgresql://user@server/neurohand</source>
        <translation>/home/therapist/neurohand.sqlite أو postgresql://user@server/neurohand</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>تطبيق</translation>
    </message>
    <message>
        <source>A new location takes effect at the next start.</source>
        <translation>يسري الموقع الجديد عند التشغيل التالي.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>اللغة</translation>
    </message>
    <message>
        <source>Data folder</source>
        <translation>مجلد البيانات</translation>
    </message>
    <message>
        <source>Log file</source>
        <translation>ملف سجل الأحداث</translation>
    </message>
    <message>
        <source>Measuring… the therapy screen appears for a few seconds with simulated signals; the hand does not move.</source>
        <translation>جارٍ القياس… تظهر شاشة العلاج لبضع ثوانٍ بإشارات محاكاة؛ لا تتحرك اليد.</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>جيد</translation>
    </message>
    <message>
        <source>too slow</source>
        <translation>بطيء جدًا</translation>
    </message>
    <message>
        <source>Signal processing: %1 ms of computing per second of EEG (limit %2 ms): %3</source>
        <translation>معالجة الإشارة: %1 مللي ثانية من الحساب لكل ثانية من EEG (الحد %2 مللي ثانية): %3</translation>
    </message>
    <message>
        <source>Signal processing: could not be measured.</source>
        <translation>معالجة الإشارة: تعذّر قياسها.</translation>
    </message>
    <message>
        <source>Decision time: %1 ms typically, %2 ms or less for 95 % of decisions (limit %3 ms): %4</source>
        <translation>زمن القرار: %1 مللي ثانية عادةً، و%2 مللي ثانية أو أقل لـ ٩٥ % من القرارات (الحد %3 مللي ثانية): %4</translation>
    </message>
    <message>
        <source>Decision time: could not be measured.</source>
        <translation>زمن القرار: تعذّر قياسه.</translation>
    </message>
    <message>
        <source>Saving a trial: %1 ms typically, %2 ms or less for 95 % of trials (limit %3 ms): %4</source>
        <translation>حفظ المحاولة: %1 مللي ثانية عادةً، و%2 مللي ثانية أو أقل لـ ٩٥ % من المحاولات (الحد %3 مللي ثانية): %4</translation>
    </message>
    <message>
        <source>Saving a trial: could not be measured.</source>
        <translation>حفظ المحاولة: تعذّر قياسه.</translation>
    </message>
    <message>
        <source>The hand&apos;s reply: %1 ms typically, %2 ms or less for 95 % of commands (limit %3 ms): %4</source>
        <translation>استجابة اليد: %1 مللي ثانية عادةً، و%2 مللي ثانية أو أقل لـ ٩٥ % من الأوامر (الحد %3 مللي ثانية): %4</translation>
    </message>
    <message>
        <source>The hand&apos;s reply: not tested, no hand is connected to this station.</source>
        <translation>استجابة اليد: لم تُختبر، لا توجد يد موصولة بهذه المحطة.</translation>
    </message>
    <message>
        <source>Therapy screen: %1 % of one processor core, %2 ms per picture (limit %3 %): %4</source>
        <translation>شاشة العلاج: %1 % من نواة معالج واحدة، %2 مللي ثانية لكل صورة (الحد %3 %): %4</translation>
    </message>
    <message>
        <source>Therapy screen: not measured.</source>
        <translation>شاشة العلاج: لم تُقس.</translation>
    </message>
    <message>
        <source>This station meets every limit.</source>
        <translation>هذه المحطة تستوفي كل الحدود.</translation>
    </message>
    <message>
        <source>This station does not meet every limit: therapy may stutter or react late. Close other programs or use a faster station.</source>
        <translation>هذه المحطة لا تستوفي كل الحدود: قد يتقطع العلاج أو يستجيب متأخرًا. أغلق البرامج الأخرى أو استخدم محطة أسرع.</translation>
    </message>
    <message>
        <source>Self-test</source>
        <translation>الاختبار الذاتي</translation>
    </message>
    <message>
        <source>Run the self-test</source>
        <translation>تشغيل الاختبار الذاتي</translation>
    </message>
    <message>
        <source>Cue sounds</source>
        <translation>أصوات الإشارات</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Volume of the cue sounds</source>
        <translation>مستوى صوت الإشارات</translation>
    </message>
    <message>
        <source>Sound off</source>
        <translation>كتم الصوت</translation>
    </message>
    <message>
        <source>Test sound</source>
        <translation>تجربة الصوت</translation>
    </message>
    <message>
        <source>Also say the cue&apos;s words (when a voice is installed)</source>
        <translation>قراءة كلمات الإشارة بصوت مسموع أيضًا (عند توفر صوت مثبّت)</translation>
    </message>
    <message>
        <source>The hand&apos;s safety signal: %1 ms late typically, %2 ms at worst (limit %3 ms; the hand relaxes after 250 ms without it): %4</source>
        <translation>إشارة أمان اليد: متأخرة %1 مللي ثانية عادةً، و%2 مللي ثانية في أسوأ الأحوال (الحد %3 مللي ثانية؛ ترتخي اليد بعد 250 مللي ثانية من دونها): %4</translation>
    </message>
    <message>
        <source>The hand&apos;s safety signal: could not be measured.</source>
        <translation>إشارة أمان اليد: تعذّر قياسها.</translation>
    </message>
    <message>
        <source>Checks that this station is fast enough for therapy: signal processing, decision time, saving a trial, the hand&apos;s reply (when one is connected), the hand&apos;s safety signal and the therapy screen, which is shown with simulated signals for a few seconds. The result is kept in the log and the audit log.</source>
        <translation>يتحقق من أن هذه المحطة سريعة بما يكفي للعلاج: معالجة الإشارة، وزمن القرار، وحفظ المحاولة، واستجابة اليد (عند توصيلها)، وإشارة أمان اليد، وشاشة العلاج التي تُعرض بإشارات محاكاة لبضع ثوانٍ. تُحفظ النتيجة في السجل وسجل التدقيق.</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::SignalCheckWidget</name>
    <message>
        <source>Too few trials to judge the brain response (%1 rest, %2 move).</source>
        <translation>المحاولات أقل من أن يُحكم بها على استجابة الدماغ (%1 راحة، %2 حركة).</translation>
    </message>
    <message>
        <source>The reference sensors (%1) had poor contact: no electrode can be trusted. Fix the reference first, then calibrate again.</source>
        <translation>كان تلامس الحساسات المرجعية (%1) ضعيفًا: لا يمكن الوثوق بأي قطب. أصلح المرجع أولًا، ثم أعد المعايرة.</translation>
    </message>
    <message>
        <source>Contact poor on %1: fix the electrodes first, then calibrate again.</source>
        <translation>التلامس ضعيف في %1: أصلح الأقطاب أولًا، ثم أعد المعايرة.</translation>
    </message>
    <message>
        <source>Clear decrease over the motor area (%1): the brain responds.</source>
        <translation>انخفاض واضح فوق المنطقة الحركية (%1): الدماغ يستجيب.</translation>
    </message>
    <message>
        <source>Clear decrease at %1, away from the motor area: the brain responds, but check that the patient imagines the hand movement.</source>
        <translation>انخفاض واضح في %1، بعيدًا عن المنطقة الحركية: الدماغ يستجيب، لكن تحقّق من أن المريض يتخيّل حركة اليد.</translation>
    </message>
    <message>
        <source>Power rises instead of falling at %1 during move: unusual. Check that the patient imagines the movement without tensing up.</source>
        <translation>ترتفع القدرة بدل أن تنخفض في %1 أثناء الحركة: أمر غير معتاد. تحقّق من أن المريض يتخيّل الحركة دون أن يشدّ عضلاته.</translation>
    </message>
    <message>
        <source>No consistent change between move and rest: the decoder has little to work with. Check the instructions and the patient&apos;s attention.</source>
        <translation>لا تغيّر ثابت بين الحركة والراحة: لدى المفكِّك القليل ليعمل به. راجع التعليمات وانتباه المريض.</translation>
    </message>
    <message>
        <source>Brain response (move against rest)</source>
        <translation>استجابة الدماغ (الحركة مقابل الراحة)</translation>
    </message>
    <message>
        <source>Bars: change in band power from rest to move. A fall (below 0) is what the decoder uses. * = significant, ! = poor contact.</source>
        <translation>الأعمدة: تغيّر قدرة النطاق من الراحة إلى الحركة. الانخفاض (تحت 0) هو ما يستخدمه المفكِّك. * = دالّ إحصائيًا، ! = تلامس ضعيف.</translation>
    </message>
    <message>
        <source>Mu 8–12 Hz</source>
        <translation>ميو 8–12 هرتز</translation>
    </message>
    <message>
        <source>Beta 13–30 Hz</source>
        <translation>بيتا 13–30 هرتز</translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation>التغيّر (%)</translation>
    </message>
</context>
<context>
    <name>neurohand::ui::TherapyScreenProbe</name>
    <message>
        <source>Self-test: the therapy screen with simulated signals</source>
        <translation>الاختبار الذاتي: شاشة العلاج بإشارات محاكاة</translation>
    </message>
    <message>
        <source>Imagine closing your hand</source>
        <translation>تخيّل أنك تُغلق يدك</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>استرخِ</translation>
    </message>
    <message>
        <source>Decision: %1, p(move) %2</source>
        <translation>القرار: %1، p(حركة) %2</translation>
    </message>
    <message>
        <source>move</source>
        <translation>حركة</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>راحة</translation>
    </message>
</context>
</TS>
