<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>AboutDialog</name>
    <message>
        <source>Patient data stays on this computer: nothing is sent anywhere. The session database and every recording, calibration, export and report the program writes are readable by you only.</source>
        <translation>Die Daten der Patienten bleiben auf diesem Computer: Nichts wird verschickt. Die Datenbank der Sitzungen und jede Aufnahme, Kalibrierung, jeder Export und Bericht des Programms sind nur für Sie lesbar.</translation>
    </message>
    <message>
        <source>Hand rehabilitation at home after stroke, with an IMU data glove.</source>
        <translation>Handtraining zu Hause nach einem Schlaganfall, mit einem Sensorhandschuh.</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>Datenordner:</translation>
    </message>
    <message>
        <source>Session database:</source>
        <translation>Datenbank der Sitzungen:</translation>
    </message>
    <message>
        <source>Settings:</source>
        <translation>Einstellungen:</translation>
    </message>
    <message>
        <source>Privacy:</source>
        <translation>Datenschutz:</translation>
    </message>
    <message>
        <source>About {program}</source>
        <translation>Über {program}</translation>
    </message>
    <message>
        <source>about</source>
        <translation>Info</translation>
    </message>
</context>
<context>
    <name>AdherenceTable</name>
    <message>
        <source>Week of
(Monday)</source>
        <translation>Woche ab
(Montag)</translation>
    </message>
    <message>
        <source>Sessions done /
prescribed</source>
        <translation>Sitzungen gemacht /
verordnet</translation>
    </message>
    <message>
        <source>Adherence</source>
        <translation>Therapietreue</translation>
    </message>
    <message>
        <source>Stopped early
(not counted)</source>
        <translation>Früh beendet
(nicht gezählt)</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>adherence per week</source>
        <translation>Therapietreue pro Woche</translation>
    </message>
    <message>
        <source>A session counts when it ran the prescribed exercise to its end with at least the prescribed sets × repetitions, in each of which the glove measured a movement; each day counts at most its sessions, each week at most its days. Weeks run Monday to Sunday in the patient&apos;s calendar.</source>
        <translation>Eine Sitzung zählt, wenn die verordnete Übung bis zum Ende lief, mit mindestens den verordneten Sätzen × Wiederholungen, und der Handschuh in jeder eine Bewegung gemessen hat. Jeder Tag zählt höchstens seine Sitzungen, jede Woche höchstens ihre Tage. Die Wochen gehen von Montag bis Sonntag im Kalender des Patienten.</translation>
    </message>
    <message>
        <source>Cannot read the program: {reason}</source>
        <translation>Das Programm kann nicht gelesen werden: {reason}</translation>
    </message>
    <message>
        <source>No home program set for this patient.</source>
        <translation>Für diesen Patienten ist kein Heimprogramm festgelegt.</translation>
    </message>
    <message>
        <source>No program in force today.</source>
        <translation>Heute gilt kein Programm.</translation>
    </message>
    <message>
        <source>Program in force since {start}: {exercises}; {per_day} a day, {days} days a week.</source>
        <translation>Programm gültig seit {start}: {exercises}; {per_day} pro Tag, {days} Tage pro Woche.</translation>
    </message>
    <message>
        <source>this week, so far</source>
        <translation>diese Woche, bis jetzt</translation>
    </message>
    <message>
        <source>revised: the earlier figure is kept</source>
        <translation>geändert: Der frühere Wert bleibt erhalten</translation>
    </message>
</context>
<context>
    <name>CalibrationView</name>
    <message>
        <source>Keep still</source>
        <translation>Ruhig halten</translation>
    </message>
    <message>
        <source>Lay your hand flat on the table and keep it completely still.</source>
        <translation>Legen Sie die Hand flach auf den Tisch. Halten Sie sie ganz ruhig.</translation>
    </message>
    <message>
        <source>Six poses</source>
        <translation>Sechs Haltungen</translation>
    </message>
    <message>
        <source>Hold the hand still in six poses: flat, palm up, thumb up, thumb down, fingers up, fingers down. Hold each for three seconds.</source>
        <translation>Halten Sie die Hand ruhig in sechs Haltungen: flach, Handfläche oben, Daumen oben, Daumen unten, Finger oben, Finger unten. Halten Sie jede drei Sekunden.</translation>
    </message>
    <message>
        <source>Figure of eight</source>
        <translation>Acht</translation>
    </message>
    <message>
        <source>Draw a slow, large figure of eight in the air, turning the forearm over as you go, away from metal and electronics.</source>
        <translation>Malen Sie langsam eine große Acht in die Luft. Drehen Sie dabei den Unterarm. Bleiben Sie weg von Metall und Elektrogeräten.</translation>
    </message>
    <message>
        <source>Flat again</source>
        <translation>Wieder flach</translation>
    </message>
    <message>
        <source>Lay the hand flat on the table again, fingers straight and together.</source>
        <translation>Legen Sie die Hand wieder flach auf den Tisch, die Finger gestreckt und zusammen.</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Calibrate the glove</source>
        <translation>Den Handschuh kalibrieren</translation>
    </message>
    <message>
        <source>Once per glove, or when it has been stored somewhere new. Takes about a minute and a half.</source>
        <translation>Einmal pro Handschuh, oder wenn er an einem neuen Ort lag. Dauert etwa eineinhalb Minuten.</translation>
    </message>
    <message>
        <source>instruction</source>
        <translation>Anleitung</translation>
    </message>
    <message>
        <source>calibration result</source>
        <translation>Ergebnis der Kalibrierung</translation>
    </message>
    <message>
        <source>Start calibration  ▶</source>
        <translation>Starten  ▶</translation>
    </message>
    <message>
        <source>Cancel  ■</source>
        <translation>Abbrechen  ■</translation>
    </message>
    <message>
        <source>Connecting to the glove…</source>
        <translation>Verbindung mit dem Handschuh…</translation>
    </message>
    <message>
        <source>✔ Calibration stored for this glove. Every step was good.</source>
        <translation>✔ Kalibrierung für diesen Handschuh gespeichert. Jeder Schritt war gut.</translation>
    </message>
    <message>
        <source>⚠ Calibration stored, but some steps should be repeated when you can (see above).</source>
        <translation>⚠ Kalibrierung gespeichert. Einige Schritte sollten Sie aber bald wiederholen (siehe oben).</translation>
    </message>
    <message>
        <source>Calibration not stored.</source>
        <translation>Kalibrierung nicht gespeichert.</translation>
    </message>
    <message>
        <source>Repeat the steps marked Repeat, then press Start calibration.</source>
        <translation>Wiederholen Sie die Schritte mit „Wiederholen“. Drücken Sie dann „Starten“.</translation>
    </message>
</context>
<context>
    <name>ClinicOverviewView</name>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Last session</source>
        <translation>Letzte Sitzung</translation>
    </message>
    <message>
        <source>Sessions
this week</source>
        <translation>Sitzungen
(Woche)</translation>
    </message>
    <message>
        <source>Adherence
this week</source>
        <translation>Treue
(Woche)</translation>
    </message>
    <message>
        <source>TAM, last 7 days
(% of norm)</source>
        <translation>TAM, 7 Tage
(% Norm)</translation>
    </message>
    <message>
        <source>TAM trend,
last 4 weeks</source>
        <translation>TAM-Verlauf,
4 Wochen</translation>
    </message>
    <message>
        <source>Needs attention</source>
        <translation>Zu beachten</translation>
    </message>
    <message>
        <source>declining</source>
        <translation>nimmt ab</translation>
    </message>
    <message>
        <source>missed sessions</source>
        <translation>Sitzungen versäumt</translation>
    </message>
    <message>
        <source>data quality</source>
        <translation>Datenqualität</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>today</source>
        <translation>heute</translation>
    </message>
    <message>
        <source>1 day ago</source>
        <translation>vor 1 Tag</translation>
    </message>
    <message>
        <source>{n} days ago</source>
        <translation>vor {n} Tagen</translation>
    </message>
    <message>
        <source>no program</source>
        <translation>kein Programm</translation>
    </message>
    <message>
        <source>{done} of {prescribed}</source>
        <translation>{done} von {prescribed}</translation>
    </message>
    <message>
        <source>too few sessions</source>
        <translation>zu wenige Sitzungen</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>gleichbleibend</translation>
    </message>
    <message>
        <source>rising {percent} % of norm a week</source>
        <translation>steigt {percent} % der Norm pro Woche</translation>
    </message>
    <message>
        <source>falling {percent} % of norm a week</source>
        <translation>fällt {percent} % der Norm pro Woche</translation>
    </message>
    <message>
        <source>no figure</source>
        <translation>kein Wert</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>Glove Rehab: clinic overview</source>
        <translation>Glove Rehab: Übersicht der Klinik</translation>
    </message>
    <message>
        <source>Your patients</source>
        <translation>Ihre Patienten</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>Wird geladen…</translation>
    </message>
    <message>
        <source>clinic overview status</source>
        <translation>Status der Klinikübersicht</translation>
    </message>
    <message>
        <source>assigned patients</source>
        <translation>zugewiesene Patienten</translation>
    </message>
    <message>
        <source>&amp;Open the patient</source>
        <translation>Patienten ö&amp;ffnen</translation>
    </message>
    <message>
        <source>The chosen patient&apos;s progress, report and home program (Enter)</source>
        <translation>Fortschritt, Bericht und Heimprogramm des gewählten Patienten (Eingabetaste)</translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation>&amp;Neu laden</translation>
    </message>
    <message>
        <source>Read the patients again from the clinic server (F5)</source>
        <translation>Die Patienten neu vom Klinikserver lesen (F5)</translation>
    </message>
    <message>
        <source>Loading from the clinic server…</source>
        <translation>Wird vom Klinikserver geladen…</translation>
    </message>
    <message>
        <source>1 patient</source>
        <translation>1 Patient</translation>
    </message>
    <message>
        <source>{n} patients</source>
        <translation>{n} Patienten</translation>
    </message>
    <message>
        <source>{patients}, {n} needing attention; as of {when}.</source>
        <translation>{patients}, {n} brauchen Aufmerksamkeit; Stand {when}.</translation>
    </message>
    <message>
        <source>No patients are assigned to you on this clinic server.</source>
        <translation>Auf diesem Klinikserver sind Ihnen keine Patienten zugewiesen.</translation>
    </message>
    <message>
        <source>Cannot read the clinic server: {reason}</source>
        <translation>Der Klinikserver kann nicht gelesen werden: {reason}</translation>
    </message>
</context>
<context>
    <name>ClinicPatientWindow</name>
    <message>
        <source>Glove Rehab: {code} {name} (clinic)</source>
        <translation>Glove Rehab: {code} {name} (Klinik)</translation>
    </message>
    <message>
        <source>Reading this patient&apos;s sessions from the clinic server…</source>
        <translation>Die Sitzungen dieses Patienten werden vom Klinikserver gelesen…</translation>
    </message>
    <message>
        <source>patient window status</source>
        <translation>Status des Patientenfensters</translation>
    </message>
    <message>
        <source>Home &amp;program…</source>
        <translation>Heim&amp;programm…</translation>
    </message>
    <message>
        <source>Set or change this patient&apos;s home program; it reaches their home at its next upload (Alt+P)</source>
        <translation>Das Heimprogramm dieses Patienten festlegen oder ändern; es erreicht sein Zuhause beim nächsten Hochladen (Alt+P)</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>Cannot read this patient from the clinic server: {error}</source>
        <translation>Dieser Patient kann nicht vom Klinikserver gelesen werden: {error}</translation>
    </message>
    <message>
        <source>1 session from the clinic server, as uploaded by the patient&apos;s home.</source>
        <translation>1 Sitzung vom Klinikserver, so wie sie von zu Hause hochgeladen wurde.</translation>
    </message>
    <message>
        <source>{n} sessions from the clinic server, as uploaded by the patient&apos;s home.</source>
        <translation>{n} Sitzungen vom Klinikserver, so wie sie von zu Hause hochgeladen wurden.</translation>
    </message>
    <message>
        <source>A program you save here reaches the home at its next upload.</source>
        <translation>Ein hier gespeichertes Programm erreicht das Zuhause beim nächsten Hochladen.</translation>
    </message>
    <message>
        <source>The program is saved on the clinic server; it reaches the patient&apos;s home at its next upload.</source>
        <translation>Das Programm ist auf dem Klinikserver gespeichert; es erreicht das Zuhause des Patienten beim nächsten Hochladen.</translation>
    </message>
