<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES" sourcelanguage="en">
<context>
    <name>AboutDialog</name>
    <message>
        <source>Patient data stays on this computer: nothing is sent anywhere. The session database and every recording, calibration, export and report the program writes are readable by you only.</source>
        <translation>Los datos de los pacientes se quedan en este ordenador: no se envía nada. La base de datos de sesiones y cada grabación, calibración, exportación e informe que escribe el programa solo los puede leer usted.</translation>
    </message>
    <message>
        <source>Hand rehabilitation at home after stroke, with an IMU data glove.</source>
        <translation>Rehabilitación de la mano en casa tras un ictus, con un guante de sensores.</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>Carpeta de datos:</translation>
    </message>
    <message>
        <source>Session database:</source>
        <translation>Base de datos de sesiones:</translation>
    </message>
    <message>
        <source>Settings:</source>
        <translation>Ajustes:</translation>
    </message>
    <message>
        <source>Privacy:</source>
        <translation>Privacidad:</translation>
    </message>
    <message>
        <source>About {program}</source>
        <translation>Acerca de {program}</translation>
    </message>
    <message>
        <source>about</source>
        <translation>acerca de</translation>
    </message>
</context>
<context>
    <name>AdherenceTable</name>
    <message>
        <source>Week of
(Monday)</source>
        <translation>Semana del
(lunes)</translation>
    </message>
    <message>
        <source>Sessions done /
prescribed</source>
        <translation>Sesiones hechas /
prescritas</translation>
    </message>
    <message>
        <source>Adherence</source>
        <translation>Adherencia</translation>
    </message>
    <message>
        <source>Stopped early
(not counted)</source>
        <translation>Parada antes
(no cuenta)</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>adherence per week</source>
        <translation>adherencia por semana</translation>
    </message>
    <message>
        <source>A session counts when it ran the prescribed exercise to its end with at least the prescribed sets × repetitions, in each of which the glove measured a movement; each day counts at most its sessions, each week at most its days. Weeks run Monday to Sunday in the patient&apos;s calendar.</source>
        <translation>Una sesión cuenta cuando hizo el ejercicio prescrito hasta el final, con al menos las series × repeticiones prescritas, y el guante midió un movimiento en cada una; cada día cuenta como mucho sus sesiones, cada semana como mucho sus días. Las semanas van de lunes a domingo en el calendario del paciente.</translation>
    </message>
    <message>
        <source>Cannot read the program: {reason}</source>
        <translation>No se puede leer el programa: {reason}</translation>
    </message>
    <message>
        <source>No home program set for this patient.</source>
        <translation>Este paciente no tiene programa en casa.</translation>
    </message>
    <message>
        <source>No program in force today.</source>
        <translation>Hoy no hay ningún programa vigente.</translation>
    </message>
    <message>
        <source>Program in force since {start}: {exercises}; {per_day} a day, {days} days a week.</source>
        <translation>Programa vigente desde el {start}: {exercises}; {per_day} al día, {days} días a la semana.</translation>
    </message>
    <message>
        <source>this week, so far</source>
        <translation>esta semana, hasta ahora</translation>
    </message>
    <message>
        <source>revised: the earlier figure is kept</source>
        <translation>revisado: se conserva la cifra anterior</translation>
    </message>
</context>
<context>
    <name>CalibrationView</name>
    <message>
        <source>Keep still</source>
        <translation>Quieta</translation>
    </message>
    <message>
        <source>Lay your hand flat on the table and keep it completely still.</source>
        <translation>Ponga la mano plana sobre la mesa y manténgala totalmente quieta.</translation>
    </message>
    <message>
        <source>Six poses</source>
        <translation>Seis posturas</translation>
    </message>
    <message>
        <source>Hold the hand still in six poses: flat, palm up, thumb up, thumb down, fingers up, fingers down. Hold each for three seconds.</source>
        <translation>Mantenga la mano quieta en seis posturas: plana, palma arriba, pulgar arriba, pulgar abajo, dedos arriba, dedos abajo. Mantenga cada una tres segundos.</translation>
    </message>
    <message>
        <source>Figure of eight</source>
        <translation>Un ocho</translation>
    </message>
    <message>
        <source>Draw a slow, large figure of eight in the air, turning the forearm over as you go, away from metal and electronics.</source>
        <translation>Dibuje en el aire un ocho grande y lento, girando el antebrazo, lejos de metales y aparatos electrónicos.</translation>
    </message>
    <message>
        <source>Flat again</source>
        <translation>Plana otra vez</translation>
    </message>
    <message>
        <source>Lay the hand flat on the table again, fingers straight and together.</source>
        <translation>Ponga otra vez la mano plana sobre la mesa, con los dedos rectos y juntos.</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Calibrar</translation>
    </message>
    <message>
        <source>Calibrate the glove</source>
        <translation>Calibrar el guante</translation>
    </message>
    <message>
        <source>Once per glove, or when it has been stored somewhere new. Takes about a minute and a half.</source>
        <translation>Una vez por guante, o cuando se ha guardado en otro sitio. Dura un minuto y medio más o menos.</translation>
    </message>
    <message>
        <source>instruction</source>
        <translation>instrucción</translation>
    </message>
    <message>
        <source>calibration result</source>
        <translation>resultado de la calibración</translation>
    </message>
    <message>
        <source>Start calibration  ▶</source>
        <translation>Empezar la calibración  ▶</translation>
    </message>
    <message>
        <source>Cancel  ■</source>
        <translation>Cancelar  ■</translation>
    </message>
    <message>
        <source>Connecting to the glove…</source>
        <translation>Conectando con el guante…</translation>
    </message>
    <message>
        <source>✔ Calibration stored for this glove. Every step was good.</source>
        <translation>✔ Calibración guardada para este guante. Todos los pasos salieron bien.</translation>
    </message>
    <message>
        <source>⚠ Calibration stored, but some steps should be repeated when you can (see above).</source>
        <translation>⚠ Calibración guardada, pero conviene repetir algunos pasos cuando pueda (vea arriba).</translation>
    </message>
    <message>
        <source>Calibration not stored.</source>
        <translation>Calibración no guardada.</translation>
    </message>
    <message>
        <source>Repeat the steps marked Repeat, then press Start calibration.</source>
        <translation>Repita los pasos marcados con «Repetir» y pulse «Empezar la calibración».</translation>
    </message>
</context>
<context>
    <name>ClinicOverviewView</name>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Last session</source>
        <translation>Última sesión</translation>
    </message>
    <message>
        <source>Sessions
this week</source>
        <translation>Sesiones
(semana)</translation>
    </message>
    <message>
        <source>Adherence
this week</source>
        <translation>Adherencia
(semana)</translation>
    </message>
    <message>
        <source>TAM, last 7 days
(% of norm)</source>
        <translation>TAM, 7 días
(% norma)</translation>
    </message>
    <message>
        <source>TAM trend,
last 4 weeks</source>
        <translation>Tendencia TAM,
4 semanas</translation>
    </message>
    <message>
        <source>Needs attention</source>
        <translation>Atención</translation>
    </message>
    <message>
        <source>declining</source>
        <translation>empeora</translation>
    </message>
    <message>
        <source>missed sessions</source>
        <translation>sesiones perdidas</translation>
    </message>
    <message>
        <source>data quality</source>
        <translation>calidad de los datos</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>today</source>
        <translation>hoy</translation>
    </message>
    <message>
        <source>1 day ago</source>
        <translation>hace 1 día</translation>
    </message>
    <message>
        <source>{n} days ago</source>
        <translation>hace {n} días</translation>
    </message>
    <message>
        <source>no program</source>
        <translation>sin programa</translation>
    </message>
    <message>
        <source>{done} of {prescribed}</source>
        <translation>{done} de {prescribed}</translation>
    </message>
    <message>
        <source>too few sessions</source>
        <translation>muy pocas sesiones</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>estable</translation>
    </message>
    <message>
        <source>rising {percent} % of norm a week</source>
        <translation>sube un {percent} % de la norma por semana</translation>
    </message>
    <message>
        <source>falling {percent} % of norm a week</source>
        <translation>baja un {percent} % de la norma por semana</translation>
    </message>
    <message>
        <source>no figure</source>
        <translation>sin dato</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nada</translation>
    </message>
    <message>
        <source>Glove Rehab: clinic overview</source>
        <translation>Glove Rehab: resumen de la clínica</translation>
    </message>
    <message>
        <source>Your patients</source>
        <translation>Sus pacientes</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>Cargando…</translation>
    </message>
    <message>
        <source>clinic overview status</source>
        <translation>estado del resumen de la clínica</translation>
    </message>
    <message>
        <source>assigned patients</source>
        <translation>pacientes asignados</translation>
    </message>
    <message>
        <source>&amp;Open the patient</source>
        <translation>&amp;Abrir el paciente</translation>
    </message>
    <message>
        <source>The chosen patient&apos;s progress, report and home program (Enter)</source>
        <translation>Progreso, informe y programa en casa del paciente elegido (Intro)</translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation>&amp;Recargar</translation>
    </message>
    <message>
        <source>Read the patients again from the clinic server (F5)</source>
        <translation>Leer otra vez los pacientes del servidor de la clínica (F5)</translation>
    </message>
    <message>
        <source>Loading from the clinic server…</source>
        <translation>Cargando del servidor de la clínica…</translation>
    </message>
    <message>
        <source>1 patient</source>
        <translation>1 paciente</translation>
    </message>
    <message>
        <source>{n} patients</source>
        <translation>{n} pacientes</translation>
    </message>
    <message>
        <source>{patients}, {n} needing attention; as of {when}.</source>
        <translation>{patients}, {n} requieren atención; a fecha de {when}.</translation>
    </message>
    <message>
        <source>No patients are assigned to you on this clinic server.</source>
        <translation>No tiene pacientes asignados en este servidor de la clínica.</translation>
    </message>
    <message>
        <source>Cannot read the clinic server: {reason}</source>
        <translation>No se puede leer el servidor de la clínica: {reason}</translation>
    </message>
</context>
<context>
    <name>ClinicPatientWindow</name>
    <message>
        <source>Glove Rehab: {code} {name} (clinic)</source>
        <translation>Glove Rehab: {code} {name} (clínica)</translation>
    </message>
    <message>
        <source>Reading this patient&apos;s sessions from the clinic server…</source>
        <translation>Leyendo las sesiones de este paciente del servidor de la clínica…</translation>
    </message>
    <message>
        <source>patient window status</source>
        <translation>estado de la ventana del paciente</translation>
    </message>
    <message>
        <source>Home &amp;program…</source>
        <translation>&amp;Programa en casa…</translation>
    </message>
    <message>
        <source>Set or change this patient&apos;s home program; it reaches their home at its next upload (Alt+P)</source>
        <translation>Fijar o cambiar el programa en casa de este paciente; llega a su casa en la próxima subida (Alt+P)</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Cerrar</translation>
    </message>
    <message>
        <source>Cannot read this patient from the clinic server: {error}</source>
        <translation>No se puede leer este paciente del servidor de la clínica: {error}</translation>
    </message>
    <message>
        <source>1 session from the clinic server, as uploaded by the patient&apos;s home.</source>
        <translation>1 sesión del servidor de la clínica, tal como la subió la casa del paciente.</translation>
    </message>
    <message>
        <source>{n} sessions from the clinic server, as uploaded by the patient&apos;s home.</source>
        <translation>{n} sesiones del servidor de la clínica, tal como las subió la casa del paciente.</translation>
    </message>
    <message>
        <source>A program you save here reaches the home at its next upload.</source>
        <translation>Un programa que guarde aquí llega a la casa en la próxima subida.</translation>
    </message>
    <message>
        <source>The program is saved on the clinic server; it reaches the patient&apos;s home at its next upload.</source>
        <translation>El programa está guardado en el servidor de la clínica; llega a la casa del paciente en la próxima subida.</translation>
    </message>
