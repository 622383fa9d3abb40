<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>EventLabels</name>
    <message>
        <source>event</source>
        <translation>evento</translation>
    </message>
    <message>
        <source>alarm</source>
        <translation>alarma</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>etapa</translation>
    </message>
    <message>
        <source>annotation</source>
        <translation>anotación</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>low</source>
        <translation>baja</translation>
    </message>
    <message>
        <source>medium</source>
        <translation>media</translation>
    </message>
    <message>
        <source>high</source>
        <translation>alta</translation>
    </message>
</context>
<context>
    <name>PatientLabels</name>
    <message>
        <source>Female</source>
        <translation>Mujer</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>Hombre</translation>
    </message>
    <message>
        <source>Other or not stated</source>
        <translation>Otro o no indicado</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Izquierda</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Derecha</translation>
    </message>
    <message>
        <source>ACL-deficient</source>
        <translation>Déficit de LCA</translation>
    </message>
    <message>
        <source>Post-reconstruction</source>
        <translation>Posreconstrucción</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Otro</translation>
    </message>
</context>
<context>
    <name>ProtocolParameters</name>
    <message>
        <source>Centre pose x</source>
        <translation>Pose central x</translation>
    </message>
    <message>
        <source>Centre pose z</source>
        <translation>Pose central z</translation>
    </message>
    <message>
        <source>Centre pose θ (ankle)</source>
        <translation>Pose central θ (tobillo)</translation>
    </message>
    <message>
        <source>Centre pose ψ (tibial)</source>
        <translation>Pose central ψ (tibial)</translation>
    </message>
    <message>
        <source>Amplitude x (half the travel)</source>
        <translation>Amplitud x (la mitad del recorrido)</translation>
    </message>
    <message>
        <source>Amplitude z (rise of the ends)</source>
        <translation>Amplitud z (elevación de los extremos)</translation>
    </message>
    <message>
        <source>Amplitude θ (ankle)</source>
        <translation>Amplitud θ (tobillo)</translation>
    </message>
    <message>
        <source>Amplitude ψ (tibial)</source>
        <translation>Amplitud ψ (tibial)</translation>
    </message>
    <message>
        <source>Knee flexion</source>
        <translation>Flexión de rodilla</translation>
    </message>
    <message>
        <source>Anterior translation</source>
        <translation>Traslación anterior</translation>
    </message>
    <message>
        <source>Internal rotation ψ</source>
        <translation>Rotación interna ψ</translation>
    </message>
    <message>
        <source>Anterior offset</source>
        <translation>Desplazamiento anterior</translation>
    </message>
    <message>
        <source>Knee flexion from</source>
        <translation>Flexión de rodilla desde</translation>
    </message>
    <message>
        <source>Knee flexion to</source>
        <translation>Flexión de rodilla hasta</translation>
    </message>
    <message>
        <source>Knee to foot (shank length)</source>
        <translation>Rodilla a pie (longitud de la pierna)</translation>
    </message>
    <message>
        <source>Linear speed</source>
        <translation>Velocidad lineal</translation>
    </message>
    <message>
        <source>Angular speed</source>
        <translation>Velocidad angular</translation>
    </message>
    <message>
        <source>Repetitions</source>
        <translation>Repeticiones</translation>
    </message>
    <message>
        <source>Warm-up repetitions</source>
        <translation>Repeticiones de calentamiento</translation>
    </message>
    <message>
        <source>Warm-up amplitude</source>
        <translation>Amplitud de calentamiento</translation>
    </message>
    <message>
        <source>Hold at the ends</source>
        <translation>Pausa en los extremos</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>WLS window S</source>
        <translation>Ventana S de WLS</translation>
    </message>
    <message>
        <source>WLS error threshold et</source>
        <translation>Umbral de error et de WLS</translation>
    </message>
    <message>
        <source>WLS convergence threshold ct</source>
        <translation>Umbral de convergencia ct de WLS</translation>
    </message>
    <message>
        <source>WLS condition threshold nt</source>
        <translation>Umbral de condición nt de WLS</translation>
    </message>
    <message>
        <source>WLS velocity threshold qpt</source>
        <translation>Umbral de velocidad qpt de WLS</translation>
    </message>
    <message>
        <source>RLS forgetting factor λ</source>
        <translation>Factor de olvido λ de RLS</translation>
    </message>
    <message>
        <source>RLS variance threshold vt</source>
        <translation>Umbral de varianza vt de RLS</translation>
    </message>
    <message>
        <source>RLS noise variance v</source>
        <translation>Varianza de ruido v de RLS</translation>
    </message>
    <message>
        <source>RLS initial variance σ₀</source>
        <translation>Varianza inicial σ₀ de RLS</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Movimiento</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>Repetitions and holds</source>
        <translation>Repeticiones y pausas</translation>
    </message>
    <message>
        <source>Estimator (expert)</source>
        <translation>Estimador (experto)</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Otro</translation>
    </message>
    <message>
        <source>Flexion-extension with hip flexion</source>
        <translation>Flexión-extensión con flexión de cadera</translation>
    </message>
    <message>
        <source>Flexion-extension with ankle and knee rotations</source>
        <translation>Flexión-extensión con rotaciones de tobillo y rodilla</translation>
    </message>
    <message>
        <source>Internal-external knee rotation</source>
        <translation>Rotación interna-externa de rodilla</translation>
    </message>
    <message>
        <source>Ankle rotation</source>
        <translation>Rotación de tobillo</translation>
    </message>
    <message>
        <source>Lachman test</source>
        <translation>Prueba de Lachman</translation>
    </message>
    <message>
        <source>Pivot-shift test (partial)</source>
        <translation>Prueba de pivot-shift (parcial)</translation>
    </message>
    <message>
        <source>Guidance (100 % carries the leg)</source>
        <translation>Guiado (100 % lleva la pierna)</translation>
    </message>
    <message>
        <source>Corridor (furthest across the path)</source>
        <translation>Pasillo (máximo a través de la trayectoria)</translation>
    </message>
    <message>
        <source>Isokinetic speed (never faster)</source>
        <translation>Velocidad isocinética (nunca más rápido)</translation>
    </message>
    <message>
        <source>Resistance along the path</source>
        <translation>Resistencia a lo largo de la trayectoria</translation>
    </message>
</context>
<context>
    <name>SessionReport</name>
    <message>
        <source>Session %1 report</source>
        <translation>Informe de la sesión %1</translation>
    </message>
    <message>
        <source>Knee rehabilitation clinic</source>
        <translation>Clínica de rehabilitación de rodilla</translation>
    </message>
</context>
<context>
    <name>genu::gui::Application</name>
    <message>
        <source>DAQ (%1)</source>
        <translation>DAQ (%1)</translation>
    </message>
    <message>
        <source>digital twin</source>
        <translation>gemelo digital</translation>
    </message>
    <message>
        <source>Genu cannot open the clinic database</source>
        <translation>Genu no puede abrir la base de datos de la clínica</translation>
    </message>
    <message>
        <source>Users</source>
        <translation>Usuarios</translation>
    </message>
    <message>
        <source>Audit trail</source>
        <translation>Registro de auditoría</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Ajustes</translation>
    </message>
    <message>
        <source>About</source>
        <translation>Acerca de</translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation>no cargada</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pacientes</translation>
    </message>
    <message>
        <source>Protocols</source>
        <translation>Protocolos</translation>
    </message>
