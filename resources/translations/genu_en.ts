<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>EventLabels</name>
    <message>
        <source>event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>low</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>medium</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>high</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PatientLabels</name>
    <message>
        <source>Female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other or not stated</source>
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
        <source>ACL-deficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Post-reconstruction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ProtocolParameters</name>
    <message>
        <source>Centre pose x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre pose z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre pose θ (ankle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre pose ψ (tibial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude x (half the travel)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude z (rise of the ends)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude θ (ankle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplitude ψ (tibial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Anterior translation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Internal rotation ψ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Anterior offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee flexion from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee flexion to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee to foot (shank length)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angular speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repetitions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warm-up repetitions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warm-up amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold at the ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS window S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS error threshold et</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS convergence threshold ct</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS condition threshold nt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS velocity threshold qpt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLS forgetting factor λ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLS variance threshold vt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLS noise variance v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLS initial variance σ₀</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repetitions and holds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimator (expert)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flexion-extension with hip flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flexion-extension with ankle and knee rotations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Internal-external knee rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ankle rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lachman test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pivot-shift test (partial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Guidance (100 % carries the leg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corridor (furthest across the path)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Isokinetic speed (never faster)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resistance along the path</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SessionReport</name>
    <message>
        <source>Session %1 report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee rehabilitation clinic</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::gui::Application</name>
    <message>
        <source>DAQ (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>digital twin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Genu cannot open the clinic database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Users</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audit trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocols</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::gui::LiveEventText</name>
    <message>
        <source>moving to the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pausing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paused (holding on the path)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped (holding)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>protocol completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the recorder caught up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the recorder writes again; resume when ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording backlog: the exercise holds until the recorder catches up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>set-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>back to neutral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency-stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the worker received %1 (#%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>repetition %1 of %2 completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stopped (holding); acknowledge to go on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fault: the supervisor holds; acknowledge the alarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held: resume re-plans from here, or end the session</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::gui::WorkerLiveSession</name>
    <message>
        <source>robot connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the digital twin (sim backend), at rest at the protocol&apos;s start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>patient and protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 v%3, %4 side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the whole path validates on the robot with a %1 kg leg (%2 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimator ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rehearsal: nothing is recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the clinic database %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the clinic server %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot&apos;s DAQ card answers on every channel (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::AboutPage</name>
    <message>
        <source>Genu %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee rehabilitation and laxity assessment with the UPV 3UPS+RPU parallel robot: model-based control with an online estimate of the patient&apos;s leg mass, without a force sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Components</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kernel:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: real-time kernel, fit for clinical sessions on the robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a real-time kernel. Fine for the digital twin, training and development; the clinical workstation runs PREEMPT_RT.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preemption:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic database:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Universitat Politècnica de València. The robot&apos;s hardware emergency stop is wired outside the software; the software emergency stop (F12 or Ctrl+Space) brings the robot to a controlled stop and holds it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy details</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::AlarmBanner</name>
    <message>
        <source>&amp;Acknowledge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acknowledge the alarm shown; it is logged with the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  (t = %2 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>  +%n more</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>genu::ui::AuditPage</name>
    <message>
        <source>Audit trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Who created, changed, viewed, exported or deleted what, and when. The trail is append-only and each entry is chained by hash to the previous one, so that any change to it can be detected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search user, object or detail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Filter:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A&amp;ction:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>U&amp;ser:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Verify chain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Detail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All actions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All users</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hash %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 entries shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The audit trail is intact: %1 entries, every hash matches its entry and the one before.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at entry #%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>somewhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The audit trail has been altered %1: %2. Keep this database for inspection and contact the person responsible for data protection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the audit trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 entries exported to %2.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to Genu</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is the first start on this workstation. Create the administrator account: the administrator manages the accounts, the settings and the robot description. There is no default password.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. admin or maria.lopez</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Repeat password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Create administrator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Long enough. A sentence of a few words is easy to remember and hard to guess.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At least %1 characters (%2 more).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a name for the administrator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::LiveCharts</name>
    <message>
        <source>Tracking error per actuator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>actuator %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mass (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Platform centre: measured and planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angles: measured and planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>psi</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>psi planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drive limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator forces against the drive limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>load (% of drive limit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient effort along the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>force (N; &gt; 0 helps the motion)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::LoginDialog</name>
    <message>
        <source>Sign in to Genu</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Genu is locked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee rehabilitation and laxity assessment on the UPV robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screen locked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Genu locked the screen after a period without use. Type your password to go on, or sign out so that someone else can sign in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sign &amp;out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The user name or the password is wrong. Check both and try again; after several failed attempts the account is locked for a while.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This account is locked after too many failed sign-ins. An administrator can unlock it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This account is locked after too many failed sign-ins, until %1. An administrator can unlock it sooner.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This account is deactivated. Ask the administrator of the clinic.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::MainWindow</name>
    <message>
        <source>Administrator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Researcher</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signed in: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not signed in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot: none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> or </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Genu - knee rehabilitation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee rehabilitation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lock the screen; your password opens it again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sign &amp;out</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientForm</name>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(choose)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not entered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient gave &amp;informed consent to treatment and recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Record number:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Given name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Family name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Birth date:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected &amp;side:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Diagnosis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis &amp;category:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body &amp;mass:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tibia length:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F&amp;oot length:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Notes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cance&amp;l</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your role may view patients but not change them.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientHistoryView</name>
    <message>
        <source>Session (oldest first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back to the list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Review session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking error (largest actuator MAE)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm, deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lachman anterior displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg mass (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracking MAE (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ ankle (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ψ tibial (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>displacement (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Born %1 · %2 · affected side %3 · %4%5 · body mass %6 · tibia %7 · foot %8%9</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · archived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sessions recorded yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient effort in active exercises (peak along the path)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>against the motion (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with the motion (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Isokinetic strength (peak over the load range)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N, mm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>peak at the set speed (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>set speed (mm/s)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientTableModel</name>
    <message>
        <source>(pseudonymised)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Archived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record no.</source>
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
        <source>Sex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis category</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::PatientsPage</name>
    <message>
        <source>Record number or name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sea&amp;rch:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both sides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Si&amp;de:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All diagnoses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dia&amp;gnosis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show arc&amp;hived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Archive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Archive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n patient(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Archive patient %1? The record and its sessions are kept; the list hides it unless archived patients are shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Archived.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolEditor</name>
    <message>
        <source>active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>passive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passive (the robot moves the leg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active (the patient moves, the robot follows)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic by mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window least squares (WLS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recursive least squares (RLS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Mode:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Estimator:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I &amp;confirm the speed above the clinical default for this protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Validate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation against the robot and the patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cance&amp;l</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New protocol from the template “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. Templates ship with Genu and are not changed: your protocol is saved as a copy under its own name, as version 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (clinic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New version of “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. Saving adds version %2; sessions keep the version they ran.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not validated yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your role may view and validate protocols but not save them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;xpert: estimator parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 to %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient: the robot with the empty platform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Changed since the last validation: validate again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>⚠ Faster than %1 mm/s or %2 deg/s: tick the confirmation to allow it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confirmed: faster than the clinical default.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Within the clinical default (%1 mm/s, %2 deg/s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic for a %1 exercise: WLS (window least squares) for passive, RLS (recursive least squares) for active. Validate to see the choice and its reason.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chosen by the clinic.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not validate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>✔ Valid: the whole path fits the robot for this leg mass.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>✖ Rejected: this protocol cannot run as it is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass checked: %1. Duration %2 min, %3 repetitions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: the protocol does not pass validation (reasons above).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved as version %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolPreview</name>
    <message>
        <source>Platform centre, sagittal plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>planned path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotations over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ψ tibial</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolTableModel</name>
    <message>
        <source>Template</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Origin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::ProtocolsPage</name>
    <message>
        <source>&amp;Library (templates ship with Genu; clinic protocols are versioned):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Version:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved “%1” version %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Version %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No protocol selected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2 version %3 · %4 · estimator %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>passive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed above the clinical default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy and edit…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New version…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Templates are read-only: edit a copy saved under a new name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit and save as the next version; sessions keep the version they ran</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::ReanalysisPanel</name>
    <message>
        <source>Replay the recording through</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RLS (recursive least squares, Algorithm 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WLS (window least squares, Algorithm 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> N^2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forgetting factor &amp;lambda:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Variance threshold vt:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Noise covariance V = v I:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Initial covariance Sigma0 = s I:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Window size S:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Error threshold et:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Convergence threshold ct:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Con&amp;dition threshold nt:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity threshold &amp;qpt:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass: recorded estimate and re-analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>re-analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>re-analysis +- sigma</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The replay failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ticks replayed through %2: %3 accepted, %4 rejected, %5 solves.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Final leg mass: re-analysis %1 kg, recorded %2 kg.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::ReviewPage</name>
    <message>
        <source>Choose a session from the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;ummary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Si&amp;gnals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;vents and notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-a&amp;nalysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking error e = q - q_ref (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator force tau (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator length q and reference (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator velocity (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Platform position x, z (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Platform angles theta, psi (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated leg mass (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Signal:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel or +/- zooms, drag or arrows pans, Shift+drag zooms to the span, Home shows all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window &amp;from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use s&amp;hown range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Zoom to window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;JSON...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Report (PDF)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Priority</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>By</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the therapist observed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note &amp;at:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg-mass scale %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1: %2, %3 v%4, %5, %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q13</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q23</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q33</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q42</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>psi</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>+- sigma</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the note first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note added at %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a session first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report of %1 pages written to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples written to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session-%1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionListPanel</name>
    <message>
        <source>Record number or pseudonym</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;tatus:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;fresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 v%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionPage</name>
    <message>
        <source>ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paused (holding)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HIGH</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MEDIUM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LOW</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stops the robot at once and holds it (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> or </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Therapy session&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>acknowledged: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controlled hold where the robot is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decelerates along the path, holds, and ends the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;End session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ends a session that holds after a fault, and saves it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotation at the current time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add &amp;note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N&amp;ote:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paused by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>resumed by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stop requested by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Loop health&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Events&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rehearsal started on the digital twin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1/%2, repetition %3/%4, %5 s left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimator %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rehearsal (not recorded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>period %1 ms&lt;br/&gt;jitter (p99) %2 ms&lt;br/&gt;missed deadlines %3&lt;br/&gt;display drops %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s  %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s  [%2] %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1 (saved)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rehearsal on the digital twin (not recorded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak force per actuator (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missed deadlines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples shown / dropped by the display</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h2&gt;Session summary&lt;/h2&gt;&lt;table cellspacing=&apos;6&apos;&gt;%1&lt;/table&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop: holding; acknowledge the alarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fault: holding; acknowledge the alarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held: resume re-plans from here, or end the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg %1 kg +- %2 kg (weighed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weighing the leg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg mass not measured: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg mass not measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset leg &amp;estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the expected leg mass (while paused or held); the estimator learns again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg estimate reset by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking MAE q13/q23/q33/q42</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How much the robot does: at 100 % it carries the leg along the path at the protocol&apos;s pace, at 0 % the patient leads and the robot only follows and compensates gravity. A change reaches the robot over about a second.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Guidance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>guidance set to %1 % by the therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; brakes on</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionReport</name>
    <message>
        <source>%1, session %2, generated %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee rehabilitation session report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: session %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>whole session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s to %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient and session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient (pseudonymised)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, version %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Started / ended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>-</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Software</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report covers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Completed repetitions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 high priority)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saturated ticks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg-mass scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking and control action per actuator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q13</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q23</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q33</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q42</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>std (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RV of control (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking MAE per stage (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2-%3 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking error e = q - q_ref</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator force tau</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated leg mass (+- one standard deviation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no samples in this window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Priority</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>By</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient effort along the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient effort per repetition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repetition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Helping, peak (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resisting, peak (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Work (J)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Guidance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Isokinetic load range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Isokinetic load range per repetition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed (mm/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak at (s of path)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionSetupPanel</name>
    <message>
        <source>%1 - %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (v%2, %3, %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search by record number or name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Search:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>window least squares (WLS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recursive least squares (RLS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rehearse on the digital twin first (no patient on the robot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Protocol:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Si&amp;de:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Estimator:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg &amp;mass on the twin:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-flight check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run pre-&amp;flight check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Detail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;tart session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fits the robot for this patient: %1 repetitions, %2 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Cannot run:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 - %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic choice: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chosen by the therapist (the automatic choice would be %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass %1 kg: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionSummary</name>
    <message>
        <source>not measured: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 kg +- %2 kg (95 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, weighed in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (last estimate)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>helping up to %1 N, resisting up to %2 N, work %3 J (band +- %4 N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % at the start, %2 % at the end (corridor +- %3 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured: the patient never pressed for the set speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>set %1 mm/s: held at %2 mm/s for %3 s, peak %4 N</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionSummaryTab</name>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>To (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE q13 (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE q23 (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE q33 (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE q42 (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking error per stage and actuator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Completed repetitions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking MAE q13/q23/q33/q42</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RV of the control action q13/q23/q33/q42</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak force q13/q23/q33/q42</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 high priority)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saturated ticks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient effort along the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Guidance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Isokinetic load range</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SessionTableModel</name>
    <message>
        <source>Running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (v%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration (min:s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leg mass (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking MAE (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::SettingsPage</name>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot this workstation drives and the defaults of its sessions. Changes to the robot and the language take effect at the next start of Genu.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Digital twin (training, rehearsal, development)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Robot through the DAQ cards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hardware configuration file (JSON)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>built-in: UPV 3UPS+RPU, CF1 geometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bro&amp;wse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Backend:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DAQ &amp;configuration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot d&amp;escription:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control &amp;rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Light</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Theme:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lock after &amp;inactivity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic database:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DAQ configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The DAQ backend needs its configuration file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no file %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: correct the marked fields.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved. The robot and language settings take effect at the next start of Genu.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty: the built-in description of the UPV 3UPS+RPU robot (CF1 geometry).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>genu::ui::UsersPage</name>
    <message>
        <source>until %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Users</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accounts of this clinic. Therapists run sessions and keep the records; researchers see pseudonymised data only; administrators manage accounts and settings. Every change is recorded in the audit trail.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed sign-ins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Created</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. maria.lopez</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at least %1 characters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;peat:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Set password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New pass&amp;word:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repea&amp;t:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Deactivate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deactivated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locked %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an account in the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Activate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a name for the new account.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account %1 (%2) added.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New password set for %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 can sign in again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is deactivated.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