</context>
<context>
    <name>GameView</name>
    <message>
        <source>caught</source>
        <translation>gefangen</translation>
    </message>
    <message>
        <source>late</source>
        <translation>spät</translation>
    </message>
    <message>
        <source>almost</source>
        <translation>fast</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>verpasst</translation>
    </message>
    <message>
        <source>Caught</source>
        <translation>Gefangen</translation>
    </message>
    <message>
        <source>Late</source>
        <translation>Spät</translation>
    </message>
    <message>
        <source>Almost</source>
        <translation>Fast</translation>
    </message>
    <message>
        <source>Missed</source>
        <translation>Verpasst</translation>
    </message>
    <message>
        <source>Keep still</source>
        <translation>Ruhig halten</translation>
    </message>
    <message>
        <source>Relax</source>
        <translation>Entspannen</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Halten</translation>
    </message>
    <message>
        <source>Open your hand</source>
        <translation>Hand öffnen</translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation>Bereit machen</translation>
    </message>
    <message>
        <source>{basis}: close your hand by {degrees}° within {seconds} s of each note.</source>
        <translation>{basis}: Schließen Sie die Hand um {degrees}°, innerhalb von {seconds} s nach jeder Note.</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Spiel</translation>
    </message>
    <message>
        <source>Catch the notes</source>
        <translation>Noten fangen</translation>
    </message>
    <message>
        <source>notes</source>
        <translation>Noten</translation>
    </message>
    <message>
        <source>Start  ▶   (Space)</source>
        <translation>Start  ▶  (Leertaste)</translation>
    </message>
    <message>
        <source>Stop  ■   (Esc)</source>
        <translation>Stopp  ■  (Esc)</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Noten:</translation>
    </message>
    <message>
        <source>difficulty</source>
        <translation>Schwierigkeit</translation>
    </message>
    <message>
        <source>Press Space to start</source>
        <translation>Drücken Sie die Leertaste zum Starten</translation>
    </message>
    <message>
        <source>feedback</source>
        <translation>Rückmeldung</translation>
    </message>
    <message>
        <source>Sit comfortably with your forearm on the table and the glove on.</source>
        <translation>Setzen Sie sich bequem hin, den Unterarm auf dem Tisch, den Handschuh an.</translation>
    </message>
    <message>
        <source>instruction</source>
        <translation>Anweisung</translation>
    </message>
    <message>
        <source>score</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>notes caught</source>
        <translation>gefangene Noten</translation>
    </message>
    <message>
        <source>summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <source>closing of your fingers</source>
        <translation>Schließen Ihrer Finger</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>now</source>
        <translation>jetzt</translation>
    </message>
    <message>
        <source>close to here</source>
        <translation>bis hier schließen</translation>
    </message>
    <message>
        <source>next</source>
        <translation>nächste</translation>
    </message>
    <message>
        <source>Choose a patient on the Start page first.</source>
        <translation>Wählen Sie zuerst auf der Startseite einen Patienten.</translation>
    </message>
    <message>
        <source>Cannot read your sessions: {error}</source>
        <translation>Ihre Sitzungen können nicht gelesen werden: {error}</translation>
    </message>
    <message>
        <source>Choose a patient first</source>
        <translation>Wählen Sie zuerst einen Patienten</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbindung wird hergestellt…</translation>
    </message>
    <message>
        <source>Lay your left hand flat on the table and keep it still.</source>
        <translation>Legen Sie die linke Hand flach auf den Tisch. Halten Sie sie ruhig.</translation>
    </message>
    <message>
        <source>Lay your right hand flat on the table and keep it still.</source>
        <translation>Legen Sie die rechte Hand flach auf den Tisch. Halten Sie sie ruhig.</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>The game waits until you press Space again.</source>
        <translation>Das Spiel wartet, bis Sie wieder die Leertaste drücken.</translation>
    </message>
    <message>
        <source>Here we go</source>
        <translation>Weiter geht&apos;s</translation>
    </message>
    <message>
        <source>Go on  ▶   (Space)</source>
        <translation>Weiter  ▶  (Leertaste)</translation>
    </message>
    <message>
        <source>Pause  ❚❚   (Space)</source>
        <translation>Pause  ❚❚  (Leertaste)</translation>
    </message>
    <message>
        <source>A note!</source>
        <translation>Eine Note!</translation>
    </message>
    <message>
        <source>The hand moved. Let&apos;s try again: flat and still.</source>
        <translation>Die Hand hat sich bewegt. Noch einmal: flach und ruhig.</translation>
    </message>
    <message>
        <source>The hand did not stay still</source>
        <translation>Die Hand war nicht ruhig</translation>
    </message>
    <message>
        <source>Rest your forearm on the table, relax, and press Space again.</source>
        <translation>Legen Sie den Unterarm auf den Tisch, entspannen Sie sich und drücken Sie wieder die Leertaste.</translation>
    </message>
    <message>
        <source>(run of {combo})</source>
        <translation>({combo} in Folge)</translation>
    </message>
    <message>
        <source>Note {n}: {word}, +{points}{extra}.</source>
        <translation>Note {n}: {word}, +{points}{extra}.</translation>
    </message>
    <message>
        <source>{word}! +{points}</source>
        <translation>{word}! +{points}</translation>
    </message>
    <message>
        <source>Note {n}: {word}{extra}.</source>
        <translation>Note {n}: {word}{extra}.</translation>
    </message>
    <message>
        <source>Score {score}</source>
        <translation>Punkte {score}</translation>
    </message>
    <message>
        <source>{caught} of {total} notes caught</source>
        <translation>{caught} von {total} Noten gefangen</translation>
    </message>
    <message>
        <source>Something went wrong</source>
        <translation>Etwas ist schiefgegangen</translation>
    </message>
    <message>
        <source>Best run: {n} notes in a row.</source>
        <translation>Beste Folge: {n} Noten hintereinander.</translation>
    </message>
    <message>
        <source>The game stopped before the end. What you did is saved.</source>
        <translation>Das Spiel wurde vor dem Ende beendet. Was Sie gemacht haben, ist gespeichert.</translation>
    </message>
    <message>
        <source>You started closing {seconds} s after each note, on average.</source>
        <translation>Sie haben im Mittel {seconds} s nach jeder Note angefangen zu schließen.</translation>
    </message>
    <message>
        <source>Your next game&apos;s targets follow from this one. Your therapist sees it under Progress.</source>
        <translation>Die Ziele Ihres nächsten Spiels richten sich nach diesem. Ihr Therapeut sieht es unter Fortschritt.</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Angehalten</translation>
    </message>
</context>
<context>
    <name>HandChoice</name>
    <message>
        <source>&amp;Left</source>
        <translation>&amp;Links</translation>
    </message>
    <message>
        <source>R&amp;ight</source>
        <translation>R&amp;echts</translation>
    </message>
    <message>
        <source>Not &amp;known</source>
        <translation>Nicht be&amp;kannt</translation>
    </message>
    <message>
        <source>Le&amp;ft hand</source>
        <translation>Linke Han&amp;d</translation>
    </message>
    <message>
        <source>Ri&amp;ght hand</source>
        <translation>Rech&amp;te Hand</translation>
    </message>
    <message>
        <source>Put the glove on that hand.</source>
        <translation>Ziehen Sie den Handschuh an diese Hand.</translation>
    </message>
    <message>
        <source>The other hand is the norm.</source>
        <translation>Die andere Hand dient zum Vergleich.</translation>
    </message>
    <message>
        <source>{hand} (affected)</source>
        <translation>{hand} (betroffen)</translation>
    </message>
    <message>
        <source>{hand} (the other)</source>
        <translation>{hand} (die andere)</translation>
    </message>
    <message>
        <source>3. Which hand?</source>
        <translation>3. Welche Hand?</translation>
    </message>
    <message>
        <source>stroke affected: left</source>
        <translation>vom Schlaganfall betroffen: links</translation>
    </message>
    <message>
        <source>stroke affected: right</source>
        <translation>vom Schlaganfall betroffen: rechts</translation>
    </message>
    <message>
        <source>stroke affected: unknown</source>
        <translation>vom Schlaganfall betroffen: unbekannt</translation>
    </message>
    <message>
        <source>exercise the left hand</source>
        <translation>die linke Hand üben</translation>
    </message>
    <message>
        <source>exercise the right hand</source>
        <translation>die rechte Hand üben</translation>
    </message>
    <message>
        <source>Stroke affected:</source>
        <translation>Betroffene Seite:</translation>
    </message>
    <message>
        <source>Exercising today:</source>
        <translation>Heute üben:</translation>
    </message>
    <message>
        <source>Choose the patient first: the affected hand is recorded for them.</source>
        <translation>Wählen Sie zuerst den Patienten: Die betroffene Hand wird bei ihm gespeichert.</translation>
    </message>
</context>
<context>
    <name>HeadingStatusLabel</name>
    <message>
        <source>heading sources</source>
        <translation>Quellen der Ausrichtung</translation>
    </message>
    <message>
        <source>ⓘ Not calibrated: the accelerometers are corrected from this session&apos;s own data.</source>
        <translation>ⓘ Nicht kalibriert: Die Beschleunigungssensoren werden aus den Daten dieser Übung korrigiert.</translation>
    </message>
    <message>
        <source>⚠ Magnetic field disturbed: finger headings from the hand model and the gyroscopes.</source>
        <translation>⚠ Magnetfeld gestört: Die Richtung der Finger kommt aus dem Handmodell und den Drehratensensoren.</translation>
    </message>
    <message>
        <source>ⓘ Headings from the hand model and the gyroscopes (they drift slowly); a calibration adds the magnetometers.</source>
        <translation>ⓘ Richtung aus dem Handmodell und den Drehratensensoren (sie weicht langsam ab); eine Kalibrierung nimmt die Magnetsensoren dazu.</translation>
    </message>
    <message>
        <source>✓ Headings from the magnetometers and the joints&apos; constraints.</source>
        <translation>✓ Richtung aus den Magnetsensoren und den Grenzen der Gelenke.</translation>
    </message>
    <message>
        <source>✓ Headings from the magnetometers.</source>
        <translation>✓ Richtung aus den Magnetsensoren.</translation>
    </message>
    <message>
        <source>Joints with headings from the magnetometers: {count}</source>
        <translation>Gelenke mit Richtung aus den Magnetsensoren: {count}</translation>
    </message>
    <message>
        <source>Joints with headings from the joints&apos; constraints: {count}</source>
        <translation>Gelenke mit Richtung aus den Grenzen der Gelenke: {count}</translation>
    </message>
    <message>
        <source>Joints with headings from the hand model and the gyroscopes: {count}</source>
        <translation>Gelenke mit Richtung aus dem Handmodell und den Drehratensensoren: {count}</translation>
    </message>
</context>
<context>
    <name>LanguageChoice</name>
    <message>
        <source>language of the window</source>
        <translation>Sprache des Fensters</translation>
    </message>
    <message>
        <source>The computer&apos;s language</source>
        <translation>Sprache des Computers</translation>
    </message>
</context>
<context>
    <name>LinkBadge</name>
    <message>
        <source>glove link state</source>
        <translation>Verbindung des Handschuhs</translation>
    </message>
    <message>
        <source>Glove: {state}</source>
        <translation>Handschuh: {state}</translation>
    </message>
    <message>
        <source>1 frame lost</source>
        <translation>1 Messung verloren</translation>
    </message>
    <message>
        <source>{n} frames lost</source>
        <translation>{n} Messungen verloren</translation>
    </message>
    <message>
        <source>1 reconnection</source>
        <translation>1 neue Verbindung</translation>
    </message>
    <message>
        <source>{n} reconnections</source>
        <translation>{n} neue Verbindungen</translation>
    </message>
    <message>
        <source>{n} dropped (computer too slow)</source>
        <translation>{n} ausgelassen (Computer zu langsam)</translation>
    </message>
</context>
<context>
    <name>LiveJointsView</name>
    <message>
        <source>Live joints</source>
        <translation>Gelenke live</translation>
    </message>
    <message>
        <source>joints to plot</source>
        <translation>angezeigte Gelenke</translation>
    </message>
    <message>
        <source>last {seconds} s</source>
        <translation>letzte {seconds} s</translation>
    </message>
    <message>
        <source>time window</source>
        <translation>Zeitfenster</translation>
    </message>
    <message>
        <source>&amp;Connect the glove</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>time before now</source>
        <translation>Zeit vor jetzt</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Zeigen:</translation>
    </message>
    <message>
        <source>{estimated}, band ±1 SD</source>
        <translation>{estimated}, Band ±1 SD</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Trennen</translation>
    </message>
    <message>
        <source>⚠ No joint angles: the joint solver is not installed.</source>
        <translation>⚠ Keine Gelenkwinkel: Der Gelenkrechner ist nicht installiert.</translation>
    </message>
    <message>
        <source>Keep the hand flat and still: finding the reference pose…</source>
        <translation>Halten Sie die Hand flach und ruhig: Die Ausgangshaltung wird gesucht…</translation>
    </message>
    <message>
        <source>Connect the glove to see its joints.</source>
        <translation>Zum Ansehen den Handschuh verbinden.</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Glove Rehab {version}</source>
        <translation>Glove Rehab {version}</translation>
    </message>
    <message>
        <source>{view} (Ctrl+{key})</source>
        <translation>{view} (Strg+{key})</translation>
    </message>
    <message>
        <source>⚙  Settings</source>
        <translation>⚙  Einstellungen</translation>
    </message>
    <message>
        <source>Settings: spoken cues, text size, contrast (Ctrl+,)</source>
        <translation>Einstellungen: Sprachansagen, Textgröße, Kontrast (Strg+,)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation>Kein Patient gewählt</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Glove Rehab…</source>
        <translation>&amp;Über Glove Rehab…</translation>
    </message>
    <message>
        <source>Patient:
{name}</source>
        <translation>Patient:
{name}</translation>
    </message>
    <message>
        <source>The glove did not stop in time; closing anyway.</source>
        <translation>Der Handschuh hat nicht rechtzeitig angehalten. Das Fenster wird trotzdem geschlossen.</translation>
    </message>
</context>
<context>
    <name>PreferencesDialog</name>
    <message>
        <source>Make a fist. Hold. Relax.</source>
        <translation>Machen Sie eine Faust. Halten. Entspannen.</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>normal</translation>
    </message>
    <message>
        <source>slower ({step})</source>
        <translation>langsamer ({step})</translation>
    </message>
    <message>
        <source>faster (+{step})</source>
        <translation>schneller (+{step})</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Say the cues aloud</source>
        <translation>Anweisungen laut sprechen</translation>
    </message>
    <message>
        <source>spoken cues</source>
        <translation>Sprachansagen</translation>
    </message>
    <message>
        <source>Voice: {name}</source>
        <translation>Stimme: {name}</translation>
    </message>
    <message>
        <source>volume</source>
        <translation>Lautstärke</translation>
    </message>
    <message>
        <source>speed of the voice</source>
        <translation>Tempo der Stimme</translation>
    </message>
    <message>
        <source>Test the voice</source>
        <translation>Stimme testen</translation>
    </message>
    <message>
        <source>text size</source>
        <translation>Textgröße</translation>
    </message>
    <message>
        <source>High contrast (black on white)</source>
        <translation>Hoher Kontrast (schwarz auf weiß)</translation>
    </message>
    <message>
        <source>high contrast</source>
        <translation>hoher Kontrast</translation>
    </message>
    <message>
        <source>Spoken cues:</source>
        <extracomment>The rows of the dialog; other settings are added as rows here (the window&apos;s language).</extracomment>
        <translation>Sprachansagen:</translation>
    </message>
    <message>
        <source>Volume:</source>
        <translation>Lautstärke:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Tempo:</translation>
    </message>
    <message>
        <source>Text size:</source>
        <translation>Textgröße:</translation>
    </message>
    <message>
        <source>Contrast:</source>
        <translation>Kontrast:</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