</context>
<context>
    <name>GameView</name>
    <message>
        <source>caught</source>
        <translation>atrapada</translation>
    </message>
    <message>
        <source>late</source>
        <translation>tarde</translation>
    </message>
    <message>
        <source>almost</source>
        <translation>casi</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>perdida</translation>
    </message>
    <message>
        <source>Caught</source>
        <translation>Atrapada</translation>
    </message>
    <message>
        <source>Late</source>
        <translation>Tarde</translation>
    </message>
    <message>
        <source>Almost</source>
        <translation>Casi</translation>
    </message>
    <message>
        <source>Missed</source>
        <translation>Perdida</translation>
    </message>
    <message>
        <source>Keep still</source>
        <translation>Quieta</translation>
    </message>
    <message>
        <source>Relax</source>
        <translation>Relájese</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Mantenga así</translation>
    </message>
    <message>
        <source>Open your hand</source>
        <translation>Abra la mano</translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation>Prepárese</translation>
    </message>
    <message>
        <source>{basis}: close your hand by {degrees}° within {seconds} s of each note.</source>
        <translation>{basis}: cierre la mano {degrees}° en menos de {seconds} s tras cada nota.</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Juego</translation>
    </message>
    <message>
        <source>Catch the notes</source>
        <translation>Atrape notas</translation>
    </message>
    <message>
        <source>notes</source>
        <translation>notas</translation>
    </message>
    <message>
        <source>Start  ▶   (Space)</source>
        <translation>Empezar  ▶  (Espacio)</translation>
    </message>
    <message>
        <source>Stop  ■   (Esc)</source>
        <translation>Parar  ■  (Esc)</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notas:</translation>
    </message>
    <message>
        <source>difficulty</source>
        <translation>dificultad</translation>
    </message>
    <message>
        <source>Press Space to start</source>
        <translation>Pulse Espacio para empezar</translation>
    </message>
    <message>
        <source>feedback</source>
        <translation>respuesta</translation>
    </message>
    <message>
        <source>Sit comfortably with your forearm on the table and the glove on.</source>
        <translation>Siéntese cómodamente, con el antebrazo sobre la mesa y el guante puesto.</translation>
    </message>
    <message>
        <source>instruction</source>
        <translation>instrucción</translation>
    </message>
    <message>
        <source>score</source>
        <translation>puntos</translation>
    </message>
    <message>
        <source>notes caught</source>
        <translation>notas atrapadas</translation>
    </message>
    <message>
        <source>summary</source>
        <translation>resumen</translation>
    </message>
    <message>
        <source>closing of your fingers</source>
        <translation>cierre de sus dedos</translation>
    </message>
    <message>
        <source>time</source>
        <translation>tiempo</translation>
    </message>
    <message>
        <source>now</source>
        <translation>ahora</translation>
    </message>
    <message>
        <source>close to here</source>
        <translation>cierre hasta aquí</translation>
    </message>
    <message>
        <source>next</source>
        <translation>siguiente</translation>
    </message>
    <message>
        <source>Choose a patient on the Start page first.</source>
        <translation>Elija primero un paciente en la página de Inicio.</translation>
    </message>
    <message>
        <source>Cannot read your sessions: {error}</source>
        <translation>No se pueden leer sus sesiones: {error}</translation>
    </message>
    <message>
        <source>Choose a patient first</source>
        <translation>Elija primero un paciente</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Conectando…</translation>
    </message>
    <message>
        <source>Lay your left hand flat on the table and keep it still.</source>
        <translation>Ponga la mano izquierda plana sobre la mesa y no la mueva.</translation>
    </message>
    <message>
        <source>Lay your right hand flat on the table and keep it still.</source>
        <translation>Ponga la mano derecha plana sobre la mesa y no la mueva.</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>The game waits until you press Space again.</source>
        <translation>El juego espera hasta que pulse Espacio otra vez.</translation>
    </message>
    <message>
        <source>Here we go</source>
        <translation>Seguimos</translation>
    </message>
    <message>
        <source>Go on  ▶   (Space)</source>
        <translation>Seguir  ▶  (Espacio)</translation>
    </message>
    <message>
        <source>Pause  ❚❚   (Space)</source>
        <translation>Pausa  ❚❚  (Espacio)</translation>
    </message>
    <message>
        <source>A note!</source>
        <translation>¡Una nota!</translation>
    </message>
    <message>
        <source>The hand moved. Let&apos;s try again: flat and still.</source>
        <translation>La mano se movió. Otra vez: plana y quieta.</translation>
    </message>
    <message>
        <source>The hand did not stay still</source>
        <translation>La mano no estuvo quieta</translation>
    </message>
    <message>
        <source>Rest your forearm on the table, relax, and press Space again.</source>
        <translation>Apoye el antebrazo en la mesa, relájese y pulse Espacio otra vez.</translation>
    </message>
    <message>
        <source>(run of {combo})</source>
        <translation>({combo} seguidas)</translation>
    </message>
    <message>
        <source>Note {n}: {word}, +{points}{extra}.</source>
        <translation>Nota {n}: {word}, +{points}{extra}.</translation>
    </message>
    <message>
        <source>{word}! +{points}</source>
        <translation>¡{word}! +{points}</translation>
    </message>
    <message>
        <source>Note {n}: {word}{extra}.</source>
        <translation>Nota {n}: {word}{extra}.</translation>
    </message>
    <message>
        <source>Score {score}</source>
        <translation>Puntos {score}</translation>
    </message>
    <message>
        <source>{caught} of {total} notes caught</source>
        <translation>{caught} de {total} notas atrapadas</translation>
    </message>
    <message>
        <source>Something went wrong</source>
        <translation>Algo salió mal</translation>
    </message>
    <message>
        <source>Best run: {n} notes in a row.</source>
        <translation>Mejor racha: {n} notas seguidas.</translation>
    </message>
    <message>
        <source>The game stopped before the end. What you did is saved.</source>
        <translation>El juego paró antes del final. Lo que hizo está guardado.</translation>
    </message>
    <message>
        <source>You started closing {seconds} s after each note, on average.</source>
        <translation>Empezó a cerrar, de media, {seconds} s después de cada nota.</translation>
    </message>
    <message>
        <source>Your next game&apos;s targets follow from this one. Your therapist sees it under Progress.</source>
        <translation>Los objetivos de su próximo juego siguen de este. Su terapeuta lo ve en Progreso.</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Detenido</translation>
    </message>
</context>
<context>
    <name>HandChoice</name>
    <message>
        <source>&amp;Left</source>
        <translation>&amp;Izquierda</translation>
    </message>
    <message>
        <source>R&amp;ight</source>
        <translation>D&amp;erecha</translation>
    </message>
    <message>
        <source>Not &amp;known</source>
        <translation>No se sa&amp;be</translation>
    </message>
    <message>
        <source>Le&amp;ft hand</source>
        <translation>Mano i&amp;zquierda</translation>
    </message>
    <message>
        <source>Ri&amp;ght hand</source>
        <translation>Mano derec&amp;ha</translation>
    </message>
    <message>
        <source>Put the glove on that hand.</source>
        <translation>Póngase el guante en esa mano.</translation>
    </message>
    <message>
        <source>The other hand is the norm.</source>
        <translation>La otra mano sirve de referencia.</translation>
    </message>
    <message>
        <source>{hand} (affected)</source>
        <translation>{hand} (afectada)</translation>
    </message>
    <message>
        <source>{hand} (the other)</source>
        <translation>{hand} (la otra)</translation>
    </message>
    <message>
        <source>3. Which hand?</source>
        <translation>3. ¿Qué mano?</translation>
    </message>
    <message>
        <source>stroke affected: left</source>
        <translation>afectada por el ictus: izquierda</translation>
    </message>
    <message>
        <source>stroke affected: right</source>
        <translation>afectada por el ictus: derecha</translation>
    </message>
    <message>
        <source>stroke affected: unknown</source>
        <translation>afectada por el ictus: no se sabe</translation>
    </message>
    <message>
        <source>exercise the left hand</source>
        <translation>ejercitar la mano izquierda</translation>
    </message>
    <message>
        <source>exercise the right hand</source>
        <translation>ejercitar la mano derecha</translation>
    </message>
    <message>
        <source>Stroke affected:</source>
        <translation>Lado del ictus:</translation>
    </message>
    <message>
        <source>Exercising today:</source>
        <translation>Hoy se ejercita:</translation>
    </message>
    <message>
        <source>Choose the patient first: the affected hand is recorded for them.</source>
        <translation>Elija primero el paciente: la mano afectada se guarda en su ficha.</translation>
    </message>
</context>
<context>
    <name>HeadingStatusLabel</name>
    <message>
        <source>heading sources</source>
        <translation>origen de la orientación</translation>
    </message>
    <message>
        <source>ⓘ Not calibrated: the accelerometers are corrected from this session&apos;s own data.</source>
        <translation>ⓘ Sin calibrar: los acelerómetros se corrigen con los datos de esta sesión.</translation>
    </message>
    <message>
        <source>⚠ Magnetic field disturbed: finger headings from the hand model and the gyroscopes.</source>
        <translation>⚠ Campo magnético alterado: la orientación de los dedos viene del modelo de la mano y de los giroscopios.</translation>
    </message>
    <message>
        <source>ⓘ Headings from the hand model and the gyroscopes (they drift slowly); a calibration adds the magnetometers.</source>
        <translation>ⓘ Orientación del modelo de la mano y de los giroscopios (se desvía despacio); una calibración añade los magnetómetros.</translation>
    </message>
    <message>
        <source>✓ Headings from the magnetometers and the joints&apos; constraints.</source>
        <translation>✓ Orientación de los magnetómetros y de los límites de las articulaciones.</translation>
    </message>
    <message>
        <source>✓ Headings from the magnetometers.</source>
        <translation>✓ Orientación de los magnetómetros.</translation>
    </message>
    <message>
        <source>Joints with headings from the magnetometers: {count}</source>
        <translation>Articulaciones con orientación de los magnetómetros: {count}</translation>
    </message>
    <message>
        <source>Joints with headings from the joints&apos; constraints: {count}</source>
        <translation>Articulaciones con orientación de los límites de las articulaciones: {count}</translation>
    </message>
    <message>
        <source>Joints with headings from the hand model and the gyroscopes: {count}</source>
        <translation>Articulaciones con orientación del modelo de la mano y de los giroscopios: {count}</translation>
    </message>
</context>
<context>
    <name>LanguageChoice</name>
    <message>
        <source>language of the window</source>
        <translation>idioma de la ventana</translation>
    </message>
    <message>
        <source>The computer&apos;s language</source>
        <translation>Idioma del ordenador</translation>
    </message>
</context>
<context>
    <name>LinkBadge</name>
    <message>
        <source>glove link state</source>
        <translation>estado de la conexión del guante</translation>
    </message>
    <message>
        <source>Glove: {state}</source>
        <translation>Guante: {state}</translation>
    </message>
    <message>
        <source>1 frame lost</source>
        <translation>1 muestra perdida</translation>
    </message>
    <message>
        <source>{n} frames lost</source>
        <translation>{n} muestras perdidas</translation>
    </message>
    <message>
        <source>1 reconnection</source>
        <translation>1 reconexión</translation>
    </message>
    <message>
        <source>{n} reconnections</source>
        <translation>{n} reconexiones</translation>
    </message>
    <message>
        <source>{n} dropped (computer too slow)</source>
        <translation>{n} descartadas (ordenador demasiado lento)</translation>
    </message>
</context>
<context>
    <name>LiveJointsView</name>
    <message>
        <source>Live joints</source>
        <translation>En vivo</translation>
    </message>
    <message>
        <source>joints to plot</source>
        <translation>articulaciones a mostrar</translation>
    </message>
    <message>
        <source>last {seconds} s</source>
        <translation>últimos {seconds} s</translation>
    </message>
    <message>
        <source>time window</source>
        <translation>ventana de tiempo</translation>
    </message>
    <message>
        <source>&amp;Connect the glove</source>
        <translation>Co&amp;nectar</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>ángulo</translation>
    </message>
    <message>
        <source>time before now</source>
        <translation>tiempo antes de ahora</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Mostrar:</translation>
    </message>
    <message>
        <source>{estimated}, band ±1 SD</source>
        <translation>{estimated}, banda ±1 DE</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>⚠ No joint angles: the joint solver is not installed.</source>
        <translation>⚠ Sin ángulos de las articulaciones: el cálculo de articulaciones no está instalado.</translation>
    </message>
    <message>
        <source>Keep the hand flat and still: finding the reference pose…</source>
        <translation>Mantenga la mano plana y quieta: buscando la postura de referencia…</translation>
    </message>
    <message>
        <source>Connect the glove to see its joints.</source>
        <translation>Conecte el guante para ver los dedos.</translation>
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
        <translation>{view} (Ctrl+{key})</translation>
    </message>
    <message>
        <source>⚙  Settings</source>
        <translation>⚙  Ajustes</translation>
    </message>
    <message>
        <source>Settings: spoken cues, text size, contrast (Ctrl+,)</source>
        <translation>Ajustes: avisos hablados, tamaño del texto, contraste (Ctrl+,)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Ajustes</translation>
    </message>
    <message>
        <source>No patient chosen</source>
        <translation>Ningún paciente elegido</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About Glove Rehab…</source>
        <translation>&amp;Acerca de Glove Rehab…</translation>
    </message>
    <message>
        <source>Patient:
{name}</source>
        <translation>Paciente:
{name}</translation>
    </message>
    <message>
        <source>The glove did not stop in time; closing anyway.</source>
        <translation>El guante no se detuvo a tiempo. La ventana se cierra de todos modos.</translation>
    </message>
</context>
<context>
    <name>PreferencesDialog</name>
    <message>
        <source>Make a fist. Hold. Relax.</source>
        <translation>Cierre el puño. Mantenga. Relájese.</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>normal</translation>
    </message>
    <message>
        <source>slower ({step})</source>
        <translation>más lenta ({step})</translation>
    </message>
    <message>
        <source>faster (+{step})</source>
        <translation>más rápida (+{step})</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Ajustes</translation>
    </message>
    <message>
        <source>Say the cues aloud</source>
        <translation>Decir los avisos en voz alta</translation>
    </message>
    <message>
        <source>spoken cues</source>
        <translation>avisos hablados</translation>
    </message>
    <message>
        <source>Voice: {name}</source>
        <translation>Voz: {name}</translation>
    </message>
    <message>
        <source>volume</source>
        <translation>volumen</translation>
    </message>
    <message>
        <source>speed of the voice</source>
        <translation>velocidad de la voz</translation>
    </message>
    <message>
        <source>Test the voice</source>
        <translation>Probar la voz</translation>
    </message>
    <message>
        <source>text size</source>
        <translation>tamaño del texto</translation>
    </message>
    <message>
        <source>High contrast (black on white)</source>
        <translation>Alto contraste (negro sobre blanco)</translation>
    </message>
    <message>
        <source>high contrast</source>
        <translation>alto contraste</translation>
    </message>
    <message>
        <source>Spoken cues:</source>
        <extracomment>The rows of the dialog; other settings are added as rows here (the window&apos;s language).</extracomment>
        <translation>Avisos hablados:</translation>
    </message>
    <message>
        <source>Volume:</source>
        <translation>Volumen:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Velocidad:</translation>
    </message>
    <message>
        <source>Text size:</source>
        <translation>Tamaño del texto:</translation>
    </message>
    <message>
        <source>Contrast:</source>
        <translation>Contraste:</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