</context>
<context>
    <name>genu::gui::LiveEventText</name>
    <message>
        <source>moving to the path</source>
        <translation>hacia la trayectoria</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en marcha</translation>
    </message>
    <message>
        <source>pausing</source>
        <translation>pausando</translation>
    </message>
    <message>
        <source>paused (holding on the path)</source>
        <translation>en pausa (sujeto en la trayectoria)</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>deteniendo</translation>
    </message>
    <message>
        <source>stopped (holding)</source>
        <translation>detenido (sujeto)</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>parada de emergencia</translation>
    </message>
    <message>
        <source>protocol completed</source>
        <translation>protocolo completado</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>en reposo</translation>
    </message>
    <message>
        <source>the recorder caught up</source>
        <translation>la grabación se ha puesto al día</translation>
    </message>
    <message>
        <source>the recorder writes again; resume when ready</source>
        <translation>la grabación vuelve a escribir; reanude cuando esté listo</translation>
    </message>
    <message>
        <source>recording backlog: the exercise holds until the recorder catches up</source>
        <translation>grabación retrasada: el ejercicio se detiene hasta que se ponga al día</translation>
    </message>
    <message>
        <source>set-up</source>
        <translation>preparación</translation>
    </message>
    <message>
        <source>test</source>
        <translation>prueba</translation>
    </message>
    <message>
        <source>back to neutral</source>
        <translation>vuelta a neutro</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>calentamiento</translation>
    </message>
    <message>
        <source>exercise</source>
        <translation>ejercicio</translation>
    </message>
    <message>
        <source>start</source>
        <translation>inicio</translation>
    </message>
    <message>
        <source>pause</source>
        <translation>pausa</translation>
    </message>
    <message>
        <source>resume</source>
        <translation>reanudación</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>parada</translation>
    </message>
    <message>
        <source>emergency-stop</source>
        <translation>parada de emergencia</translation>
    </message>
    <message>
        <source>the worker received %1 (#%2)</source>
        <translation>el controlador recibió %1 (n.º %2)</translation>
    </message>
    <message>
        <source>stage %1: %2</source>
        <translation>etapa %1: %2</translation>
    </message>
    <message>
        <source>repetition %1 of %2 completed</source>
        <translation>repetición %1 de %2 completada</translation>
    </message>
    <message>
        <source>emergency stopped (holding); acknowledge to go on</source>
        <translation>parado por emergencia (sujeto); confirme para continuar</translation>
    </message>
    <message>
        <source>fault: the supervisor holds; acknowledge the alarm</source>
        <translation>fallo: el supervisor sujeta el robot; confirme la alarma</translation>
    </message>
    <message>
        <source>held: resume re-plans from here, or end the session</source>
        <translation>sujeto: reanudar replanifica desde aquí, o finalice la sesión</translation>
    </message>
</context>
<context>
    <name>genu::gui::WorkerLiveSession</name>
    <message>
        <source>robot connected</source>
        <translation>robot conectado</translation>
    </message>
    <message>
        <source>the digital twin (sim backend), at rest at the protocol&apos;s start</source>
        <translation>el gemelo digital (backend sim), en reposo al inicio del protocolo</translation>
    </message>
    <message>
        <source>patient and protocol</source>
        <translation>paciente y protocolo</translation>
    </message>
    <message>
        <source>limits</source>
        <translation>límites</translation>
    </message>
    <message>
        <source>%1, %2 v%3, %4 side</source>
        <translation>%1, %2 v%3, lado %4</translation>
    </message>
    <message>
        <source>the whole path validates on the robot with a %1 kg leg (%2 s)</source>
        <translation>toda la trayectoria es válida en el robot con una pierna de %1 kg (%2 s)</translation>
    </message>
    <message>
        <source>estimator ready</source>
        <translation>estimador listo</translation>
    </message>
    <message>
        <source>recording ready</source>
        <translation>grabación lista</translation>
    </message>
    <message>
        <source>rehearsal: nothing is recorded</source>
        <translation>ensayo: no se graba nada</translation>
    </message>
    <message>
        <source>the clinic database %1</source>
        <translation>la base de datos de la clínica %1</translation>
    </message>
    <message>
        <source>the clinic server %1</source>
        <translation>el servidor de la clínica %1</translation>
    </message>
    <message>
        <source>the robot&apos;s DAQ card answers on every channel (%1)</source>
        <translation>la tarjeta DAQ del robot responde en todos los canales (%1)</translation>
    </message>
</context>
<context>
    <name>genu::ui::AboutPage</name>
    <message>
        <source>Genu %1</source>
        <translation>Genu %1</translation>
    </message>
    <message>
        <source>Knee rehabilitation and laxity assessment with the UPV 3UPS+RPU parallel robot: model-based control with an online estimate of the patient&apos;s leg mass, without a force sensor.</source>
        <translation>Rehabilitación de rodilla y evaluación de la laxitud con el robot paralelo 3UPS+RPU de la UPV: control basado en modelo con una estimación en línea de la masa de la pierna del paciente, sin sensor de fuerza.</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>Componentes</translation>
    </message>
    <message>
        <source>This workstation</source>
        <translation>Este puesto de trabajo</translation>
    </message>
    <message>
        <source>Kernel:</source>
        <translation>Núcleo:</translation>
    </message>
    <message>
        <source>%1: real-time kernel, fit for clinical sessions on the robot.</source>
        <translation>%1: núcleo de tiempo real, apto para sesiones clínicas con el robot.</translation>
    </message>
    <message>
        <source>%1: not a real-time kernel. Fine for the digital twin, training and development; the clinical workstation runs PREEMPT_RT.</source>
        <translation>%1: no es un núcleo de tiempo real. Adecuado para el gemelo digital, la formación y el desarrollo; el puesto clínico usa PREEMPT_RT.</translation>
    </message>
    <message>
        <source>Preemption:</source>
        <translation>Apropiación:</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <source>Clinic database:</source>
        <translation>Base de datos de la clínica:</translation>
    </message>
    <message>
        <source>Universitat Politècnica de València. The robot&apos;s hardware emergency stop is wired outside the software; the software emergency stop (F12 or Ctrl+Space) brings the robot to a controlled stop and holds it.</source>
        <translation>Universitat Politècnica de València. La parada de emergencia física del robot está cableada fuera del software; la parada de emergencia del software (F12 o Ctrl+Espacio) detiene el robot de forma controlada y lo mantiene en posición.</translation>
    </message>
    <message>
        <source>&amp;Copy details</source>
        <translation>&amp;Copiar detalles</translation>
    </message>
</context>
<context>
    <name>genu::ui::AlarmBanner</name>
    <message>
        <source>&amp;Acknowledge</source>
        <translation>&amp;Reconocer</translation>
    </message>
    <message>
        <source>Acknowledge the alarm shown; it is logged with the session</source>
        <translation>Reconocer la alarma mostrada; queda registrada con la sesión</translation>
    </message>
    <message>
        <source>%1  (t = %2 s)</source>
        <translation>%1  (t = %2 s)</translation>
    </message>
    <message numerus="yes">
        <source>  +%n more</source>
        <translation>
            <numerusform>  +%n más</numerusform>
            <numerusform>  +%n más</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>genu::ui::AuditPage</name>
    <message>
        <source>Audit trail</source>
        <translation>Registro de auditoría</translation>
    </message>
    <message>
        <source>Who created, changed, viewed, exported or deleted what, and when. The trail is append-only and each entry is chained by hash to the previous one, so that any change to it can be detected.</source>
        <translation>Quién creó, cambió, consultó, exportó o borró qué, y cuándo. El registro solo admite añadir entradas y cada una está encadenada por hash a la anterior, de modo que cualquier cambio se puede detectar.</translation>
    </message>
    <message>
        <source>Search user, object or detail</source>
        <translation>Buscar usuario, objeto o detalle</translation>
    </message>
    <message>
        <source>&amp;Filter:</source>
        <translation>&amp;Filtro:</translation>
    </message>
    <message>
        <source>A&amp;ction:</source>
        <translation>A&amp;cción:</translation>
    </message>
    <message>
        <source>U&amp;ser:</source>
        <translation>U&amp;suario:</translation>
    </message>
    <message>
        <source>&amp;Verify chain</source>
        <translation>&amp;Verificar la cadena</translation>
    </message>
    <message>
        <source>&amp;Export CSV...</source>
        <translation>&amp;Exportar CSV...</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Hora</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Usuario</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Acción</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Objeto</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Detalle</translation>
    </message>
    <message>
        <source>All actions</source>
        <translation>Todas las acciones</translation>
    </message>
    <message>
        <source>All users</source>
        <translation>Todos los usuarios</translation>
    </message>
    <message>
        <source>hash %1</source>
        <translation>hash %1</translation>
    </message>
    <message>
        <source>%1 of %2 entries shown</source>
        <translation>%1 de %2 entradas mostradas</translation>
    </message>
    <message>
        <source>The audit trail is intact: %1 entries, every hash matches its entry and the one before.</source>
        <translation>El registro de auditoría está íntegro: %1 entradas; cada hash coincide con su entrada y con la anterior.</translation>
    </message>
    <message>
        <source>at entry #%1</source>
        <translation>en la entrada n.º %1</translation>
    </message>
    <message>
        <source>somewhere</source>
        <translation>en algún punto</translation>
    </message>
    <message>
        <source>The audit trail has been altered %1: %2. Keep this database for inspection and contact the person responsible for data protection.</source>
        <translation>El registro de auditoría ha sido alterado %1: %2. Conserve esta base de datos para su inspección y avise al responsable de protección de datos.</translation>
    </message>
    <message>
        <source>Export the audit trail</source>
        <translation>Exportar el registro de auditoría</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>%1 entries exported to %2.</source>
        <translation>%1 entradas exportadas a %2.</translation>
    </message>
</context>
<context>
    <name>genu::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to Genu</source>
        <translation>Bienvenido a Genu</translation>
    </message>
    <message>
        <source>This is the first start on this workstation. Create the administrator account: the administrator manages the accounts, the settings and the robot description. There is no default password.</source>
        <translation>Es el primer inicio en este puesto. Cree la cuenta de administrador: el administrador gestiona las cuentas, los ajustes y la descripción del robot. No hay contraseña predeterminada.</translation>
    </message>
    <message>
        <source>e.g. admin or maria.lopez</source>
        <translation>p. ej. admin o maria.lopez</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Contraseña:</translation>
    </message>
    <message>
        <source>&amp;Repeat password:</source>
        <translation>&amp;Repita la contraseña:</translation>
    </message>
    <message>
        <source>&amp;Create administrator</source>
        <translation>Crear &amp;administrador</translation>
    </message>
    <message>
        <source>Long enough. A sentence of a few words is easy to remember and hard to guess.</source>
        <translation>Suficientemente larga. Una frase de unas pocas palabras es fácil de recordar y difícil de adivinar.</translation>
    </message>
    <message>
        <source>At least %1 characters (%2 more).</source>
        <translation>Al menos %1 caracteres (faltan %2).</translation>
    </message>
    <message>
        <source>Enter a name for the administrator.</source>
        <translation>Escriba un nombre para el administrador.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>La contraseña necesita al menos %1 caracteres.</translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation>Las dos contraseñas no coinciden. Escriba la misma contraseña dos veces.</translation>
    </message>
</context>
<context>
    <name>genu::ui::LiveCharts</name>
    <message>
        <source>Tracking error per actuator</source>
        <translation>Error de seguimiento por actuador</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>error (mm)</source>
        <translation>error (mm)</translation>
    </message>
    <message>
        <source>actuator %1</source>
        <translation>actuador %1</translation>
    </message>
    <message>
        <source>Estimated leg mass</source>
        <translation>Masa estimada de la pierna</translation>
    </message>
    <message>
        <source>mass (kg)</source>
        <translation>masa (kg)</translation>
    </message>
    <message>
        <source>95 % band</source>
        <translation>banda del 95 %</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>estimación</translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <source>Platform centre: measured and planned</source>
        <translation>Centro de la plataforma: medido y planificado</translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation>x (mm)</translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation>z (mm)</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>planificado</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>medido</translation>
    </message>
    <message>
        <source>Angles: measured and planned</source>
        <translation>Ángulos: medidos y planificados</translation>
    </message>
    <message>
        <source>angle (deg)</source>
        <translation>ángulo (grados)</translation>
    </message>
    <message>
        <source>theta</source>
        <translation>theta</translation>
    </message>
    <message>
        <source>psi</source>
        <translation>psi</translation>
    </message>
    <message>
        <source>theta planned</source>
        <translation>theta planificado</translation>
    </message>
    <message>
        <source>psi planned</source>
        <translation>psi planificado</translation>
    </message>
    <message>
        <source>drive limit</source>
        <translation>límite del accionamiento</translation>
    </message>
    <message>
        <source>Actuator forces against the drive limits</source>
        <translation>Fuerzas frente a los límites</translation>
    </message>
    <message>
        <source>load (% of drive limit)</source>
        <translation>carga (% del límite)</translation>
    </message>
    <message>
        <source>Patient effort along the path</source>
        <translation>Esfuerzo del paciente a lo largo de la trayectoria</translation>
    </message>
    <message>
        <source>force (N; &gt; 0 helps the motion)</source>
        <translation>fuerza (N; &gt; 0 ayuda al movimiento)</translation>
    </message>
</context>
<context>
    <name>genu::ui::LoginDialog</name>
    <message>
        <source>Sign in to Genu</source>
        <translation>Iniciar sesión en Genu</translation>
    </message>
    <message>
        <source>Genu is locked</source>
        <translation>Genu está bloqueado</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>Iniciar sesión</translation>
    </message>
    <message>
        <source>Knee rehabilitation and laxity assessment on the UPV robot.</source>
        <translation>Rehabilitación de rodilla y evaluación de la laxitud con el robot de la UPV.</translation>
    </message>
    <message>
        <source>Screen locked</source>
        <translation>Pantalla bloqueada</translation>
    </message>
    <message>
        <source>Genu locked the screen after a period without use. Type your password to go on, or sign out so that someone else can sign in.</source>
        <translation>Genu ha bloqueado la pantalla tras un periodo sin uso. Escriba su contraseña para continuar, o cierre la sesión para que otra persona pueda entrar.</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Usuario:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Contraseña:</translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation>&amp;Iniciar sesión</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Desbloquear</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>Sign &amp;out</source>
        <translation>Cerrar &amp;sesión</translation>
    </message>
    <message>
        <source>The user name or the password is wrong. Check both and try again; after several failed attempts the account is locked for a while.</source>
        <translation>El nombre de usuario o la contraseña no son correctos. Compruebe ambos y vuelva a intentarlo; tras varios intentos fallidos la cuenta se bloquea durante un tiempo.</translation>
    </message>
    <message>
        <source>This account is locked after too many failed sign-ins. An administrator can unlock it.</source>
        <translation>Esta cuenta está bloqueada tras demasiados intentos fallidos. Un administrador puede desbloquearla.</translation>
    </message>
    <message>
        <source>This account is locked after too many failed sign-ins, until %1. An administrator can unlock it sooner.</source>
        <translation>Esta cuenta está bloqueada tras demasiados intentos fallidos, hasta las %1. Un administrador puede desbloquearla antes.</translation>
    </message>
    <message>
        <source>This account is deactivated. Ask the administrator of the clinic.</source>
        <translation>Esta cuenta está desactivada. Consulte al administrador de la clínica.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Escriba su nombre de usuario.</translation>
    </message>
</context>
<context>
    <name>genu::ui::MainWindow</name>
    <message>
        <source>Administrator</source>
        <translation>Administrador</translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation>Terapeuta</translation>
    </message>
    <message>
        <source>Researcher</source>
        <translation>Investigador</translation>
    </message>
    <message>
        <source>Signed in: %1 (%2)</source>
        <translation>Sesión de %1 (%2)</translation>
    </message>
    <message>
        <source>Not signed in</source>
        <translation>Sin sesión iniciada</translation>
    </message>
    <message>
        <source>Robot: none</source>
        <translation>Robot: ninguno</translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation>Robot: %1</translation>
    </message>
    <message>
        <source>Emergency stop: %1</source>
        <translation>Parada de emergencia: %1</translation>
    </message>
    <message>
        <source> or </source>
        <translation> o </translation>
    </message>
    <message>
        <source>Genu - knee rehabilitation</source>
        <translation>Genu - rehabilitación de rodilla</translation>
    </message>
    <message>
        <source>Knee rehabilitation</source>
        <translation>Rehabilitación de rodilla</translation>
    </message>
    <message>
        <source>&amp;Lock</source>
        <translation>&amp;Bloquear</translation>
    </message>
    <message>
        <source>Lock the screen; your password opens it again</source>
        <translation>Bloquear la pantalla; su contraseña la vuelve a abrir</translation>
    </message>
    <message>
        <source>Sign &amp;out</source>
        <translation>Cerrar &amp;sesión</translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientForm</name>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>(choose)</source>
        <translation>(elija)</translation>
    </message>
    <message>
        <source>not entered</source>
        <translation>no indicado</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source>The patient gave &amp;informed consent to treatment and recording</source>
        <translation>El paciente dio su &amp;consentimiento informado al tratamiento y a la grabación</translation>
    </message>
    <message>
        <source>&amp;Record number:</source>
        <translation>N.º de &amp;historia:</translation>
    </message>
    <message>
        <source>&amp;Given name:</source>
        <translation>No&amp;mbre:</translation>
    </message>
    <message>
        <source>&amp;Family name:</source>
        <translation>&amp;Apellidos:</translation>
    </message>
    <message>
        <source>&amp;Birth date:</source>
        <translation>Fecha de &amp;nacimiento:</translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation>Se&amp;xo:</translation>
    </message>
    <message>
        <source>Affected &amp;side:</source>
        <translation>&amp;Lado afectado:</translation>
    </message>
    <message>
        <source>&amp;Diagnosis:</source>
        <translation>&amp;Diagnóstico:</translation>
    </message>
    <message>
        <source>Diagnosis &amp;category:</source>
        <translation>Ca&amp;tegoría del diagnóstico:</translation>
    </message>
    <message>
        <source>Body &amp;mass:</source>
        <translation>&amp;Masa corporal:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>Al&amp;tura:</translation>
    </message>
    <message>
        <source>&amp;Tibia length:</source>
        <translation>Longitud de la t&amp;ibia:</translation>
    </message>
    <message>
        <source>F&amp;oot length:</source>
        <translation>Longitud del &amp;pie:</translation>
    </message>
    <message>
        <source>&amp;Notes:</source>
        <translation>N&amp;otas:</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>Cance&amp;l</source>
        <translation>Cance&amp;lar</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Paciente %1</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuevo paciente</translation>
    </message>
    <message>
        <source>Your role may view patients but not change them.</source>
        <translation>Su rol permite ver pacientes pero no modificarlos.</translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientHistoryView</name>
    <message>
        <source>Session (oldest first)</source>
        <translation>Sesión (la más antigua primero)</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>&amp;Back to the list</source>
        <translation>&amp;Volver a la lista</translation>
    </message>
    <message>
        <source>&amp;Edit record</source>
        <translation>&amp;Editar ficha</translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation>&amp;Iniciar sesión de terapia</translation>
    </message>
    <message>
        <source>&amp;Review session</source>
        <translation>&amp;Revisar sesión</translation>
    </message>
    <message>
        <source>Estimated leg mass</source>
        <translation>Masa estimada de la pierna</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>Tracking error (largest actuator MAE)</source>
        <translation>Error de seguimiento (MAE del peor actuador)</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation>Rango de movimiento</translation>
    </message>
    <message>
        <source>mm, deg</source>
        <translation>mm, grados</translation>
    </message>
    <message>
        <source>Lachman anterior displacement</source>
        <translation>Desplazamiento anterior de Lachman</translation>
    </message>
    <message>
        <source>leg mass (kg)</source>
        <translation>masa de la pierna (kg)</translation>
    </message>
    <message>
        <source>tracking MAE (mm)</source>
        <translation>MAE de seguimiento (mm)</translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation>x (mm)</translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation>z (mm)</translation>
    </message>
    <message>
        <source>θ ankle (deg)</source>
        <translation>θ tobillo (grados)</translation>
    </message>
    <message>
        <source>ψ tibial (deg)</source>
        <translation>ψ tibial (grados)</translation>
    </message>
    <message>
        <source>displacement (mm)</source>
        <translation>desplazamiento (mm)</translation>
    </message>
    <message>
        <source>%1, %2 (%3)</source>
        <translation>%1, %2 (%3)</translation>
    </message>
    <message>
        <source>Born %1 · %2 · affected side %3 · %4%5 · body mass %6 · tibia %7 · foot %8%9</source>
        <translation>Nacimiento %1 · %2 · lado afectado %3 · %4%5 · masa corporal %6 · tibia %7 · pie %8%9</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source> · archived</source>
        <translation> · archivado</translation>
    </message>
    <message>
        <source>No sessions recorded yet.</source>
        <translation>Aún no hay sesiones registradas.</translation>
    </message>
    <message>
        <source>Patient effort in active exercises (peak along the path)</source>
        <translation>Esfuerzo del paciente en ejercicios activos (pico a lo largo de la trayectoria)</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>against the motion (N)</source>
        <translation>en contra del movimiento (N)</translation>
    </message>
    <message>
        <source>with the motion (N)</source>
        <translation>a favor del movimiento (N)</translation>
    </message>
    <message>
        <source>Isokinetic strength (peak over the load range)</source>
        <translation>Fuerza isocinética (pico en el rango de carga)</translation>
    </message>
    <message>
        <source>N, mm/s</source>
        <translation>N, mm/s</translation>
    </message>
    <message>
        <source>peak at the set speed (N)</source>
        <translation>pico a la velocidad fijada (N)</translation>
    </message>
    <message>
        <source>set speed (mm/s)</source>
        <translation>velocidad fijada (mm/s)</translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientTableModel</name>
    <message>
        <source>(pseudonymised)</source>
        <translation>(seudonimizado)</translation>
    </message>
    <message>
        <source>Archived</source>
        <translation>Archivado</translation>
    </message>
    <message>
        <source>Active</source>
        <translation>Activo</translation>
    </message>
    <message>
        <source>Record no.</source>
        <translation>N.º de historia</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>Nacimiento</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sexo</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Lado afectado</translation>
    </message>
    <message>
        <source>Diagnosis category</source>
        <translation>Categoría del diagnóstico</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnóstico</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientsPage</name>
    <message>
        <source>Record number or name</source>
        <translation>N.º de historia o nombre</translation>
    </message>
    <message>
        <source>Sea&amp;rch:</source>
        <translation>&amp;Buscar:</translation>
    </message>
    <message>
        <source>Both sides</source>
        <translation>Ambos lados</translation>
    </message>
    <message>
        <source>Si&amp;de:</source>
        <translation>La&amp;do:</translation>
    </message>
    <message>
        <source>All diagnoses</source>
        <translation>Todos los diagnósticos</translation>
    </message>
    <message>
        <source>Dia&amp;gnosis:</source>
        <translation>Dia&amp;gnóstico:</translation>
    </message>
    <message>
        <source>Show arc&amp;hived</source>
        <translation>Mostrar arc&amp;hivados</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>Archivar</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Conservar</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>&amp;Nuevo paciente</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Archive</source>
        <translation>&amp;Archivar</translation>
    </message>
    <message>
        <source>&amp;History</source>
        <translation>&amp;Historial</translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation>&amp;Iniciar sesión de terapia</translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation>Guardado.</translation>
    </message>
    <message numerus="yes">
        <source>%n patient(s)</source>
        <translation>
            <numerusform>%n paciente</numerusform>
            <numerusform>%n pacientes</numerusform>
        </translation>
    </message>
    <message>
        <source>Archive patient %1? The record and its sessions are kept; the list hides it unless archived patients are shown.</source>
        <translation>¿Archivar al paciente %1? La ficha y sus sesiones se conservan; la lista lo oculta salvo que se muestren los archivados.</translation>
    </message>
    <message>
        <source>Archived.</source>
        <translation>Archivado.</translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolEditor</name>
    <message>
        <source>active</source>
        <translation>activo</translation>
    </message>
    <message>
        <source>passive</source>
        <translation>pasivo</translation>
    </message>
    <message>
        <source>Passive (the robot moves the leg)</source>
        <translation>Pasivo (el robot mueve la pierna)</translation>
    </message>
    <message>
        <source>Active (the patient moves, the robot follows)</source>
        <translation>Activo (el paciente mueve, el robot acompaña)</translation>
    </message>
    <message>
        <source>Automatic by mode</source>
        <translation>Automático según el modo</translation>
    </message>
    <message>
        <source>Window least squares (WLS)</source>
        <translation>Mínimos cuadrados por ventana (WLS)</translation>
    </message>
    <message>
        <source>Recursive least squares (RLS)</source>
        <translation>Mínimos cuadrados recursivos (RLS)</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocolo</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>&amp;Mode:</source>
        <translation>&amp;Modo:</translation>
    </message>
    <message>
        <source>&amp;Estimator:</source>
        <translation>&amp;Estimador:</translation>
    </message>
    <message>
        <source>I &amp;confirm the speed above the clinical default for this protocol</source>
        <translation>&amp;Confirmo la velocidad superior a la clínica por defecto para este protocolo</translation>
    </message>
    <message>
        <source>&amp;Validate</source>
        <translation>&amp;Validar</translation>
    </message>
    <message>
        <source>Validation against the robot and the patient</source>
        <translation>Validación frente al robot y al paciente</translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation>&amp;Paciente:</translation>
    </message>
    <message>
        <source>&amp;Save version</source>
        <translation>&amp;Guardar versión</translation>
    </message>
    <message>
        <source>Cance&amp;l</source>
        <translation>Cance&amp;lar</translation>
    </message>
    <message>
        <source>New protocol from the template “%1”</source>
        <translation>Nuevo protocolo a partir de la plantilla «%1»</translation>
    </message>
    <message>
        <source>%1. Templates ship with Genu and are not changed: your protocol is saved as a copy under its own name, as version 1.</source>
        <translation>%1. Las plantillas vienen con Genu y no se modifican: su protocolo se guarda como copia con su propio nombre, como versión 1.</translation>
    </message>
    <message>
        <source>%1 (clinic)</source>
        <translation>%1 (clínica)</translation>
    </message>
    <message>
        <source>New version of “%1”</source>
        <translation>Nueva versión de «%1»</translation>
    </message>
    <message>
        <source>%1. Saving adds version %2; sessions keep the version they ran.</source>
        <translation>%1. Al guardar se añade la versión %2; las sesiones conservan la versión con la que se realizaron.</translation>
    </message>
    <message>
        <source>Not validated yet.</source>
        <translation>Aún no validado.</translation>
    </message>
    <message>
        <source>Your role may view and validate protocols but not save them.</source>
        <translation>Su rol permite ver y validar protocolos pero no guardarlos.</translation>
    </message>
    <message>
        <source>E&amp;xpert: estimator parameters</source>
        <translation>E&amp;xperto: parámetros del estimador</translation>
    </message>
    <message>
        <source>%1 to %2 %3</source>
        <translation>%1 a %2 %3</translation>
    </message>
    <message>
        <source>No patient: the robot with the empty platform</source>
        <translation>Sin paciente: el robot con la plataforma vacía</translation>
    </message>
    <message>
        <source>Changed since the last validation: validate again.</source>
        <translation>Modificado desde la última validación: vuelva a validar.</translation>
    </message>
    <message>
        <source>⚠ Faster than %1 mm/s or %2 deg/s: tick the confirmation to allow it.</source>
        <translation>⚠ Más rápido que %1 mm/s o %2 grados/s: marque la confirmación para permitirlo.</translation>
    </message>
    <message>
        <source>Confirmed: faster than the clinical default.</source>
        <translation>Confirmado: más rápido que el valor clínico por defecto.</translation>
    </message>
    <message>
        <source>Within the clinical default (%1 mm/s, %2 deg/s).</source>
        <translation>Dentro del valor clínico por defecto (%1 mm/s, %2 grados/s).</translation>
    </message>
    <message>
        <source>Runs %1: %2</source>
        <translation>Usa %1: %2</translation>
    </message>
    <message>
        <source>Automatic for a %1 exercise: WLS (window least squares) for passive, RLS (recursive least squares) for active. Validate to see the choice and its reason.</source>
        <translation>Automático para un ejercicio %1: WLS (mínimos cuadrados por ventana) para el pasivo, RLS (mínimos cuadrados recursivos) para el activo. Valide para ver la elección y su motivo.</translation>
    </message>
    <message>
        <source>Chosen by the clinic.</source>
        <translation>Elegido por la clínica.</translation>
    </message>
    <message>
        <source>Could not validate.</source>
        <translation>No se pudo validar.</translation>
    </message>
    <message>
        <source>✔ Valid: the whole path fits the robot for this leg mass.</source>
        <translation>✔ Válido: toda la trayectoria cabe en el robot para esta masa de pierna.</translation>
    </message>
    <message>
        <source>✖ Rejected: this protocol cannot run as it is.</source>
        <translation>✖ Rechazado: este protocolo no puede ejecutarse tal como está.</translation>
    </message>
    <message>
        <source>Leg mass checked: %1. Duration %2 min, %3 repetitions.</source>
        <translation>Masa de pierna comprobada: %1. Duración %2 min, %3 repeticiones.</translation>
    </message>
    <message>
        <source>Not saved: the protocol does not pass validation (reasons above).</source>
        <translation>No guardado: el protocolo no supera la validación (motivos arriba).</translation>
    </message>
    <message>
        <source>Saved as version %1.</source>
        <translation>Guardado como versión %1.</translation>
    </message>
    <message>
        <source>Not saved.</source>
        <translation>No guardado.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>No guardado: %1</translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolPreview</name>
    <message>
        <source>Platform centre, sagittal plane</source>
        <translation>Centro de la plataforma, plano sagital</translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation>x (mm)</translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation>z (mm)</translation>
    </message>
    <message>
        <source>planned path</source>
        <translation>trayectoria planificada</translation>
    </message>
    <message>
        <source>Rotations over time</source>
        <translation>Rotaciones en el tiempo</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>grados</translation>
    </message>
    <message>
        <source>θ ankle</source>
        <translation>θ tobillo</translation>
    </message>
    <message>
        <source>ψ tibial</source>
        <translation>ψ tibial</translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolTableModel</name>
    <message>
        <source>Template</source>
        <translation>Plantilla</translation>
    </message>
    <message>
        <source>Clinic</source>
        <translation>Clínica</translation>
    </message>
    <message>
        <source>WLS</source>
        <translation>WLS</translation>
    </message>
    <message>
        <source>RLS</source>
        <translation>RLS</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automático</translation>
    </message>
    <message>
        <source>Active</source>
        <translation>Activo</translation>
    </message>
    <message>
        <source>Passive</source>
        <translation>Pasivo</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocolo</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Origen</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation>Estimador</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>Guardado</translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolsPage</name>
    <message>
        <source>&amp;Library (templates ship with Genu; clinic protocols are versioned):</source>
        <translation>&amp;Biblioteca (las plantillas vienen con Genu; los protocolos de la clínica tienen versiones):</translation>
    </message>
    <message>
        <source>&amp;Version:</source>
        <translation>&amp;Versión:</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parámetro</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Saved “%1” version %2.</source>
        <translation>Guardado «%1», versión %2.</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>Version %1, %2</source>
        <translation>Versión %1, %2</translation>
    </message>
    <message>
        <source>No protocol selected.</source>
        <translation>Ningún protocolo seleccionado.</translation>
    </message>
    <message>
        <source>%1 · %2 version %3 · %4 · estimator %5</source>
        <translation>%1 · %2 versión %3 · %4 · estimador %5</translation>
    </message>
    <message>
        <source>active</source>
        <translation>activo</translation>
    </message>
    <message>
        <source>passive</source>
        <translation>pasivo</translation>
    </message>
    <message>
        <source>Speed above the clinical default</source>
        <translation>Velocidad superior a la clínica por defecto</translation>
    </message>
    <message>
        <source>confirmed</source>
        <translation>confirmada</translation>
    </message>
    <message>
        <source>&amp;Copy and edit…</source>
        <translation>&amp;Copiar y editar…</translation>
    </message>
    <message>
        <source>&amp;New version…</source>
        <translation>&amp;Nueva versión…</translation>
    </message>
    <message>
        <source>Templates are read-only: edit a copy saved under a new name</source>
        <translation>Las plantillas son de solo lectura: edite una copia guardada con otro nombre</translation>
    </message>
    <message>
        <source>Edit and save as the next version; sessions keep the version they ran</source>
        <translation>Editar y guardar como la siguiente versión; las sesiones conservan la versión con la que se realizaron</translation>
    </message>
</context>
<context>
    <name>genu::ui::ReanalysisPanel</name>
    <message>
        <source>Replay the recording through</source>
        <translation>Reproducir la grabación con</translation>
    </message>
    <message>
        <source>RLS (recursive least squares, Algorithm 2)</source>
        <translation>RLS (mínimos cuadrados recursivos, algoritmo 2)</translation>
    </message>
    <message>
        <source>WLS (window least squares, Algorithm 1)</source>
        <translation>WLS (mínimos cuadrados por ventana, algoritmo 1)</translation>
    </message>
    <message>
        <source> N^2</source>
        <translation> N^2</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Método:</translation>
    </message>
    <message>
        <source>Forgetting factor &amp;lambda:</source>
        <translation>Factor de olvido &amp;lambda:</translation>
    </message>
    <message>
        <source>&amp;Variance threshold vt:</source>
        <translation>Umbral de &amp;varianza vt:</translation>
    </message>
    <message>
        <source>&amp;Noise covariance V = v I:</source>
        <translation>Covarianza del &amp;ruido V = v I:</translation>
    </message>
    <message>
        <source>&amp;Initial covariance Sigma0 = s I:</source>
        <translation>Covarianza &amp;inicial Sigma0 = s I:</translation>
    </message>
    <message>
        <source>&amp;Window size S:</source>
        <translation>Tamaño de &amp;ventana S:</translation>
    </message>
    <message>
        <source>&amp;Error threshold et:</source>
        <translation>Umbral de &amp;error et:</translation>
    </message>
    <message>
        <source>&amp;Convergence threshold ct:</source>
        <translation>Umbral de &amp;convergencia ct:</translation>
    </message>
    <message>
        <source>Con&amp;dition threshold nt:</source>
        <translation>Umbral de con&amp;dición nt:</translation>
    </message>
    <message>
        <source>Velocity threshold &amp;qpt:</source>
        <translation>Umbral de velocidad &amp;qpt:</translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation>&amp;Reproducir</translation>
    </message>
    <message>
        <source>Leg mass: recorded estimate and re-analysis</source>
        <translation>Masa de la pierna: estimación grabada y reanálisis</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>grabada</translation>
    </message>
    <message>
        <source>re-analysis</source>
        <translation>reanálisis</translation>
    </message>
    <message>
        <source>re-analysis +- sigma</source>
        <translation>reanálisis +- sigma</translation>
    </message>
    <message>
        <source>The replay failed: %1</source>
        <translation>La reproducción falló: %1</translation>
    </message>
    <message>
        <source>%1 ticks replayed through %2: %3 accepted, %4 rejected, %5 solves.</source>
        <translation>%1 ciclos reproducidos con %2: %3 aceptados, %4 rechazados, %5 resoluciones.</translation>
    </message>
    <message>
        <source>Final leg mass: re-analysis %1 kg, recorded %2 kg.</source>
        <translation>Masa final de la pierna: reanálisis %1 kg, grabada %2 kg.</translation>
    </message>
</context>
<context>
    <name>genu::ui::ReviewPage</name>
    <message>
        <source>Choose a session from the list.</source>
        <translation>Elija una sesión de la lista.</translation>
    </message>
    <message>
        <source>S&amp;ummary</source>
        <translation>Res&amp;umen</translation>
    </message>
    <message>
        <source>Si&amp;gnals</source>
        <translation>Se&amp;ñales</translation>
    </message>
    <message>
        <source>E&amp;vents and notes</source>
        <translation>E&amp;ventos y notas</translation>
    </message>
    <message>
        <source>Re-a&amp;nalysis</source>
        <translation>Re&amp;análisis</translation>
    </message>
    <message>
        <source>Tracking error e = q - q_ref (mm)</source>
        <translation>Error de seguimiento e = q - q_ref (mm)</translation>
    </message>
    <message>
        <source>Actuator force tau (N)</source>
        <translation>Fuerza del actuador tau (N)</translation>
    </message>
    <message>
        <source>Actuator length q and reference (m)</source>
        <translation>Longitud del actuador q y referencia (m)</translation>
    </message>
    <message>
        <source>Actuator velocity (m/s)</source>
        <translation>Velocidad del actuador (m/s)</translation>
    </message>
    <message>
        <source>Platform position x, z (m)</source>
        <translation>Posición de la plataforma x, z (m)</translation>
    </message>
    <message>
        <source>Platform angles theta, psi (deg)</source>
        <translation>Ángulos de la plataforma theta, psi (grados)</translation>
    </message>
    <message>
        <source>Estimated leg mass (kg)</source>
        <translation>Masa estimada de la pierna (kg)</translation>
    </message>
    <message>
        <source>&amp;Signal:</source>
        <translation>&amp;Señal:</translation>
    </message>
    <message>
        <source>Show &amp;all</source>
        <translation>Mostrar &amp;todo</translation>
    </message>
    <message>
        <source>Wheel or +/- zooms, drag or arrows pans, Shift+drag zooms to the span, Home shows all</source>
        <translation>La rueda o +/- amplían, arrastrar o las flechas desplazan, Mayús+arrastrar amplía al tramo, Inicio lo muestra todo</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Window &amp;from:</source>
        <translation>Ventana &amp;desde:</translation>
    </message>
    <message>
        <source>&amp;to:</source>
        <translation>&amp;hasta:</translation>
    </message>
    <message>
        <source>Use s&amp;hown range</source>
        <translation>Usar el rango &amp;mostrado</translation>
    </message>
    <message>
        <source>&amp;Zoom to window</source>
        <translation>&amp;Ampliar a la ventana</translation>
    </message>
    <message>
        <source>Export &amp;CSV...</source>
        <translation>Exportar &amp;CSV...</translation>
    </message>
    <message>
        <source>Export &amp;JSON...</source>
        <translation>Exportar &amp;JSON...</translation>
    </message>
    <message>
        <source>&amp;Report (PDF)...</source>
        <translation>&amp;Informe (PDF)...</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Prioridad</translation>
    </message>
    <message>
        <source>Text</source>
        <translation>Texto</translation>
    </message>
    <message>
        <source>By</source>
        <translation>Por</translation>
    </message>
    <message>
        <source>What the therapist observed</source>
        <translation>Lo que observó el terapeuta</translation>
    </message>
    <message>
        <source>&amp;Add note</source>
        <translation>&amp;Añadir nota</translation>
    </message>
    <message>
        <source>Note &amp;at:</source>
        <translation>Nota &amp;en:</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>Leg-mass scale %1</source>
        <translation>Escala de masa de la pierna %1</translation>
    </message>
    <message>
        <source>Session %1: %2, %3 v%4, %5, %6</source>
        <translation>Sesión %1: %2, %3 v%4, %5, %6</translation>
    </message>
    <message>
        <source>q13</source>
        <translation>q13</translation>
    </message>
    <message>
        <source>q23</source>
        <translation>q23</translation>
    </message>
    <message>
        <source>q33</source>
        <translation>q33</translation>
    </message>
    <message>
        <source>q42</source>
        <translation>q42</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>%1 reference</source>
        <translation>%1 referencia</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>grados</translation>
    </message>
    <message>
        <source>theta</source>
        <translation>theta</translation>
    </message>
    <message>
        <source>psi</source>
        <translation>psi</translation>
    </message>
    <message>
        <source>leg mass</source>
        <translation>masa de la pierna</translation>
    </message>
    <message>
        <source>+- sigma</source>
        <translation>+- sigma</translation>
    </message>
    <message>
        <source>Write the note first.</source>
        <translation>Escriba primero la nota.</translation>
    </message>
    <message>
        <source>Note added at %1 s.</source>
        <translation>Nota añadida en %1 s.</translation>
    </message>
    <message>
        <source>Choose a session first.</source>
        <translation>Elija primero una sesión.</translation>
    </message>
    <message>
        <source>Report of %1 pages written to %2.</source>
        <translation>Informe de %1 páginas escrito en %2.</translation>
    </message>
    <message>
        <source>%1 samples written to %2.</source>
        <translation>%1 muestras escritas en %2.</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export session %1</source>
        <translation>Exportar la sesión %1</translation>
    </message>
    <message>
        <source>session-%1%2</source>
        <translation>sesion-%1%2</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revisión</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionListPanel</name>
    <message>
        <source>Record number or pseudonym</source>
        <translation>N.º de historia o seudónimo</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Todos</translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation>&amp;Paciente:</translation>
    </message>
    <message>
        <source>S&amp;tatus:</source>
        <translation>Es&amp;tado:</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocolo</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation>Masa de la pierna</translation>
    </message>
    <message>
        <source>Re&amp;fresh</source>
        <translation>Actuali&amp;zar</translation>
    </message>
    <message>
        <source>%1 v%2</source>
        <translation>%1 v%2</translation>
    </message>
    <message>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>no medida</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionPage</name>
    <message>
        <source>ready</source>
        <translation>preparado</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en marcha</translation>
    </message>
    <message>
        <source>paused (holding)</source>
        <translation>en pausa (manteniendo)</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>deteniendo</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>terminada</translation>
    </message>
    <message>
        <source>HIGH</source>
        <translation>ALTA</translation>
    </message>
    <message>
        <source>MEDIUM</source>
        <translation>MEDIA</translation>
    </message>
    <message>
        <source>LOW</source>
        <translation>BAJA</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>PARADA DE EMERGENCIA</translation>
    </message>
    <message>
        <source>Stops the robot at once and holds it (%1)</source>
        <translation>Detiene el robot en el acto y lo mantiene (%1)</translation>
    </message>
    <message>
        <source> or </source>
        <translation> o </translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>Parada de emergencia</translation>
    </message>
    <message>
        <source>&lt;b&gt;Therapy session&lt;/b&gt;</source>
        <translation>&lt;b&gt;Sesión de terapia&lt;/b&gt;</translation>
    </message>
    <message>
        <source>acknowledged: %1</source>
        <translation>reconocida: %1</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <source>Controlled hold where the robot is</source>
        <translation>Mantener el robot de forma controlada donde está</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Reanudar</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>&amp;Detener</translation>
    </message>
    <message>
        <source>Decelerates along the path, holds, and ends the session</source>
        <translation>Decelera a lo largo de la trayectoria, mantiene y termina la sesión</translation>
    </message>
    <message>
        <source>&amp;End session</source>
        <translation>&amp;Terminar la sesión</translation>
    </message>
    <message>
        <source>Ends a session that holds after a fault, and saves it</source>
        <translation>Termina una sesión detenida tras un fallo y la guarda</translation>
    </message>
    <message>
        <source>Annotation at the current time</source>
        <translation>Anotación en el instante actual</translation>
    </message>
    <message>
        <source>Add &amp;note</source>
        <translation>Añadir &amp;nota</translation>
    </message>
    <message>
        <source>N&amp;ote:</source>
        <translation>N&amp;ota:</translation>
    </message>
    <message>
        <source>paused by the therapist</source>
        <translation>pausada por el terapeuta</translation>
    </message>
    <message>
        <source>resumed by the therapist</source>
        <translation>reanudada por el terapeuta</translation>
    </message>
    <message>
        <source>stop requested by the therapist</source>
        <translation>parada solicitada por el terapeuta</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>nota: %1</translation>
    </message>
    <message>
        <source>Session events</source>
        <translation>Eventos de la sesión</translation>
    </message>
    <message>
        <source>&lt;b&gt;Loop health&lt;/b&gt;</source>
        <translation>&lt;b&gt;Estado del lazo&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Events&lt;/b&gt;</source>
        <translation>&lt;b&gt;Eventos&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;Nueva sesión</translation>
    </message>
    <message>
        <source>rehearsal started on the digital twin</source>
        <translation>ensayo iniciado en el gemelo digital</translation>
    </message>
    <message>
        <source>session started</source>
        <translation>sesión iniciada</translation>
    </message>
    <message>
        <source>EMERGENCY STOP by the therapist</source>
        <translation>PARADA DE EMERGENCIA por el terapeuta</translation>
    </message>
    <message>
        <source>stage %1/%2, repetition %3/%4, %5 s left</source>
        <translation>etapa %1/%2, repetición %3/%4, quedan %5 s</translation>
    </message>
    <message>
        <source>estimator %1</source>
        <translation>estimador %1</translation>
    </message>
    <message>
        <source>rehearsal (not recorded)</source>
        <translation>ensayo (sin grabar)</translation>
    </message>
    <message>
        <source>recording: %1</source>
        <translation>grabación: %1</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>grabando</translation>
    </message>
    <message>
        <source>not recording</source>
        <translation>sin grabar</translation>
    </message>
    <message>
        <source>period %1 ms&lt;br/&gt;jitter (p99) %2 ms&lt;br/&gt;missed deadlines %3&lt;br/&gt;display drops %4</source>
        <translation>periodo %1 ms&lt;br/&gt;fluctuación (p99) %2 ms&lt;br/&gt;plazos incumplidos %3&lt;br/&gt;muestras no mostradas %4</translation>
    </message>
    <message>
        <source>%1 s  %2</source>
        <translation>%1 s  %2</translation>
    </message>
    <message>
        <source>%1 s  [%2] %3</source>
        <translation>%1 s  [%2] %3</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sesión</translation>
    </message>
    <message>
        <source>#%1 (saved)</source>
        <translation>n.º %1 (guardada)</translation>
    </message>
    <message>
        <source>rehearsal on the digital twin (not recorded)</source>
        <translation>ensayo en el gemelo digital (sin grabar)</translation>
    </message>
    <message>
        <source>not saved</source>
        <translation>sin guardar</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>Fin</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation>Estimador</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 de %2</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Peak force per actuator (N)</source>
        <translation>Fuerza máxima por actuador (N)</translation>
    </message>
    <message>
        <source>Missed deadlines</source>
        <translation>Plazos incumplidos</translation>
    </message>
    <message>
        <source>Samples shown / dropped by the display</source>
        <translation>Muestras mostradas / descartadas por la vista</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation>Alarmas</translation>
    </message>
    <message>
        <source>Annotations</source>
        <translation>Anotaciones</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Session summary&lt;/h2&gt;&lt;table cellspacing=&apos;6&apos;&gt;%1&lt;/table&gt;</source>
        <translation>&lt;h2&gt;Resumen de la sesión&lt;/h2&gt;&lt;table cellspacing=&apos;6&apos;&gt;%1&lt;/table&gt;</translation>
    </message>
    <message>
        <source>emergency stop: holding; acknowledge the alarm</source>
        <translation>parada de emergencia: sujeto; confirme la alarma</translation>
    </message>
    <message>
        <source>fault: holding; acknowledge the alarm</source>
        <translation>fallo: sujeto; confirme la alarma</translation>
    </message>
    <message>
        <source>held: resume re-plans from here, or end the session</source>
        <translation>sujeto: reanudar replanifica desde aquí, o finalice la sesión</translation>
    </message>
    <message>
        <source>leg %1 kg +- %2 kg (weighed)</source>
        <translation>pierna %1 kg +- %2 kg (pesada)</translation>
    </message>
    <message>
        <source>weighing the leg</source>
        <translation>pesando la pierna</translation>
    </message>
    <message>
        <source>leg mass not measured: %1</source>
        <translation>masa de la pierna no medida: %1</translation>
    </message>
    <message>
        <source>leg mass not measured</source>
        <translation>masa de la pierna no medida</translation>
    </message>
    <message>
        <source>Reset leg &amp;estimate</source>
        <translation>Reiniciar la &amp;estimación</translation>
    </message>
    <message>
        <source>Back to the expected leg mass (while paused or held); the estimator learns again</source>
        <translation>Vuelve a la masa esperada de la pierna (en pausa o sujeto); el estimador aprende de nuevo</translation>
    </message>
    <message>
        <source>leg estimate reset by the therapist</source>
        <translation>estimación de la pierna reiniciada por el terapeuta</translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation>Masa de la pierna</translation>
    </message>
    <message>
        <source>Tracking MAE q13/q23/q33/q42</source>
        <translation>MAE de seguimiento q13/q23/q33/q42</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>How much the robot does: at 100 % it carries the leg along the path at the protocol&apos;s pace, at 0 % the patient leads and the robot only follows and compensates gravity. A change reaches the robot over about a second.</source>
        <translation>Cuánto hace el robot: al 100 % lleva la pierna por la trayectoria al ritmo del protocolo, al 0 % el paciente guía y el robot solo le sigue y compensa la gravedad. Un cambio llega al robot en alrededor de un segundo.</translation>
    </message>
    <message>
        <source>&amp;Guidance:</source>
        <translation>&amp;Guiado:</translation>
    </message>
    <message>
        <source>guidance set to %1 % by the therapist</source>
        <translation>guiado fijado al %1 % por el terapeuta</translation>
    </message>
    <message>
        <source>%1; brakes on</source>
        <translation>%1; frenos puestos</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionReport</name>
    <message>
        <source>%1, session %2, generated %3</source>
        <translation>%1, sesión %2, generado el %3</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Página %1 de %2</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>Página %1</translation>
    </message>
    <message>
        <source>Knee rehabilitation session report</source>
        <translation>Informe de sesión de rehabilitación de rodilla</translation>
    </message>
    <message>
        <source>%1: session %2, %3</source>
        <translation>%1: sesión %2, %3</translation>
    </message>
    <message>
        <source>whole session</source>
        <translation>toda la sesión</translation>
    </message>
    <message>
        <source>%1 s to %2 s</source>
        <translation>de %1 s a %2 s</translation>
    </message>
    <message>
        <source>start</source>
        <translation>inicio</translation>
    </message>
    <message>
        <source>end</source>
        <translation>fin</translation>
    </message>
    <message>
        <source>Patient and session</source>
        <translation>Paciente y sesión</translation>
    </message>
    <message>
        <source>Patient (pseudonymised)</source>
        <translation>Paciente (seudonimizado)</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sesión</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocolo</translation>
    </message>
    <message>
        <source>%1, version %2</source>
        <translation>%1, versión %2</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lado</translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation>Terapeuta</translation>
    </message>
    <message>
        <source>Started / ended</source>
        <translation>Inicio / fin</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation>Estimador</translation>
    </message>
    <message>
        <source>Control rate</source>
        <translation>Frecuencia de control</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>Software</translation>
    </message>
    <message>
        <source>Report covers</source>
        <translation>El informe abarca</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Resumen</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Completed repetitions</source>
        <translation>Repeticiones completadas</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation>Alarmas</translation>
    </message>
    <message>
        <source>%1 (%2 high priority)</source>
        <translation>%1 (%2 de prioridad alta)</translation>
    </message>
    <message>
        <source>Saturated ticks</source>
        <translation>Ciclos saturados</translation>
    </message>
    <message>
        <source>Leg-mass scale</source>
        <translation>Escala de masa de la pierna</translation>
    </message>
    <message>
        <source>Tracking and control action per actuator</source>
        <translation>Seguimiento y acción de control por actuador</translation>
    </message>
    <message>
        <source>q13</source>
        <translation>q13</translation>
    </message>
    <message>
        <source>q23</source>
        <translation>q23</translation>
    </message>
    <message>
        <source>q33</source>
        <translation>q33</translation>
    </message>
    <message>
        <source>q42</source>
        <translation>q42</translation>
    </message>
    <message>
        <source>MAE (mm)</source>
        <translation>MAE (mm)</translation>
    </message>
    <message>
        <source>std (mm)</source>
        <translation>desv. típ. (mm)</translation>
    </message>
    <message>
        <source>RV of control (N)</source>
        <translation>RV del control (N)</translation>
    </message>
    <message>
        <source>Overall</source>
        <translation>Global</translation>
    </message>
    <message>
        <source>Tracking MAE per stage (mm)</source>
        <translation>MAE de seguimiento por etapa (mm)</translation>
    </message>
    <message>
        <source>%1 (%2-%3 s)</source>
        <translation>%1 (%2-%3 s)</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Etapa</translation>
    </message>
    <message>
        <source>Signals</source>
        <translation>Señales</translation>
    </message>
    <message>
        <source>Tracking error e = q - q_ref</source>
        <translation>Error de seguimiento e = q - q_ref</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Actuator force tau</source>
        <translation>Fuerza del actuador tau</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Estimated leg mass (+- one standard deviation)</source>
        <translation>Masa estimada de la pierna (+- una desviación típica)</translation>
    </message>
    <message>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <source>leg mass</source>
        <translation>masa de la pierna</translation>
    </message>
    <message>
        <source>no samples in this window</source>
        <translation>no hay muestras en esta ventana</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Eventos</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Prioridad</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Evento</translation>
    </message>
    <message>
        <source>By</source>
        <translation>Por</translation>
    </message>
    <message>
        <source>Therapist notes</source>
        <translation>Notas del terapeuta</translation>
    </message>
    <message>
        <source>no notes</source>
        <translation>sin notas</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>Therapist: %1</source>
        <translation>Terapeuta: %1</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Fecha</translation>
    </message>
    <message>
        <source>Exported by %1</source>
        <translation>Exportado por %1</translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation>Masa de la pierna</translation>
    </message>
    <message>
        <source>Patient effort along the path</source>
        <translation>Esfuerzo del paciente a lo largo de la trayectoria</translation>
    </message>
    <message>
        <source>Patient effort per repetition</source>
        <translation>Esfuerzo del paciente por repetición</translation>
    </message>
    <message>
        <source>Repetition</source>
        <translation>Repetición</translation>
    </message>
    <message>
        <source>Helping, peak (N)</source>
        <translation>A favor, pico (N)</translation>
    </message>
    <message>
        <source>Resisting, peak (N)</source>
        <translation>En contra, pico (N)</translation>
    </message>
    <message>
        <source>Work (J)</source>
        <translation>Trabajo (J)</translation>
    </message>
    <message>
        <source>Guidance</source>
        <translation>Guiado</translation>
    </message>
    <message>
        <source>Isokinetic load range</source>
        <translation>Rango de carga isocinético</translation>
    </message>
    <message>
        <source>Isokinetic load range per repetition</source>
        <translation>Rango de carga isocinético por repetición</translation>
    </message>
    <message>
        <source>Speed (mm/s)</source>
        <translation>Velocidad (mm/s)</translation>
    </message>
    <message>
        <source>Peak (N)</source>
        <translation>Pico (N)</translation>
    </message>
    <message>
        <source>Peak at (s of path)</source>
        <translation>Pico en (s de trayectoria)</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionSetupPanel</name>
    <message>
        <source>%1 - %2, %3</source>
        <translation>%1 - %2, %3</translation>
    </message>
    <message>
        <source>%1 (v%2, %3, %4)</source>
        <translation>%1 (v%2, %3, %4)</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Search by record number or name</source>
        <translation>Buscar por n.º de historia o nombre</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pacientes</translation>
    </message>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Buscar:</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
    <message>
        <source>left</source>
        <translation>izquierda</translation>
    </message>
    <message>
        <source>right</source>
        <translation>derecha</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automático</translation>
    </message>
    <message>
        <source>window least squares (WLS)</source>
        <translation>mínimos cuadrados por ventana (WLS)</translation>
    </message>
    <message>
        <source>recursive least squares (RLS)</source>
        <translation>mínimos cuadrados recursivos (RLS)</translation>
    </message>
    <message>
        <source>&amp;Rehearse on the digital twin first (no patient on the robot)</source>
        <translation>&amp;Ensayar antes en el gemelo digital (sin paciente en el robot)</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source>&amp;Protocol:</source>
        <translation>&amp;Protocolo:</translation>
    </message>
    <message>
        <source>Si&amp;de:</source>
        <translation>La&amp;do:</translation>
    </message>
    <message>
        <source>&amp;Estimator:</source>
        <translation>&amp;Estimador:</translation>
    </message>
    <message>
        <source>Leg &amp;mass on the twin:</source>
        <translation>&amp;Masa de la pierna en el gemelo:</translation>
    </message>
    <message>
        <source>Pre-flight check</source>
        <translation>Comprobación previa</translation>
    </message>
    <message>
        <source>Run pre-&amp;flight check</source>
        <translation>Hacer la comprobación &amp;previa</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Comprobación</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Detalle</translation>
    </message>
    <message>
        <source>S&amp;tart session</source>
        <translation>Emp&amp;ezar la sesión</translation>
    </message>
    <message>
        <source>Fits the robot for this patient: %1 repetitions, %2 s.</source>
        <translation>Cabe en el robot para este paciente: %1 repeticiones, %2 s.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cannot run:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;No se puede ejecutar:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>%1 - %2</source>
        <translation>%1 - %2</translation>
    </message>
    <message>
        <source>Automatic choice: %1</source>
        <translation>Elección automática: %1</translation>
    </message>
    <message>
        <source>Chosen by the therapist (the automatic choice would be %1)</source>
        <translation>Elegido por el terapeuta (la elección automática sería %1)</translation>
    </message>
    <message>
        <source>Leg mass %1 kg: %2</source>
        <translation>Masa de la pierna %1 kg: %2</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>correcto</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>FALLO</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionSummary</name>
    <message>
        <source>not measured: %1</source>
        <translation>no medida: %1</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>no medida</translation>
    </message>
    <message>
        <source>%1 kg +- %2 kg (95 %)</source>
        <translation>%1 kg +- %2 kg (95 %)</translation>
    </message>
    <message>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <source>%1, weighed in %2</source>
        <translation>%1, pesada en %2</translation>
    </message>
    <message>
        <source>%1 (last estimate)</source>
        <translation>%1 (última estimación)</translation>
    </message>
    <message>
        <source>helping up to %1 N, resisting up to %2 N, work %3 J (band +- %4 N)</source>
        <translation>a favor hasta %1 N, en contra hasta %2 N, trabajo %3 J (banda +- %4 N)</translation>
    </message>
    <message>
        <source>%1 % at the start, %2 % at the end (corridor +- %3 mm)</source>
        <translation>%1 % al inicio, %2 % al final (pasillo +- %3 mm)</translation>
    </message>
    <message>
        <source>not measured: the patient never pressed for the set speed</source>
        <translation>no medido: el paciente nunca empujó hasta la velocidad fijada</translation>
    </message>
    <message>
        <source>set %1 mm/s: held at %2 mm/s for %3 s, peak %4 N</source>
        <translation>fijada %1 mm/s: mantenida a %2 mm/s durante %3 s, pico %4 N</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionSummaryTab</name>
    <message>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Etapa</translation>
    </message>
    <message>
        <source>From (s)</source>
        <translation>Desde (s)</translation>
    </message>
    <message>
        <source>To (s)</source>
        <translation>Hasta (s)</translation>
    </message>
    <message>
        <source>MAE q13 (mm)</source>
        <translation>MAE q13 (mm)</translation>
    </message>
    <message>
        <source>MAE q23 (mm)</source>
        <translation>MAE q23 (mm)</translation>
    </message>
    <message>
        <source>MAE q33 (mm)</source>
        <translation>MAE q33 (mm)</translation>
    </message>
    <message>
        <source>MAE q42 (mm)</source>
        <translation>MAE q42 (mm)</translation>
    </message>
    <message>
        <source>Tracking error per stage and actuator</source>
        <translation>Error de seguimiento por etapa y actuador</translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation>Terapeuta</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lado</translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation>Estimador</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Completed repetitions</source>
        <translation>Repeticiones completadas</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>Tracking MAE q13/q23/q33/q42</source>
        <translation>MAE de seguimiento q13/q23/q33/q42</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>RV of the control action q13/q23/q33/q42</source>
        <translation>RV de la acción de control q13/q23/q33/q42</translation>
    </message>
    <message>
        <source>%1 N</source>
        <translation>%1 N</translation>
    </message>
    <message>
        <source>Peak force q13/q23/q33/q42</source>
        <translation>Fuerza máxima q13/q23/q33/q42</translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation>Masa de la pierna</translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation>Alarmas</translation>
    </message>
    <message>
        <source>%1 (%2 high priority)</source>
        <translation>%1 (%2 de prioridad alta)</translation>
    </message>
    <message>
        <source>Saturated ticks</source>
        <translation>Ciclos saturados</translation>
    </message>
    <message>
        <source>Patient effort along the path</source>
        <translation>Esfuerzo del paciente a lo largo de la trayectoria</translation>
    </message>
    <message>
        <source>Guidance</source>
        <translation>Guiado</translation>
    </message>
    <message>
        <source>Isokinetic load range</source>
        <translation>Rango de carga isocinético</translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionTableModel</name>
    <message>
        <source>Running</source>
        <translation>En curso</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>Completada</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Detenida</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>Abortada</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>Interrumpida</translation>
    </message>
    <message>
        <source>%1 (v%2)</source>
        <translation>%1 (v%2)</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>Protocolo</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lado</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Duration (min:s)</source>
        <translation>Duración (min:s)</translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation>Terapeuta</translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation>Estimador</translation>
    </message>
    <message>
        <source>Leg mass (kg)</source>
        <translation>Masa de la pierna (kg)</translation>
    </message>
    <message>
        <source>Tracking MAE (mm)</source>
        <translation>MAE de seguimiento (mm)</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>no medida</translation>
    </message>
</context>
<context>
    <name>genu::ui::SettingsPage</name>
    <message>
        <source>Settings</source>
        <translation>Ajustes</translation>
    </message>
    <message>
        <source>The robot this workstation drives and the defaults of its sessions. Changes to the robot and the language take effect at the next start of Genu.</source>
        <translation>El robot que maneja este puesto y los valores por defecto de sus sesiones. Los cambios del robot y del idioma se aplican en el siguiente inicio de Genu.</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>&amp;Digital twin (training, rehearsal, development)</source>
        <translation>&amp;Gemelo digital (formación, ensayo, desarrollo)</translation>
    </message>
    <message>
        <source>&amp;Robot through the DAQ cards</source>
        <translation>&amp;Robot a través de las tarjetas DAQ</translation>
    </message>
    <message>
        <source>hardware configuration file (JSON)</source>
        <translation>archivo de configuración del hardware (JSON)</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>&amp;Examinar...</translation>
    </message>
    <message>
        <source>built-in: UPV 3UPS+RPU, CF1 geometry</source>
        <translation>integrada: UPV 3UPS+RPU, geometría CF1</translation>
    </message>
    <message>
        <source>Bro&amp;wse...</source>
        <translation>E&amp;xaminar...</translation>
    </message>
    <message>
        <source>Backend:</source>
        <translation>Motor:</translation>
    </message>
    <message>
        <source>DAQ &amp;configuration:</source>
        <translation>&amp;Configuración DAQ:</translation>
    </message>
    <message>
        <source>Robot d&amp;escription:</source>
        <translation>D&amp;escripción del robot:</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Control &amp;rate:</source>
        <translation>&amp;Frecuencia de control:</translation>
    </message>
    <message>
        <source>Workstation</source>
        <translation>Puesto de trabajo</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>Claro</translation>
    </message>
    <message>
        <source>Dark</source>
        <translation>Oscuro</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <source>&amp;Theme:</source>
        <translation>&amp;Tema:</translation>
    </message>
    <message>
        <source>Lock after &amp;inactivity:</source>
        <translation>Bloquear tras &amp;inactividad:</translation>
    </message>
    <message>
        <source>Clinic database:</source>
        <translation>Base de datos de la clínica:</translation>
    </message>
    <message>
        <source>&amp;Save settings</source>
        <translation>&amp;Guardar ajustes</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>DAQ configuration</source>
        <translation>Configuración DAQ</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>Archivos JSON (*.json)</translation>
    </message>
    <message>
        <source>Robot description</source>
        <translation>Descripción del robot</translation>
    </message>
    <message>
        <source>The DAQ backend needs its configuration file.</source>
        <translation>El motor DAQ necesita su archivo de configuración.</translation>
    </message>
    <message>
        <source>There is no file %1.</source>
        <translation>No existe el archivo %1.</translation>
    </message>
    <message>
        <source>Not saved: correct the marked fields.</source>
        <translation>No guardado: corrija los campos marcados.</translation>
    </message>
    <message>
        <source>Saved. The robot and language settings take effect at the next start of Genu.</source>
        <translation>Guardado. Los ajustes del robot y del idioma se aplican en el siguiente inicio de Genu.</translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation>Guardado.</translation>
    </message>
    <message>
        <source>Empty: the built-in description of the UPV 3UPS+RPU robot (CF1 geometry).</source>
        <translation>Vacío: la descripción integrada del robot 3UPS+RPU de la UPV (geometría CF1).</translation>
    </message>
</context>
<context>
    <name>genu::ui::UsersPage</name>
    <message>
        <source>until %1</source>
        <translation>hasta las %1</translation>
    </message>
    <message>
        <source>Users</source>
        <translation>Usuarios</translation>
    </message>
    <message>
        <source>Accounts of this clinic. Therapists run sessions and keep the records; researchers see pseudonymised data only; administrators manage accounts and settings. Every change is recorded in the audit trail.</source>
        <translation>Cuentas de esta clínica. Los terapeutas realizan las sesiones y llevan las fichas; los investigadores solo ven datos seudonimizados; los administradores gestionan las cuentas y los ajustes. Cada cambio queda en el registro de auditoría.</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Usuario</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rol</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Failed sign-ins</source>
        <translation>Intentos fallidos</translation>
    </message>
    <message>
        <source>Created</source>
        <translation>Creada</translation>
    </message>
    <message>
        <source>New account</source>
        <translation>Nueva cuenta</translation>
    </message>
    <message>
        <source>e.g. maria.lopez</source>
        <translation>p. ej. maria.lopez</translation>
    </message>
    <message>
        <source>at least %1 characters</source>
        <translation>al menos %1 caracteres</translation>
    </message>
    <message>
        <source>&amp;Add account</source>
        <translation>&amp;Añadir cuenta</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Rol:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Contraseña:</translation>
    </message>
    <message>
        <source>Re&amp;peat:</source>
        <translation>Re&amp;pita:</translation>
    </message>
    <message>
        <source>Selected account</source>
        <translation>Cuenta seleccionada</translation>
    </message>
    <message>
        <source>&amp;Set password</source>
        <translation>&amp;Establecer contraseña</translation>
    </message>
    <message>
        <source>New pass&amp;word:</source>
        <translation>Nueva contra&amp;seña:</translation>
    </message>
    <message>
        <source>Repea&amp;t:</source>
        <translation>Repi&amp;ta:</translation>
    </message>
    <message>
        <source>&amp;Deactivate</source>
        <translation>&amp;Desactivar</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Desbloquear</translation>
    </message>
    <message>
        <source>Active</source>
        <translation>Activa</translation>
    </message>
    <message>
        <source>Deactivated</source>
        <translation>Desactivada</translation>
    </message>
    <message>
        <source>Locked %1</source>
        <translation>Bloqueada %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;, %2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;, %2</translation>
    </message>
    <message>
        <source>Select an account in the list.</source>
        <translation>Seleccione una cuenta de la lista.</translation>
    </message>
    <message>
        <source>&amp;Activate</source>
        <translation>&amp;Activar</translation>
    </message>
    <message>
        <source>Enter a name for the new account.</source>
        <translation>Escriba un nombre para la nueva cuenta.</translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation>Las dos contraseñas no coinciden. Escriba la misma contraseña dos veces.</translation>
    </message>
    <message>
        <source>Account %1 (%2) added.</source>
        <translation>Cuenta %1 (%2) añadida.</translation>
    </message>
    <message>
        <source>New password set for %1.</source>
        <translation>Nueva contraseña establecida para %1.</translation>
    </message>
    <message>
        <source>%1 can sign in again.</source>
        <translation>%1 puede volver a iniciar sesión.</translation>
    </message>
    <message>
        <source>%1 is deactivated.</source>
        <translation>%1 está desactivada.</translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation>%1 está desbloqueada.</translation>
    </message>
</context>
</TS>