</context>
<context>
    <name>ProgramEditor</name>
    <message>
        <source>no target</source>
        <translation>kein Ziel</translation>
    </message>
    <message>
        <source>sets</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <source>repetitions a set</source>
        <translation>Wiederholungen pro Satz</translation>
    </message>
    <message>
        <source>TAM target, degrees</source>
        <translation>TAM-Ziel, Grad</translation>
    </message>
    <message>
        <source>success target, percent</source>
        <translation>Erfolgsziel, Prozent</translation>
    </message>
    <message>
        <source>a TAM target must be at least {deg}°</source>
        <translation>ein TAM-Ziel muss mindestens {deg}° sein</translation>
    </message>
    <message>
        <source>Home program: {name}</source>
        <translation>Heimprogramm: {name}</translation>
    </message>
    <message>
        <source>Exercises: tick each one, then its sets and repetitions</source>
        <translation>Übungen: Kreuzen Sie jede an, dann ihre Sätze und Wiederholungen</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Sets</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <source>Repetitions
a set</source>
        <translation>Wiederholungen
pro Satz</translation>
    </message>
    <message>
        <source>Target TAM
(optional)</source>
        <translation>Ziel-TAM
(freiwillig)</translation>
    </message>
    <message>
        <source>Target success
(optional)</source>
        <translation>Ziel-Erfolg
(freiwillig)</translation>
    </message>
    <message>
        <source>&amp;Ends on:</source>
        <translation>&amp;Endet am:</translation>
    </message>
    <message>
        <source>notes for the patient</source>
        <translation>Hinweise für den Patienten</translation>
    </message>
    <message>
        <source>who sets the program</source>
        <translation>wer das Programm festlegt</translation>
    </message>
    <message>
        <source>Sessions of each exercise a &amp;day:</source>
        <translation>Sitzungen je Übung pro &amp;Tag:</translation>
    </message>
    <message>
        <source>Days a &amp;week:</source>
        <translation>Tage pro &amp;Woche:</translation>
    </message>
    <message>
        <source>&amp;Starts on:</source>
        <translation>&amp;Beginnt am:</translation>
    </message>
    <message>
        <source>&amp;Notes for the patient:</source>
        <translation>&amp;Hinweise für den Patienten:</translation>
    </message>
    <message>
        <source>Set &amp;by:</source>
        <translation>Festgelegt &amp;von:</translation>
    </message>
    <message>
        <source>&amp;Program</source>
        <translation>&amp;Programm</translation>
    </message>
    <message>
        <source>&amp;Adherence</source>
        <translation>Therapie&amp;treue</translation>
    </message>
    <message>
        <source>Reading the patient&apos;s program…</source>
        <translation>Das Programm des Patienten wird gelesen…</translation>
    </message>
    <message>
        <source>Save the pro&amp;gram</source>
        <translation>Pro&amp;gramm speichern</translation>
    </message>
    <message>
        <source>Cannot read the program: {reason}</source>
        <translation>Das Programm kann nicht gelesen werden: {reason}</translation>
    </message>
    <message>
        <source>No program yet: choose the exercises.</source>
        <translation>Noch kein Programm: Wählen Sie die Übungen.</translation>
    </message>
    <message>
        <source>Changing the program set on {date}: saving sets a new one from its start date; the old one stays in the history.</source>
        <translation>Sie ändern das Programm vom {date}: Speichern legt ab seinem Beginn ein neues fest. Das alte bleibt im Verlauf.</translation>
    </message>
    <message>
        <source>Tick at least one exercise.</source>
        <translation>Kreuzen Sie mindestens eine Übung an.</translation>
    </message>
    <message>
        <source>The program cannot start before today ({date}).</source>
        <translation>Das Programm kann nicht vor heute ({date}) beginnen.</translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation>Wird gespeichert…</translation>
    </message>
    <message>
        <source>The program was not saved: {reason}</source>
        <translation>Das Programm wurde nicht gespeichert: {reason}</translation>
    </message>
</context>
<context>
    <name>ProgressView</name>
    <message>
        <source>complete</source>
        <translation>vollständig</translation>
    </message>
    <message>
        <source>incomplete</source>
        <translation>unvollständig</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>Date
(UTC)</source>
        <translation>Datum
(UTC)</translation>
    </message>
    <message>
        <source>Exercise
(hand, glove)</source>
        <translation>Übung
(Hand, Handschuh)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Reached
(95 % CI)</source>
        <translation>Erreicht
(95 % KI)</translation>
    </message>
    <message>
        <source>TAM
%</source>
        <translation>TAM
%</translation>
    </message>
    <message>
        <source>Data
quality</source>
        <translation>Daten-
qualität</translation>
    </message>
    <message>
        <source>Rep</source>
        <translation>Wdh.</translation>
    </message>
    <message>
        <source>Gesture</source>
        <translation>Geste</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Reaction
(s)</source>
        <translation>Reaktion
(s)</translation>
    </message>
    <message>
        <source>Go at
(s)</source>
        <translation>Los bei
(s)</translation>
    </message>
    <message>
        <source>Onset
(s)</source>
        <translation>Beginn
(s)</translation>
    </message>
    <message>
        <source>Peak
(s)</source>
        <translation>Spitze
(s)</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>Active range
(± 1 SD)</source>
        <translation>Aktiv
(± 1 SD)</translation>
    </message>
    <message>
        <source>Normal active
range (°)</source>
        <translation>Norm-
bereich (°)</translation>
    </message>
    <message>
        <source>Of normal
arc</source>
        <translation>Vom
Normbogen</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Finger</translation>
    </message>
    <message>
        <source>TAM (± 1 SD)</source>
        <translation>TAM (± 1 SD)</translation>
    </message>
    <message>
        <source>Of
norm</source>
        <translation>Von der
Norm</translation>
    </message>
    <message>
        <source>ASSH grade</source>
        <translation>ASSH-Stufe</translation>
    </message>
    <message>
        <source>Norm used</source>
        <translation>Norm</translation>
    </message>
    <message>
        <source>hollow: estimated</source>
        <translation>hohl: geschätzt</translation>
    </message>
    <message>
        <source>fist clench</source>
        <translation>Faust schließen</translation>
    </message>
    <message>
        <source>index point</source>
        <translation>Zeigefinger zeigen</translation>
    </message>
    <message>
        <source>range of motion</source>
        <translation>Beweglichkeit</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation>&amp;Neu laden</translation>
    </message>
    <message>
        <source>&amp;Export session…</source>
        <translation>Sitzung &amp;exportieren…</translation>
    </message>
    <message>
        <source>PDF &amp;report…</source>
        <translation>PDF-&amp;Bericht…</translation>
    </message>
    <message>
        <source>sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>trend</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Each finger (mean of its flexion joints)</source>
        <translation>Jeder Finger (Mittel seiner Beugegelenke)</translation>
    </message>
    <message>
        <source>joint of the active range trend</source>
        <translation>Gelenk des Verlaufs des aktiven Umfangs</translation>
    </message>
    <message>
        <source>&amp;Joint:</source>
        <translation>&amp;Gelenk:</translation>
    </message>
    <message>
        <source>hand of the trend</source>
        <translation>Hand des Verlaufs</translation>
    </message>
    <message>
        <source>Han&amp;d:</source>
        <translation>&amp;Hand:</translation>
    </message>
    <message>
        <source>session date</source>
        <translation>Datum der Sitzung</translation>
    </message>
    <message>
        <source>trend legend</source>
        <translation>Legende des Verlaufs</translation>
    </message>
    <message>
        <source>Choose a session above to see it in detail.</source>
        <translation>Wählen Sie oben eine Sitzung, um sie genau zu sehen.</translation>
    </message>
    <message>
        <source>repetitions</source>
        <translation>Wiederholungen</translation>
    </message>
    <message>
        <source>active range per joint</source>
        <translation>aktiver Umfang pro Gelenk</translation>
    </message>
    <message>
        <source>total active motion per finger</source>
        <translation>aktive Gesamtbeweglichkeit pro Finger</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>Beugung</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>fingers (solid)</source>
        <translation>Finger (durchgezogen)</translation>
    </message>
    <message>
        <source>thumb (dashed)</source>
        <translation>Daumen (gestrichelt)</translation>
    </message>
    <message>
        <source>replay position</source>
        <translation>Stelle der Wiedergabe</translation>
    </message>
    <message>
        <source>▶ &amp;Play</source>
        <translation>▶ &amp;Abspielen</translation>
    </message>
    <message>
        <source>&amp;Trend</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <source>Repetitio&amp;ns</source>
        <translation>&amp;Wdh.</translation>
    </message>
    <message>
        <source>R&amp;anges</source>
        <translation>&amp;Umfänge</translation>
    </message>
    <message>
        <source>&amp;Fingers</source>
        <translation>&amp;Finger</translation>
    </message>
    <message>
        <source>&amp;Curves</source>
        <translation>&amp;Kurven</translation>
    </message>
    <message>
        <source>A&amp;dherence</source>
        <translation>E&amp;inhaltung</translation>
    </message>
    <message>
        <source>each figure over the sessions, at their dates</source>
        <translation>jeder Wert über die Sitzungen, an ihren Tagen</translation>
    </message>
    <message>
        <source>the session&apos;s repetitions, with why each failed one failed</source>
        <translation>die Wiederholungen der Sitzung, und warum jede misslungene misslang</translation>
    </message>
    <message>
        <source>each joint&apos;s active range beside its normal range</source>
        <translation>der aktive Umfang jedes Gelenks neben seinem normalen</translation>
    </message>
    <message>
        <source>each finger&apos;s total active motion, ASSH grade and the norm used</source>
        <translation>die aktive Gesamtbeweglichkeit jedes Fingers, ASSH-Stufe und die verwendete Norm</translation>
    </message>
    <message>
        <source>the session&apos;s recorded curves</source>
        <translation>die aufgezeichneten Kurven der Sitzung</translation>
    </message>
    <message>
        <source>Progress: {name}</source>
        <translation>Fortschritt: {name}</translation>
    </message>
    <message>
        <source>Choose a patient on the Start page.</source>
        <translation>Wählen Sie einen Patienten auf der Seite Start.</translation>
    </message>
    <message>
        <source>estimated</source>
        <translation>geschätzt</translation>
    </message>
    <message>
        <source>{ok} of {n}</source>
        <translation>{ok} von {n}</translation>
    </message>
    <message>
        <source>no movement</source>
        <translation>keine Bewegung</translation>
    </message>
    <message>
        <source>{n} no movement</source>
        <translation>{n} ohne Bewegung</translation>
    </message>
    <message>
        <source>full glove</source>
        <translation>voller Handschuh</translation>
    </message>
    <message>
        <source>reduced glove</source>
        <translation>reduzierter Handschuh</translation>
    </message>
    <message>
        <source>good</source>
        <translation>gut</translation>
    </message>
    <message>
        <source>{n} with data-quality warnings</source>
        <translation>{n} mit Warnungen zur Datenqualität</translation>
    </message>
    <message>
        <source>No sessions yet for this patient.</source>
        <translation>Noch keine Sitzungen für diesen Patienten.</translation>
    </message>
    <message>
        <source>1 session</source>
        <translation>1 Sitzung</translation>
    </message>
    <message>
        <source>{n} sessions</source>
        <translation>{n} Sitzungen</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>95-%-Intervall</translation>
    </message>
    <message>
        <source>normal arc {deg}°</source>
        <translation>normaler Bogen {deg}°</translation>
    </message>
    <message>
        <source>no published norm for this joint</source>
        <translation>keine veröffentlichte Norm für dieses Gelenk</translation>
    </message>
    <message>
        <source>norm</source>
        <translation>Norm</translation>
    </message>
    <message>
        <source>norm: {norm}</source>
        <translation>Norm: {norm}</translation>
    </message>
    <message>
        <source>(earlier sessions: {norms})</source>
        <translation>(frühere Sitzungen: {norms})</translation>
    </message>
    <message>
        <source>(not a measurement)</source>
        <translation>(keine Messung)</translation>
    </message>
    <message>
        <source>{seconds} s of joint angles</source>
        <translation>{seconds} s Gelenkwinkel</translation>
    </message>
    <message>
        <source>no joint angles recorded</source>
        <translation>keine Gelenkwinkel</translation>
    </message>
    <message>
        <source>Session {id}, {when} UTC: {exercise}, {hand}, {layout} ({n} IMUs), {duration}.</source>
        <translation>Sitzung {id}, {when} UTC: {exercise}, {hand}, {layout} ({n} IMUs), {duration}.</translation>
    </message>
    <message>
        <source>Norm: {norm}.</source>
        <translation>Norm: {norm}.</translation>
    </message>
    <message>
        <source>Game: {game}.</source>
        <translation>Spiel: {game}.</translation>
    </message>
    <message>
        <source>Success: {success}.</source>
        <translation>Erfolg: {success}.</translation>
    </message>
    <message>
        <source>Data: {lost} frames lost, {reconnections} reconnections, {seconds} s magnetic disturbance</source>
        <translation>Daten: {lost} verloren, {reconnections} neu verbunden, {seconds} s Magnetstörung</translation>
    </message>
    <message>
        <source>Replay: {seconds} s</source>
        <translation>Wiedergabe: {seconds} s</translation>
    </message>
    <message>
        <source>■ &amp;Pause</source>
        <translation>■ &amp;Pause</translation>
    </message>
    <message>
        <source>Choose a session to export.</source>
        <translation>Wählen Sie eine Sitzung zum Exportieren.</translation>
    </message>
    <message>
        <source>Export the session into</source>
        <translation>Die Sitzung exportieren nach</translation>
    </message>
    <message>
        <source>Exported: {files}</source>
        <translation>Exportiert: {files}</translation>
    </message>
    <message>
        <source>Save the progress report</source>
        <translation>Den Fortschrittsbericht speichern</translation>
    </message>
    <message>
        <source>Writing the report…</source>
        <translation>Der Bericht wird geschrieben…</translation>
    </message>
    <message>
        <source>Report written: {path}</source>
        <translation>Bericht geschrieben: {path}</translation>
    </message>
    <message>
        <source>The report could not be written: {reason}</source>
        <translation>Der Bericht konnte nicht geschrieben werden: {reason}</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>{grade} from {percent} %</source>
        <translation>{grade} ab {percent} %</translation>
    </message>
    <message>
        <source>How to read this report. Success counts the repetitions where a movement was detected; the range after it is the 95 % confidence interval of the success rate (Wilson score interval), wide when there are few repetitions. Repetitions with no movement detected are counted apart and enter no average. TAM (Total Active Motion, MCP + PIP + DIP flexion minus extension deficits) is a percentage of the norm named beside it; ASSH grades: {grades}, {poor} below. A number shown as &quot;about X +/- Y deg (estimated)&quot; or marked ~ is an estimate: its uncertainty (one standard deviation) exceeds the threshold at which the glove measures that joint; do not read it as a measurement. Sessions recorded before uncertainties were stored say &quot;{not_recorded}&quot;.</source>
        <translation>So lesen Sie diesen Bericht. Der Erfolg zählt die Wiederholungen, in denen eine Bewegung erkannt wurde; der Bereich dahinter ist das 95-%-Konfidenzintervall der Erfolgsrate (Wilson-Intervall), breit bei wenigen Wiederholungen. Wiederholungen ohne erkannte Bewegung werden getrennt gezählt und gehen in keinen Mittelwert ein. TAM (Total Active Motion, Beugung in MCP + PIP + DIP abzüglich der Streckdefizite) ist ein Prozentsatz der daneben genannten Norm; ASSH-Stufen: {grades}, darunter {poor}. Eine Zahl in der Form &quot;etwa X +/- Y Grad (geschätzt)&quot; oder mit ~ ist eine Schätzung: Ihre Unsicherheit (eine Standardabweichung) liegt über der Schwelle, bis zu der der Handschuh dieses Gelenk misst; lesen Sie sie nicht als Messung. Sitzungen, die vor der Speicherung der Unsicherheiten aufgezeichnet wurden, zeigen &quot;{not_recorded}&quot;.</translation>
    </message>
    <message>
        <source>{lost} lost frames ({seconds} s), {reconnections} reconnections, {magnetic} s magnetic disturbance</source>
        <translation>{lost} Messungen verloren ({seconds} s), {reconnections} neue Verbindungen, {magnetic} s magnetische Störung</translation>
    </message>
    <message>
        <source>ended early</source>
        <translation>früh beendet</translation>
    </message>
    <message>
        <source>{layout} ({n} IMUs)</source>
        <translation>{layout} ({n} IMUs)</translation>
    </message>
    <message>
        <source>{first} to {last}</source>
        <translation>{first} bis {last}</translation>
    </message>
    <message>
        <source>no sessions yet</source>
        <translation>noch keine Sitzungen</translation>
    </message>
    <message>
        <source>Glove Rehab progress report: {patient}</source>
        <translation>Glove Rehab Fortschrittsbericht: {patient}</translation>
    </message>
    <message>
        <source>{n} session(s), {period} (times UTC). Generated {generated}.</source>
        <translation>{n} Sitzung(en), {period} (Zeiten in UTC). Erstellt am {generated}.</translation>
    </message>
    <message>
        <source>No sessions recorded yet.</source>
        <translation>Noch keine Sitzungen aufgezeichnet.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>date (UTC)</source>
        <translation>Datum (UTC)</translation>
    </message>
    <message>
        <source>exercise, hand</source>
        <translation>Übung, Hand</translation>
    </message>
    <message>
        <source>glove layout</source>
        <translation>Aufbau des Handschuhs</translation>
    </message>
    <message>
        <source>success (95 % CI)</source>
        <translation>Erfolg (95-%-KI)</translation>
    </message>
    <message>
        <source>mean TAM</source>
        <translation>mittlere TAM</translation>
    </message>
    <message>
        <source>data quality</source>
        <translation>Datenqualität</translation>
    </message>
    <message>
        <source>Sessions (continued)</source>
        <translation>Sitzungen (Fortsetzung)</translation>
    </message>
    <message>
        <source>Shaded: a session with a data-quality warning (frames lost, the glove reconnected, more than a second of magnetic disturbance, or ended early).</source>
        <translation>Grau hinterlegt: eine Sitzung mit einer Warnung zur Datenqualität (Messungen verloren, der Handschuh neu verbunden, mehr als eine Sekunde magnetische Störung, oder früh beendet).</translation>
    </message>
    <message>
        <source>Progress over time</source>
        <translation>Fortschritt im Verlauf</translation>
    </message>
    <message>
        <source>One point per session, at its date. Hollow points: estimated (see page 1).</source>
        <translation>Ein Punkt pro Sitzung, an ihrem Datum. Hohle Punkte: geschätzt (siehe Seite 1).</translation>
    </message>
    <message>
        <source>solid</source>
        <translation>durchgezogen</translation>
    </message>
    <message>
        <source>dashed</source>
        <translation>gestrichelt</translation>
    </message>
    <message>
        <source>dotted</source>
        <translation>gepunktet</translation>
    </message>
    <message>
        <source>TAM, % of norm</source>
        <translation>TAM, % der Norm</translation>
    </message>
    <message>
        <source>Total Active Motion per finger (ASSH grade bands)</source>
        <translation>Aktive Gesamtbeweglichkeit pro Finger (ASSH-Stufen)</translation>
    </message>
    <message>
        <source>successful