</context>
<context>
    <name>ProgramEditor</name>
    <message>
        <source>no target</source>
        <translation>sin objetivo</translation>
    </message>
    <message>
        <source>sets</source>
        <translation>series</translation>
    </message>
    <message>
        <source>repetitions a set</source>
        <translation>repeticiones por serie</translation>
    </message>
    <message>
        <source>TAM target, degrees</source>
        <translation>objetivo TAM, grados</translation>
    </message>
    <message>
        <source>success target, percent</source>
        <translation>objetivo de éxito, por ciento</translation>
    </message>
    <message>
        <source>a TAM target must be at least {deg}°</source>
        <translation>un objetivo TAM debe ser de al menos {deg}°</translation>
    </message>
    <message>
        <source>Home program: {name}</source>
        <translation>Programa en casa: {name}</translation>
    </message>
    <message>
        <source>Exercises: tick each one, then its sets and repetitions</source>
        <translation>Ejercicios: marque cada uno y luego sus series y repeticiones</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
    <message>
        <source>Sets</source>
        <translation>Series</translation>
    </message>
    <message>
        <source>Repetitions
a set</source>
        <translation>Repeticiones
por serie</translation>
    </message>
    <message>
        <source>Target TAM
(optional)</source>
        <translation>TAM objetivo
(opcional)</translation>
    </message>
    <message>
        <source>Target success
(optional)</source>
        <translation>Éxito objetivo
(opcional)</translation>
    </message>
    <message>
        <source>&amp;Ends on:</source>
        <translation>&amp;Termina el:</translation>
    </message>
    <message>
        <source>notes for the patient</source>
        <translation>notas para el paciente</translation>
    </message>
    <message>
        <source>who sets the program</source>
        <translation>quién fija el programa</translation>
    </message>
    <message>
        <source>Sessions of each exercise a &amp;day:</source>
        <translation>Sesiones de cada ejercicio al &amp;día:</translation>
    </message>
    <message>
        <source>Days a &amp;week:</source>
        <translation>Días a la &amp;semana:</translation>
    </message>
    <message>
        <source>&amp;Starts on:</source>
        <translation>&amp;Empieza el:</translation>
    </message>
    <message>
        <source>&amp;Notes for the patient:</source>
        <translation>&amp;Notas para el paciente:</translation>
    </message>
    <message>
        <source>Set &amp;by:</source>
        <translation>Fijado p&amp;or:</translation>
    </message>
    <message>
        <source>&amp;Program</source>
        <translation>&amp;Programa</translation>
    </message>
    <message>
        <source>&amp;Adherence</source>
        <translation>&amp;Adherencia</translation>
    </message>
    <message>
        <source>Reading the patient&apos;s program…</source>
        <translation>Leyendo el programa del paciente…</translation>
    </message>
    <message>
        <source>Save the pro&amp;gram</source>
        <translation>&amp;Guardar el programa</translation>
    </message>
    <message>
        <source>Cannot read the program: {reason}</source>
        <translation>No se puede leer el programa: {reason}</translation>
    </message>
    <message>
        <source>No program yet: choose the exercises.</source>
        <translation>Aún no hay programa: elija los ejercicios.</translation>
    </message>
    <message>
        <source>Changing the program set on {date}: saving sets a new one from its start date; the old one stays in the history.</source>
        <translation>Cambia el programa fijado el {date}: al guardar se fija uno nuevo desde su fecha de inicio; el antiguo queda en el historial.</translation>
    </message>
    <message>
        <source>Tick at least one exercise.</source>
        <translation>Marque al menos un ejercicio.</translation>
    </message>
    <message>
        <source>The program cannot start before today ({date}).</source>
        <translation>El programa no puede empezar antes de hoy ({date}).</translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation>Guardando…</translation>
    </message>
    <message>
        <source>The program was not saved: {reason}</source>
        <translation>El programa no se guardó: {reason}</translation>
    </message>
</context>
<context>
    <name>ProgressView</name>
    <message>
        <source>complete</source>
        <translation>completa</translation>
    </message>
    <message>
        <source>incomplete</source>
        <translation>incompleta</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fallida</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>grabando</translation>
    </message>
    <message>
        <source>Date
(UTC)</source>
        <translation>Fecha
(UTC)</translation>
    </message>
    <message>
        <source>Exercise
(hand, glove)</source>
        <translation>Ejercicio
(mano, guante)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Reached
(95 % CI)</source>
        <translation>Alcanzado
(IC 95 %)</translation>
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
        <translation>Calidad
de datos</translation>
    </message>
    <message>
        <source>Rep</source>
        <translation>Rep.</translation>
    </message>
    <message>
        <source>Gesture</source>
        <translation>Gesto</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Reaction
(s)</source>
        <translation>Reacción
(s)</translation>
    </message>
    <message>
        <source>Go at
(s)</source>
        <translation>«Ya» a
los (s)</translation>
    </message>
    <message>
        <source>Onset
(s)</source>
        <translation>Inicio
(s)</translation>
    </message>
    <message>
        <source>Peak
(s)</source>
        <translation>Pico
(s)</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>Active range
(± 1 SD)</source>
        <translation>Activa
(± 1 DE)</translation>
    </message>
    <message>
        <source>Normal active
range (°)</source>
        <translation>Rango
normal (°)</translation>
    </message>
    <message>
        <source>Of normal
arc</source>
        <translation>Del arco
normal</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Dedo</translation>
    </message>
    <message>
        <source>TAM (± 1 SD)</source>
        <translation>TAM (± 1 DE)</translation>
    </message>
    <message>
        <source>Of
norm</source>
        <translation>De la
norma</translation>
    </message>
    <message>
        <source>ASSH grade</source>
        <translation>Grado ASSH</translation>
    </message>
    <message>
        <source>Norm used</source>
        <translation>Norma</translation>
    </message>
    <message>
        <source>hollow: estimated</source>
        <translation>hueco: estimado</translation>
    </message>
    <message>
        <source>fist clench</source>
        <translation>cerrar el puño</translation>
    </message>
    <message>
        <source>index point</source>
        <translation>señalar con el índice</translation>
    </message>
    <message>
        <source>range of motion</source>
        <translation>amplitud de movimiento</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Progreso</translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation>&amp;Recargar</translation>
    </message>
    <message>
        <source>&amp;Export session…</source>
        <translation>&amp;Exportar la sesión…</translation>
    </message>
    <message>
        <source>PDF &amp;report…</source>
        <translation>&amp;Informe PDF…</translation>
    </message>
    <message>
        <source>sessions</source>
        <translation>sesiones</translation>
    </message>
    <message>
        <source>trend</source>
        <translation>tendencia</translation>
    </message>
    <message>
        <source>Each finger (mean of its flexion joints)</source>
        <translation>Cada dedo (media de sus articulaciones de flexión)</translation>
    </message>
    <message>
        <source>joint of the active range trend</source>
        <translation>articulación de la tendencia de la amplitud activa</translation>
    </message>
    <message>
        <source>&amp;Joint:</source>
        <translation>Articu&amp;lación:</translation>
    </message>
    <message>
        <source>hand of the trend</source>
        <translation>mano de la tendencia</translation>
    </message>
    <message>
        <source>Han&amp;d:</source>
        <translation>&amp;Mano:</translation>
    </message>
    <message>
        <source>session date</source>
        <translation>fecha de la sesión</translation>
    </message>
    <message>
        <source>trend legend</source>
        <translation>leyenda de la tendencia</translation>
    </message>
    <message>
        <source>Choose a session above to see it in detail.</source>
        <translation>Elija arriba una sesión para verla en detalle.</translation>
    </message>
    <message>
        <source>repetitions</source>
        <translation>repeticiones</translation>
    </message>
    <message>
        <source>active range per joint</source>
        <translation>amplitud activa por articulación</translation>
    </message>
    <message>
        <source>total active motion per finger</source>
        <translation>movimiento activo total por dedo</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>flexión</translation>
    </message>
    <message>
        <source>time</source>
        <translation>tiempo</translation>
    </message>
    <message>
        <source>fingers (solid)</source>
        <translation>dedos (continua)</translation>
    </message>
    <message>
        <source>thumb (dashed)</source>
        <translation>pulgar (discontinua)</translation>
    </message>
    <message>
        <source>replay position</source>
        <translation>posición de la reproducción</translation>
    </message>
    <message>
        <source>▶ &amp;Play</source>
        <translation>▶ Re&amp;producir</translation>
    </message>
    <message>
        <source>&amp;Trend</source>
        <translation>&amp;Tendencia</translation>
    </message>
    <message>
        <source>Repetitio&amp;ns</source>
        <translation>Re&amp;p.</translation>
    </message>
    <message>
        <source>R&amp;anges</source>
        <translation>R&amp;angos</translation>
    </message>
    <message>
        <source>&amp;Fingers</source>
        <translation>&amp;Dedos</translation>
    </message>
    <message>
        <source>&amp;Curves</source>
        <translation>&amp;Curvas</translation>
    </message>
    <message>
        <source>A&amp;dherence</source>
        <translation>Ad&amp;herencia</translation>
    </message>
    <message>
        <source>each figure over the sessions, at their dates</source>
        <translation>cada cifra a lo largo de las sesiones, en sus fechas</translation>
    </message>
    <message>
        <source>the session&apos;s repetitions, with why each failed one failed</source>
        <translation>las repeticiones de la sesión, con por qué falló cada una que falló</translation>
    </message>
    <message>
        <source>each joint&apos;s active range beside its normal range</source>
        <translation>la amplitud activa de cada articulación junto a la normal</translation>
    </message>
    <message>
        <source>each finger&apos;s total active motion, ASSH grade and the norm used</source>
        <translation>el movimiento activo total de cada dedo, el grado ASSH y la norma usada</translation>
    </message>
    <message>
        <source>the session&apos;s recorded curves</source>
        <translation>las curvas grabadas de la sesión</translation>
    </message>
    <message>
        <source>Progress: {name}</source>
        <translation>Progreso: {name}</translation>
    </message>
    <message>
        <source>Choose a patient on the Start page.</source>
        <translation>Elija un paciente en la página Inicio.</translation>
    </message>
    <message>
        <source>estimated</source>
        <translation>estimado</translation>
    </message>
    <message>
        <source>{ok} of {n}</source>
        <translation>{ok} de {n}</translation>
    </message>
    <message>
        <source>no movement</source>
        <translation>sin movimiento</translation>
    </message>
    <message>
        <source>{n} no movement</source>
        <translation>{n} sin movimiento</translation>
    </message>
    <message>
        <source>full glove</source>
        <translation>guante completo</translation>
    </message>
    <message>
        <source>reduced glove</source>
        <translation>guante reducido</translation>
    </message>
    <message>
        <source>good</source>
        <translation>bien</translation>
    </message>
    <message>
        <source>{n} with data-quality warnings</source>
        <translation>{n} con avisos de calidad de datos</translation>
    </message>
    <message>
        <source>No sessions yet for this patient.</source>
        <translation>Aún no hay sesiones de este paciente.</translation>
    </message>
    <message>
        <source>1 session</source>
        <translation>1 sesión</translation>
    </message>
    <message>
        <source>{n} sessions</source>
        <translation>{n} sesiones</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>intervalo del 95 %</translation>
    </message>
    <message>
        <source>normal arc {deg}°</source>
        <translation>arco normal {deg}°</translation>
    </message>
    <message>
        <source>no published norm for this joint</source>
        <translation>no hay norma publicada para esta articulación</translation>
    </message>
    <message>
        <source>norm</source>
        <translation>norma</translation>
    </message>
    <message>
        <source>norm: {norm}</source>
        <translation>norma: {norm}</translation>
    </message>
    <message>
        <source>(earlier sessions: {norms})</source>
        <translation>(sesiones anteriores: {norms})</translation>
    </message>
    <message>
        <source>(not a measurement)</source>
        <translation>(no es una medida)</translation>
    </message>
    <message>
        <source>{seconds} s of joint angles</source>
        <translation>{seconds} s de ángulos articulares</translation>
    </message>
    <message>
        <source>no joint angles recorded</source>
        <translation>sin ángulos</translation>
    </message>
    <message>
        <source>Session {id}, {when} UTC: {exercise}, {hand}, {layout} ({n} IMUs), {duration}.</source>
        <translation>Sesión {id}, {when} UTC: {exercise}, {hand}, {layout} ({n} IMU), {duration}.</translation>
    </message>
    <message>
        <source>Norm: {norm}.</source>
        <translation>Norma: {norm}.</translation>
    </message>
    <message>
        <source>Game: {game}.</source>
        <translation>Juego: {game}.</translation>
    </message>
    <message>
        <source>Success: {success}.</source>
        <translation>Éxito: {success}.</translation>
    </message>
    <message>
        <source>Data: {lost} frames lost, {reconnections} reconnections, {seconds} s magnetic disturbance</source>
        <translation>Datos: {lost} perdidas, {reconnections} reconexiones, {seconds} s de interferencia magnética</translation>
    </message>
    <message>
        <source>Replay: {seconds} s</source>
        <translation>Reproducción: {seconds} s</translation>
    </message>
    <message>
        <source>■ &amp;Pause</source>
        <translation>■ &amp;Pausa</translation>
    </message>
    <message>
        <source>Choose a session to export.</source>
        <translation>Elija una sesión para exportar.</translation>
    </message>
    <message>
        <source>Export the session into</source>
        <translation>Exportar la sesión a</translation>
    </message>
    <message>
        <source>Exported: {files}</source>
        <translation>Exportado: {files}</translation>
    </message>
    <message>
        <source>Save the progress report</source>
        <translation>Guardar el informe de progreso</translation>
    </message>
    <message>
        <source>Writing the report…</source>
        <translation>Escribiendo el informe…</translation>
    </message>
    <message>
        <source>Report written: {path}</source>
        <translation>Informe escrito: {path}</translation>
    </message>
    <message>
        <source>The report could not be written: {reason}</source>
        <translation>No se pudo escribir el informe: {reason}</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>{grade} from {percent} %</source>
        <translation>{grade} desde el {percent} %</translation>
    </message>
    <message>
        <source>How to read this report. Success counts the repetitions where a movement was detected; the range after it is the 95 % confidence interval of the success rate (Wilson score interval), wide when there are few repetitions. Repetitions with no movement detected are counted apart and enter no average. TAM (Total Active Motion, MCP + PIP + DIP flexion minus extension deficits) is a percentage of the norm named beside it; ASSH grades: {grades}, {poor} below. A number shown as &quot;about X +/- Y deg (estimated)&quot; or marked ~ is an estimate: its uncertainty (one standard deviation) exceeds the threshold at which the glove measures that joint; do not read it as a measurement. Sessions recorded before uncertainties were stored say &quot;{not_recorded}&quot;.</source>
        <translation>Cómo leer este informe. El éxito cuenta las repeticiones en las que se detectó un movimiento; el rango detrás es el intervalo de confianza del 95 % de la tasa de éxito (intervalo de Wilson), ancho cuando hay pocas repeticiones. Las repeticiones sin movimiento detectado se cuentan aparte y no entran en ninguna media. El TAM (Total Active Motion, flexión de MCP + PIP + DIP menos los déficits de extensión) es un porcentaje de la norma indicada a su lado; grados ASSH: {grades}, {poor} por debajo. Un número mostrado como &quot;aprox. X +/- Y grados (estimado)&quot; o marcado con ~ es una estimación: su incertidumbre (una desviación estándar) supera el umbral hasta el que el guante mide esa articulación; no lo lea como una medida. Las sesiones grabadas antes de guardar las incertidumbres indican &quot;{not_recorded}&quot;.</translation>
    </message>
    <message>
        <source>{lost} lost frames ({seconds} s), {reconnections} reconnections, {magnetic} s magnetic disturbance</source>
        <translation>{lost} muestras perdidas ({seconds} s), {reconnections} reconexiones, {magnetic} s de perturbación magnética</translation>
    </message>
    <message>
        <source>ended early</source>
        <translation>terminada antes</translation>
    </message>
    <message>
        <source>{layout} ({n} IMUs)</source>
        <translation>{layout} ({n} IMU)</translation>
    </message>
    <message>
        <source>{first} to {last}</source>
        <translation>del {first} al {last}</translation>
    </message>
    <message>
        <source>no sessions yet</source>
        <translation>aún sin sesiones</translation>
    </message>
    <message>
        <source>Glove Rehab progress report: {patient}</source>
        <translation>Glove Rehab, informe de progreso: {patient}</translation>
    </message>
    <message>
        <source>{n} session(s), {period} (times UTC). Generated {generated}.</source>
        <translation>{n} sesión(es), {period} (horas en UTC). Generado el {generated}.</translation>
    </message>
    <message>
        <source>No sessions recorded yet.</source>
        <translation>Aún no hay sesiones grabadas.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sesiones</translation>
    </message>
    <message>
        <source>date (UTC)</source>
        <translation>fecha (UTC)</translation>
    </message>
    <message>
        <source>exercise, hand</source>
        <translation>ejercicio, mano</translation>
    </message>
    <message>
        <source>glove layout</source>
        <translation>disposición del guante</translation>
    </message>
    <message>
        <source>success (95 % CI)</source>
        <translation>éxito (IC 95 %)</translation>
    </message>
    <message>
        <source>mean TAM</source>
        <translation>TAM medio</translation>
    </message>
    <message>
        <source>data quality</source>
        <translation>calidad de los datos</translation>
    </message>
    <message>
        <source>Sessions (continued)</source>
        <translation>Sesiones (continuación)</translation>
    </message>
    <message>
        <source>Shaded: a session with a data-quality warning (frames lost, the glove reconnected, more than a second of magnetic disturbance, or ended early).</source>
        <translation>Sombreado: una sesión con un aviso de calidad de datos (muestras perdidas, el guante se reconectó, más de un segundo de perturbación magnética, o terminada antes).</translation>
    </message>
    <message>
        <source>Progress over time</source>
        <translation>Progreso en el tiempo</translation>
    </message>
    <message>
        <source>One point per session, at its date. Hollow points: estimated (see page 1).</source>
        <translation>Un punto por sesión, en su fecha. Puntos huecos: estimados (vea la página 1).</translation>
    </message>
    <message>
        <source>solid</source>
        <translation>continua</translation>
    </message>
    <message>
        <source>dashed</source>
        <translation>discontinua</translation>
    </message>
    <message>
        <source>dotted</source>
        <translation>punteada</translation>
    </message>
    <message>
        <source>TAM, % of norm</source>
        <translation>TAM, % de la norma</translation>
    </message>
    <message>
        <source>Total Active Motion per finger (ASSH grade bands)</source>
        <translation>Movimiento activo total por dedo (bandas de grado ASSH)</translation>
    </message>
    <message>
        <source>successful