(95 % CI)</source>
        <translation>erfolgreich
(95-%-KI)</translation>
    </message>
    <message>
        <source>{n} no mvt</source>
        <translation>{n} o. Bew.</translation>
    </message>
    <message>
        <source>% of repetitions
with movement</source>
        <translation>% der Wiederholungen
mit Bewegung</translation>
    </message>
    <message>
        <source>Success (repetitions with no movement counted apart, red)</source>
        <translation>Erfolg (Wiederholungen ohne Bewegung getrennt gezählt, rot)</translation>
    </message>
    <message>
        <source>mean AROM of
flexion joints, °</source>
        <translation>mittlerer AROM der
Beugegelenke, °</translation>
    </message>
    <message>
        <source>Active range of motion per digit, mean of its flexion joints (hollow: one of them estimated)</source>
        <translation>Aktiver Bewegungsumfang pro Finger, Mittel seiner Beugegelenke (hohl: eines davon geschätzt)</translation>
    </message>
    <message>
        <source>reaction time, s</source>
        <translation>Reaktionszeit, s</translation>
    </message>
    <message>
        <source>movement time, s</source>
        <translation>Bewegungszeit, s</translation>
    </message>
    <message>
        <source>peak speed, °/s (right axis)</source>
        <translation>Höchstgeschwindigkeit, °/s (rechte Achse)</translation>
    </message>
    <message>
        <source>s (mean)</source>
        <translation>s (Mittel)</translation>
    </message>
    <message>
        <source>peak speed, °/s</source>
        <translation>Höchstgeschwindigkeit, °/s</translation>
    </message>
    <message>
        <source>Speed and timing (means over repetitions with movement)</source>
        <translation>Geschwindigkeit und Zeiten (Mittel über Wiederholungen mit Bewegung)</translation>
    </message>
    <message>
        <source>session date</source>
        <translation>Datum der Sitzung</translation>
    </message>
    <message>
        <source>full</source>
        <translation>voll</translation>
    </message>
    <message>
        <source>reduced</source>
        <translation>reduziert</translation>
    </message>
    <message>
        <source>Latest session of the {hand}: {when} UTC</source>
        <translation>Letzte Sitzung, {hand}: {when} UTC</translation>
    </message>
    <message>
        <source>Latest session: {when} UTC</source>
        <translation>Letzte Sitzung: {when} UTC</translation>
    </message>
    <message>
        <source>{exercise}, {status}; glove {serial}, {layout} layout ({n} IMUs). Success: {success}. Norm: {norm}.</source>
        <translation>{exercise}, {status}; Handschuh {serial}, Aufbau {layout} ({n} IMUs). Erfolg: {success}. Norm: {norm}.</translation>
    </message>
    <message>
        <source>Data quality: {frames} frames stored, {lost} lost ({seconds} s), {reconnections} reconnections, {magnetic} s under magnetic disturbance</source>
        <translation>Datenqualität: {frames} Messungen gespeichert, {lost} verloren ({seconds} s), {reconnections} neue Verbindungen, {magnetic} s unter magnetischer Störung</translation>
    </message>
    <message>
        <source>: good.</source>
        <translation>: gut.</translation>
    </message>
    <message>
        <source>Active range of motion per joint</source>
        <translation>Aktiver Bewegungsumfang pro Gelenk</translation>
    </message>
    <message>
        <source>Arc between the most flexed and the most extended posture the patient held, beside the joint&apos;s published average normal active range (negative: hyperextension; where a source gives only the total arc, the arc), or the arc of the patient&apos;s unaffected hand where it was measured (norm source). Shaded: estimated.</source>
        <translation>Bogen zwischen der am stärksten gebeugten und der am stärksten gestreckten gehaltenen Haltung, neben dem veröffentlichten mittleren normalen aktiven Umfang des Gelenks (negativ: Überstreckung; wo eine Quelle nur den Gesamtbogen nennt, der Bogen), oder dem Bogen der nicht betroffenen Hand des Patienten, wo er gemessen wurde (Quelle der Norm). Grau hinterlegt: geschätzt.</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>active range (+/- 1 SD)</source>
        <translation>aktiver Umfang (+/- 1 SD)</translation>
    </message>
    <message>
        <source>normal active range, deg</source>
        <translation>Normbereich, Grad</translation>
    </message>
    <message>
        <source>of normal arc</source>
        <translation>vom Normbogen</translation>
    </message>
    <message>
        <source>norm source</source>
        <translation>Quelle der Norm</translation>
    </message>
    <message>
        <source>Active range of motion per joint (continued)</source>
        <translation>Aktiver Bewegungsumfang pro Gelenk (Fortsetzung)</translation>
    </message>
    <message>
        <source>Sources of the norms:</source>
        <translation>Quellen der Normen:</translation>
    </message>
    <message>
        <source>No active range recorded in this session.</source>
        <translation>In dieser Sitzung wurde kein aktiver Umfang aufgezeichnet.</translation>
    </message>
    <message>
        <source>Latest session (continued)</source>
        <translation>Letzte Sitzung (Fortsetzung)</translation>
    </message>
    <message>
        <source>Total Active Motion and ASSH grade per finger</source>
        <translation>Aktive Gesamtbeweglichkeit und ASSH-Stufe pro Finger</translation>
    </message>
    <message>
        <source>finger</source>
        <translation>Finger</translation>
    </message>
    <message>
        <source>TAM (+/- 1 SD)</source>
        <translation>TAM (+/- 1 SD)</translation>
    </message>
    <message>
        <source>of norm</source>
        <translation>von der Norm</translation>
    </message>
    <message>
        <source>ASSH grade</source>
        <translation>ASSH-Stufe</translation>
    </message>
    <message>
        <source>norm used</source>
        <translation>verwendete Norm</translation>
    </message>
    <message>
        <source>No TAM stored for this session (TAM is taken in the exercises that close the fist).</source>
        <translation>Für diese Sitzung ist keine TAM gespeichert (TAM wird in den Übungen gemessen, die die Faust schließen).</translation>
    </message>
    <message>
        <source>fist clench</source>
        <translation>Faust</translation>
    </message>
    <message>
        <source>index point</source>
        <translation>Zeigefinger zeigen</translation>
    </message>
    <message>
        <source>open hand</source>
        <translation>offene Hand</translation>
    </message>
    <message>
        <source>pinch</source>
        <translation>Zangengriff</translation>
    </message>
    <message>
        <source>thumbs up</source>
        <translation>Daumen hoch</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>Ruhe</translation>
    </message>
    <message>
        <source>Repetitions</source>
        <translation>Wiederholungen</translation>
    </message>
    <message>
        <source>Shaded: not successful or no movement detected, with why. ±: one SD; ~: an estimate (see page 1).</source>
        <translation>Grau hinterlegt: nicht erfolgreich oder keine Bewegung erkannt, mit Grund. ±: eine SD; ~: eine Schätzung (siehe Seite 1).</translation>
    </message>
    <message>
        <source>rep</source>
        <translation>Wdh.</translation>
    </message>
    <message>
        <source>gesture</source>
        <translation>Geste</translation>
    </message>
    <message>
        <source>outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>recognised (confidence)</source>
        <translation>erkannt (Sicherheit)</translation>
    </message>
    <message>
        <source>reaction s</source>
        <translation>Reaktion s</translation>
    </message>
    <message>
        <source>peak °/s</source>
        <translation>Spitze °/s</translation>
    </message>
    <message>
        <source>reached %</source>
        <translation>erreicht %</translation>
    </message>
    <message>
        <source>hold s</source>
        <translation>Halten s</translation>
    </message>
    <message>
        <source>Repetitions (continued)</source>
        <translation>Wiederholungen (Fortsetzung)</translation>
    </message>
    <message>
        <source>Latest session, {when}: every repetition</source>
        <translation>Letzte Sitzung, {when}: jede Wiederholung</translation>
    </message>
    <message>
        <source>The latest session has no repetition.</source>
        <translation>Die letzte Sitzung hat keine Wiederholung.</translation>
    </message>
    <message>
        <source>Earlier sessions: repetitions that did not succeed, newest first</source>
        <translation>Frühere Sitzungen: nicht erfolgreiche Wiederholungen, die neuesten zuerst</translation>
    </message>
    <message>
        <source>date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Home program and adherence</source>
        <translation>Heimprogramm und Therapietreue</translation>
    </message>
    <message>
        <source>Programs set</source>
        <translation>Festgelegte Programme</translation>
    </message>
    <message>
        <source>Adherence per week</source>
        <translation>Therapietreue pro Woche</translation>
    </message>
    <message>
        <source>{title} (continued)</source>
        <translation>{title} (Fortsetzung)</translation>
    </message>
    <message>
        <source>{patient}, page {k} of {n}</source>
        <translation>{patient}, Seite {k} von {n}</translation>
    </message>