(95 % CI)</source>
        <translation>con éxito
(IC 95 %)</translation>
    </message>
    <message>
        <source>{n} no mvt</source>
        <translation>{n} sin mov.</translation>
    </message>
    <message>
        <source>% of repetitions
with movement</source>
        <translation>% de repeticiones
con movimiento</translation>
    </message>
    <message>
        <source>Success (repetitions with no movement counted apart, red)</source>
        <translation>Éxito (repeticiones sin movimiento contadas aparte, en rojo)</translation>
    </message>
    <message>
        <source>mean AROM of
flexion joints, °</source>
        <translation>AROM medio de las
articulaciones de flexión, °</translation>
    </message>
    <message>
        <source>Active range of motion per digit, mean of its flexion joints (hollow: one of them estimated)</source>
        <translation>Amplitud activa de movimiento por dedo, media de sus articulaciones de flexión (hueco: una estimada)</translation>
    </message>
    <message>
        <source>reaction time, s</source>
        <translation>tiempo de reacción, s</translation>
    </message>
    <message>
        <source>movement time, s</source>
        <translation>tiempo de movimiento, s</translation>
    </message>
    <message>
        <source>peak speed, °/s (right axis)</source>
        <translation>velocidad máxima, °/s (eje derecho)</translation>
    </message>
    <message>
        <source>s (mean)</source>
        <translation>s (media)</translation>
    </message>
    <message>
        <source>peak speed, °/s</source>
        <translation>velocidad máxima, °/s</translation>
    </message>
    <message>
        <source>Speed and timing (means over repetitions with movement)</source>
        <translation>Velocidad y tiempos (medias de las repeticiones con movimiento)</translation>
    </message>
    <message>
        <source>session date</source>
        <translation>fecha de la sesión</translation>
    </message>
    <message>
        <source>full</source>
        <translation>completo</translation>
    </message>
    <message>
        <source>reduced</source>
        <translation>reducido</translation>
    </message>
    <message>
        <source>Latest session of the {hand}: {when} UTC</source>
        <translation>Última sesión, {hand}: {when} UTC</translation>
    </message>
    <message>
        <source>Latest session: {when} UTC</source>
        <translation>Última sesión: {when} UTC</translation>
    </message>
    <message>
        <source>{exercise}, {status}; glove {serial}, {layout} layout ({n} IMUs). Success: {success}. Norm: {norm}.</source>
        <translation>{exercise}, {status}; guante {serial}, disposición {layout} ({n} IMU). Éxito: {success}. Norma: {norm}.</translation>
    </message>
    <message>
        <source>Data quality: {frames} frames stored, {lost} lost ({seconds} s), {reconnections} reconnections, {magnetic} s under magnetic disturbance</source>
        <translation>Calidad de los datos: {frames} muestras guardadas, {lost} perdidas ({seconds} s), {reconnections} reconexiones, {magnetic} s con perturbación magnética</translation>
    </message>
    <message>
        <source>: good.</source>
        <translation>: buena.</translation>
    </message>
    <message>
        <source>Active range of motion per joint</source>
        <translation>Amplitud activa de movimiento por articulación</translation>
    </message>
    <message>
        <source>Arc between the most flexed and the most extended posture the patient held, beside the joint&apos;s published average normal active range (negative: hyperextension; where a source gives only the total arc, the arc), or the arc of the patient&apos;s unaffected hand where it was measured (norm source). Shaded: estimated.</source>
        <translation>Arco entre la postura más flexionada y la más extendida que mantuvo el paciente, junto a la amplitud activa normal media publicada de la articulación (negativo: hiperextensión; cuando una fuente solo da el arco total, el arco), o el arco de la mano no afectada del paciente cuando se midió (fuente de la norma). Sombreado: estimado.</translation>
    </message>
    <message>
        <source>joint</source>
        <translation>articulación</translation>
    </message>
    <message>
        <source>active range (+/- 1 SD)</source>
        <translation>amplitud activa (+/- 1 DE)</translation>
    </message>
    <message>
        <source>normal active range, deg</source>
        <translation>rango normal, grados</translation>
    </message>
    <message>
        <source>of normal arc</source>
        <translation>del arco normal</translation>
    </message>
    <message>
        <source>norm source</source>
        <translation>fuente de la norma</translation>
    </message>
    <message>
        <source>Active range of motion per joint (continued)</source>
        <translation>Amplitud activa de movimiento por articulación (continuación)</translation>
    </message>
    <message>
        <source>Sources of the norms:</source>
        <translation>Fuentes de las normas:</translation>
    </message>
    <message>
        <source>No active range recorded in this session.</source>
        <translation>En esta sesión no se grabó ninguna amplitud activa.</translation>
    </message>
    <message>
        <source>Latest session (continued)</source>
        <translation>Última sesión (continuación)</translation>
    </message>
    <message>
        <source>Total Active Motion and ASSH grade per finger</source>
        <translation>Movimiento activo total y grado ASSH por dedo</translation>
    </message>
    <message>
        <source>finger</source>
        <translation>dedo</translation>
    </message>
    <message>
        <source>TAM (+/- 1 SD)</source>
        <translation>TAM (+/- 1 DE)</translation>
    </message>
    <message>
        <source>of norm</source>
        <translation>de la norma</translation>
    </message>
    <message>
        <source>ASSH grade</source>
        <translation>grado ASSH</translation>
    </message>
    <message>
        <source>norm used</source>
        <translation>norma usada</translation>
    </message>
    <message>
        <source>No TAM stored for this session (TAM is taken in the exercises that close the fist).</source>
        <translation>No hay TAM guardado en esta sesión (el TAM se toma en los ejercicios que cierran el puño).</translation>
    </message>
    <message>
        <source>fist clench</source>
        <translation>puño</translation>
    </message>
    <message>
        <source>index point</source>
        <translation>señalar con el índice</translation>
    </message>
    <message>
        <source>open hand</source>
        <translation>mano abierta</translation>
    </message>
    <message>
        <source>pinch</source>
        <translation>pinza</translation>
    </message>
    <message>
        <source>thumbs up</source>
        <translation>pulgar arriba</translation>
    </message>
    <message>
        <source>rest</source>
        <translation>reposo</translation>
    </message>
    <message>
        <source>Repetitions</source>
        <translation>Repeticiones</translation>
    </message>
    <message>
        <source>Shaded: not successful or no movement detected, with why. ±: one SD; ~: an estimate (see page 1).</source>
        <translation>Sombreado: sin éxito o sin movimiento detectado, con el motivo. ±: una DE; ~: una estimación (vea la página 1).</translation>
    </message>
    <message>
        <source>rep</source>
        <translation>rep.</translation>
    </message>
    <message>
        <source>gesture</source>
        <translation>gesto</translation>
    </message>
    <message>
        <source>outcome</source>
        <translation>resultado</translation>
    </message>
    <message>
        <source>recognised (confidence)</source>
        <translation>reconocido (confianza)</translation>
    </message>
    <message>
        <source>reaction s</source>
        <translation>reacción s</translation>
    </message>
    <message>
        <source>peak °/s</source>
        <translation>pico °/s</translation>
    </message>
    <message>
        <source>reached %</source>
        <translation>alcanzado %</translation>
    </message>
    <message>
        <source>hold s</source>
        <translation>mantener s</translation>
    </message>
    <message>
        <source>Repetitions (continued)</source>
        <translation>Repeticiones (continuación)</translation>
    </message>
    <message>
        <source>Latest session, {when}: every repetition</source>
        <translation>Última sesión, {when}: todas las repeticiones</translation>
    </message>
    <message>
        <source>The latest session has no repetition.</source>
        <translation>La última sesión no tiene ninguna repetición.</translation>
    </message>
    <message>
        <source>Earlier sessions: repetitions that did not succeed, newest first</source>
        <translation>Sesiones anteriores: repeticiones sin éxito, las más recientes primero</translation>
    </message>
    <message>
        <source>date</source>
        <translation>fecha</translation>
    </message>
    <message>
        <source>Home program and adherence</source>
        <translation>Programa en casa y adherencia</translation>
    </message>
    <message>
        <source>Programs set</source>
        <translation>Programas fijados</translation>
    </message>
    <message>
        <source>Adherence per week</source>
        <translation>Adherencia por semana</translation>
    </message>
    <message>
        <source>{title} (continued)</source>
        <translation>{title} (continuación)</translation>
    </message>
    <message>
        <source>{patient}, page {k} of {n}</source>
        <translation>{patient}, página {k} de {n}</translation>
    </message>
</context>
<context>
    <name>SessionView</name>
    <message>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
    <message>
        <source>exercise</source>
        <translation>ejercicio</translation>
    </message>
    <message>
        <source>sets</source>
        <translation>series</translation>
    </message>
    <message>
        <source>Sets of repetitions, with {seconds} s of rest between two</source>
        <translation>Series de repeticiones, con {seconds} s de descanso entre dos</translation>
    </message>
    <message>
        <source>repetitions</source>
        <translation>repeticiones</translation>
    </message>
    <message>
        <source>Start  ▶</source>
        <translation>Empezar  ▶</translation>
    </message>
    <message>
        <source>Stop  ■</source>
        <translation>Parar  ■</translation>
    </message>
    <message>
        <source>Pause  ❚❚</source>
        <translation>Pausa  ❚❚</translation>
    </message>
    <message>
        <source>Exercise:</source>
        <translation>Ejercicio:</translation>
    </message>
    <message>
        <source>Sets:</source>
        <translation>Series:</translation>
    </message>
    <message>
        <source>Repetitions:</source>
        <translation>Repeticiones:</translation>
    </message>
    <message>
        <source>key Space</source>
        <translation>tecla Espacio</translation>
    </message>
    <message>
        <source>key R</source>
        <translation>tecla R</translation>
    </message>
    <message>
        <source>key Esc</source>
        <translation>tecla Esc</translation>
    </message>
    <message>
        <source>Press Start when you are ready</source>
        <translation>Pulse Empezar cuando quiera</translation>
    </message>
    <message>
        <source>cue</source>
        <translation>indicación</translation>
    </message>
    <message>
        <source>countdown</source>
        <translation>cuenta atrás</translation>
    </message>
    <message>
        <source>Sit comfortably with your forearm on the table and the glove on.</source>
        <translation>Siéntese cómodamente, con el antebrazo sobre la mesa y el guante puesto.</translation>
    </message>
    <message>
        <source>repetition counter</source>
        <translation>contador de repeticiones</translation>
    </message>
    <message>
        <source>summary</source>
        <translation>resumen</translation>
    </message>
    <message>
        <source>bend</source>
        <translation>flexión</translation>
    </message>
    <message>
        <source>fingers (thick)</source>
        <translation>dedos (gruesa)</translation>
    </message>
    <message>
        <source>thumb (thin)</source>
        <translation>pulgar (fina)</translation>
    </message>
    <message>
        <source>fingers</source>
        <translation>dedos</translation>
    </message>
    <message>
        <source>thumb</source>
        <translation>pulgar</translation>
    </message>
    <message>
        <source>Choose a patient first (Start page)</source>
        <translation>Elija primero un paciente (página Inicio)</translation>
    </message>
    <message>
        <source>Connecting to the glove…</source>
        <translation>Conectando con el guante…</translation>
    </message>
    <message>
        <source>Lay your left hand flat on the table and keep it still.</source>
        <translation>Ponga la mano izquierda plana sobre la mesa y no la mueva.</translation>
    </message>
    <message>
        <source>Lay your right hand flat on the table and keep it still.</source>
        <translation>Ponga la mano derecha plana sobre la mesa y no la mueva.</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Press Space to go on.</source>
        <translation>Pulse Espacio para seguir.</translation>
    </message>
    <message>
        <source>Going on…</source>
        <translation>Seguimos…</translation>
    </message>
    <message>
        <source>Stop the exercise?</source>
        <translation>¿Parar el ejercicio?</translation>
    </message>
    <message>
        <source>Stop the exercise now? What you did so far is saved.</source>
        <translation>¿Parar el ejercicio ahora? Lo que hizo hasta ahora está guardado.</translation>
    </message>
    <message>
        <source>Go on  ▶</source>
        <translation>Seguir  ▶</translation>
    </message>
    <message>
        <source>Space: go on</source>
        <translation>Espacio: seguir</translation>
    </message>
    <message>
        <source>Space: pause</source>
        <translation>Espacio: pausa</translation>
    </message>
    <message>
        <source>Space: start</source>
        <translation>Espacio: empezar</translation>
    </message>
    <message>
        <source>R: repeat</source>
        <translation>R: repetir</translation>
    </message>
    <message>
        <source>Esc: stop</source>
        <translation>Esc: parar</translation>
    </message>
    <message>
        <source>(This glove has no stored calibration yet.)</source>
        <translation>(Este guante aún no está calibrado.)</translation>
    </message>
    <message>
        <source>The hand moved. Let&apos;s try again: flat and still.</source>
        <translation>La mano se movió. Otra vez: plana y quieta.</translation>
    </message>
    <message>
        <source>The hand did not stay still</source>
        <translation>La mano no estuvo quieta</translation>
    </message>
    <message>
        <source>Rest your forearm on the table, relax, and press Start again.</source>
        <translation>Apoye el antebrazo en la mesa, relájese y pulse Empezar otra vez.</translation>
    </message>
    <message>
        <source>Which hand?</source>
        <translation>¿Qué mano?</translation>
    </message>
    <message>
        <source>This glove cannot be used</source>
        <translation>Este guante no se puede usar</translation>
    </message>
    <message>
        <source>Something went wrong</source>
        <translation>Algo salió mal</translation>
    </message>
    <message>
        <source>Repetition {n} of {total}</source>
        <translation>Repetición {n} de {total}</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <source>Joint angles are not available from this glove.</source>
        <translation>Este guante no da ángulos de las articulaciones.</translation>
    </message>
    <message>
        <source>Keep the hand flat and still: finding the reference pose…</source>
        <translation>Mantenga la mano plana y quieta: buscando la postura de referencia…</translation>
    </message>
</context>
<context>
    <name>StartView</name>
    <message>
        <source>serial port</source>
        <translation>puerto serie</translation>
    </message>
    <message>
        <source>The hand length must be a number of millimetres, for example 180, or left empty.</source>
        <translation>La longitud de la mano debe ser un número de milímetros, por ejemplo 180, o quedar vacía.</translation>
    </message>
    <message>
        <source>A hand length of {value} mm cannot be right: it is usually between {lo} and {hi} mm, from the crease of the wrist to the tip of the middle finger. Measure again, or leave it empty.</source>
        <translation>Una longitud de mano de {value} mm no puede ser correcta: suele estar entre {lo} y {hi} mm, desde el pliegue de la muñeca hasta la punta del dedo corazón. Mida otra vez o déjela vacía.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>patients</source>
        <translation>pacientes</translation>
    </message>
    <message>
        <source>New patient&apos;s name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>new patient name</source>
        <translation>nombre del paciente nuevo</translation>
    </message>
    <message>
        <source>&amp;Add patient</source>
        <translation>Añadir pa&amp;ciente</translation>
    </message>
    <message>
        <source>e.g. 180</source>
        <translation>p. ej. 180</translation>
    </message>
    <message>
        <source>new patient&apos;s hand length in millimetres</source>
        <translation>longitud de la mano del paciente nuevo en milímetros</translation>
    </message>
    <message>
        <source>From the crease of the wrist to the tip of the middle finger. Leave empty if not measured: an average hand is used.</source>
        <translation>Desde el pliegue de la muñeca hasta la punta del dedo corazón. Déjela vacía si no se ha medido: se usa una mano media.</translation>
    </message>
    <message>
        <source>&amp;Hand length in mm (optional):</source>
        <translation>&amp;Longitud de la mano en mm (opcional):</translation>
    </message>
    <message>
        <source>1. Who is exercising?</source>
        <translation>1. ¿Quién se ejercita?</translation>
    </message>
    <message>
        <source>New patient:</source>
        <translation>Paciente nuevo:</translation>
    </message>
    <message>
        <source>2. Which glove?</source>
        <translation>2. ¿Qué guante?</translation>
    </message>
    <message>
        <source>Find my glove &amp;automatically</source>
        <translation>Buscar mi guante &amp;automáticamente</translation>
    </message>
    <message>
        <source>Glove on &amp;port:</source>
        <translation>En el &amp;puerto:</translation>
    </message>
    <message>
        <source>&amp;Simulated glove (no glove needed)</source>
        <translation>Guante &amp;simulado (sin guante real)</translation>
    </message>
    <message>
        <source>&amp;Refresh ports</source>
        <translation>Busca&amp;r</translation>
    </message>
    <message>
        <source>12 sensors (full)</source>
        <translation>12 sensores (completo)</translation>
    </message>
    <message>
        <source>6 sensors (reduced)</source>
        <translation>6 sensores (reducido)</translation>
    </message>
    <message>
        <source>simulated glove layout</source>
        <translation>disposición del guante simulado</translation>
    </message>
    <message>
        <source>&amp;Connect the glove</source>
        <translation>Co&amp;nectar</translation>
    </message>
    <message>
        <source>Calibrate the glove…</source>
        <translation>Calibrar el guante…</translation>
    </message>
    <message>
        <source>Start exercising  ▶</source>
        <translation>Empezar el ejercicio  ▶</translation>
    </message>
    <message>
        <source>Hand length {mm} mm</source>
        <translation>Longitud de la mano {mm} mm</translation>
    </message>
    <message>
        <source>Hand length not measured</source>
        <translation>Longitud de la mano sin medir</translation>
    </message>
    <message>
        <source>No patients yet: type a name and press Add patient.</source>
        <translation>Aún no hay pacientes: escriba un nombre y pulse «Añadir paciente».</translation>
    </message>
    <message>
        <source>{name}: hand length {mm} mm.</source>
        <translation>{name}: longitud de la mano {mm} mm.</translation>
    </message>
    <message>
        <source>{name}: hand length not measured; an average hand is used.</source>
        <translation>{name}: mano sin medir; se usa una mano media.</translation>
    </message>
    <message>
        <source>Type the new patient&apos;s name first.</source>
        <translation>Escriba primero el nombre del paciente nuevo.</translation>
    </message>
    <message>
        <source>{name} was added, hand length {mm} mm.</source>
        <translation>Se ha añadido a {name}, longitud de la mano {mm} mm.</translation>
    </message>
    <message>
        <source>{name} was added.</source>
        <translation>Se ha añadido a {name}.</translation>
    </message>
    <message>
        <source>Cannot read the patients: {reason}</source>
        <translation>No se pueden leer los pacientes: {reason}</translation>
    </message>
    <message>
        <source>Cannot list the serial ports: {reason}</source>
        <translation>No se pueden listar los puertos serie: {reason}</translation>
    </message>
    <message>
        <source>Glove found on {port}.</source>
        <translation>Guante encontrado en {port}.</translation>
    </message>
    <message>
        <source>No glove recognised among the serial ports; choose its port, or use the simulated glove.</source>
        <translation>No se reconoce ningún guante; elija su puerto o use el guante simulado.</translation>
    </message>
    <message>
        <source>⚠ No glove found. Plug it in and press Refresh ports, or use the simulated glove.</source>
        <translation>⚠ No hay ningún guante. Conéctelo y pulse «Buscar», o use el guante simulado.</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Conectando…</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>full</source>
        <translation>completa</translation>
    </message>
    <message>
        <source>reduced</source>
        <translation>reducida</translation>
    </message>
    <message>
        <source>Glove {serial}: {n} sensors ({layout} layout), {rate} samples per second.</source>
        <translation>Guante {serial}: {n} sensores (disposición {layout}), {rate} muestras por segundo.</translation>
    </message>
    <message>
        <source>Choose or add a patient first</source>
        <translation>Elija o añada primero un paciente</translation>
    </message>
</context>
<context>
    <name>StepPicture</name>
    <message>
        <source>six poses, each held still</source>
        <translation>seis posturas, cada una quieta</translation>
    </message>
</context>
<context>
    <name>StepRow</name>
    <message>
        <source>{step} progress</source>
        <translation>progreso: {step}</translation>
    </message>
</context>
<context>
    <name>SyncStatusLabel</name>
    <message>
        <source>clinic sync state</source>
        <translation>estado de la sincronización con la clínica</translation>
    </message>
    <message>
        <source>Clinic: checking…</source>
        <translation>Clínica: comprobando…</translation>
    </message>
    <message>
        <source>Clinic: {status}</source>
        <translation>Clínica: {status}</translation>
    </message>
</context>
<context>
    <name>TodaysPlan</name>
    <message>
        <source>Today&apos;s exercises</source>
        <translation>Los ejercicios de hoy</translation>
    </message>
    <message>
        <source>today&apos;s plan</source>
        <translation>plan de hoy</translation>
    </message>
    <message>
        <source>this week</source>
        <translation>esta semana</translation>
    </message>
    <message>
        <source>Opens the exercise page with this exercise, its sets and repetitions set (Alt+N)</source>
        <translation>Abre la página de ejercicio con este ejercicio, sus series y repeticiones (Alt+N)</translation>
    </message>
    <message>
        <source>Set the home pro&amp;gram…</source>
        <translation>Fijar el pro&amp;grama en casa…</translation>
    </message>
    <message>
        <source>For the therapist: the exercises, how often, from when</source>
        <translation>Para el terapeuta: los ejercicios, cuántas veces, desde cuándo</translation>
    </message>
    <message>
        <source>Cannot read today&apos;s plan: {reason}</source>
        <translation>No se puede leer el plan de hoy: {reason}</translation>
    </message>
    <message>
        <source>Choose a patient to see their exercises for today.</source>
        <translation>Elija un paciente para ver sus ejercicios de hoy.</translation>
    </message>
    <message>
        <source>No exercise program for today.</source>
        <translation>Hoy no hay programa de ejercicios.</translation>
    </message>
    <message>
        <source>&amp;Next: {exercise} {dose}  ▶</source>
        <translation>&amp;Siguiente: {exercise} {dose}  ▶</translation>
    </message>
    <message>
        <source>1 repetition</source>
        <translation>1 repetición</translation>
    </message>
    <message>
        <source>{n} repetitions</source>
        <translation>{n} repeticiones</translation>
    </message>
    <message>
        <source>{exercise}, {sets} sets of {repetitions}</source>
        <translation>{exercise}, {sets} series de {repetitions}</translation>
    </message>
    <message>
        <source>{exercise}, {repetitions}</source>
        <translation>{exercise}, {repetitions}</translation>
    </message>
    <message>
        <source>This week: {done} of {prescribed} sessions done</source>
        <translation>Esta semana: {done} de {prescribed} sesiones hechas</translation>
    </message>
    <message>
        <source>Note from your therapist: {notes}</source>
        <translation>Nota de su terapeuta: {notes}</translation>
    </message>
    <message>
        <source>{done} of {per_day} done</source>
        <translation>{done} de {per_day} hechas</translation>
    </message>
    <message>
        <source>({n} more than asked)</source>
        <translation>({n} más de lo pedido)</translation>
    </message>
    <message>
        <source>{n} stopped early</source>
        <translation>{n} paradas antes</translation>
    </message>