</context>
<context>
    <name>SessionView</name>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>sets</source>
        <translation>Sätze</translation>
    </message>
    <message>
        <source>Sets of repetitions, with {seconds} s of rest between two</source>
        <translation>Sätze von Wiederholungen, mit {seconds} s Pause zwischen zwei Sätzen</translation>
    </message>
    <message>
        <source>repetitions</source>
        <translation>Wiederholungen</translation>
    </message>
    <message>
        <source>Start  ▶</source>
        <translation>Start  ▶</translation>
    </message>
    <message>
        <source>Stop  ■</source>
        <translation>Stopp  ■</translation>
    </message>
    <message>
        <source>Pause  ❚❚</source>
        <translation>Pause  ❚❚</translation>
    </message>
    <message>
        <source>Exercise:</source>
        <translation>Übung:</translation>
    </message>
    <message>
        <source>Sets:</source>
        <translation>Sätze:</translation>
    </message>
    <message>
        <source>Repetitions:</source>
        <translation>Wiederholungen:</translation>
    </message>
    <message>
        <source>key Space</source>
        <translation>Leertaste</translation>
    </message>
    <message>
        <source>key R</source>
        <translation>Taste R</translation>
    </message>
    <message>
        <source>key Esc</source>
        <translation>Taste Esc</translation>
    </message>
    <message>
        <source>Press Start when you are ready</source>
        <translation>Drücken Sie Start, wenn Sie bereit sind</translation>
    </message>
    <message>
        <source>cue</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>countdown</source>
        <translation>Countdown</translation>
    </message>
    <message>
        <source>Sit comfortably with your forearm on the table and the glove on.</source>
        <translation>Setzen Sie sich bequem hin. Legen Sie den Unterarm auf den Tisch. Ziehen Sie den Handschuh an.</translation>
    </message>
    <message>
        <source>repetition counter</source>
        <translation>Zähler der Wiederholungen</translation>
    </message>
    <message>
        <source>summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <source>bend</source>
        <translation>Beugung</translation>
    </message>
    <message>
        <source>fingers (thick)</source>
        <translation>Finger (dick)</translation>
    </message>
    <message>
        <source>thumb (thin)</source>
        <translation>Daumen (dünn)</translation>
    </message>
    <message>
        <source>fingers</source>
        <translation>Finger</translation>
    </message>
    <message>
        <source>thumb</source>
        <translation>Daumen</translation>
    </message>
    <message>
        <source>Choose a patient first (Start page)</source>
        <translation>Wählen Sie zuerst einen Patienten (Seite Start)</translation>
    </message>
    <message>
        <source>Connecting to the glove…</source>
        <translation>Verbindung mit dem Handschuh…</translation>
    </message>
    <message>
        <source>Lay your left hand flat on the table and keep it still.</source>
        <translation>Legen Sie die linke Hand flach auf den Tisch. Halten Sie sie ruhig.</translation>
    </message>
    <message>
        <source>Lay your right hand flat on the table and keep it still.</source>
        <translation>Legen Sie die rechte Hand flach auf den Tisch. Halten Sie sie ruhig.</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Press Space to go on.</source>
        <translation>Drücken Sie die Leertaste, um weiterzumachen.</translation>
    </message>
    <message>
        <source>Going on…</source>
        <translation>Es geht weiter…</translation>
    </message>
    <message>
        <source>Stop the exercise?</source>
        <translation>Übung beenden?</translation>
    </message>
    <message>
        <source>Stop the exercise now? What you did so far is saved.</source>
        <translation>Die Übung jetzt beenden? Was Sie bisher gemacht haben, ist gespeichert.</translation>
    </message>
    <message>
        <source>Go on  ▶</source>
        <translation>Weiter  ▶</translation>
    </message>
    <message>
        <source>Space: go on</source>
        <translation>Leertaste: weiter</translation>
    </message>
    <message>
        <source>Space: pause</source>
        <translation>Leertaste: Pause</translation>
    </message>
    <message>
        <source>Space: start</source>
        <translation>Leertaste: Start</translation>
    </message>
    <message>
        <source>R: repeat</source>
        <translation>R: wiederholen</translation>
    </message>
    <message>
        <source>Esc: stop</source>
        <translation>Esc: beenden</translation>
    </message>
    <message>
        <source>(This glove has no stored calibration yet.)</source>
        <translation>(Dieser Handschuh ist noch nicht kalibriert.)</translation>
    </message>
    <message>
        <source>The hand moved. Let&apos;s try again: flat and still.</source>
        <translation>Die Hand hat sich bewegt. Noch einmal: flach und ruhig.</translation>
    </message>
    <message>
        <source>The hand did not stay still</source>
        <translation>Die Hand war nicht ruhig</translation>
    </message>
    <message>
        <source>Rest your forearm on the table, relax, and press Start again.</source>
        <translation>Legen Sie den Unterarm auf den Tisch. Entspannen Sie sich. Drücken Sie dann wieder Start.</translation>
    </message>
    <message>
        <source>Which hand?</source>
        <translation>Welche Hand?</translation>
    </message>
    <message>
        <source>This glove cannot be used</source>
        <translation>Dieser Handschuh passt nicht</translation>
    </message>
    <message>
        <source>Something went wrong</source>
        <translation>Etwas ist schiefgegangen</translation>
    </message>
    <message>
        <source>Repetition {n} of {total}</source>
        <translation>Wiederholung {n} von {total}</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <source>Joint angles are not available from this glove.</source>
        <translation>Dieser Handschuh liefert keine Gelenkwinkel.</translation>
    </message>
    <message>
        <source>Keep the hand flat and still: finding the reference pose…</source>
        <translation>Halten Sie die Hand flach und ruhig: Die Ausgangshaltung wird gesucht…</translation>
    </message>
</context>
<context>
    <name>StartView</name>
    <message>
        <source>serial port</source>
        <translation>serieller Anschluss</translation>
    </message>
    <message>
        <source>The hand length must be a number of millimetres, for example 180, or left empty.</source>
        <translation>Die Handlänge muss eine Zahl in Millimetern sein, zum Beispiel 180. Oder lassen Sie das Feld leer.</translation>
    </message>
    <message>
        <source>A hand length of {value} mm cannot be right: it is usually between {lo} and {hi} mm, from the crease of the wrist to the tip of the middle finger. Measure again, or leave it empty.</source>
        <translation>Eine Handlänge von {value} mm kann nicht stimmen. Sie liegt meist zwischen {lo} und {hi} mm, von der Falte am Handgelenk bis zur Spitze des Mittelfingers. Messen Sie noch einmal, oder lassen Sie das Feld leer.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>New patient&apos;s name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>new patient name</source>
        <translation>Name des neuen Patienten</translation>
    </message>
    <message>
        <source>&amp;Add patient</source>
        <translation>Patient hinzu&amp;fügen</translation>
    </message>
    <message>
        <source>e.g. 180</source>
        <translation>z. B. 180</translation>
    </message>
    <message>
        <source>new patient&apos;s hand length in millimetres</source>
        <translation>Handlänge des neuen Patienten in Millimetern</translation>
    </message>
    <message>
        <source>From the crease of the wrist to the tip of the middle finger. Leave empty if not measured: an average hand is used.</source>
        <translation>Von der Falte am Handgelenk bis zur Spitze des Mittelfingers. Leer lassen, wenn nicht gemessen: Dann wird eine mittlere Hand verwendet.</translation>
    </message>
    <message>
        <source>&amp;Hand length in mm (optional):</source>
        <translation>&amp;Handlänge in mm (freiwillig):</translation>
    </message>
    <message>
        <source>1. Who is exercising?</source>
        <translation>1. Wer übt?</translation>
    </message>
    <message>
        <source>New patient:</source>
        <translation>Neuer Patient:</translation>
    </message>
    <message>
        <source>2. Which glove?</source>
        <translation>2. Welcher Handschuh?</translation>
    </message>
    <message>
        <source>Find my glove &amp;automatically</source>
        <translation>Handschuh &amp;automatisch finden</translation>
    </message>
    <message>
        <source>Glove on &amp;port:</source>
        <translation>Am A&amp;nschluss:</translation>
    </message>
    <message>
        <source>&amp;Simulated glove (no glove needed)</source>
        <translation>&amp;Simulierter Handschuh (ohne echten)</translation>
    </message>
    <message>
        <source>&amp;Refresh ports</source>
        <translation>Neu s&amp;uchen</translation>
    </message>
    <message>
        <source>12 sensors (full)</source>
        <translation>12 Sensoren (voll)</translation>
    </message>
    <message>
        <source>6 sensors (reduced)</source>
        <translation>6 Sensoren (reduziert)</translation>
    </message>
    <message>
        <source>simulated glove layout</source>
        <translation>Aufbau des simulierten Handschuhs</translation>
    </message>
    <message>
        <source>&amp;Connect the glove</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <source>Calibrate the glove…</source>
        <translation>Handschuh kalibrieren…</translation>
    </message>
    <message>
        <source>Start exercising  ▶</source>
        <translation>Mit dem Üben beginnen  ▶</translation>
    </message>
    <message>
        <source>Hand length {mm} mm</source>
        <translation>Handlänge {mm} mm</translation>
    </message>
    <message>
        <source>Hand length not measured</source>
        <translation>Handlänge nicht gemessen</translation>
    </message>
    <message>
        <source>No patients yet: type a name and press Add patient.</source>
        <translation>Noch keine Patienten: Namen eingeben und „Patient hinzufügen“ drücken.</translation>
    </message>
    <message>
        <source>{name}: hand length {mm} mm.</source>
        <translation>{name}: Handlänge {mm} mm.</translation>
    </message>
    <message>
        <source>{name}: hand length not measured; an average hand is used.</source>
        <translation>{name}: Handlänge nicht gemessen; es gilt eine mittlere Hand.</translation>
    </message>
    <message>
        <source>Type the new patient&apos;s name first.</source>
        <translation>Geben Sie zuerst den Namen des neuen Patienten ein.</translation>
    </message>
    <message>
        <source>{name} was added, hand length {mm} mm.</source>
        <translation>{name} wurde hinzugefügt, Handlänge {mm} mm.</translation>
    </message>
    <message>
        <source>{name} was added.</source>
        <translation>{name} wurde hinzugefügt.</translation>
    </message>
    <message>
        <source>Cannot read the patients: {reason}</source>
        <translation>Die Patienten können nicht gelesen werden: {reason}</translation>
    </message>
    <message>
        <source>Cannot list the serial ports: {reason}</source>
        <translation>Die seriellen Anschlüsse können nicht gelesen werden: {reason}</translation>
    </message>
    <message>
        <source>Glove found on {port}.</source>
        <translation>Handschuh gefunden an {port}.</translation>
    </message>
    <message>
        <source>No glove recognised among the serial ports; choose its port, or use the simulated glove.</source>
        <translation>Kein Handschuh erkannt. Wählen Sie seinen Anschluss oder den simulierten Handschuh.</translation>
    </message>
    <message>
        <source>⚠ No glove found. Plug it in and press Refresh ports, or use the simulated glove.</source>
        <translation>⚠ Kein Handschuh gefunden. Anschließen und „Neu suchen“ drücken, oder den simulierten nehmen.</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbindung wird hergestellt…</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Trennen</translation>
    </message>
    <message>
        <source>full</source>
        <translation>voller</translation>
    </message>
    <message>
        <source>reduced</source>
        <translation>reduzierter</translation>
    </message>
    <message>
        <source>Glove {serial}: {n} sensors ({layout} layout), {rate} samples per second.</source>
        <translation>Handschuh {serial}: {n} Sensoren ({layout} Aufbau), {rate} Messungen pro Sekunde.</translation>
    </message>
    <message>
        <source>Choose or add a patient first</source>
        <translation>Wählen Sie zuerst einen Patienten oder fügen Sie einen hinzu</translation>
    </message>
</context>
<context>
    <name>StepPicture</name>
    <message>
        <source>six poses, each held still</source>
        <translation>sechs Haltungen, jede ruhig gehalten</translation>
    </message>
</context>
<context>
    <name>StepRow</name>
    <message>
        <source>{step} progress</source>
        <translation>Fortschritt: {step}</translation>
    </message>
</context>
<context>
    <name>SyncStatusLabel</name>
    <message>
        <source>clinic sync state</source>
        <translation>Abgleich mit der Klinik</translation>
    </message>
    <message>
        <source>Clinic: checking…</source>
        <translation>Klinik: wird geprüft…</translation>
    </message>
    <message>
        <source>Clinic: {status}</source>
        <translation>Klinik: {status}</translation>
    </message>
</context>
<context>
    <name>TodaysPlan</name>
    <message>
        <source>Today&apos;s exercises</source>
        <translation>Die Übungen von heute</translation>
    </message>
    <message>
        <source>today&apos;s plan</source>
        <translation>Plan für heute</translation>
    </message>
    <message>
        <source>this week</source>
        <translation>diese Woche</translation>
    </message>
    <message>
        <source>Opens the exercise page with this exercise, its sets and repetitions set (Alt+N)</source>
        <translation>Öffnet die Übungsseite mit dieser Übung, ihren Sätzen und Wiederholungen (Alt+N)</translation>
    </message>
    <message>
        <source>Set the home pro&amp;gram…</source>
        <translation>Heim&amp;programm festlegen…</translation>
    </message>
    <message>
        <source>For the therapist: the exercises, how often, from when</source>
        <translation>Für die Therapie: die Übungen, wie oft, ab wann</translation>
    </message>
    <message>
        <source>Cannot read today&apos;s plan: {reason}</source>
        <translation>Der Plan für heute kann nicht gelesen werden: {reason}</translation>
    </message>
    <message>
        <source>Choose a patient to see their exercises for today.</source>
        <translation>Wählen Sie einen Patienten, um seine Übungen für heute zu sehen.</translation>
    </message>
    <message>
        <source>No exercise program for today.</source>
        <translation>Heute gibt es kein Übungsprogramm.</translation>
    </message>
    <message>
        <source>&amp;Next: {exercise} {dose}  ▶</source>
        <translation>&amp;Nächste: {exercise} {dose}  ▶</translation>
    </message>
    <message>
        <source>1 repetition</source>
        <translation>1 Wiederholung</translation>
    </message>
    <message>
        <source>{n} repetitions</source>
        <translation>{n} Wiederholungen</translation>
    </message>
    <message>
        <source>{exercise}, {sets} sets of {repetitions}</source>
        <translation>{exercise}, {sets} Sätze zu {repetitions}</translation>
    </message>
    <message>
        <source>{exercise}, {repetitions}</source>
        <translation>{exercise}, {repetitions}</translation>
    </message>
    <message>
        <source>This week: {done} of {prescribed} sessions done</source>
        <translation>Diese Woche: {done} von {prescribed} Sitzungen gemacht</translation>
    </message>
    <message>
        <source>Note from your therapist: {notes}</source>
        <translation>Hinweis von Ihrer Therapie: {notes}</translation>
    </message>
    <message>
        <source>{done} of {per_day} done</source>
        <translation>{done} von {per_day} gemacht</translation>
    </message>
    <message>
        <source>({n} more than asked)</source>
        <translation>({n} mehr als verlangt)</translation>
    </message>
    <message>
        <source>{n} stopped early</source>
        <translation>{n} früh beendet</translation>
    </message>