</context>
<context>
    <name>WeeklyGoal</name>
    <message>
        <source>weekly goal</source>
        <translation>objetivo semanal</translation>
    </message>
    <message>
        <source>Cannot read your week: {error}</source>
        <translation>No se puede leer su semana: {error}</translation>
    </message>
</context>
<context>
    <name>WhichHand</name>
    <message>
        <source>This glove does not say which hand it is for. Which hand is wearing the glove?</source>
        <translation>Este guante no dice para qué mano es. ¿En qué mano lleva el guante?</translation>
    </message>
    <message>
        <source>which hand question</source>
        <translation>pregunta: qué mano</translation>
    </message>
    <message>
        <source>&amp;Left hand</source>
        <translation>Mano &amp;izquierda</translation>
    </message>
    <message>
        <source>the left hand is wearing the glove</source>
        <translation>el guante está en la mano izquierda</translation>
    </message>
    <message>
        <source>&amp;Right hand</source>
        <translation>Mano &amp;derecha</translation>
    </message>
    <message>
        <source>the right hand is wearing the glove</source>
        <translation>el guante está en la mano derecha</translation>
    </message>
</context>
<context>
    <name>calibration</name>
    <message>
        <source>the hand was not held flat and still long enough at the end</source>
        <translation>al final la mano no estuvo plana y quieta el tiempo suficiente</translation>
    </message>
    <message>
        <source>no data came from the glove</source>
        <translation>no llegaron datos del guante</translation>
    </message>
    <message>
        <source>your thumb</source>
        <translation>su pulgar</translation>
    </message>
    <message>
        <source>your index finger</source>
        <translation>su dedo índice</translation>
    </message>
    <message>
        <source>your middle finger</source>
        <translation>su dedo corazón</translation>
    </message>
    <message>
        <source>your ring finger</source>
        <translation>su dedo anular</translation>
    </message>
    <message>
        <source>your little finger</source>
        <translation>su dedo meñique</translation>
    </message>
    <message>
        <source>the back of your hand</source>
        <translation>el dorso de la mano</translation>
    </message>
    <message>
        <source>all four fingers</source>
        <translation>los cuatro dedos</translation>
    </message>
    <message>
        <source> and </source>
        <translation> y </translation>
    </message>
    <message>
        <source>the sensor on {part}: {problem}</source>
        <translation>el sensor de {part}: {problem}</translation>
    </message>
    <message>
        <source>Hold your hand still for longer (you held it {held} s; {needed} s are needed).</source>
        <translation>Mantenga la mano quieta más tiempo (la mantuvo {held}&#xa0;s; hacen falta {needed}&#xa0;s).</translation>
    </message>
    <message>
        <source>Keep your hand still: {parts} moved.</source>
        <translation>Mantenga la mano quieta: hubo movimiento en {parts}.</translation>
    </message>
    <message>
        <source>Lay your hand flat on the table: the back of your hand was tilted {degrees} degrees.</source>
        <translation>Ponga la mano plana sobre la mesa: el dorso de la mano estaba inclinado {degrees} grados.</translation>
    </message>
    <message>
        <source>Straighten your fingers and lay them flat: {parts} was bent.</source>
        <translation>Estire los dedos y apóyelos planos: {parts} estaba doblado.</translation>
    </message>
    <message>
        <source>Straighten your fingers and lay them flat: {parts} were bent.</source>
        <translation>Estire los dedos y apóyelos planos: {parts} estaban doblados.</translation>
    </message>
</context>
<context>
    <name>cues</name>
    <message>
        <source>make a fist</source>
        <translation>cierre el puño</translation>
    </message>
    <message>
        <source>point your index finger</source>
        <translation>señale con el dedo índice</translation>
    </message>
    <message>
        <source>open your hand wide</source>
        <translation>abra bien la mano</translation>
    </message>
    <message>
        <source>pinch thumb and index</source>
        <translation>junte el pulgar y el índice</translation>
    </message>
    <message>
        <source>thumbs up</source>
        <translation>pulgar arriba</translation>
    </message>
    <message>
        <source>Hand flat and still</source>
        <translation>Mano plana y quieta</translation>
    </message>
    <message>
        <source>Relax</source>
        <translation>Relájese</translation>
    </message>
    <message>
        <source>Go: {gesture}</source>
        <translation>Ya: {gesture}</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Mantenga así</translation>
    </message>
    <message>
        <source>Rest</source>
        <translation>Descanso</translation>
    </message>
    <message>
        <source>On average you moved about {percent} % of the way to the target posture</source>
        <translation>De media llegó a cerca del {percent}&#xa0;% del camino hasta la postura objetivo</translation>
    </message>
    <message>
        <source> (an estimate, give or take {percent} %: the glove cannot see every joint of your fingers)</source>
        <translation> (estimación, ±&#xa0;{percent}&#xa0;%: el guante no ve todas las articulaciones)</translation>
    </message>
    <message>
        <source> (an estimate: the glove cannot see every joint of your fingers)</source>
        <translation> (estimación: el guante no ve todas las articulaciones)</translation>
    </message>
    <message>
        <source>The session could not be saved completely: {reason}</source>
        <translation>La sesión no se pudo guardar por completo: {reason}</translation>
    </message>
    <message>
        <source>Well done: you finished all {n} repetitions.</source>
        <translation>¡Muy bien! Ha terminado las {n} repeticiones.</translation>
    </message>
    <message>
        <source>The session stopped after {n} of {planned} repetitions. What you did is saved.</source>
        <translation>La sesión se detuvo tras {n} de {planned} repeticiones. Lo que hizo está guardado.</translation>
    </message>
    <message>
        <source>The session stopped before the first repetition was measured.</source>
        <translation>La sesión se detuvo antes de medir la primera repetición.</translation>
    </message>
    <message>
        <source>You reached the target every time ({ok} of {n}).</source>
        <translation>Alcanzó el objetivo cada vez ({ok} de {n}).</translation>
    </message>
    <message>
        <source>You reached the target in {ok} of {n} repetitions.</source>
        <translation>Alcanzó el objetivo {ok} de {n} veces.</translation>
    </message>
    <message>
        <source>The target was not reached this time (0 of {n}). Every attempt trains your hand.</source>
        <translation>Esta vez no alcanzó el objetivo (0 de {n}). Cada intento entrena su mano.</translation>
    </message>
    <message>
        <source>You started moving {seconds} s after “Go”, on average.</source>
        <translation>De media empezó {seconds}&#xa0;s después de «Ya».</translation>
    </message>
    <message>
        <source>No movement was seen in 1 repetition.</source>
        <translation>En 1 repetición no se vio ningún movimiento.</translation>
    </message>
    <message>
        <source>No movement was seen in {n} repetitions.</source>
        <translation>En {n} repeticiones no se vio ningún movimiento.</translation>
    </message>
    <message>
        <source>Your fingers bent to about {percent} % of a typical full range</source>
        <translation>Sus dedos se doblaron cerca del {percent}&#xa0;% de lo habitual</translation>
    </message>
    <message>
        <source> (an estimate, give or take {percent} %: the glove cannot see your finger tips)</source>
        <translation> (estimación, ±&#xa0;{percent}&#xa0;%: el guante no ve las puntas de los dedos)</translation>
    </message>
    <message>
        <source>Your therapist can see the details under Progress.</source>
        <translation>Su terapeuta ve los detalles en Progreso.</translation>
    </message>
</context>
<context>
    <name>engine</name>
    <message>
        <source>unexpected error: {kind}: {error}</source>
        <translation>error inesperado: {kind}: {error}</translation>
    </message>
    <message>
        <source>could not finish: {error}</source>
        <translation>no se pudo terminar: {error}</translation>
    </message>
</context>
<context>
    <name>games</name>
    <message>
        <source>Targets set for a first game (no session measured yet)</source>
        <translation>Objetivos para un primer juego (aún no hay sesiones medidas)</translation>
    </message>
    <message>
        <source>Targets set from your last 1 session</source>
        <translation>Objetivos según su última sesión</translation>
    </message>
    <message>
        <source>Targets set from your last {n} sessions</source>
        <translation>Objetivos según sus últimas {n} sesiones</translation>
    </message>
    <message>
        <source>Score {points}: {caught} of {targets} notes caught ({hit} in time, {late} late)</source>
        <translation>{points} puntos: {caught} de {targets} notas atrapadas ({hit} a tiempo, {late} tarde)</translation>
    </message>
</context>
<context>
    <name>glove</name>
    <message>
        <source>poses {poses} were not held still</source>
        <extracomment>Poses needed: the offsets and scales (six unknowns) must be fixed by the data; the cross terms may lean on the prior. Spread of pose directions below which the fit is poorly determined (six cube faces give 1, a 45-degree cone of tilts around one axis about 0.5). Rms of ``|a| - g`` after the fit above which something moved during a pose, m/s^2. Rms deviation within one pose above which the IMU was not held still, m/s^2. Prior of the fit (MAP rather than plain least squares): the MPU9250 datasheet&apos;s tolerances, scale +-3 %, cross-axis +-2 % and zero-g offset +-80 mg, as one standard deviation each; and the error of one pose&apos;s |a| (noise, and the sway of a hand holding a pose). Poses that leave a direction undetermined (a sensor on the thumb, turned about its bone, sees gravity near few of its axes) then keep that direction near the datasheet&apos;s nominal instead of fitting noise: unregularised, such fits were seen to make the tilt error several times worse.</extracomment>
        <translation>las posturas {poses} no se mantuvieron quietas</translation>
    </message>
    <message>
        <source>poses cover too few directions (spread {spread} &lt; {needed})</source>
        <translation>las posturas cubren muy pocas direcciones (dispersión {spread} &lt; {needed})</translation>
    </message>
    <message>
        <source>residual {residual} m/s^2 exceeds {limit} m/s^2</source>
        <translation>el error residual {residual} m/s² supera {limit} m/s²</translation>
    </message>
    <message>
        <source>the fit found a negative scale: poses are inconsistent</source>
        <translation>el ajuste no cuadra: las posturas se contradicen</translation>
    </message>
    <message>
        <source>still period {duration} s is shorter than {needed} s</source>
        <extracomment>Largest change of the mean between the two halves of the period, rad/s (a slow turn passes the noise test). Shortest useful still period, s.</extracomment>
        <translation>el periodo quieto duró {duration} s; hacen falta {needed} s</translation>
    </message>
    <message>
        <source>the sensor moved: rms rate {noise} rad/s exceeds {limit} rad/s</source>
        <translation>el sensor se movió: la velocidad de giro {noise} rad/s supera {limit} rad/s</translation>
    </message>
    <message>
        <source>the rate drifted by {drift} rad/s during the period (slow turn?)</source>
        <translation>la velocidad de giro cambió {drift} rad/s (¿giro lento?)</translation>
    </message>
    <message>
        <source>figure-eight covered {covered} of directions (need {needed})</source>
        <extracomment>Fraction of direction cells a good figure-eight visits. Isotropy of the directions below which the ellipsoid is poorly determined. Residual above which the environment was not clean (or the sensor moved through a disturbance), as a fraction of the field.</extracomment>
        <translation>el ocho cubrió {covered} de las direcciones (hace falta {needed})</translation>
    </message>
    <message>
        <source>directions bunched on one side (spread {spread} &lt; {needed})</source>
        <translation>las direcciones quedaron de un solo lado (dispersión {spread} &lt; {needed})</translation>
    </message>
    <message>
        <source>residual {residual} uT is large: move away from steel and electronics and repeat</source>
        <translation>el error residual {residual} µT es grande: aléjese del acero y de los aparatos eléctricos y repita</translation>
    </message>
    <message>
        <source>no still period found: start the calibration with the hand still on the table</source>
        <translation>no se encontró un periodo quieto: empiece la calibración con la mano quieta sobre la mesa</translation>
    </message>
    <message>
        <source>found {found} still poses, need 6: hold each pose still for {seconds} s</source>
        <translation>se encontraron {found} posturas quietas, hacen falta 6: mantenga cada postura quieta {seconds} s</translation>
    </message>
    <message>
        <source>{segment} gyroscope: {problem}</source>
        <translation>{segment}, giroscopio: {problem}</translation>
    </message>
    <message>
        <source>{segment} accelerometer: {problem}</source>
        <translation>{segment}, acelerómetro: {problem}</translation>
    </message>
    <message>
        <source>{segment} magnetometer: {problem}</source>
        <translation>{segment}, magnetómetro: {problem}</translation>
    </message>
    <message>
        <source>{path}: no such recording</source>
        <translation>{path}: esta grabación no existe</translation>
    </message>
    <message>
        <source>{path}: not a glove-rehab recording (not an .npz archive: damaged, cut short, or another kind of file)</source>
        <translation>{path}: no es una grabación de Glove Rehab (no es un archivo .npz: dañado, incompleto u otro tipo de archivo)</translation>
    </message>
    <message>
        <source>{path}: not a readable recording, damaged or not .npz ({error})</source>
        <translation>{path}: grabación ilegible, dañada o no .npz ({error})</translation>
    </message>
    <message>
        <source>{path}: recording format version {version}; this program reads {reads}</source>
        <translation>{path}: formato de grabación versión {version}; este programa lee la versión {reads}</translation>
    </message>
    <message>
        <source>This glove is for the left hand. Today&apos;s exercise is for the right hand: put on the right-hand glove, or choose the left hand.</source>
        <translation>Este guante es para la mano izquierda. El ejercicio de hoy es para la mano derecha: póngase el guante de la mano derecha o elija la mano izquierda.</translation>
    </message>
    <message>
        <source>This glove is for the right hand. Today&apos;s exercise is for the left hand: put on the left-hand glove, or choose the right hand.</source>
        <translation>Este guante es para la mano derecha. El ejercicio de hoy es para la mano izquierda: póngase el guante de la mano izquierda o elija la mano derecha.</translation>
    </message>
    <message>
        <source>back of the hand</source>
        <translation>dorso de la mano</translation>
    </message>
    <message>
        <source>thumb, base in the palm</source>
        <translation>pulgar, base en la palma</translation>
    </message>
    <message>
        <source>thumb, first bone</source>
        <translation>pulgar, primera falange</translation>
    </message>
    <message>
        <source>thumb, tip bone</source>
        <translation>pulgar, falange de la punta</translation>
    </message>
    <message>
        <source>index finger, first bone</source>
        <translation>índice, primera falange</translation>
    </message>
    <message>
        <source>index finger, middle bone</source>
        <translation>índice, falange media</translation>
    </message>
    <message>
        <source>index finger, tip bone</source>
        <translation>índice, falange de la punta</translation>
    </message>
    <message>
        <source>middle finger, first bone</source>
        <translation>dedo medio, primera falange</translation>
    </message>
    <message>
        <source>middle finger, middle bone</source>
        <translation>dedo medio, falange media</translation>
    </message>
    <message>
        <source>middle finger, tip bone</source>
        <translation>dedo medio, falange de la punta</translation>
    </message>
    <message>
        <source>ring finger, first bone</source>
        <translation>anular, primera falange</translation>
    </message>
    <message>
        <source>ring finger, middle bone</source>
        <translation>anular, falange media</translation>
    </message>
    <message>
        <source>ring finger, tip bone</source>
        <translation>anular, falange de la punta</translation>
    </message>
    <message>
        <source>little finger, first bone</source>
        <translation>meñique, primera falange</translation>
    </message>
    <message>
        <source>little finger, middle bone</source>
        <translation>meñique, falange media</translation>
    </message>
    <message>
        <source>little finger, tip bone</source>
        <translation>meñique, falange de la punta</translation>
    </message>
    <message>
        <source>base in the palm</source>
        <extracomment>Which bone of its digit a segment is, in plain words (the second half of its display name), marked alone too: the calibration wizard says the digit in its own words and the bone beside it.</extracomment>
        <translation>base en la palma</translation>
    </message>
    <message>
        <source>first bone</source>
        <translation>primera falange</translation>
    </message>
    <message>
        <source>middle bone</source>
        <translation>falange media</translation>
    </message>
    <message>
        <source>tip bone</source>
        <translation>falange de la punta</translation>
    </message>
    <message>
        <source>the calibration is for {n} IMUs, this glove has {glove_n}</source>
        <translation>la calibración es para {n} sensores; este guante tiene {glove_n}</translation>
    </message>
    <message>
        <source>no reference pose in the first {seconds} s: start with the hand flat on the table and still for at least a second</source>
        <extracomment>(S,) bool, the IMUs whose heading came from the hand model at the reference pose (set with it). (S,) rad, the turn about the vertical given to each IMU&apos;s (canonical) orientation for that. The in-session accelerometer fit of a glove without a calibration (None with one, or when off).</extracomment>
        <translation>no hubo postura de referencia en los primeros {seconds} s: empiece con la mano plana sobre la mesa y quieta al menos un segundo</translation>
    </message>
    <message>
        <source>the recording ended before a reference pose was found: it needs the hand still and flat at the start</source>
        <translation>la grabación terminó antes de encontrar una postura de referencia: al principio la mano debe estar plana y quieta</translation>
    </message>
    <message>
        <source>the glove speaks wire protocol {version}; this program reads {major}.x (update the glove firmware)</source>
        <translation>el guante usa el protocolo {version}; este programa lee {major}.x (actualice el software del guante)</translation>
    </message>
    <message>
        <source>the glove speaks wire protocol {version}; this program reads {major}.x (update glove-rehab)</source>
        <translation>el guante usa el protocolo {version}; este programa lee {major}.x (actualice Glove Rehab)</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>conectando</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>conectado</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>perdido</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>reconectando</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>terminado</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>cerrado</translation>
    </message>
    <message>
        <source>the glove changed: {old} ({old_layout}, {old_n} IMUs) became {new} ({new_layout}, {new_n} IMUs); start a new session</source>
        <translation>el guante cambió: {old} ({old_layout}, {old_n} sensores) pasó a ser {new} ({new_layout}, {new_n} sensores); empiece una sesión nueva</translation>
    </message>
    <message>
        <source>state {state}; {bytes} bytes read, {crc} CRC errors, {decode} decode errors, {refused} refused</source>
        <translation>estado {state}; {bytes} bytes leídos, {crc} errores de suma de control, {decode} errores de lectura, {refused} rechazados</translation>
    </message>
    <message>
        <source>{port}: {message}</source>
        <translation>{port}: {message}</translation>
    </message>
    <message>
        <source>{message}; last error: {error}</source>
        <translation>{message}; último error: {error}</translation>
    </message>
    <message>
        <source>no hello from a glove on {port} within {seconds} s ({details}): is the glove plugged in and running the glove-rehab firmware?</source>
        <translation>ningún guante respondió en {port} en {seconds} s ({details}): ¿está el guante conectado y con el software de Glove Rehab?</translation>
    </message>
    <message>
        <source>any matching port</source>
        <translation>ningún puerto adecuado</translation>
    </message>
    <message>
        <source>no valid message for {seconds} s</source>
        <translation>ningún mensaje válido durante {seconds} s</translation>
    </message>
    <message>
        <source>cannot list serial ports: {error}</source>
        <translation>no se pueden listar los puertos serie: {error}</translation>
    </message>
    <message>
        <source>no serial port with USB serial number {serial}</source>
        <translation>ningún puerto serie con el número de serie USB {serial}</translation>
    </message>
    <message>
        <source>no serial port with USB id {usb_id}</source>
        <translation>ningún puerto serie con el identificador USB {usb_id}</translation>
    </message>
    <message>
        <source>cannot open {port}: {error}</source>
        <translation>no se puede abrir {port}: {error}</translation>
    </message>
</context>
<context>
    <name>goal</name>
    <message>
        <source>This week {met} of {goal} days</source>
        <translation>Esta semana {met} de {goal} días</translation>
    </message>
    <message>
        <source>goal reached</source>
        <translation>objetivo cumplido</translation>
    </message>
    <message>
        <source>streak {days}, {weeks}</source>
        <translation>racha {days}, {weeks}</translation>
    </message>
    <message>
        <source>from your home program</source>
        <translation>de su programa en casa</translation>
    </message>
    <message>
        <source>a default goal</source>
        <translation>un objetivo por defecto</translation>
    </message>
    <message>
        <source>, {n} sessions each day</source>
        <translation>, {n} sesiones cada día</translation>
    </message>
    <message>
        <source>Goal: {days} a week{per_day} ({source})</source>
        <translation>Objetivo: {days} a la semana{per_day} ({source})</translation>
    </message>
    <message>
        <source>This week: {met} of {goal} days done</source>
        <translation>Esta semana: {met} de {goal} días hechos</translation>
    </message>
    <message>
        <source>goal reached!</source>
        <translation>¡objetivo cumplido!</translation>
    </message>
    <message>
        <source>Streak: {weeks} in a row with the goal reached, {days} in a row exercised</source>
        <translation>Racha: {weeks} cumpliendo el objetivo, {days} haciendo ejercicio</translation>
    </message>
    <message>
        <source>exercise today to keep it going</source>
        <translation>haga ejercicio hoy para no romperla</translation>
    </message>
    <message>
        <source>start one today</source>
        <translation>empiece una hoy</translation>
    </message>
    <message>
        <source>Mo</source>
        <translation>Lu</translation>
    </message>
    <message>
        <source>Tu</source>
        <translation>Ma</translation>
    </message>
    <message>
        <source>We</source>
        <translation>Mi</translation>
    </message>
    <message>
        <source>Th</source>
        <translation>Ju</translation>
    </message>
    <message>
        <source>Fr</source>
        <translation>Vi</translation>
    </message>
    <message>
        <source>Sa</source>
        <translation>Sá</translation>
    </message>
    <message>
        <source>Su</source>
        <translation>Do</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 día</translation>
    </message>
    <message>
        <source>{n} days</source>
        <translation>{n} días</translation>
    </message>
    <message>
        <source>1 week</source>
        <translation>1 semana</translation>
    </message>
    <message>
        <source>{n} weeks</source>
        <translation>{n} semanas</translation>
    </message>
</context>
<context>
    <name>grades</name>
    <message>
        <source>excellent</source>
        <translation>excelente</translation>
    </message>
    <message>
        <source>good</source>
        <translation>bueno</translation>
    </message>
    <message>
        <source>fair</source>
        <translation>regular</translation>
    </message>
    <message>
        <source>poor</source>
        <translation>deficiente</translation>
    </message>
</context>
<context>
    <name>joints</name>
    <message>
        <source>estimated</source>
        <translation>estimado</translation>
    </message>
    <message>
        <source>thumb</source>
        <translation>pulgar</translation>
    </message>
    <message>
        <source>index</source>
        <translation>índice</translation>
    </message>
    <message>
        <source>middle</source>
        <translation>corazón</translation>
    </message>
    <message>
        <source>ring</source>
        <translation>anular</translation>
    </message>
    <message>
        <source>little</source>
        <translation>meñique</translation>
    </message>
    <message>
        <source>{digit} {joint} flexion</source>
        <translation>{digit} {joint} flexión</translation>
    </message>
    <message>
        <source>{digit} {joint} abduction</source>
        <translation>{digit} {joint} abducción</translation>
    </message>
    <message>
        <source>{joint} flexion</source>
        <translation>{joint} flexión</translation>
    </message>
    <message>
        <source>{joint} abduction</source>
        <translation>{joint} abducción</translation>
    </message>
</context>
<context>
    <name>marks</name>
    <message>
        <source>Connected</source>
        <translation>Conectado</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Conectando…</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>Perdido</translation>
    </message>
    <message>
        <source>Reconnecting…</source>
        <translation>Reconectando…</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>No conectado</translation>
    </message>
    <message>
        <source>Good</source>
        <translation>Bien</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>Repetir</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Revisar</translation>
    </message>
</context>
<context>
    <name>norms</name>
    <message>
        <source>the unaffected left hand, session {session}</source>
        <translation>la mano izquierda no afectada, sesión {session}</translation>
    </message>
    <message>
        <source>the unaffected right hand, session {session}</source>
        <translation>la mano derecha no afectada, sesión {session}</translation>
    </message>
    <message>
        <source>mixed: {sources}</source>
        <translation>mixta: {sources}</translation>
    </message>
    <message>
        <source>published norm ({degrees} deg)</source>
        <translation>norma publicada ({degrees} grados)</translation>
    </message>
    <message>
        <source>given norm</source>
        <translation>norma indicada</translation>
    </message>
</context>
<context>
    <name>programs</name>
    <message>
        <source>week (Monday)</source>
        <translation>semana (lunes)</translation>
    </message>
    <message>
        <source>sessions done / prescribed</source>
        <translation>sesiones hechas / prescritas</translation>
    </message>
    <message>
        <source>adherence</source>
        <translation>adherencia</translation>
    </message>
    <message>
        <source>stopped early (not counted)</source>
        <translation>paradas antes (no cuentan)</translation>
    </message>
    <message>
        <source>note</source>
        <translation>nota</translation>
    </message>
    <message>
        <source>from</source>
        <translation>desde</translation>
    </message>
    <message>
        <source>to</source>
        <translation>hasta</translation>
    </message>
    <message>
        <source>exercises (sets x repetitions, targets)</source>
        <translation>ejercicios (series x repeticiones, objetivos)</translation>
    </message>
    <message>
        <source>sessions</source>
        <translation>sesiones</translation>
    </message>
    <message>
        <source>state</source>
        <translation>estado</translation>
    </message>
    <message>
        <source>target TAM {deg} deg</source>
        <translation>TAM objetivo {deg} grados</translation>
    </message>
    <message>
        <source>target success {percent} %</source>
        <translation>éxito objetivo {percent} %</translation>
    </message>
    <message>
        <source>withdrawn {date}</source>
        <translation>retirado el {date}</translation>
    </message>
    <message>
        <source>set {date}</source>
        <translation>fijado el {date}</translation>
    </message>
    <message>
        <source>by {author}</source>
        <translation>por {author}</translation>
    </message>
    <message>
        <source>at the clinic</source>
        <translation>en la clínica</translation>
    </message>
    <message>
        <source>replaced from {date}</source>
        <translation>sustituido desde el {date}</translation>
    </message>
    <message>
        <source>this week, so far</source>
        <translation>esta semana, hasta ahora</translation>
    </message>
    <message>
        <source>revised (the earlier figure is kept in the database)</source>
        <translation>revisado (la cifra anterior se conserva en la base de datos)</translation>
    </message>
    <message>
        <source>No program is in force today.</source>
        <translation>Hoy no hay ningún programa vigente.</translation>
    </message>
    <message>
        <source>Program in force since {start} until {end}</source>
        <translation>Programa vigente del {start} al {end}</translation>
    </message>
    <message>
        <source>Program in force since {start}</source>
        <translation>Programa vigente desde el {start}</translation>
    </message>
    <message>
        <source>{exercises}; {per_day} session(s) of each a day, {days} day(s) a week.</source>
        <translation>{exercises}; {per_day} sesión(es) de cada uno al día, {days} día(s) a la semana.</translation>
    </message>
    <message>
        <source>Notes: {notes}</source>
        <translation>Notas: {notes}</translation>
    </message>
    <message>
        <source>Targets, against what the glove measured:</source>
        <translation>Objetivos, frente a lo que midió el guante:</translation>
    </message>
    <message>
        <source>Adherence per week, Monday to Sunday in the patient&apos;s calendar ({zone}): sessions done of the sessions prescribed. A session is done when it ran the prescribed exercise to its end with at least the prescribed sets x repetitions in which the glove measured a movement; each day counts at most the sessions prescribed for it, each week at most its days per week. A session stopped early, or with fewer repetitions, is counted apart and not as done.</source>
        <translation>Adherencia por semana, de lunes a domingo en el calendario del paciente ({zone}): sesiones hechas de las prescritas. Una sesión está hecha cuando hizo el ejercicio prescrito hasta el final, con al menos las series x repeticiones prescritas en las que el guante midió un movimiento; cada día cuenta como mucho las sesiones prescritas para él, cada semana como mucho sus días por semana. Una sesión parada antes, o con menos repeticiones, se cuenta aparte y no como hecha.</translation>
    </message>
    <message>
        <source>{per_day} a day, {days} days a week</source>
        <translation>{per_day} al día, {days} días a la semana</translation>
    </message>
    <message>
        <source>{exercise}, {first} to {last}</source>
        <translation>{exercise}, del {first} al {last}</translation>
    </message>
    <message>
        <source>{head}: no session, nothing to compare with the targets</source>
        <translation>{head}: ninguna sesión, nada que comparar con los objetivos</translation>
    </message>
    <message>
        <source>success {ok} of {n} repetitions with a movement ({rate}), target {target} %</source>
        <translation>éxito en {ok} de {n} repeticiones con movimiento ({rate}), objetivo {target} %</translation>
    </message>
    <message>
        <source>mean TAM not measured, target {target} deg</source>
        <translation>TAM medio no medido, objetivo {target} grados</translation>
    </message>
    <message>
        <source>mean TAM about {tam} deg (estimated), target {target} deg</source>
        <translation>TAM medio de unos {tam} grados (estimado), objetivo {target} grados</translation>
    </message>
    <message>
        <source>mean TAM {tam} deg, target {target} deg</source>
        <translation>TAM medio {tam} grados, objetivo {target} grados</translation>
    </message>
    <message>
        <source>{head} ({n} session(s))</source>
        <translation>{head} ({n} sesión(es))</translation>
    </message>
    <message>
        <source>{sets} sets of {repetitions} make {n} repetitions in one session; at most {most} (the most one session runs in the window): prescribe more sessions a day instead</source>
        <translation>{sets} series de {repetitions} suman {n} repeticiones en una sesión; como máximo {most} (lo más que admite una sesión): prescriba más sesiones al día</translation>
    </message>
    <message>
        <source>a program needs at least one exercise</source>
        <translation>un programa necesita al menos un ejercicio</translation>
    </message>
    <message>
        <source>the program ends ({end}) before it starts ({start})</source>
        <translation>el programa termina ({end}) antes de empezar ({start})</translation>
    </message>
</context>
<context>
    <name>protocols</name>
    <message>
        <source>Fist clench</source>
        <translation>Cerrar el puño</translation>
    </message>
    <message>
        <source>Index point (&quot;number one&quot;)</source>
        <translation>Señalar con el índice («número uno»)</translation>
    </message>
    <message>
        <source>Range of motion: open and close every finger fully</source>
        <translation>Amplitud de movimiento: abrir y cerrar del todo cada dedo</translation>
    </message>
    <message>
        <source>Lay your hand flat on the table, fingers straight and together, and keep it still.</source>
        <translation>Ponga la mano plana sobre la mesa, con los dedos rectos y juntos, y no la mueva.</translation>
    </message>
    <message>
        <source>Relax your hand on the table.</source>
        <translation>Relaje la mano sobre la mesa.</translation>
    </message>
    <message>
        <source>Relax your hand.</source>
        <translation>Relaje la mano.</translation>
    </message>
    <message>
        <source>Make a fist: close all your fingers, thumb over them. Go!</source>
        <translation>Cierre el puño: doble todos los dedos, con el pulgar encima. ¡Ya!</translation>
    </message>
    <message>
        <source>Close your hand as tightly as you can: bend every finger fully. Go!</source>
        <translation>Cierre la mano lo más fuerte que pueda: doble del todo cada dedo. ¡Ya!</translation>
    </message>
    <message>
        <source>Open your hand as wide as you can: straighten and spread every finger. Go!</source>
        <translation>Abra la mano todo lo que pueda: estire y separe cada dedo. ¡Ya!</translation>
    </message>
    <message>
        <source>Point with your index finger: curl the other fingers in, keep the index straight. Go!</source>
        <translation>Señale con el índice: doble los otros dedos y mantenga el índice recto. ¡Ya!</translation>
    </message>
    <message>
        <source>Hold it.</source>
        <translation>Manténgalo.</translation>
    </message>
    <message>
        <source>Open your hand and relax.</source>
        <translation>Abra la mano y relájese.</translation>
    </message>
    <message>
        <source>Rest.</source>
        <translation>Descanse.</translation>
    </message>
    <message>
        <source>Rest for a moment. Set {next} of {sets} starts soon.</source>
        <translation>Descanse un momento. La serie {next} de {sets} empieza pronto.</translation>
    </message>
    <message>
        <source>Catch the notes (game)</source>
        <extracomment>The notes game&apos;s title and cue sentences (assessment.games.notes.TITLE, INSTRUCTIONS), shown like a protocol&apos;s.</extracomment>
        <translation>Atrapar las notas (juego)</translation>
    </message>
    <message>
        <source>A note! Close your hand to catch it.</source>
        <translation>¡Una nota! Cierre la mano para atraparla.</translation>
    </message>
    <message>
        <source>Open your hand.</source>
        <translation>Abra la mano.</translation>
    </message>
    <message>
        <source>Get ready for the next note.</source>
        <translation>Prepárese para la siguiente nota.</translation>
    </message>
</context>
<context>
    <name>repetitions</name>
    <message>
        <source>no movement detected</source>
        <translation>ningún movimiento detectado</translation>
    </message>
    <message>
        <source>started too late: {reaction} s after the cue (at most {most} s)</source>
        <translation>empezó demasiado tarde: {reaction} s después de la señal (como máximo {most} s)</translation>
    </message>
    <message>
        <source>did not hold the gesture: {held} s (at least {least} s)</source>
        <translation>no mantuvo el gesto: {held} s (al menos {least} s)</translation>
    </message>
    <message>
        <source>the other fingers moved too: individuation {individuation} (at least {least})</source>
        <translation>los otros dedos también se movieron: independencia {individuation} (al menos {least})</translation>
    </message>
    <message>
        <source>moved the other way: the hand opened instead of closing</source>
        <extracomment>Several reasons of one repetition are joined with this.</extracomment>
        <translation>se movió al revés: la mano se abrió en lugar de cerrarse</translation>
    </message>
    <message>
        <source>moved the other way: the hand closed instead of opening</source>
        <translation>se movió al revés: la mano se cerró en lugar de abrirse</translation>
    </message>
    <message>
        <source>did not reach the target: {percent} % of the asked-for closing (at least {least} %)</source>
        <translation>no alcanzó el objetivo: {percent} % del cierre pedido (al menos {least} %)</translation>
    </message>
    <message>
        <source>did not reach the target: {percent} % of the asked-for opening (at least {least} %)</source>
        <translation>no alcanzó el objetivo: {percent} % de la apertura pedida (al menos {least} %)</translation>
    </message>
</context>
<context>
    <name>sessions</name>
    <message>
        <source>stopped before the end</source>
        <translation>detenida antes del final</translation>
    </message>
    <message>
        <source>the glove stream ended before the protocol did</source>
        <translation>los datos del guante terminaron antes que el ejercicio</translation>
    </message>
    <message>
        <source>stopped by an error</source>
        <translation>detenida por un error</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrumpida</translation>
    </message>
    <message>
        <source>the hand never held still for the calibration</source>
        <translation>la mano nunca estuvo quieta para la calibración</translation>
    </message>
    <message>
        <source>the protocol stopped early</source>
        <translation>el ejercicio terminó antes de tiempo</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>el disco está lleno</translation>
    </message>
    <message>
        <source>the disk reported an input/output error</source>
        <translation>el disco informó de un error de lectura o escritura</translation>
    </message>
    <message>
        <source>the database could not be written ({error})</source>
        <translation>no se pudo escribir la base de datos ({error})</translation>
    </message>
    <message>
        <source>Recording stopped: {message} ({path}). {saved} frames were saved; the last {held} frames ({seconds} s) were not. Free some space or check the disk, then start a new session.</source>
        <translation>Grabación detenida: {message} ({path}). Se guardaron {saved} muestras; las últimas {held} muestras ({seconds} s) no. Libere espacio o revise el disco y empiece una sesión nueva.</translation>
    </message>
</context>
<context>
    <name>speech</name>
    <message>
        <source>spoken cues are switched off for this run</source>
        <translation>los avisos hablados están apagados en esta ejecución</translation>
    </message>
    <message>
        <source>the espeak-ng program is not installed</source>
        <translation>el programa espeak-ng no está instalado</translation>
    </message>
    <message>
        <source>Qt&apos;s text-to-speech (PySide6-Addons) is not installed or has no engine</source>
        <translation>la síntesis de voz de Qt (PySide6-Addons) no está instalada o no tiene motor</translation>
    </message>
    <message>
        <source>no speech on this machine: install espeak-ng, or Qt&apos;s text-to-speech (pip install &apos;glove-rehab[speech]&apos;)</source>
        <translation>no hay voz en este ordenador: instale espeak-ng o la síntesis de voz de Qt (pip install &apos;glove-rehab[speech]&apos;)</translation>
    </message>
</context>
<context>
    <name>summaries</name>
    <message>
        <source>no published norm</source>
        <translation>sin norma publicada</translation>
    </message>
    <message>
        <source>arc {arc}</source>
        <translation>arco {arc}</translation>
    </message>
    <message>
        <source>{low} to {high} (arc {arc})</source>
        <translation>{low} a {high} (arco {arc})</translation>
    </message>
    <message>
        <source>incomplete: {why}</source>
        <translation>incompleta: {why}</translation>
    </message>
    <message>
        <source>ended early</source>
        <translation>terminada antes</translation>
    </message>
    <message>
        <source>failed: {why}</source>
        <translation>fallida: {why}</translation>
    </message>
    <message>
        <source>{n} frames lost ({seconds} s)</source>
        <translation>{n} muestras perdidas ({seconds} s)</translation>
    </message>
    <message>
        <source>glove reconnected {n}×</source>
        <translation>guante reconectado {n}×</translation>
    </message>
    <message>
        <source>{seconds} s of magnetic disturbance</source>
        <translation>{seconds} s de perturbación magnética</translation>
    </message>
    <message>
        <source>Total active motion</source>
        <translation>Movimiento activo total (TAM)</translation>
    </message>
    <message>
        <source>% of normal</source>
        <translation>% de lo normal</translation>
    </message>
    <message>
        <source>Active range of motion</source>
        <translation>Amplitud activa de movimiento</translation>
    </message>
    <message>
        <source>Repetitions that reached the target</source>
        <translation>Repeticiones que alcanzaron el objetivo</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Velocidad máxima</translation>
    </message>
    <message>
        <source>Smoothness (SPARC, closer to 0 is smoother)</source>
        <translation>Suavidad (SPARC, más cerca de 0 es más suave)</translation>
    </message>
    <message>
        <source>Reaction time</source>
        <translation>Tiempo de reacción</translation>
    </message>
    <message>
        <source>hand not recorded</source>
        <translation>mano no registrada</translation>
    </message>
    <message>
        <source>left hand</source>
        <translation>mano izquierda</translation>
    </message>
    <message>
        <source>right hand</source>
        <translation>mano derecha</translation>
    </message>
    <message>
        <source>{hand} (affected)</source>
        <translation>{hand} (afectada)</translation>
    </message>
    <message>
        <source>{hand} (unaffected)</source>
        <translation>{hand} (no afectada)</translation>
    </message>
    <message>
        <source>score {score}, {caught} of {targets} notes caught</source>
        <translation>{score} puntos, {caught} de {targets} notas atrapadas</translation>
    </message>
    <message>
        <source>{x} deg (SD not recorded)</source>
        <translation>{x} grados (DE no registrada)</translation>
    </message>
    <message>
        <source>about {x} +/- {sd} deg (estimated)</source>
        <translation>aprox. {x} +/- {sd} grados (estimado)</translation>
    </message>
    <message>
        <source>{x} +/- {sd} deg</source>
        <translation>{x} +/- {sd} grados</translation>
    </message>
    <message>
        <source>no repetition with movement</source>
        <translation>ninguna repetición con movimiento</translation>
    </message>
    <message>
        <source>{k} of {n} ({rate} %, 95 % CI {low}-{high} %)</source>
        <translation>{k} de {n} ({rate} %, IC 95 % {low}-{high} %)</translation>
    </message>
    <message>
        <source>{n} without movement</source>
        <translation>{n} sin movimiento</translation>
    </message>
    <message>
        <source>success</source>
        <translation>éxito</translation>
    </message>
    <message>
        <source>not successful</source>
        <translation>sin éxito</translation>
    </message>
    <message>
        <source>no movement detected</source>
        <translation>ningún movimiento detectado</translation>
    </message>
    <message>
        <source>reason not recorded</source>
        <translation>motivo no registrado</translation>
    </message>
    <message>
        <source>not graded (the exercise does not ask for both full flexion and full extension)</source>
        <translation>sin grado (el ejercicio no pide flexión y extensión completas)</translation>
    </message>
    <message>
        <source>{grade} (grading not recorded)</source>
        <translation>{grade} (grado no registrado)</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
</context>
</TS>