</context>
<context>
    <name>WeeklyGoal</name>
    <message>
        <source>weekly goal</source>
        <translation>Wochenziel</translation>
    </message>
    <message>
        <source>Cannot read your week: {error}</source>
        <translation>Ihre Woche kann nicht gelesen werden: {error}</translation>
    </message>
</context>
<context>
    <name>WhichHand</name>
    <message>
        <source>This glove does not say which hand it is for. Which hand is wearing the glove?</source>
        <translation>Dieser Handschuh sagt nicht, für welche Hand er ist. An welcher Hand tragen Sie den Handschuh?</translation>
    </message>
    <message>
        <source>which hand question</source>
        <translation>Frage: welche Hand</translation>
    </message>
    <message>
        <source>&amp;Left hand</source>
        <translation>&amp;Linke Hand</translation>
    </message>
    <message>
        <source>the left hand is wearing the glove</source>
        <translation>die linke Hand trägt den Handschuh</translation>
    </message>
    <message>
        <source>&amp;Right hand</source>
        <translation>&amp;Rechte Hand</translation>
    </message>
    <message>
        <source>the right hand is wearing the glove</source>
        <translation>die rechte Hand trägt den Handschuh</translation>
    </message>
</context>
<context>
    <name>calibration</name>
    <message>
        <source>the hand was not held flat and still long enough at the end</source>
        <translation>Am Ende lag die Hand nicht lange genug flach und ruhig</translation>
    </message>
    <message>
        <source>no data came from the glove</source>
        <translation>vom Handschuh kamen keine Daten</translation>
    </message>
    <message>
        <source>your thumb</source>
        <translation>Ihr Daumen</translation>
    </message>
    <message>
        <source>your index finger</source>
        <translation>Ihr Zeigefinger</translation>
    </message>
    <message>
        <source>your middle finger</source>
        <translation>Ihr Mittelfinger</translation>
    </message>
    <message>
        <source>your ring finger</source>
        <translation>Ihr Ringfinger</translation>
    </message>
    <message>
        <source>your little finger</source>
        <translation>Ihr kleiner Finger</translation>
    </message>
    <message>
        <source>the back of your hand</source>
        <translation>Ihr Handrücken</translation>
    </message>
    <message>
        <source>all four fingers</source>
        <translation>alle vier Finger</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <source>the sensor on {part}: {problem}</source>
        <translation>Sensor – {part}: {problem}</translation>
    </message>
    <message>
        <source>Hold your hand still for longer (you held it {held} s; {needed} s are needed).</source>
        <translation>Halten Sie die Hand länger ruhig (Sie hielten sie {held}&#xa0;s; nötig sind {needed}&#xa0;s).</translation>
    </message>
    <message>
        <source>Keep your hand still: {parts} moved.</source>
        <translation>Halten Sie die Hand ruhig. Bewegt hat sich: {parts}.</translation>
    </message>
    <message>
        <source>Lay your hand flat on the table: the back of your hand was tilted {degrees} degrees.</source>
        <translation>Legen Sie die Hand flach auf den Tisch. Ihr Handrücken war um {degrees} Grad geneigt.</translation>
    </message>
    <message>
        <source>Straighten your fingers and lay them flat: {parts} was bent.</source>
        <translation>Strecken Sie die Finger und legen Sie sie flach. Gebeugt war: {parts}.</translation>
    </message>
    <message>
        <source>Straighten your fingers and lay them flat: {parts} were bent.</source>
        <translation>Strecken Sie die Finger und legen Sie sie flach. Gebeugt waren: {parts}.</translation>
    </message>
</context>
<context>
    <name>cues</name>
    <message>
        <source>make a fist</source>
        <translation>Faust machen</translation>
    </message>
    <message>
        <source>point your index finger</source>
        <translation>Mit dem Zeigefinger zeigen</translation>
    </message>
    <message>
        <source>open your hand wide</source>
        <translation>Hand weit öffnen</translation>
    </message>
    <message>
        <source>pinch thumb and index</source>
        <translation>Daumen an Zeigefinger</translation>
    </message>
    <message>
        <source>thumbs up</source>
        <translation>Daumen hoch</translation>
    </message>
    <message>
        <source>Hand flat and still</source>
        <translation>Hand flach und ruhig</translation>
    </message>
    <message>
        <source>Relax</source>
        <translation>Entspannen</translation>
    </message>
    <message>
        <source>Go: {gesture}</source>
        <translation>Los: {gesture}</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Halten</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>On average you moved about {percent} % of the way to the target posture</source>
        <translation>Im Mittel schafften Sie etwa {percent}&#xa0;% des Weges zum Ziel</translation>
    </message>
    <message>
        <source> (an estimate, give or take {percent} %: the glove cannot see every joint of your fingers)</source>
        <translation> (geschätzt, ±&#xa0;{percent}&#xa0;%: Der Handschuh sieht nicht jedes Fingergelenk)</translation>
    </message>
    <message>
        <source> (an estimate: the glove cannot see every joint of your fingers)</source>
        <translation> (geschätzt: Der Handschuh sieht nicht jedes Fingergelenk)</translation>
    </message>
    <message>
        <source>The session could not be saved completely: {reason}</source>
        <translation>Die Übung konnte nicht ganz gespeichert werden: {reason}</translation>
    </message>
    <message>
        <source>Well done: you finished all {n} repetitions.</source>
        <translation>Gut gemacht! Sie haben alle {n} Wiederholungen geschafft.</translation>
    </message>
    <message>
        <source>The session stopped after {n} of {planned} repetitions. What you did is saved.</source>
        <translation>Die Übung endete nach {n} von {planned} Wiederholungen. Was Sie gemacht haben, ist gespeichert.</translation>
    </message>
    <message>
        <source>The session stopped before the first repetition was measured.</source>
        <translation>Die Übung endete vor der ersten Wiederholung.</translation>
    </message>
    <message>
        <source>You reached the target every time ({ok} of {n}).</source>
        <translation>Sie haben das Ziel jedes Mal erreicht ({ok} von {n}).</translation>
    </message>
    <message>
        <source>You reached the target in {ok} of {n} repetitions.</source>
        <translation>Sie haben das Ziel {ok} von {n} Mal erreicht.</translation>
    </message>
    <message>
        <source>The target was not reached this time (0 of {n}). Every attempt trains your hand.</source>
        <translation>Diesmal wurde das Ziel nicht erreicht (0 von {n}). Jeder Versuch trainiert Ihre Hand.</translation>
    </message>
    <message>
        <source>You started moving {seconds} s after “Go”, on average.</source>
        <translation>Sie begannen im Mittel {seconds}&#xa0;s nach „Los“.</translation>
    </message>
    <message>
        <source>No movement was seen in 1 repetition.</source>
        <translation>In 1 Wiederholung war keine Bewegung zu sehen.</translation>
    </message>
    <message>
        <source>No movement was seen in {n} repetitions.</source>
        <translation>In {n} Wiederholungen war keine Bewegung zu sehen.</translation>
    </message>
    <message>
        <source>Your fingers bent to about {percent} % of a typical full range</source>
        <translation>Ihre Finger beugten sich etwa {percent}&#xa0;% so weit wie üblich</translation>
    </message>
    <message>
        <source> (an estimate, give or take {percent} %: the glove cannot see your finger tips)</source>
        <translation> (geschätzt, ±&#xa0;{percent}&#xa0;%: Der Handschuh sieht die Fingerspitzen nicht)</translation>
    </message>
    <message>
        <source>Your therapist can see the details under Progress.</source>
        <translation>Ihr Therapieteam sieht die Details unter Fortschritt.</translation>
    </message>
</context>
<context>
    <name>engine</name>
    <message>
        <source>unexpected error: {kind}: {error}</source>
        <translation>Unerwarteter Fehler: {kind}: {error}</translation>
    </message>
    <message>
        <source>could not finish: {error}</source>
        <translation>konnte nicht abgeschlossen werden: {error}</translation>
    </message>
</context>
<context>
    <name>games</name>
    <message>
        <source>Targets set for a first game (no session measured yet)</source>
        <translation>Ziele für ein erstes Spiel (noch keine Sitzung gemessen)</translation>
    </message>
    <message>
        <source>Targets set from your last 1 session</source>
        <translation>Ziele aus Ihrer letzten Sitzung</translation>
    </message>
    <message>
        <source>Targets set from your last {n} sessions</source>
        <translation>Ziele aus Ihren letzten {n} Sitzungen</translation>
    </message>
    <message>
        <source>Score {points}: {caught} of {targets} notes caught ({hit} in time, {late} late)</source>
        <translation>{points} Punkte: {caught} von {targets} Noten gefangen ({hit} rechtzeitig, {late} spät)</translation>
    </message>
</context>
<context>
    <name>glove</name>
    <message>
        <source>poses {poses} were not held still</source>
        <extracomment>Poses needed: the offsets and scales (six unknowns) must be fixed by the data; the cross terms may lean on the prior. Spread of pose directions below which the fit is poorly determined (six cube faces give 1, a 45-degree cone of tilts around one axis about 0.5). Rms of ``|a| - g`` after the fit above which something moved during a pose, m/s^2. Rms deviation within one pose above which the IMU was not held still, m/s^2. Prior of the fit (MAP rather than plain least squares): the MPU9250 datasheet&apos;s tolerances, scale +-3 %, cross-axis +-2 % and zero-g offset +-80 mg, as one standard deviation each; and the error of one pose&apos;s |a| (noise, and the sway of a hand holding a pose). Poses that leave a direction undetermined (a sensor on the thumb, turned about its bone, sees gravity near few of its axes) then keep that direction near the datasheet&apos;s nominal instead of fitting noise: unregularised, such fits were seen to make the tilt error several times worse.</extracomment>
        <translation>die Haltungen {poses} wurden nicht ruhig gehalten</translation>
    </message>
    <message>
        <source>poses cover too few directions (spread {spread} &lt; {needed})</source>
        <translation>die Haltungen zeigen in zu wenige Richtungen (Streuung {spread} &lt; {needed})</translation>
    </message>
    <message>
        <source>residual {residual} m/s^2 exceeds {limit} m/s^2</source>
        <translation>Restfehler {residual} m/s² ist größer als {limit} m/s²</translation>
    </message>
    <message>
        <source>the fit found a negative scale: poses are inconsistent</source>
        <translation>die Auswertung passt nicht zusammen: die Haltungen widersprechen sich</translation>
    </message>
    <message>
        <source>still period {duration} s is shorter than {needed} s</source>
        <extracomment>Largest change of the mean between the two halves of the period, rad/s (a slow turn passes the noise test). Shortest useful still period, s.</extracomment>
        <translation>die Ruhephase war {duration} s lang, nötig sind {needed} s</translation>
    </message>
    <message>
        <source>the sensor moved: rms rate {noise} rad/s exceeds {limit} rad/s</source>
        <translation>der Sensor hat sich bewegt: Drehrate {noise} rad/s ist größer als {limit} rad/s</translation>
    </message>
    <message>
        <source>the rate drifted by {drift} rad/s during the period (slow turn?)</source>
        <translation>die Drehrate hat sich um {drift} rad/s verändert (langsam gedreht?)</translation>
    </message>
    <message>
        <source>figure-eight covered {covered} of directions (need {needed})</source>
        <extracomment>Fraction of direction cells a good figure-eight visits. Isotropy of the directions below which the ellipsoid is poorly determined. Residual above which the environment was not clean (or the sensor moved through a disturbance), as a fraction of the field.</extracomment>
        <translation>die Acht hat {covered} der Richtungen erreicht (nötig sind {needed})</translation>
    </message>
    <message>
        <source>directions bunched on one side (spread {spread} &lt; {needed})</source>
        <translation>die Richtungen lagen alle auf einer Seite (Streuung {spread} &lt; {needed})</translation>
    </message>
    <message>
        <source>residual {residual} uT is large: move away from steel and electronics and repeat</source>
        <translation>Restfehler {residual} µT ist groß: gehen Sie weg von Stahl und Elektrogeräten und wiederholen Sie den Schritt</translation>
    </message>
    <message>
        <source>no still period found: start the calibration with the hand still on the table</source>
        <translation>keine Ruhephase gefunden: beginnen Sie die Kalibrierung mit der Hand ruhig auf dem Tisch</translation>
    </message>
    <message>
        <source>found {found} still poses, need 6: hold each pose still for {seconds} s</source>
        <translation>{found} ruhige Haltungen gefunden, nötig sind 6: halten Sie jede Haltung {seconds} s ruhig</translation>
    </message>
    <message>
        <source>{segment} gyroscope: {problem}</source>
        <translation>{segment}, Drehratensensor: {problem}</translation>
    </message>
    <message>
        <source>{segment} accelerometer: {problem}</source>
        <translation>{segment}, Beschleunigungssensor: {problem}</translation>
    </message>
    <message>
        <source>{segment} magnetometer: {problem}</source>
        <translation>{segment}, Magnetfeldsensor: {problem}</translation>
    </message>
    <message>
        <source>{path}: no such recording</source>
        <translation>{path}: diese Aufnahme gibt es nicht</translation>
    </message>
    <message>
        <source>{path}: not a glove-rehab recording (not an .npz archive: damaged, cut short, or another kind of file)</source>
        <translation>{path}: keine Glove-Rehab-Aufnahme (kein .npz-Archiv: beschädigt, unvollständig oder eine andere Art Datei)</translation>
    </message>
    <message>
        <source>{path}: not a readable recording, damaged or not .npz ({error})</source>
        <translation>{path}: Aufnahme nicht lesbar, beschädigt oder kein .npz ({error})</translation>
    </message>
    <message>
        <source>{path}: recording format version {version}; this program reads {reads}</source>
        <translation>{path}: Aufnahmeformat Version {version}; dieses Programm liest Version {reads}</translation>
    </message>
    <message>
        <source>This glove is for the left hand. Today&apos;s exercise is for the right hand: put on the right-hand glove, or choose the left hand.</source>
        <translation>Dieser Handschuh ist für die linke Hand. Die Übung heute ist für die rechte Hand. Ziehen Sie den Handschuh für die rechte Hand an, oder wählen Sie die linke Hand.</translation>
    </message>
    <message>
        <source>This glove is for the right hand. Today&apos;s exercise is for the left hand: put on the left-hand glove, or choose the right hand.</source>
        <translation>Dieser Handschuh ist für die rechte Hand. Die Übung heute ist für die linke Hand. Ziehen Sie den Handschuh für die linke Hand an, oder wählen Sie die rechte Hand.</translation>
    </message>
    <message>
        <source>back of the hand</source>
        <translation>Handrücken</translation>
    </message>
    <message>
        <source>thumb, base in the palm</source>
        <translation>Daumen, Ansatz in der Handfläche</translation>
    </message>
    <message>
        <source>thumb, first bone</source>
        <translation>Daumen, erstes Glied</translation>
    </message>
    <message>
        <source>thumb, tip bone</source>
        <translation>Daumen, Endglied</translation>
    </message>
    <message>
        <source>index finger, first bone</source>
        <translation>Zeigefinger, erstes Glied</translation>
    </message>
    <message>
        <source>index finger, middle bone</source>
        <translation>Zeigefinger, Mittelglied</translation>
    </message>
    <message>
        <source>index finger, tip bone</source>
        <translation>Zeigefinger, Endglied</translation>
    </message>
    <message>
        <source>middle finger, first bone</source>
        <translation>Mittelfinger, erstes Glied</translation>
    </message>
    <message>
        <source>middle finger, middle bone</source>
        <translation>Mittelfinger, Mittelglied</translation>
    </message>
    <message>
        <source>middle finger, tip bone</source>
        <translation>Mittelfinger, Endglied</translation>
    </message>
    <message>
        <source>ring finger, first bone</source>
        <translation>Ringfinger, erstes Glied</translation>
    </message>
    <message>
        <source>ring finger, middle bone</source>
        <translation>Ringfinger, Mittelglied</translation>
    </message>
    <message>
        <source>ring finger, tip bone</source>
        <translation>Ringfinger, Endglied</translation>
    </message>
    <message>
        <source>little finger, first bone</source>
        <translation>kleiner Finger, erstes Glied</translation>
    </message>
    <message>
        <source>little finger, middle bone</source>
        <translation>kleiner Finger, Mittelglied</translation>
    </message>
    <message>
        <source>little finger, tip bone</source>
        <translation>kleiner Finger, Endglied</translation>
    </message>
    <message>
        <source>base in the palm</source>
        <extracomment>Which bone of its digit a segment is, in plain words (the second half of its display name), marked alone too: the calibration wizard says the digit in its own words and the bone beside it.</extracomment>
        <translation>Ansatz in der Handfläche</translation>
    </message>
    <message>
        <source>first bone</source>
        <translation>erstes Glied</translation>
    </message>
    <message>
        <source>middle bone</source>
        <translation>Mittelglied</translation>
    </message>
    <message>
        <source>tip bone</source>
        <translation>Endglied</translation>
    </message>
    <message>
        <source>the calibration is for {n} IMUs, this glove has {glove_n}</source>
        <translation>die Kalibrierung ist für {n} Sensoren, dieser Handschuh hat {glove_n}</translation>
    </message>
    <message>
        <source>no reference pose in the first {seconds} s: start with the hand flat on the table and still for at least a second</source>
        <extracomment>(S,) bool, the IMUs whose heading came from the hand model at the reference pose (set with it). (S,) rad, the turn about the vertical given to each IMU&apos;s (canonical) orientation for that. The in-session accelerometer fit of a glove without a calibration (None with one, or when off).</extracomment>
        <translation>keine Ausgangshaltung in den ersten {seconds} s: legen Sie die Hand zu Beginn flach auf den Tisch und halten Sie sie mindestens eine Sekunde ruhig</translation>
    </message>
    <message>
        <source>the recording ended before a reference pose was found: it needs the hand still and flat at the start</source>
        <translation>die Aufnahme endete, bevor eine Ausgangshaltung gefunden wurde: die Hand muss zu Beginn flach und ruhig liegen</translation>
    </message>
    <message>
        <source>the glove speaks wire protocol {version}; this program reads {major}.x (update the glove firmware)</source>
        <translation>der Handschuh spricht Protokoll {version}; dieses Programm liest {major}.x (bringen Sie die Software des Handschuhs auf den neuesten Stand)</translation>
    </message>
    <message>
        <source>the glove speaks wire protocol {version}; this program reads {major}.x (update glove-rehab)</source>
        <translation>der Handschuh spricht Protokoll {version}; dieses Programm liest {major}.x (bringen Sie Glove Rehab auf den neuesten Stand)</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbindet</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>verloren</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>verbindet neu</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>beendet</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>the glove changed: {old} ({old_layout}, {old_n} IMUs) became {new} ({new_layout}, {new_n} IMUs); start a new session</source>
        <translation>der Handschuh hat gewechselt: aus {old} ({old_layout}, {old_n} Sensoren) wurde {new} ({new_layout}, {new_n} Sensoren); beginnen Sie eine neue Sitzung</translation>
    </message>
    <message>
        <source>state {state}; {bytes} bytes read, {crc} CRC errors, {decode} decode errors, {refused} refused</source>
        <translation>Zustand {state}; {bytes} Bytes gelesen, {crc} Prüfsummenfehler, {decode} Lesefehler, {refused} abgelehnt</translation>
    </message>
    <message>
        <source>{port}: {message}</source>
        <translation>{port}: {message}</translation>
    </message>
    <message>
        <source>{message}; last error: {error}</source>
        <translation>{message}; letzter Fehler: {error}</translation>
    </message>
    <message>
        <source>no hello from a glove on {port} within {seconds} s ({details}): is the glove plugged in and running the glove-rehab firmware?</source>
        <translation>kein Handschuh hat sich an {port} innerhalb von {seconds} s gemeldet ({details}): Ist der Handschuh eingesteckt und läuft darauf die Glove-Rehab-Software?</translation>
    </message>
    <message>
        <source>any matching port</source>
        <translation>einem passenden Anschluss</translation>
    </message>
    <message>
        <source>no valid message for {seconds} s</source>
        <translation>seit {seconds} s keine gültige Nachricht</translation>
    </message>
    <message>
        <source>cannot list serial ports: {error}</source>
        <translation>die seriellen Anschlüsse können nicht aufgelistet werden: {error}</translation>
    </message>
    <message>
        <source>no serial port with USB serial number {serial}</source>
        <translation>kein serieller Anschluss mit der USB-Seriennummer {serial}</translation>
    </message>
    <message>
        <source>no serial port with USB id {usb_id}</source>
        <translation>kein serieller Anschluss mit der USB-Kennung {usb_id}</translation>
    </message>
    <message>
        <source>cannot open {port}: {error}</source>
        <translation>{port} kann nicht geöffnet werden: {error}</translation>
    </message>
</context>
<context>
    <name>goal</name>
    <message>
        <source>This week {met} of {goal} days</source>
        <translation>Diese Woche {met} von {goal} Tagen</translation>
    </message>
    <message>
        <source>goal reached</source>
        <translation>Ziel erreicht</translation>
    </message>
    <message>
        <source>streak {days}, {weeks}</source>
        <translation>Serie {days}, {weeks}</translation>
    </message>
    <message>
        <source>from your home program</source>
        <translation>aus Ihrem Heimprogramm</translation>
    </message>
    <message>
        <source>a default goal</source>
        <translation>ein Standardziel</translation>
    </message>
    <message>
        <source>, {n} sessions each day</source>
        <translation>, {n} Sitzungen pro Tag</translation>
    </message>
    <message>
        <source>Goal: {days} a week{per_day} ({source})</source>
        <translation>Ziel: {days} pro Woche{per_day} ({source})</translation>
    </message>
    <message>
        <source>This week: {met} of {goal} days done</source>
        <translation>Diese Woche: {met} von {goal} Tagen geschafft</translation>
    </message>
    <message>
        <source>goal reached!</source>
        <translation>Ziel erreicht!</translation>
    </message>
    <message>
        <source>Streak: {weeks} in a row with the goal reached, {days} in a row exercised</source>
        <translation>Serie: {weeks} in Folge mit erreichtem Ziel, {days} in Folge geübt</translation>
    </message>
    <message>
        <source>exercise today to keep it going</source>
        <translation>üben Sie heute, damit sie weitergeht</translation>
    </message>
    <message>
        <source>start one today</source>
        <translation>beginnen Sie heute eine</translation>
    </message>
    <message>
        <source>Mo</source>
        <translation>Mo</translation>
    </message>
    <message>
        <source>Tu</source>
        <translation>Di</translation>
    </message>
    <message>
        <source>We</source>
        <translation>Mi</translation>
    </message>
    <message>
        <source>Th</source>
        <translation>Do</translation>
    </message>
    <message>
        <source>Fr</source>
        <translation>Fr</translation>
    </message>
    <message>
        <source>Sa</source>
        <translation>Sa</translation>
    </message>
    <message>
        <source>Su</source>
        <translation>So</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 Tag</translation>
    </message>
    <message>
        <source>{n} days</source>
        <translation>{n} Tage</translation>
    </message>
    <message>
        <source>1 week</source>
        <translation>1 Woche</translation>
    </message>
    <message>
        <source>{n} weeks</source>
        <translation>{n} Wochen</translation>
    </message>
</context>
<context>
    <name>grades</name>
    <message>
        <source>excellent</source>
        <translation>sehr gut</translation>
    </message>
    <message>
        <source>good</source>
        <translation>gut</translation>
    </message>
    <message>
        <source>fair</source>
        <translation>mäßig</translation>
    </message>
    <message>
        <source>poor</source>
        <translation>schwach</translation>
    </message>
</context>
<context>
    <name>joints</name>
    <message>
        <source>estimated</source>
        <translation>geschätzt</translation>
    </message>
    <message>
        <source>thumb</source>
        <translation>Daumen</translation>
    </message>
    <message>
        <source>index</source>
        <translation>Zeigefinger</translation>
    </message>
    <message>
        <source>middle</source>
        <translation>Mittelfinger</translation>
    </message>
    <message>
        <source>ring</source>
        <translation>Ringfinger</translation>
    </message>
    <message>
        <source>little</source>
        <translation>kleiner Finger</translation>
    </message>
    <message>
        <source>{digit} {joint} flexion</source>
        <translation>{digit} {joint} Beugung</translation>
    </message>
    <message>
        <source>{digit} {joint} abduction</source>
        <translation>{digit} {joint} Abspreizung</translation>
    </message>
    <message>
        <source>{joint} flexion</source>
        <translation>{joint} Beugung</translation>
    </message>
    <message>
        <source>{joint} abduction</source>
        <translation>{joint} Abspreizung</translation>
    </message>
</context>
<context>
    <name>marks</name>
    <message>
        <source>Connected</source>
        <translation>Verbunden</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbindet…</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>Verloren</translation>
    </message>
    <message>
        <source>Reconnecting…</source>
        <translation>Verbindet neu…</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>Beendet</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <source>Good</source>
        <translation>Gut</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfen</translation>
    </message>
</context>
<context>
    <name>norms</name>
    <message>
        <source>the unaffected left hand, session {session}</source>
        <translation>die nicht betroffene linke Hand, Sitzung {session}</translation>
    </message>
    <message>
        <source>the unaffected right hand, session {session}</source>
        <translation>die nicht betroffene rechte Hand, Sitzung {session}</translation>
    </message>
    <message>
        <source>mixed: {sources}</source>
        <translation>gemischt: {sources}</translation>
    </message>
    <message>
        <source>published norm ({degrees} deg)</source>
        <translation>veröffentlichter Normwert ({degrees} Grad)</translation>
    </message>
    <message>
        <source>given norm</source>
        <translation>vorgegebener Normwert</translation>
    </message>
</context>
<context>
    <name>programs</name>
    <message>
        <source>week (Monday)</source>
        <translation>Woche (Montag)</translation>
    </message>
    <message>
        <source>sessions done / prescribed</source>
        <translation>Sitzungen gemacht / verordnet</translation>
    </message>
    <message>
        <source>adherence</source>
        <translation>Therapietreue</translation>
    </message>
    <message>
        <source>stopped early (not counted)</source>
        <translation>früh beendet (nicht gezählt)</translation>
    </message>
    <message>
        <source>note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>from</source>
        <translation>von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>exercises (sets x repetitions, targets)</source>
        <translation>Übungen (Sätze x Wiederholungen, Ziele)</translation>
    </message>
    <message>
        <source>sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>state</source>
        <translation>Stand</translation>
    </message>
    <message>
        <source>target TAM {deg} deg</source>
        <translation>Ziel-TAM {deg} Grad</translation>
    </message>
    <message>
        <source>target success {percent} %</source>
        <translation>Ziel-Erfolg {percent} %</translation>
    </message>
    <message>
        <source>withdrawn {date}</source>
        <translation>zurückgezogen am {date}</translation>
    </message>
    <message>
        <source>set {date}</source>
        <translation>festgelegt am {date}</translation>
    </message>
    <message>
        <source>by {author}</source>
        <translation>von {author}</translation>
    </message>
    <message>
        <source>at the clinic</source>
        <translation>in der Klinik</translation>
    </message>
    <message>
        <source>replaced from {date}</source>
        <translation>ersetzt ab {date}</translation>
    </message>
    <message>
        <source>this week, so far</source>
        <translation>diese Woche, bis jetzt</translation>
    </message>
    <message>
        <source>revised (the earlier figure is kept in the database)</source>
        <translation>geändert (der frühere Wert bleibt in der Datenbank)</translation>
    </message>
    <message>
        <source>No program is in force today.</source>
        <translation>Heute gilt kein Programm.</translation>
    </message>
    <message>
        <source>Program in force since {start} until {end}</source>
        <translation>Programm gültig vom {start} bis {end}</translation>
    </message>
    <message>
        <source>Program in force since {start}</source>
        <translation>Programm gültig seit {start}</translation>
    </message>
    <message>
        <source>{exercises}; {per_day} session(s) of each a day, {days} day(s) a week.</source>
        <translation>{exercises}; {per_day} Sitzung(en) je Übung pro Tag, {days} Tag(e) pro Woche.</translation>
    </message>
    <message>
        <source>Notes: {notes}</source>
        <translation>Hinweise: {notes}</translation>
    </message>
    <message>
        <source>Targets, against what the glove measured:</source>
        <translation>Ziele, verglichen mit dem, was der Handschuh gemessen hat:</translation>
    </message>
    <message>
        <source>Adherence per week, Monday to Sunday in the patient&apos;s calendar ({zone}): sessions done of the sessions prescribed. A session is done when it ran the prescribed exercise to its end with at least the prescribed sets x repetitions in which the glove measured a movement; each day counts at most the sessions prescribed for it, each week at most its days per week. A session stopped early, or with fewer repetitions, is counted apart and not as done.</source>
        <translation>Therapietreue pro Woche, Montag bis Sonntag im Kalender des Patienten ({zone}): gemachte von den verordneten Sitzungen. Eine Sitzung ist gemacht, wenn die verordnete Übung bis zum Ende lief, mit mindestens den verordneten Sätzen x Wiederholungen, in denen der Handschuh eine Bewegung gemessen hat; jeder Tag zählt höchstens die für ihn verordneten Sitzungen, jede Woche höchstens ihre Tage pro Woche. Eine früh beendete Sitzung, oder eine mit weniger Wiederholungen, wird getrennt gezählt und nicht als gemacht.</translation>
    </message>
    <message>
        <source>{per_day} a day, {days} days a week</source>
        <translation>{per_day} pro Tag, {days} Tage pro Woche</translation>
    </message>
    <message>
        <source>{exercise}, {first} to {last}</source>
        <translation>{exercise}, {first} bis {last}</translation>
    </message>
    <message>
        <source>{head}: no session, nothing to compare with the targets</source>
        <translation>{head}: keine Sitzung, nichts mit den Zielen zu vergleichen</translation>
    </message>
    <message>
        <source>success {ok} of {n} repetitions with a movement ({rate}), target {target} %</source>
        <translation>Erfolg bei {ok} von {n} Wiederholungen mit Bewegung ({rate}), Ziel {target} %</translation>
    </message>
    <message>
        <source>mean TAM not measured, target {target} deg</source>
        <translation>mittlerer TAM nicht gemessen, Ziel {target} Grad</translation>
    </message>
    <message>
        <source>mean TAM about {tam} deg (estimated), target {target} deg</source>
        <translation>mittlerer TAM etwa {tam} Grad (geschätzt), Ziel {target} Grad</translation>
    </message>
    <message>
        <source>mean TAM {tam} deg, target {target} deg</source>
        <translation>mittlerer TAM {tam} Grad, Ziel {target} Grad</translation>
    </message>
    <message>
        <source>{head} ({n} session(s))</source>
        <translation>{head} ({n} Sitzung(en))</translation>
    </message>
    <message>
        <source>{sets} sets of {repetitions} make {n} repetitions in one session; at most {most} (the most one session runs in the window): prescribe more sessions a day instead</source>
        <translation>{sets} Sätze mit {repetitions} ergeben {n} Wiederholungen in einer Sitzung; höchstens {most} (mehr läuft in einer Sitzung nicht): verordnen Sie stattdessen mehr Sitzungen pro Tag</translation>
    </message>
    <message>
        <source>a program needs at least one exercise</source>
        <translation>ein Programm braucht mindestens eine Übung</translation>
    </message>
    <message>
        <source>the program ends ({end}) before it starts ({start})</source>
        <translation>das Programm endet ({end}), bevor es beginnt ({start})</translation>
    </message>
</context>
<context>
    <name>protocols</name>
    <message>
        <source>Fist clench</source>
        <translation>Faust schließen</translation>
    </message>
    <message>
        <source>Index point (&quot;number one&quot;)</source>
        <translation>Mit dem Zeigefinger zeigen („Nummer eins“)</translation>
    </message>
    <message>
        <source>Range of motion: open and close every finger fully</source>
        <translation>Beweglichkeit: jeden Finger ganz öffnen und schließen</translation>
    </message>
    <message>
        <source>Lay your hand flat on the table, fingers straight and together, and keep it still.</source>
        <translation>Legen Sie die Hand flach auf den Tisch, die Finger gestreckt und zusammen. Halten Sie sie ruhig.</translation>
    </message>
    <message>
        <source>Relax your hand on the table.</source>
        <translation>Lassen Sie die Hand locker auf dem Tisch liegen.</translation>
    </message>
    <message>
        <source>Relax your hand.</source>
        <translation>Entspannen Sie die Hand.</translation>
    </message>
    <message>
        <source>Make a fist: close all your fingers, thumb over them. Go!</source>
        <translation>Machen Sie eine Faust: Schließen Sie alle Finger, den Daumen darüber. Los!</translation>
    </message>
    <message>
        <source>Close your hand as tightly as you can: bend every finger fully. Go!</source>
        <translation>Schließen Sie die Hand so fest Sie können: Beugen Sie jeden Finger ganz. Los!</translation>
    </message>
    <message>
        <source>Open your hand as wide as you can: straighten and spread every finger. Go!</source>
        <translation>Öffnen Sie die Hand so weit Sie können: Strecken und spreizen Sie jeden Finger. Los!</translation>
    </message>
    <message>
        <source>Point with your index finger: curl the other fingers in, keep the index straight. Go!</source>
        <translation>Zeigen Sie mit dem Zeigefinger: Beugen Sie die anderen Finger ein. Der Zeigefinger bleibt gestreckt. Los!</translation>
    </message>
    <message>
        <source>Hold it.</source>
        <translation>Halten Sie.</translation>
    </message>
    <message>
        <source>Open your hand and relax.</source>
        <translation>Öffnen Sie die Hand und entspannen Sie sich.</translation>
    </message>
    <message>
        <source>Rest.</source>
        <translation>Pause.</translation>
    </message>
    <message>
        <source>Rest for a moment. Set {next} of {sets} starts soon.</source>
        <translation>Ruhen Sie sich kurz aus. Satz {next} von {sets} beginnt gleich.</translation>
    </message>
    <message>
        <source>Catch the notes (game)</source>
        <extracomment>The notes game&apos;s title and cue sentences (assessment.games.notes.TITLE, INSTRUCTIONS), shown like a protocol&apos;s.</extracomment>
        <translation>Noten fangen (Spiel)</translation>
    </message>
    <message>
        <source>A note! Close your hand to catch it.</source>
        <translation>Eine Note! Schließen Sie die Hand, um sie zu fangen.</translation>
    </message>
    <message>
        <source>Open your hand.</source>
        <translation>Öffnen Sie die Hand.</translation>
    </message>
    <message>
        <source>Get ready for the next note.</source>
        <translation>Machen Sie sich bereit für die nächste Note.</translation>
    </message>
</context>
<context>
    <name>repetitions</name>
    <message>
        <source>no movement detected</source>
        <translation>keine Bewegung erkannt</translation>
    </message>
    <message>
        <source>started too late: {reaction} s after the cue (at most {most} s)</source>
        <translation>zu spät begonnen: {reaction} s nach dem Signal (höchstens {most} s)</translation>
    </message>
    <message>
        <source>did not hold the gesture: {held} s (at least {least} s)</source>
        <translation>die Haltung nicht lange genug gehalten: {held} s (mindestens {least} s)</translation>
    </message>
    <message>
        <source>the other fingers moved too: individuation {individuation} (at least {least})</source>
        <translation>die anderen Finger haben sich mitbewegt: Trennung {individuation} (mindestens {least})</translation>
    </message>
    <message>
        <source>moved the other way: the hand opened instead of closing</source>
        <extracomment>Several reasons of one repetition are joined with this.</extracomment>
        <translation>in die andere Richtung bewegt: die Hand hat sich geöffnet statt geschlossen</translation>
    </message>
    <message>
        <source>moved the other way: the hand closed instead of opening</source>
        <translation>in die andere Richtung bewegt: die Hand hat sich geschlossen statt geöffnet</translation>
    </message>
    <message>
        <source>did not reach the target: {percent} % of the asked-for closing (at least {least} %)</source>
        <translation>Ziel nicht erreicht: {percent} % des verlangten Schließens (mindestens {least} %)</translation>
    </message>
    <message>
        <source>did not reach the target: {percent} % of the asked-for opening (at least {least} %)</source>
        <translation>Ziel nicht erreicht: {percent} % des verlangten Öffnens (mindestens {least} %)</translation>
    </message>
</context>
<context>
    <name>sessions</name>
    <message>
        <source>stopped before the end</source>
        <translation>vor dem Ende beendet</translation>
    </message>
    <message>
        <source>the glove stream ended before the protocol did</source>
        <translation>die Daten des Handschuhs endeten vor der Übung</translation>
    </message>
    <message>
        <source>stopped by an error</source>
        <translation>durch einen Fehler beendet</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>the hand never held still for the calibration</source>
        <translation>die Hand lag für die Kalibrierung nie ruhig</translation>
    </message>
    <message>
        <source>the protocol stopped early</source>
        <translation>die Übung endete zu früh</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>die Festplatte ist voll</translation>
    </message>
    <message>
        <source>the disk reported an input/output error</source>
        <translation>die Festplatte meldet einen Lese- oder Schreibfehler</translation>
    </message>
    <message>
        <source>the database could not be written ({error})</source>
        <translation>die Datenbank konnte nicht geschrieben werden ({error})</translation>
    </message>
    <message>
        <source>Recording stopped: {message} ({path}). {saved} frames were saved; the last {held} frames ({seconds} s) were not. Free some space or check the disk, then start a new session.</source>
        <translation>Aufnahme gestoppt: {message} ({path}). {saved} Messungen wurden gespeichert, die letzten {held} Messungen ({seconds} s) nicht. Schaffen Sie Platz oder prüfen Sie die Festplatte und beginnen Sie dann eine neue Sitzung.</translation>
    </message>
</context>
<context>
    <name>speech</name>
    <message>
        <source>spoken cues are switched off for this run</source>
        <translation>Sprachansagen sind für diesen Start ausgeschaltet</translation>
    </message>
    <message>
        <source>the espeak-ng program is not installed</source>
        <translation>das Programm espeak-ng ist nicht installiert</translation>
    </message>
    <message>
        <source>Qt&apos;s text-to-speech (PySide6-Addons) is not installed or has no engine</source>
        <translation>Qts Sprachausgabe (PySide6-Addons) ist nicht installiert oder hat keine Engine</translation>
    </message>
    <message>
        <source>no speech on this machine: install espeak-ng, or Qt&apos;s text-to-speech (pip install &apos;glove-rehab[speech]&apos;)</source>
        <translation>keine Sprachausgabe auf diesem Computer: Installieren Sie espeak-ng oder Qts Sprachausgabe (pip install &apos;glove-rehab[speech]&apos;)</translation>
    </message>
</context>
<context>
    <name>summaries</name>
    <message>
        <source>no published norm</source>
        <translation>keine veröffentlichte Norm</translation>
    </message>
    <message>
        <source>arc {arc}</source>
        <translation>Bogen {arc}</translation>
    </message>
    <message>
        <source>{low} to {high} (arc {arc})</source>
        <translation>{low} bis {high} (Bogen {arc})</translation>
    </message>
    <message>
        <source>incomplete: {why}</source>
        <translation>unvollständig: {why}</translation>
    </message>
    <message>
        <source>ended early</source>
        <translation>früh beendet</translation>
    </message>
    <message>
        <source>failed: {why}</source>
        <translation>fehlgeschlagen: {why}</translation>
    </message>
    <message>
        <source>{n} frames lost ({seconds} s)</source>
        <translation>{n} Messungen verloren ({seconds} s)</translation>
    </message>
    <message>
        <source>glove reconnected {n}×</source>
        <translation>Handschuh {n}× neu verbunden</translation>
    </message>
    <message>
        <source>{seconds} s of magnetic disturbance</source>
        <translation>{seconds} s magnetische Störung</translation>
    </message>
    <message>
        <source>Total active motion</source>
        <translation>Aktive Gesamtbeweglichkeit (TAM)</translation>
    </message>
    <message>
        <source>% of normal</source>
        <translation>% der Norm</translation>
    </message>
    <message>
        <source>Active range of motion</source>
        <translation>Aktiver Bewegungsumfang</translation>
    </message>
    <message>
        <source>Repetitions that reached the target</source>
        <translation>Wiederholungen mit erreichtem Ziel</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Höchstgeschwindigkeit</translation>
    </message>
    <message>
        <source>Smoothness (SPARC, closer to 0 is smoother)</source>
        <translation>Flüssigkeit (SPARC, näher an 0 ist flüssiger)</translation>
    </message>
    <message>
        <source>Reaction time</source>
        <translation>Reaktionszeit</translation>
    </message>
    <message>
        <source>hand not recorded</source>
        <translation>Hand nicht erfasst</translation>
    </message>
    <message>
        <source>left hand</source>
        <translation>linke Hand</translation>
    </message>
    <message>
        <source>right hand</source>
        <translation>rechte Hand</translation>
    </message>
    <message>
        <source>{hand} (affected)</source>
        <translation>{hand} (betroffen)</translation>
    </message>
    <message>
        <source>{hand} (unaffected)</source>
        <translation>{hand} (nicht betroffen)</translation>
    </message>
    <message>
        <source>score {score}, {caught} of {targets} notes caught</source>
        <translation>{score} Punkte, {caught} von {targets} Noten gefangen</translation>
    </message>
    <message>
        <source>{x} deg (SD not recorded)</source>
        <translation>{x} Grad (SD nicht erfasst)</translation>
    </message>
    <message>
        <source>about {x} +/- {sd} deg (estimated)</source>
        <translation>etwa {x} +/- {sd} Grad (geschätzt)</translation>
    </message>
    <message>
        <source>{x} +/- {sd} deg</source>
        <translation>{x} +/- {sd} Grad</translation>
    </message>
    <message>
        <source>no repetition with movement</source>
        <translation>keine Wiederholung mit Bewegung</translation>
    </message>
    <message>
        <source>{k} of {n} ({rate} %, 95 % CI {low}-{high} %)</source>
        <translation>{k} von {n} ({rate} %, 95-%-KI {low}-{high} %)</translation>
    </message>
    <message>
        <source>{n} without movement</source>
        <translation>{n} ohne Bewegung</translation>
    </message>
    <message>
        <source>success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <source>not successful</source>
        <translation>nicht erfolgreich</translation>
    </message>
    <message>
        <source>no movement detected</source>
        <translation>keine Bewegung erkannt</translation>
    </message>
    <message>
        <source>reason not recorded</source>
        <translation>Grund nicht erfasst</translation>
    </message>
    <message>
        <source>not graded (the exercise does not ask for both full flexion and full extension)</source>
        <translation>nicht eingestuft (die Übung verlangt nicht volle Beugung und volle Streckung)</translation>
    </message>
    <message>
        <source>{grade} (grading not recorded)</source>
        <translation>{grade} (Einstufung nicht erfasst)</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>nicht erfasst</translation>
    </message>
</context>
</TS>
