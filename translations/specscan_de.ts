<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/specscan_main.cpp" line="+166"/>
        <source>SpecScan: robotic line-scan inspection of glossy free-form parts.</source>
        <translation>SpecScan: robotergestützte Zeilenkamera-Inspektion glänzender Freiformteile.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Mesh or CAD file to open, or a demo part (demo:mirror, demo:mouse, demo:bottle, demo:ycb-bottle).</source>
        <translation>Zu öffnende Netz- oder CAD-Datei oder ein Demoteil (demo:mirror, demo:mouse, demo:bottle, demo:ycb-bottle).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>[mesh]</source>
        <translation>[netz]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>User interface language, e.g. de or zh_CN.</source>
        <translation>Sprache der Benutzeroberfläche, z. B. de oder zh_CN.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>language</source>
        <translation>sprache</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cell description file (robot, camera, light) for the cell to use.</source>
        <translation>Zellenbeschreibungsdatei (Roboter, Kamera, Beleuchtung) der zu verwendenden Zelle.</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+25"/>
        <source>file</source>
        <translation>datei</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>Render benchmark: open demo:mirror, plan it, orbit the camera for the given number of frames and print one JSON line.</source>
        <translation>Render-Benchmark: demo:mirror öffnen, planen, die Kamera für die angegebene Anzahl Bilder um das Teil kreisen lassen und eine JSON-Zeile ausgeben.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sample count of the benchmark&apos;s large plan (default 1000000).</source>
        <translation>Punktanzahl des großen Benchmark-Plans (Standard 1000000).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>count</source>
        <translation>Anzahl</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Part on the simulated cell&apos;s table (default demo:mirror).</source>
        <translation>Teil auf dem Tisch der simulierten Zelle (Standard demo:mirror).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Records database (runs, reviews, accounts); default %1.</source>
        <translation>Datensatz-Datenbank (Läufe, Sichtprüfungen, Konten); Standard %1.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Only one mesh can be opened at a time.</source>
        <translation>Es kann nur ein Netz gleichzeitig geöffnet werden.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The cell file %1 does not exist.</source>
        <translation>Die Zellendatei %1 existiert nicht.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The cell file %1 cannot be read.</source>
        <translation>Die Zellendatei %1 kann nicht gelesen werden.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>SpecScan</source>
        <translation>SpecScan</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>--bench-render needs a positive number of frames.</source>
        <translation>--bench-render braucht eine positive Anzahl Bilder.</translation>
    </message>
</context>
<context>
    <name>specscan::ui::AboutDialog</name>
    <message>
        <location filename="../ui/main/about_dialog.cpp" line="+23"/>
        <source>About SpecScan</source>
        <translation>Über SpecScan</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Robotic line-scan inspection of glossy free-form parts.</source>
        <translation>Robotergestützte Zeilenkamera-Inspektion glänzender Freiformteile.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Build:</source>
        <translation>Build:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Libraries:</source>
        <translation>Bibliotheken:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>License:</source>
        <translation>Lizenz:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Copyright 2026 the SpecScan developers. Proprietary software, all rights reserved (see LICENSE); the libraries above keep their own licenses.</source>
        <translation>Copyright 2026 die SpecScan-Entwickler. Proprietäre Software, alle Rechte vorbehalten (siehe LICENSE); die oben genannten Bibliotheken behalten ihre eigenen Lizenzen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Data credits:</source>
        <translation>Datenquellen:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>YCB mustard bottle (demo:ycb-bottle) from the YCB Object and Model Set, CC BY 4.0</source>
        <translation>YCB-Senfflasche (demo:ycb-bottle) aus dem YCB Object and Model Set, CC BY 4.0</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Copy to Clipboard</source>
        <translation>In die Zwischenablage kopieren</translation>
    </message>
</context>
<context>
    <name>specscan::ui::AccessControl</name>
    <message>
        <location filename="../ui/users/access_control.cpp" line="+50"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+18"/>
        <location line="+13"/>
        <source>No user accounts are available: the records database is not open.</source>
        <translation>Keine Benutzerkonten verfügbar: Die Datensatz-Datenbank ist nicht geöffnet.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Permission denied: no user accounts are available to allow “%1”.</source>
        <translation>Zugriff verweigert: Es sind keine Benutzerkonten verfügbar, die „%1“ erlauben könnten.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Permission denied: %1 may not %2 (needs the permission “%3”).</source>
        <translation>Zugriff verweigert: %1 darf nicht %2 (erfordert die Berechtigung „%3“).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Permission denied: log in to %1.</source>
        <translation>Zugriff verweigert: Melden Sie sich an, um Folgendes zu tun: %1.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Engineer</source>
        <translation>Ingenieur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Admin</source>
        <translation>Administrator</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The account is locked until %1 after too many wrong passwords. An admin can unlock it.</source>
        <translation>Das Konto ist nach zu vielen falschen Passwörtern bis %1 gesperrt. Ein Administrator kann es entsperren.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Wrong user name or password.</source>
        <translation>Falscher Benutzername oder falsches Passwort.</translation>
    </message>
</context>
<context>
    <name>specscan::ui::CellHeader</name>
    <message>
        <location filename="../ui/cell/cell_header.cpp" line="+172"/>
        <location line="+72"/>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <location line="-70"/>
        <location line="+161"/>
        <source>Connecting</source>
        <translation>Verbinde</translation>
    </message>
    <message>
        <location line="-159"/>
        <source>Connected</source>
        <translation>Verbunden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reconnecting</source>
        <translation>Verbinde erneut</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fault</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+80"/>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <location line="-74"/>
        <source>Normal</source>
        <translation>Normal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reduced</source>
        <translation>Reduziert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Protective stop</source>
        <translation>Schutzstopp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recovery</source>
        <translation>Wiederherstellung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safeguard stop</source>
        <translation>Schutzeinrichtungsstopp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>System emergency stop</source>
        <translation>System-Not-Halt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot emergency stop</source>
        <translation>Roboter-Not-Halt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safety violation</source>
        <translation>Sicherheitsverletzung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safety fault</source>
        <translation>Sicherheitsfehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validate joint id</source>
        <translation>Gelenk-ID prüfen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Automatic mode safeguard stop</source>
        <translation>Schutzstopp im Automatikbetrieb</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Three-position enabling stop</source>
        <translation>Stopp durch Zustimmtaster</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Undefined safety mode</source>
        <translation>Undefinierter Sicherheitsmodus</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>System e-stop</source>
        <translation>System-Not-Halt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot e-stop</source>
        <translation>Roboter-Not-Halt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Violation</source>
        <translation>Verletzung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validate joints</source>
        <translation>Gelenke prüfen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Auto safeguard stop</source>
        <translation>Auto-Schutzstopp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Enabling stop</source>
        <translation>Zustimmstopp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Undefined</source>
        <translation>Undefiniert</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No controller</source>
        <translation>Keine Steuerung</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Confirm safety</source>
        <translation>Sicherheit bestätigen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Booting</source>
        <translation>Startet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Power off</source>
        <translation>Ausgeschaltet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Power on</source>
        <translation>Eingeschaltet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Idle</source>
        <translation>Bereit (Leerlauf)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Backdrive</source>
        <translation>Rücktrieb</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Updating firmware</source>
        <translation>Firmware-Aktualisierung</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>NO CELL</source>
        <translation>KEINE ZELLE</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>NONE</source>
        <translation>KEINE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMULATED CELL</source>
        <translation>SIMULIERTE ZELLE</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>SIM</source>
        <translation>SIM</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>REAL CELL</source>
        <translation>REALE ZELLE</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>REAL</source>
        <translation>REAL</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every device is a simulator: nothing moves, images are rendered.</source>
        <translation>Alle Geräte sind Simulatoren: nichts bewegt sich, Bilder werden berechnet.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real devices are connected: the robot moves.</source>
        <translation>Reale Geräte sind verbunden: der Roboter bewegt sich.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Emergency stop</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stopped (safety)</source>
        <translation>Gestoppt (Sicherheit)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Device fault</source>
        <translation>Gerätefehler</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No devices</source>
        <translation>Keine Geräte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Robot moving</source>
        <translation>Roboter bewegt sich</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cell: %1</source>
        <translation>Zelle: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stopped</source>
        <translation>Gestoppt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Safety: %1</source>
        <translation>Sicherheit: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Robot safety mode: %1</source>
        <translation>Sicherheitsmodus des Roboters: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>EMERGENCY STOP</source>
        <translation>NOT-HALT</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PROTECTIVE STOP</source>
        <translation>SCHUTZSTOPP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No stop</source>
        <translation>Kein Stopp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1
A protective stop is never reset automatically: remove the cause, then unlock it deliberately in the Devices panel.</source>
        <translation>%1
Ein Schutzstopp wird nie automatisch zurückgesetzt: Ursache beseitigen, dann bewusst im Bereich Geräte entriegeln.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Remote</source>
        <translation>Fernsteuerung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Local</source>
        <translation>Lokal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The controller accepts commands from SpecScan.</source>
        <translation>Die Steuerung nimmt Befehle von SpecScan an.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The teach pendant has control: SpecScan cannot move the robot.</source>
        <translation>Das Handbediengerät hat die Kontrolle: SpecScan kann den Roboter nicht bewegen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed %1</source>
        <translation>Geschwindigkeit %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Safety: —</source>
        <translation>Sicherheit: —</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop: —</source>
        <translation>Stopp: —</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No robot state: the robot is not connected.</source>
        <translation>Kein Roboterzustand: der Roboter ist nicht verbunden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Control: —</source>
        <translation>Steuerung: —</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed —</source>
        <translation>Geschwindigkeit —</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Line camera</source>
        <translation>Zeilenkamera</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+2"/>
        <source>Light</source>
        <translation>Beleuchtung</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Depth camera</source>
        <translation>Tiefenkamera</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Line</source>
        <translation>Zeile</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Not configured</source>
        <translation>Nicht konfiguriert</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Next step: %1</source>
        <translation>Nächster Schritt: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Recipe: none</source>
        <translation>Rezept: keines</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recipe: %1 v%2</source>
        <translation>Rezept: %1 v%2</translation>
    </message>
</context>
<context>
    <name>specscan::ui::DevicesDock</name>
    <message>
        <location filename="../ui/cell/devices_dock.cpp" line="+99"/>
        <location line="+8"/>
        <source>Unlock Protective Stop</source>
        <translation>Schutzstopp entriegeln</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Unlock the protective stop only after the cause has been removed and the cell is clear. Unlock now?</source>
        <translation>Den Schutzstopp erst entriegeln, wenn die Ursache beseitigt und die Zelle frei ist. Jetzt entriegeln?</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unlock the protective stop</source>
        <translation>den Schutzstopp entriegeln</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line camera</source>
        <translation>Zeilenkamera</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Light</source>
        <translation>Beleuchtung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth camera</source>
        <translation>Tiefenkamera</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Unlock Protective Stop...</source>
        <translation>Schutzstopp entriegeln...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sensor %1 px, max. line rate %2 kHz, exposure %3–%4 µs</source>
        <translation>Sensor %1 px, max. Zeilenrate %2 kHz, Belichtung %3–%4 µs</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 × %2 px, fx %3, fy %4, cx %5, cy %6 px, range %7–%8 m</source>
        <translation>%1 × %2 px, fx %3, fy %4, cx %5, cy %6 px, Bereich %7–%8 m</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Not configured in this cell.</source>
        <translation>In dieser Zelle nicht konfiguriert.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>simulated (%1)</source>
        <translation>simuliert (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>real (%1)</source>
        <translation>real (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — driver: %2</source>
        <translation>%1 — Treiber: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Next step: %1</source>
        <translation>Nächster Schritt: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Reconnect</source>
        <translation>Neu verbinden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Robot mode: %1
Safety mode: %2
Joints (deg): %3
TCP (mm): %4, %5, %6
TCP rotation vector (rad): %7, %8, %9</source>
        <translation>Robotermodus: %1
Sicherheitsmodus: %2
Gelenke (Grad): %3
TCP (mm): %4, %5, %6
TCP-Rotationsvektor (rad): %7, %8, %9</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No robot state (not connected).</source>
        <translation>Kein Roboterzustand (nicht verbunden).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Speed %1 %</source>
        <translation>Geschwindigkeit %1 %</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: %2 px at %3 kHz, exposure %4 µs
Frames %5, lines %6, incomplete %7, dropped %8</source>
        <translation>%1: %2 px bei %3 kHz, Belichtung %4 µs
Bilder %5, Zeilen %6, unvollständig %7, verworfen %8</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Acquiring</source>
        <translation>Nimmt auf</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Idle</source>
        <translation>Bereit (Leerlauf)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Mode: %1, brightness %2 %, %3</source>
        <translation>Modus: %1, Helligkeit %2 %, %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>continuous</source>
        <translation>Dauerlicht</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pulse</source>
        <translation>Puls</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>on</source>
        <translation>an</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>enabled, dark</source>
        <translation>aktiviert, dunkel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fault: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::Error</name>
    <message>
        <location filename="../ui/main/error_text.cpp" line="+13"/>
        <source>A parameter is out of its valid range.</source>
        <translation>Ein Parameter liegt außerhalb seines gültigen Bereichs.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The file or part does not exist.</source>
        <translation>Die Datei oder das Teil existiert nicht.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The file exists but cannot be read.</source>
        <translation>Die Datei existiert, kann aber nicht gelesen werden.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SpecScan cannot read this file type.</source>
        <translation>SpecScan kann diesen Dateityp nicht lesen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The file is damaged or not what its name says.</source>
        <translation>Die Datei ist beschädigt oder nicht das, was ihr Name angibt.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file contains no usable geometry.</source>
        <translation>Die Datei enthält keine verwendbare Geometrie.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The part is larger than the configured limit.</source>
        <translation>Das Teil ist größer als die eingestellte Grenze.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reading or writing failed at the system level.</source>
        <translation>Lesen oder Schreiben ist auf Systemebene fehlgeschlagen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A device reported a fault.</source>
        <translation>Ein Gerät hat einen Fehler gemeldet.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The operation timed out.</source>
        <translation>Die Zeit für den Vorgang ist abgelaufen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Your role does not allow this action.</source>
        <translation>Ihre Rolle erlaubt diese Aktion nicht.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>An internal error occurred.</source>
        <translation>Ein interner Fehler ist aufgetreten.</translation>
    </message>
</context>
<context>
    <name>specscan::ui::FirstAdminDialog</name>
    <message>
        <location filename="../ui/users/first_admin_dialog.cpp" line="+97"/>
        <source>The user name must be 1 to 64 characters: letters A–Z, digits, dot, underscore or hyphen.</source>
        <translation>Der Benutzername muss 1 bis 64 Zeichen lang sein: Buchstaben A–Z, Ziffern, Punkt, Unterstrich oder Bindestrich.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The password must have at least %1 characters.</source>
        <translation>Das Passwort muss mindestens %1 Zeichen haben.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The password must not be the user name.</source>
        <translation>Das Passwort darf nicht der Benutzername sein.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The two passwords differ. Type the same password twice.</source>
        <translation>Die beiden Passwörter stimmen nicht überein. Geben Sie zweimal dasselbe Passwort ein.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Create the Administrator</source>
        <translation>Administrator anlegen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>This is the first start of SpecScan on this cell: there are no user accounts yet. Create the administrator, who then creates the accounts of operators and engineers.</source>
        <translation>Dies ist der erste Start von SpecScan in dieser Zelle: Es gibt noch keine Benutzerkonten. Legen Sie den Administrator an, der dann die Konten der Bediener und Ingenieure anlegt.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Password rules: at least %1 characters, not the user name. Five wrong passwords in a row lock an account for %2 minutes.</source>
        <translation>Passwortregeln: mindestens %1 Zeichen, nicht der Benutzername. Fünf falsche Passwörter in Folge sperren ein Konto für %2 Minuten.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;User name:</source>
        <translation>&amp;Benutzername:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Repeat password:</source>
        <translation>Passwort &amp;wiederholen:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create</source>
        <translation>Anlegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>specscan::ui::HelpBrowser</name>
    <message>
        <location filename="../ui/main/main_window_records.cpp" line="+347"/>
        <location filename="../ui/users/help_browser.cpp" line="+100"/>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/users/help_browser.cpp" line="+1"/>
        <source>Open the SpecScan user guide</source>
        <translation>Das SpecScan-Benutzerhandbuch öffnen</translation>
    </message>
    <message>
        <location filename="../ui/users/help_browser.cpp" line="-28"/>
        <source>The user guide could not be read.</source>
        <translation>Das Benutzerhandbuch konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>SpecScan User Guide</source>
        <translation>SpecScan-Benutzerhandbuch</translation>
    </message>
</context>
<context>
    <name>specscan::ui::HistoryPage</name>
    <message>
        <location filename="../ui/history/history_page.cpp" line="+65"/>
        <location line="+361"/>
        <source>Pass</source>
        <translation>i. O.</translation>
    </message>
    <message>
        <location line="-359"/>
        <source>FAIL</source>
        <translation>N. I. O.</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+357"/>
        <source>Undecided</source>
        <translation>Ohne Urteil</translation>
    </message>
    <message>
        <location line="-353"/>
        <source>Interrupted</source>
        <translation>Unterbrochen</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+353"/>
        <source>Processing</source>
        <translation>In Bearbeitung</translation>
    </message>
    <message>
        <location line="-351"/>
        <location line="+352"/>
        <source>Completed</source>
        <translation>Abgeschlossen</translation>
    </message>
    <message>
        <location line="-350"/>
        <location line="+351"/>
        <source>Aborted</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="-349"/>
        <location line="+350"/>
        <source>Failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
    <message>
        <location line="-343"/>
        <source>%1: %2 (%3)</source>
        <translation>%1: %2 (%3)</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Created</source>
        <translation>Angelegt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial</source>
        <translation>Seriennummer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lot</source>
        <translation>Los</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Part number</source>
        <translation>Teilenummer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Recipe</source>
        <translation>Rezept</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>Urteil</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Defects</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cycle time</source>
        <translation>Taktzeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cell</source>
        <translation>Zelle</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1@%2</source>
        <translation>%1@%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (reviewed)</source>
        <translation>%1 (gesichtet)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMULATED</source>
        <translation>SIMULIERT</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Real</source>
        <translation>Real</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Result id: %1</source>
        <translation>Ergebnis-ID: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reviewed by %1 at %2; automatic verdict: %3</source>
        <translation>Gesichtet von %1 am %2; automatisches Urteil: %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Partial: not every patch was scanned</source>
        <translation>Unvollständig: Nicht alle Patches wurden gescannt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recorded on the simulated cell</source>
        <translation>In der simulierten Zelle aufgezeichnet</translation>
    </message>
    <message>
        <location line="+187"/>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only runs created on or after this local date</source>
        <translation>Nur Läufe, die an oder nach diesem lokalen Datum angelegt wurden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only runs created on or before this local date</source>
        <translation>Nur Läufe, die an oder vor diesem lokalen Datum angelegt wurden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Serial</source>
        <translation>&amp;Seriennummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Lot</source>
        <translation>&amp;Los</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Part number</source>
        <translation>&amp;Teilenummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recipe</source>
        <translation>&amp;Rezept</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Verdict</source>
        <translation>&amp;Urteil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;tate</source>
        <translation>&amp;Zustand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>any</source>
        <translation>beliebig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact serial number</source>
        <translation>Exakte Seriennummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact lot number</source>
        <translation>Exakte Losnummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact part number (product id)</source>
        <translation>Exakte Teilenummer (Produkt-ID)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exact recipe id (the part number the recipe is for)</source>
        <translation>Exakte Rezept-ID (die Teilenummer, für die das Rezept gilt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+5"/>
        <source>Any</source>
        <translation>Alle</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Fail</source>
        <translation>n. i. O.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The verdict that counts: the reviewed one, else the automatic one</source>
        <translation>Das maßgebliche Urteil: das nach Sichtprüfung, sonst das automatische</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Interrupted only</source>
        <translation>Nur unterbrochene</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open (read-only)</source>
        <translation>Ö&amp;ffnen (nur lesen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reopen the selected run for viewing; nothing can be changed</source>
        <translation>Den ausgewählten Lauf zur Ansicht erneut öffnen; es kann nichts geändert werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF &amp;report…</source>
        <translation>&amp;PDF-Bericht…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the inspection report of the selected run as PDF</source>
        <translation>Den Prüfbericht des ausgewählten Laufs als PDF schreiben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Export</source>
        <translation>Exp&amp;ortieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the runs shown, or their defects, for spreadsheets and MES imports</source>
        <translation>Die angezeigten Läufe oder ihre Fehler für Tabellenkalkulationen und MES-Importe exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Runs as CSV…</source>
        <translation>Läufe als CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Runs as JSON…</source>
        <translation>Läufe als JSON…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Defects as CSV…</source>
        <translation>Fehler als CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Defects as JSON…</source>
        <translation>Fehler als JSON…</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+13"/>
        <location line="+109"/>
        <location line="+31"/>
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n Lauf</numerusform>
            <numerusform>%n Läufe</numerusform>
        </translation>
    </message>
    <message>
        <location line="-30"/>
        <location line="+117"/>
        <location line="+47"/>
        <source>No records database is open.</source>
        <translation>Es ist keine Datensatz-Datenbank geöffnet.</translation>
    </message>
    <message>
        <location line="-149"/>
        <source>Could not read the runs</source>
        <translation>Die Läufe konnten nicht gelesen werden</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>Save the PDF report</source>
        <translation>PDF-Bericht speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF-Dokumente (*.pdf)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Select a run first.</source>
        <translation>Wählen Sie zuerst einen Lauf aus.</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+45"/>
        <source>No file name given.</source>
        <translation>Kein Dateiname angegeben.</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>Writing the report of %1…</source>
        <translation>Bericht von %1 wird geschrieben…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The report was not written</source>
        <translation>Der Bericht wurde nicht geschrieben</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Report written: %1</source>
        <translation>Bericht geschrieben: %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Export the runs</source>
        <translation>Läufe exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Export the defects</source>
        <translation>Fehler exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>JSON files (*.json)</source>
        <translation>JSON-Dateien (*.json)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exporting to %1…</source>
        <translation>Export nach %1…</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The export was not written</source>
        <translation>Der Export wurde nicht geschrieben</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Exported: %1</source>
        <translation>Exportiert: %1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LiveImageDock</name>
    <message>
        <location filename="../ui/scan/line_image_view.cpp" line="+122"/>
        <source>No frame yet. The newest frame of the line camera appears here during a scan.</source>
        <translation>Noch kein Bild. Während eines Scans erscheint hier das neueste Bild der Zeilenkamera.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 × %2 px, %3 bit</source>
        <translation>%1 × %2 px, %3 Bit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exposure</source>
        <translation>Belichtung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 µs</source>
        <translation>%1 µs</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line rate</source>
        <translation>Zeilenrate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dropped frames</source>
        <translation>Verworfene Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Missing lines</source>
        <translation>Fehlende Zeilen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Display</source>
        <translation>Anzeige</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>values %1 to %2 stretched</source>
        <translation>Werte %1 bis %2 gespreizt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Live Image</source>
        <translation>Livebild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel: zoom, drag: pan, double-click: fit</source>
        <translation>Mausrad: Zoom, Ziehen: Verschieben, Doppelklick: Einpassen</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LocaliseDock</name>
    <message>
        <location filename="../ui/localise/localise_dock.cpp" line="+164"/>
        <source>Localisation failed</source>
        <translation>Lokalisierung fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>Part placed at Δx %1 mm, Δy %2 mm, Δyaw %3° from nominal (the localisation should find this).</source>
        <translation>Teil bei Δx %1 mm, Δy %2 mm, ΔGier %3° von der Sollposition abgelegt (die Lokalisierung sollte das finden).</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Accepted for the scan: x %1, y %2, z %3 mm, yaw %4°</source>
        <translation>Für den Scan übernommen: x %1, y %2, z %3 mm, Gier %4°</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+192"/>
        <source>No pose accepted yet: the scan needs an accepted pose.</source>
        <translation>Noch keine Pose übernommen: Der Scan braucht eine übernommene Pose.</translation>
    </message>
    <message>
        <location line="-164"/>
        <source>OK: the part was found</source>
        <translation>OK: Das Teil wurde gefunden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No table plane</source>
        <translation>Keine Tischebene</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No hole: the part is not where it should be</source>
        <translation>Kein Loch: Das Teil liegt nicht, wo es liegen sollte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Footprint mismatch</source>
        <translation>Umriss passt nicht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not converged</source>
        <translation>Nicht konvergiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ambiguous: %1 cannot be determined</source>
        <translation>Mehrdeutig: %1 lässt sich nicht bestimmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a degree of freedom</source>
        <translation>ein Freiheitsgrad</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Not localised</source>
        <translation>Nicht lokalisiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture a depth frame to see the table, then press Localise.</source>
        <translation>Nehmen Sie ein Tiefenbild auf, um den Tisch zu sehen, und drücken Sie dann „Lokalisieren“.</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+96"/>
        <source>Load a part first (Part stage).</source>
        <translation>Laden Sie zuerst ein Teil (Schritt Teil).</translation>
    </message>
    <message>
        <location line="-93"/>
        <source>%1 × %2 pixels, %3 with depth</source>
        <translation>%1 × %2 Pixel, %3 mit Tiefe</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Depth frame captured</source>
        <translation>Tiefenbild aufgenommen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check that the table and the hole the part leaves are visible, then press Localise.</source>
        <translation>Prüfen Sie, dass der Tisch und das Loch, das das Teil hinterlässt, sichtbar sind, und drücken Sie dann „Lokalisieren“.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Check the pose and the green boundary on the part, then press Accept.</source>
        <translation>Prüfen Sie die Pose und den grünen Rand am Teil und drücken Sie dann „Pose übernehmen“.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Check that the depth camera sees the table (lens clear, table 0.4 to 2 m away) and that the cell file&apos;s table plane is right, then capture again.</source>
        <translation>Prüfen Sie, dass die Tiefenkamera den Tisch sieht (Objektiv frei, Tisch 0,4 bis 2 m entfernt) und dass die Tischebene in der Zellendatei stimmt, und nehmen Sie dann erneut auf.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Check that the part lies on the table near its nominal position and in the depth camera&apos;s view, then localise again.</source>
        <translation>Prüfen Sie, dass das Teil nahe seiner Sollposition und im Sichtfeld der Tiefenkamera auf dem Tisch liegt, und lokalisieren Sie dann erneut.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Check that the loaded part is the one on the table and that nothing touches it, then localise again.</source>
        <translation>Prüfen Sie, dass das geladene Teil das Teil auf dem Tisch ist und nichts es berührt, und lokalisieren Sie dann erneut.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Move the part closer to its nominal position (within 50 mm and 20°) and localise again.</source>
        <translation>Legen Sie das Teil näher an seine Sollposition (innerhalb von 50 mm und 20°) und lokalisieren Sie erneut.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The outline of this part is symmetric. Only if the part itself is symmetric about that axis confirm below and accept; otherwise turn the part until it matches its nominal orientation.</source>
        <translation>Der Umriss dieses Teils ist symmetrisch. Nur wenn das Teil selbst um diese Achse symmetrisch ist, bestätigen Sie unten und übernehmen; andernfalls drehen Sie das Teil, bis es seiner Sollorientierung entspricht.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Details: %1</source>
        <translation>Details: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>n = (%1, %2, %3), d = %4 mm, %5 inliers, RMS %6 mm</source>
        <translation>n = (%1, %2, %3), d = %4 mm, %5 Inlier, RMS %6 mm</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>x %1, y %2, z %3 mm, yaw %4°</source>
        <translation>x %1, y %2, z %3 mm, Gier %4°</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Δ %1, %2 mm, Δyaw %3°</source>
        <translation>Δ %1, %2 mm, ΔGier %3°</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 mm (%2 ICP iterations, %3 s)</source>
        <translation>%1 mm (%2 ICP-Iterationen, %3 s)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>mean %1 mm, std %2 mm, %3 points</source>
        <translation>Mittel %1 mm, Std.-Abw. %2 mm, %3 Punkte</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 % of the boundary within 3 mm, hole / footprint area %2</source>
        <translation>%1 % des Randes innerhalb 3 mm, Fläche Loch / Umriss %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No depth camera is configured for this cell.</source>
        <translation>Für diese Zelle ist keine Tiefenkamera konfiguriert.</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+9"/>
        <source>Localise</source>
        <translation>Lokalisieren</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Simulated cell</source>
        <translation>Simulierte Zelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place part</source>
        <translation>Teil ablegen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Put the simulated part at a random offset from its nominal pose (up to 15 mm and 5°), so that the localisation has something to find.</source>
        <translation>Legt das simulierte Teil mit einem zufälligen Versatz zur Sollpose ab (bis 15 mm und 5°), damit die Lokalisierung etwas zu finden hat.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The simulated part lies at its nominal pose.</source>
        <translation>Das simulierte Teil liegt in seiner Sollpose.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel (Esc)</source>
        <translation>Abbrechen (Esc)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pose (base)</source>
        <translation>Pose (Basis)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Offset from nominal</source>
        <translation>Versatz zur Sollpose</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Boundary distance</source>
        <translation>Randabstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>Passung</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+7"/>
        <source>Table plane</source>
        <translation>Tischebene</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Depth frame</source>
        <translation>Tiefenbild</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shown in the 3D view</source>
        <translation>In der 3D-Ansicht gezeigt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Depth cloud (grey: table, amber: objects)</source>
        <translation>Tiefenpunktwolke (grau: Tisch, bernstein: Objekte)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hole boundary before ICP (orange)</source>
        <translation>Lochrand vor ICP (orange)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hole boundary after ICP (green)</source>
        <translation>Lochrand nach ICP (grün)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The part is symmetric: accept the ambiguous pose</source>
        <translation>Das Teil ist symmetrisch: mehrdeutige Pose übernehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accept pose</source>
        <translation>Pose übernehmen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use this pose for the scan. Enabled when the verdict is OK (or ambiguous and confirmed for a symmetric part).</source>
        <translation>Diese Pose für den Scan verwenden. Aktiv, wenn das Ergebnis OK ist (oder mehrdeutig und für ein symmetrisches Teil bestätigt).</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LogDock</name>
    <message>
        <location filename="../ui/main/log_dock.cpp" line="+66"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LoginDialog</name>
    <message>
        <location filename="../ui/users/login_dialog.cpp" line="+103"/>
        <location line="+8"/>
        <source>Log In</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Log in to SpecScan. Operators run scans and review defects; engineers also edit recipes, plans and the cell.</source>
        <translation>Bei SpecScan anmelden. Bediener führen Scans aus und sichten Fehler; Ingenieure bearbeiten zusätzlich Rezepte, Pläne und die Zelle.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;User name:</source>
        <translation>&amp;Benutzername:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Your SpecScan account (letters, digits, dot, underscore, hyphen)</source>
        <translation>Ihr SpecScan-Konto (Buchstaben, Ziffern, Punkt, Unterstrich, Bindestrich)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Five wrong passwords in a row lock the account for a few minutes</source>
        <translation>Fünf falsche Passwörter in Folge sperren das Konto für einige Minuten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>specscan::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/main_window.cpp" line="+79"/>
        <source>Car &amp;Mirror Housing</source>
        <translation>Auto-&amp;Spiegelgehäuse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Computer M&amp;ouse Shell</source>
        <translation>Computer&amp;maus-Gehäuse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Bottle</source>
        <translation>&amp;Flasche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;YCB Mustard Bottle (scanned)</source>
        <translation>&amp;YCB-Senfflasche (gescannt)</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>Planning %1...</source>
        <translation>Plane %1...</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Planning cancelled</source>
        <translation>Planung abgebrochen</translation>
    </message>
    <message>
        <location line="+147"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a mesh or CAD file (%1)</source>
        <translation>Netz- oder CAD-Datei öffnen (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Demo Part</source>
        <translation>&amp;Demoteil öffnen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Clear Menu</source>
        <translation>Menü &amp;leeren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Main Toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset &amp;Camera</source>
        <translation>&amp;Kamera zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole part again</source>
        <translation>Das ganze Teil wieder zeigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset &amp;Layout</source>
        <translation>&amp;Layout zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel loading or planning (Esc)</source>
        <translation>Laden oder Planen abbrechen (Esc)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 Part</source>
        <translation>1 Teil</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>2 Plan</source>
        <translation>2 Planen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>3 Localise</source>
        <translation>3 Lokalisieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>4 Scan</source>
        <translation>4 Scannen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>5 Review</source>
        <translation>5 Prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load and check the part (Ctrl+1)</source>
        <translation>Teil laden und prüfen (Strg+1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan the scan and preview the path (Ctrl+2)</source>
        <translation>Scan planen und Bahn vorab ansehen (Strg+2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find the part on the table with the depth camera (Ctrl+3)</source>
        <translation>Teil mit der Tiefenkamera auf dem Tisch finden (Strg+3)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run the scan (Ctrl+4)</source>
        <translation>Scan ausführen (Strg+4)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Review the detections (Ctrl+5)</source>
        <translation>Befunde prüfen (Strg+5)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Workflow</source>
        <translation>Arbeitsablauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Layers</source>
        <translation>&amp;Ebenen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regions</source>
        <translation>Regionen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Patches</source>
        <translation>Patches</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tour</source>
        <translation>Tour</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Coverage</source>
        <translation>Abdeckung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cell</source>
        <translation>Zelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unreachable</source>
        <translation>Unerreichbar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exterior points coloured by region</source>
        <translation>Außenpunkte nach Region eingefärbt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patch outlines with their scan direction</source>
        <translation>Patch-Umrisse mit Scanrichtung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The line camera at the start of every pass</source>
        <translation>Die Zeilenkamera am Anfang jeder Bahn</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The tour through the passes, numbered</source>
        <translation>Die Tour durch die Bahnen, nummeriert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Passes covering each point; uncovered points in red</source>
        <translation>Bahnen je Punkt; nicht abgedeckte Punkte rot</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table, robot base and depth camera</source>
        <translation>Tisch, Robotersockel und Tiefenkamera</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The arm at the path preview&apos;s pose</source>
        <translation>Der Arm in der Pose der Bahnvorschau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Passes the arm cannot follow where the part lies, in red</source>
        <translation>Bahnen, denen der Arm an der Lage des Teils nicht folgen kann, rot</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan the scan of the loaded part (F5)</source>
        <translation>Scan des geladenen Teils planen (F5)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path Preview</source>
        <translation>Bahnvorschau</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About SpecScan</source>
        <translation>Über &amp;SpecScan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Loading progress</source>
        <translation>Ladefortschritt</translation>
    </message>
    <message>
        <location line="+163"/>
        <source>Localisation: %1</source>
        <translation>Lokalisierung: %1</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Load a part first (Part stage).</source>
        <translation>Zuerst ein Teil laden (Schritt Teil).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check the parameters: %1</source>
        <translation>Parameter prüfen: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Review the detections, browse the history and the statistics (Ctrl+5)</source>
        <translation>Befunde prüfen, Verlauf und Statistik durchsehen (Strg+5)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Review (Ctrl+5): no records database is open</source>
        <translation>Prüfen (Strg+5): Es ist keine Datensatz-Datenbank geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/main/main_window_records.cpp" line="-209"/>
        <source>Recipe saved as version %1 in %2</source>
        <translation>Rezept als Version %1 in %2 gespeichert</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Review of %1 closed: %2</source>
        <translation>Sichtprüfung von %1 abgeschlossen: %2</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>No records database is open: there are no accounts to log in to.</source>
        <translation>Es ist keine Datensatz-Datenbank geöffnet: Es gibt keine Konten zum Anmelden.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>open user management</source>
        <translation>die Benutzerverwaltung öffnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Users</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>not logged in</source>
        <translation>nicht angemeldet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Logged in since %1 (UTC)</source>
        <translation>Angemeldet seit %1 (UTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File &gt; Log In</source>
        <translation>Datei &gt; Anmelden</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Review</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Reci&amp;pe...</source>
        <translation>&amp;Rezept öffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open an inspection recipe: plan, camera, detection and verdict settings</source>
        <translation>Ein Prüfrezept öffnen: Plan-, Kamera-, Erkennungs- und Urteilseinstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save Recipe</source>
        <translation>Rezept &amp;speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the recipe as a new version (engineers)</source>
        <translation>Das Rezept als neue Version speichern (Ingenieure)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Recipe &amp;As...</source>
        <translation>Rezept speichern &amp;unter...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Log &amp;In...</source>
        <translation>&amp;Anmelden...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Log &amp;Out</source>
        <translation>Ab&amp;melden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Tools</source>
        <translation>E&amp;xtras</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Users...</source>
        <translation>&amp;Benutzer...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accounts and roles (admins)</source>
        <translation>Konten und Rollen (Administratoren)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Settings...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Language and theme</source>
        <translation>Sprache und Design</translation>
    </message>
    <message>
        <location filename="../ui/main/main_window.cpp" line="+37"/>
        <location line="+130"/>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <location line="-101"/>
        <source>Planned %1: %2 regions, %3 patches</source>
        <translation>%1 geplant: %2 Regionen, %3 Patches</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Planning failed: %1</source>
        <translation>Planung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning failed</source>
        <translation>Planung fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&lt;br&gt;Reachable by the arm</source>
        <translation>&lt;br&gt;Für den Arm erreichbar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;br&gt;&lt;span style=&apos;color:#e62828&apos;&gt;Unreachable:&lt;/span&gt; %1</source>
        <translation>&lt;br&gt;&lt;span style=&apos;color:#e62828&apos;&gt;Unerreichbar:&lt;/span&gt; %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;Patch %1&lt;/b&gt; (region %2, pass %3 of the tour)&lt;br&gt;%4 × %5 mm, depth %6 mm, max. angle %7°&lt;br&gt;%8 points, %9 lines at %10 kHz, ROI %11 px from %12</source>
        <translation>&lt;b&gt;Patch %1&lt;/b&gt; (Region %2, Bahn %3 der Tour)&lt;br&gt;%4 × %5 mm, Tiefe %6 mm, max. Winkel %7°&lt;br&gt;%8 Punkte, %9 Zeilen bei %10 kHz, ROI %11 px ab %12</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>&lt;b&gt;&lt;span style=&apos;color:%1&apos;&gt;■&lt;/span&gt; Region %2&lt;/b&gt;&lt;br&gt;%3 points, %4 patches, max. angle to the mean normal %5°&lt;br&gt;mean normal (%6, %7, %8)</source>
        <translation>&lt;b&gt;&lt;span style=&apos;color:%1&apos;&gt;■&lt;/span&gt; Region %2&lt;/b&gt;&lt;br&gt;%3 Punkte, %4 Patches, max. Winkel zur mittleren Normalen %5°&lt;br&gt;mittlere Normale (%6, %7, %8)</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>Cell: %1</source>
        <translation>Zelle: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No part loaded</source>
        <translation>Kein Teil geladen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 — %2 × %3 × %4 mm, %5 triangles</source>
        <translation>%1 — %2 × %3 × %4 mm, %5 Dreiecke</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>SpecScan</source>
        <translation>SpecScan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — SpecScan</source>
        <translation>%1 — SpecScan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SpecScan — cell %1</source>
        <translation>SpecScan — Zelle %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 — SpecScan — cell %2</source>
        <translation>%1 — SpecScan — Zelle %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Meshes and CAD files (%1)</source>
        <translation>Netze und CAD-Dateien (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open Part</source>
        <translation>Teil öffnen</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+7"/>
        <source>Loading: %p%</source>
        <translation>Laden: %p%</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Loading %1...</source>
        <translation>%1 wird geladen...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: %p%</source>
        <translation>%1: %p%</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Loaded %1</source>
        <translation>%1 geladen</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Could not open %1</source>
        <translation>%1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot Open Part</source>
        <translation>Teil kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not open %1.</source>
        <translation>%1 konnte nicht geöffnet werden.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Loading %1 cancelled</source>
        <translation>Laden von %1 abgebrochen</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PartInfoDock</name>
    <message>
        <location filename="../ui/main/part_info_dock.cpp" line="+47"/>
        <location line="+10"/>
        <source>Part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Property</source>
        <translation>Eigenschaft</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>none loaded</source>
        <translation>keines geladen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Triangles</source>
        <translation>Dreiecke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vertices</source>
        <translation>Eckpunkte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 × %2 × %3 mm</source>
        <translation>%1 × %2 × %3 mm</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>%1 (from the file)</source>
        <translation>%1 (aus der Datei)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (assumed)</source>
        <translation>%1 (angenommen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file does not declare its unit; check the size below.</source>
        <translation>Die Datei gibt ihre Einheit nicht an; prüfen Sie die Größe unten.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Box minimum</source>
        <translation>Quader-Minimum</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+1"/>
        <source>(%1, %2, %3) mm</source>
        <translation>(%1, %2, %3) mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Box maximum</source>
        <translation>Quader-Maximum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 cm²</source>
        <translation>%1 cm²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Watertight</source>
        <translation>Wasserdicht</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open boundary edges</source>
        <translation>Offene Randkanten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Non-manifold edges</source>
        <translation>Nicht-mannigfaltige Kanten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inconsistently oriented edges</source>
        <translation>Inkonsistent orientierte Kanten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dropped degenerate triangles</source>
        <translation>Entfernte degenerierte Dreiecke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Merged vertices</source>
        <translation>Zusammengeführte Eckpunkte</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Import warnings</source>
        <translation>Importwarnungen</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PartView</name>
    <message>
        <location filename="../ui/views/part_view.cpp" line="+775"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+108"/>
        <location line="+621"/>
        <source>No part loaded.
Open a mesh or CAD file with File ▸ Open…, pick a demo part, or drop a file here.</source>
        <translation>Kein Teil geladen.
Öffnen Sie eine Netz- oder CAD-Datei mit Datei ▸ Öffnen…, wählen Sie ein Demoteil oder ziehen Sie eine Datei hierher.</translation>
    </message>
    <message>
        <location line="-345"/>
        <source>Regions N&lt;sub&gt;R&lt;/sub&gt; = %1 (γ = %2°)&lt;br&gt;Patches: %3&lt;br&gt;Coverage: %4 %&lt;br&gt;&lt;span style=&apos;color:#f28b82&apos;&gt;■&lt;/span&gt; not covered (coverage layer)</source>
        <translation>Regionen N&lt;sub&gt;R&lt;/sub&gt; = %1 (γ = %2°)&lt;br&gt;Patches: %3&lt;br&gt;Abdeckung: %4 %&lt;br&gt;&lt;span style=&apos;color:#f28b82&apos;&gt;■&lt;/span&gt; nicht abgedeckt (Ebene Abdeckung)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;span style=&apos;color:#e62828&apos;&gt;☒&lt;/span&gt; unreachable where the part lies: %1 of %2 passes</source>
        <translation>&lt;span style=&apos;color:#e62828&apos;&gt;☒&lt;/span&gt; an der Lage des Teils unerreichbar: %1 von %2 Bahnen</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PathPreview</name>
    <message>
        <location filename="../ui/plan/path_preview.cpp" line="+85"/>
        <source>Previous pose</source>
        <translation>Vorherige Pose</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next pose</source>
        <translation>Nächste Pose</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+63"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="-63"/>
        <location line="+69"/>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <location line="-68"/>
        <source>Scrub through the camera poses of the tour</source>
        <translation>Durch die Kameraposen der Tour blättern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback speed</source>
        <translation>Wiedergabegeschwindigkeit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 of %2 poses cannot be reached by the arm in this cell: the plan cannot be executed as it is.</source>
        <translation>%1 von %2 Posen sind für den Arm in dieser Zelle nicht erreichbar: der Plan ist so nicht ausführbar.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>All %1 poses are reachable (inverse kinematics within the joint limits).</source>
        <translation>Alle %1 Posen sind erreichbar (inverse Kinematik innerhalb der Gelenkgrenzen).</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Plan the part to preview the robot&apos;s path.</source>
        <translation>Teil planen, um die Roboterbahn vorab zu sehen.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Pose %1 of %2: pass %3 of %4 (patch %5), %6</source>
        <translation>Pose %1 von %2: Bahn %3 von %4 (Patch %5), %6</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>last line</source>
        <translation>letzte Zeile</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>first line</source>
        <translation>erste Zeile</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unreachable: %1</source>
        <translation>Nicht erreichbar: %1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::PlanDock</name>
    <message>
        <location filename="../ui/plan/plan_dock.cpp" line="+181"/>
        <location line="+36"/>
        <source>Plan</source>
        <translation>Planen</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>Region similarity γ:</source>
        <translation>Regionsähnlichkeit γ:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patch similarity β:</source>
        <translation>Patch-Ähnlichkeit β:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples N&lt;sub&gt;M&lt;/sub&gt;:</source>
        <translation>Abtastpunkte N&lt;sub&gt;M&lt;/sub&gt;:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segmentation:</source>
        <translation>Segmentierung:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Focal length f:</source>
        <translation>Brennweite f:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>f-number:</source>
        <translation>Blendenzahl:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Working distance w:</source>
        <translation>Arbeitsabstand w:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan speed v:</source>
        <translation>Scangeschwindigkeit v:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Largest angle between a point&apos;s normal and its region&apos;s mean normal (paper eq. 5), 1–89°.</source>
        <translation>Größter Winkel zwischen der Normalen eines Punkts und der mittleren Normalen seiner Region (Gl. 5 des Artikels), 1–89°.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest angle between a point&apos;s normal and its patch&apos;s camera axis (paper eq. 7), 1–89°.</source>
        <translation>Größter Winkel zwischen der Normalen eines Punkts und der Kameraachse seines Patches (Gl. 7 des Artikels), 1–89°.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points sampled on the surface; 0 = automatic (about six across the widest in-focus pass), up to 2,000,000.</source>
        <translation>Auf der Oberfläche abgetastete Punkte; 0 = automatisch (etwa sechs über die breiteste scharfe Bahn), bis 2.000.000.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed of the sampling and the segmentation: the same seed gives the same plan.</source>
        <translation>Startwert für Abtastung und Segmentierung: gleicher Startwert, gleicher Plan.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fast: same guarantee as the paper&apos;s Algorithm 1 with far fewer passes. Paper: Algorithm 1 as written.</source>
        <translation>Schnell: dieselbe Garantie wie Algorithmus 1 des Artikels mit weit weniger Durchläufen. Artikel: Algorithmus 1 wie beschrieben.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lens focal length in mm (Cinegon 1.8/16: 16 mm).</source>
        <translation>Brennweite des Objektivs in mm (Cinegon 1.8/16: 16 mm).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Aperture f-number; larger gives more depth of view V&lt;sub&gt;D&lt;/sub&gt; (Cinegon: f/1.8 to f/16).</source>
        <translation>Blendenzahl; größer ergibt mehr Schärfentiefe V&lt;sub&gt;D&lt;/sub&gt; (Cinegon: f/1,8 bis f/16).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance from the camera to the surface along the optical axis, in mm.</source>
        <translation>Abstand der Kamera zur Oberfläche entlang der optischen Achse, in mm.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Travel speed of the camera during a pass, in mm/s; sets the line rate (eq. 17).</source>
        <translation>Verfahrgeschwindigkeit der Kamera während einer Bahn, in mm/s; bestimmt die Zeilenrate (Gl. 17).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fast</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper (Algorithm 1)</source>
        <translation>Artikel (Algorithmus 1)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Plan the scan of the loaded part (F5)</source>
        <translation>Scan des geladenen Teils planen (F5)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel planning (Esc)</source>
        <translation>Planung abbrechen (Esc)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N_M: sampled points</source>
        <translation>N_M: abgetastete Punkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N_E: exterior points</source>
        <translation>N_E: Außenpunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N_R: regions</source>
        <translation>N_R: Regionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patches (passes)</source>
        <translation>Patches (Bahnen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coverage</source>
        <translation>Abdeckung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path length</source>
        <translation>Weglänge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan time</source>
        <translation>Scanzeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reachable passes</source>
        <translation>Erreichbare Bahnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling</source>
        <translation>Abtastung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exterior filter</source>
        <translation>Außenfilter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segmentation</source>
        <translation>Segmentierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patch planning</source>
        <translation>Patch-Planung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tour</source>
        <translation>Tour</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coverage check</source>
        <translation>Abdeckungsprüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Planning time</source>
        <translation>Planungszeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Parameters changed since this plan was made: plan again before scanning.</source>
        <translation>Parameter seit diesem Plan geändert: vor dem Scannen neu planen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+146"/>
        <source>Click a patch or a region point in the 3D view to see its numbers.</source>
        <translation>Einen Patch oder Regionspunkt in der 3D-Ansicht anklicken, um seine Werte zu sehen.</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Field of view V&lt;sub&gt;F&lt;/sub&gt; = %1 mm, depth of view V&lt;sub&gt;D&lt;/sub&gt; = %2 mm, pixel footprint %3 µm</source>
        <translation>Sichtfeld V&lt;sub&gt;F&lt;/sub&gt; = %1 mm, Schärfentiefe V&lt;sub&gt;D&lt;/sub&gt; = %2 mm, Pixelabdruck %3 µm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Line rate %1 kHz of at most %2 kHz%3</source>
        <translation>Zeilenrate %1 kHz von höchstens %2 kHz%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> — too fast for the camera: lower the speed</source>
        <translation> — zu schnell für die Kamera: Geschwindigkeit senken</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+6"/>
        <source>Planning: %p%</source>
        <translation>Planung: %p%</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: %p%</source>
        <translation>%1: %p%</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not checked</source>
        <translation>nicht geprüft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 of %2 (%3 %)</source>
        <translation>%1 von %2 (%3 %)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
</context>
<context>
    <name>specscan::ui::RecipeActions</name>
    <message>
        <location filename="../ui/users/recipe_actions.cpp" line="+44"/>
        <source>SpecScan recipes (*.json);;All files (*)</source>
        <translation>SpecScan-Rezepte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Recipe Warning</source>
        <translation>Rezeptwarnung</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>%1 = %2 is outside the Plan panel&apos;s range; the panel shows %3 and a save writes that.</source>
        <translation>%1 = %2 liegt außerhalb des Bereichs im Fenster „Planen“; das Fenster zeigt %3, und beim Speichern wird dieser Wert geschrieben.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>open recipe %1</source>
        <translation>Rezept %1 öffnen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opening the recipe was refused: %1</source>
        <translation>Das Öffnen des Rezepts wurde abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+9"/>
        <location line="+116"/>
        <source>Open Recipe</source>
        <translation>Rezept öffnen</translation>
    </message>
    <message>
        <location line="-120"/>
        <source>%1 The recipe in use is unchanged.

%2</source>
        <translation>%1 Das verwendete Rezept bleibt unverändert.

%2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>The recipe&apos;s CAD %1 cannot be checked: %2</source>
        <translation>Das CAD %1 des Rezepts kann nicht geprüft werden: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The CAD %1 changed since the recipe was saved (SHA-256 differs); check the plan before scanning.</source>
        <translation>Das CAD %1 hat sich seit dem Speichern des Rezepts geändert (SHA-256 weicht ab); prüfen Sie den Plan vor dem Scannen.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Recipe Warnings</source>
        <translation>Rezeptwarnungen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>A recipe save is still running.</source>
        <translation>Ein Rezept wird noch gespeichert.</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+84"/>
        <source>save recipe %1</source>
        <translation>Rezept %1 speichern</translation>
    </message>
    <message>
        <location line="-81"/>
        <location line="+84"/>
        <source>Saving the recipe was refused; nothing was written.

%1</source>
        <translation>Das Speichern des Rezepts wurde abgelehnt; es wurde nichts geschrieben.

%1</translation>
    </message>
    <message>
        <location line="-82"/>
        <location line="+6"/>
        <location line="+31"/>
        <location line="+17"/>
        <location line="+30"/>
        <source>Save Recipe</source>
        <translation>Rezept speichern</translation>
    </message>
    <message>
        <location line="-80"/>
        <location line="+30"/>
        <source>The recipe was not saved: %1</source>
        <translation>Das Rezept wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The recipe was saved, but the audit log could not be written: %1</source>
        <translation>Das Rezept wurde gespeichert, aber das Audit-Protokoll konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location line="+39"/>
        <location line="+8"/>
        <source>Save Recipe As</source>
        <translation>Rezept speichern unter</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Part number (the product id runs are filed under):</source>
        <translation>Teilenummer (die Produkt-ID, unter der Läufe abgelegt werden):</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ReportWriter</name>
    <message>
        <location filename="../ui/reports/report_writer.cpp" line="+91"/>
        <source>Inspection report</source>
        <translation>Prüfbericht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial number</source>
        <translation>Seriennummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lot</source>
        <translation>Los</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Part number</source>
        <translation>Teilenummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Result id</source>
        <translation>Ergebnis-ID</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Job</source>
        <translation>Auftrag</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recipe</source>
        <translation>Rezept</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1, version %2</source>
        <translation>%1, Version %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recipe hash (SHA-256)</source>
        <translation>Rezept-Hash (SHA-256)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan hash</source>
        <translation>Plan-Hash</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scanned with software</source>
        <translation>Geprüft mit Software</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Report written by software</source>
        <translation>Bericht erstellt von Software</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Started (UTC)</source>
        <translation>Begonnen (UTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ended (UTC)</source>
        <translation>Beendet (UTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time</source>
        <translation>Taktzeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> (partial)</source>
        <translation> (unvollständig)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (simulated cell)</source>
        <translation> (simulierte Zelle)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patches</source>
        <translation>Bahnen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 of %2 scanned</source>
        <translation>%1 von %2 geprüft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Automatic verdict</source>
        <translation>Automatisches Urteil</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+4"/>
        <source>Reviewed verdict</source>
        <translation>Urteil nach Sichtprüfung</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>%1 (by %2, %3 UTC)</source>
        <translation>%1 (von %2, %3 UTC)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>not reviewed</source>
        <translation>nicht gesichtet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No device serials were recorded.</source>
        <translation>Es wurden keine Geräte-Seriennummern aufgezeichnet.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Defects (%1)</source>
        <translation>Fehler (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No defects were found.</source>
        <translation>Es wurden keine Fehler gefunden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No.</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Crop</source>
        <translation>Ausschnitt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Defect</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decision</source>
        <translation>Entscheidung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reviewers</source>
        <translation>Prüfer</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>no image</source>
        <translation>kein Bild</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>image not available</source>
        <translation>Bild nicht verfügbar</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>open</source>
        <translation>offen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: %2&lt;br&gt;%3 UTC</source>
        <translation>%1: %2&lt;br&gt;%3 UTC</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1, %2 mm, score %3&lt;br&gt;patch %4, position %5 mm</source>
        <translation>%1, %2 mm, Bewertung %3&lt;br&gt;Bahn %4, Position %5 mm</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 further defects are not listed.</source>
        <translation>%1 weitere Fehler sind nicht aufgeführt.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Written %1 UTC by %2.</source>
        <translation>Erstellt %1 UTC von %2.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Inspection report %1</source>
        <translation>Prüfbericht %1</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ReviewJob</name>
    <message>
        <location filename="../ui/review/review_job.cpp" line="+168"/>
        <source>No records database is open.</source>
        <translation>Es ist keine Datensatz-Datenbank geöffnet.</translation>
    </message>
    <message>
        <location line="+41"/>
        <location line="+32"/>
        <source>No run is open for review.</source>
        <translation>Es ist kein Lauf zur Sichtprüfung geöffnet.</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>Log in to record review decisions (the review records who decided).</source>
        <translation>Melden Sie sich an, um Entscheidungen der Sichtprüfung zu speichern (die Sichtprüfung hält fest, wer entschieden hat).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Defect %1 is not listed in this review.</source>
        <translation>Fehler %1 ist in dieser Sichtprüfung nicht aufgeführt.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Log in to close the review (the review records who closed it).</source>
        <translation>Melden Sie sich an, um die Sichtprüfung abzuschließen (die Sichtprüfung hält fest, wer sie abgeschlossen hat).</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ReviewPage</name>
    <message>
        <location filename="../ui/review/review_page.cpp" line="+30"/>
        <source>Scratch</source>
        <translation>Kratzer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dent</source>
        <translation>Delle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dust</source>
        <translation>Staub</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reflection</source>
        <translation>Reflexion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edge</source>
        <translation>Kante</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Other</source>
        <translation>Sonstiges</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Accepted (real defect)</source>
        <translation>Akzeptiert (echter Fehler)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rejected (false alarm)</source>
        <translation>Verworfen (Fehlalarm)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+32"/>
        <source>Unsure</source>
        <translation>Unsicher</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>PASS</source>
        <translation>I. O.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FAIL</source>
        <translation>N. I. O.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>undecided</source>
        <translation>ohne Urteil</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>scratch</source>
        <translation>Kratzer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pit</source>
        <translation>Delle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dust</source>
        <translation>Staub</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>other</source>
        <translation>sonstiges</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Accepted</source>
        <translation>Akzeptiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rejected</source>
        <translation>Verworfen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open</source>
        <translation>Offen</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1  %2 mm  %3</source>
        <translation>%1  %2 mm  %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Defect %1, patch %2: %3, %4 mm, score %5 (severity %6)</source>
        <translation>Fehler %1, Patch %2: %3, %4 mm, Bewertung %5 (Schweregrad %6)</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>image not available</source>
        <translation>Bild nicht verfügbar</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>loading…</source>
        <translation>wird geladen…</translation>
    </message>
    <message>
        <location line="+192"/>
        <source>The run could not be opened for review.</source>
        <translation>Der Lauf konnte nicht zur Sichtprüfung geöffnet werden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The run could not be opened for review: %1</source>
        <translation>Der Lauf konnte nicht zur Sichtprüfung geöffnet werden: %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The decision was not stored: %1</source>
        <translation>Die Entscheidung wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Review closed: the part verdict %1 is stored.</source>
        <translation>Sichtprüfung abgeschlossen: Das Teil-Urteil %1 ist gespeichert.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The review was not closed: %1</source>
        <translation>Die Sichtprüfung wurde nicht abgeschlossen: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>image not available
%1</source>
        <translation>Bild nicht verfügbar
%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+41"/>
        <source>Open a finished run to review its defects.</source>
        <translation>Öffnen Sie einen abgeschlossenen Lauf, um seine Fehler zu sichten.</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>&amp;Accept (A)</source>
        <translation>A&amp;kzeptieren (A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A real defect</source>
        <translation>Ein echter Fehler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reject (R)</source>
        <translation>Ve&amp;rwerfen (R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A false alarm; needs a reason</source>
        <translation>Ein Fehlalarm; erfordert einen Grund</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Unsure (U)</source>
        <translation>&amp;Unsicher (U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ask someone else; does not complete the review</source>
        <translation>Jemand anderen fragen; schließt die Sichtprüfung nicht ab</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reason:</source>
        <translation>Grund:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comment:</source>
        <translation>Kommentar:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optional comment (Enter to edit, Enter again to return)</source>
        <translation>Optionaler Kommentar (Enter zum Bearbeiten, erneut Enter zum Zurückkehren)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(no reason)</source>
        <translation>(kein Grund)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Decisions on this defect:</source>
        <translation>Entscheidungen zu diesem Fehler:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decision</source>
        <translation>Entscheidung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Comment</source>
        <translation>Kommentar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close review</source>
        <translation>Sichtprüfung abschließen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Keys: A accept, R reject, U unsure, N / P or arrows next / previous, Home / End, O overlay, F fit, +/- zoom, Enter comment</source>
        <translation>Tasten: A akzeptieren, R verwerfen, U unsicher, N / P oder Pfeiltasten nächster / vorheriger, Pos1 / Ende, O Overlay, F einpassen, +/- Zoom, Enter Kommentar</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Opening run %1…</source>
        <translation>Lauf %1 wird geöffnet…</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>image not available
the defect has no stored image</source>
        <translation>Bild nicht verfügbar
zu diesem Fehler ist kein Bild gespeichert</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Loading image…</source>
        <translation>Bild wird geladen…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No run open for review.</source>
        <translation>Kein Lauf zur Sichtprüfung geöffnet.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Run %1 — serial %2, part %3, %4</source>
        <translation>Lauf %1 — Seriennummer %2, Teil %3, %4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 of %2 decided (%3 accepted, %4 rejected, %5 unsure, %6 open)</source>
        <translation>%1 von %2 entschieden (%3 akzeptiert, %4 verworfen, %5 unsicher, %6 offen)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Part verdict: %1</source>
        <translation>Teil-Urteil: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (reviewed %1 by %2)</source>
        <translation> (gesichtet am %1 von %2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>This run has no flagged defects to review.</source>
        <translation>Dieser Lauf hat keine markierten Fehler zu sichten.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>at x %1, y %2, z %3 mm on the part</source>
        <translation>bei x %1, y %2, z %3 mm auf dem Teil</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>position on the part not mapped</source>
        <translation>Position auf dem Teil nicht zugeordnet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Defect %1 of %2 (id %3, patch %4): %5, %6 mm, score %7, %8. Decision: %9</source>
        <translation>Fehler %1 von %2 (ID %3, Patch %4): %5, %6 mm, Bewertung %7, %8. Entscheidung: %9</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>open</source>
        <translation>offen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>No run is open for review.</source>
        <translation>Es ist kein Lauf zur Sichtprüfung geöffnet.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This run is open read-only: decisions cannot be changed here.</source>
        <translation>Dieser Lauf ist schreibgeschützt geöffnet: Entscheidungen können hier nicht geändert werden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No user is logged in: log in to record review decisions.</source>
        <translation>Kein Benutzer angemeldet: Melden Sie sich an, um Entscheidungen der Sichtprüfung zu speichern.</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Still storing the previous decision; press the key again in a moment.</source>
        <translation>Die vorherige Entscheidung wird noch gespeichert; drücken Sie die Taste gleich noch einmal.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A rejection (false alarm) needs a reason: choose one in the list, then press R again.</source>
        <translation>Ein Verwerfen (Fehlalarm) erfordert einen Grund: Wählen Sie einen in der Liste und drücken Sie dann erneut R.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Storing…</source>
        <translation>Wird gespeichert…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Stored: %1.</source>
        <translation>Gespeichert: %1.</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Every defect needs a decision (accept or reject) before the review can be closed.</source>
        <translation>Jeder Fehler braucht eine Entscheidung (akzeptieren oder verwerfen), bevor die Sichtprüfung abgeschlossen werden kann.</translation>
    </message>
</context>
<context>
    <name>specscan::ui::ScanDock</name>
    <message>
        <location filename="../ui/scan/scan_dock.cpp" line="+45"/>
        <source>Idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+510"/>
        <source>Preflight</source>
        <translation>Vorabprüfung</translation>
    </message>
    <message>
        <location line="-508"/>
        <source>Localising</source>
        <translation>Lokalisiert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scanning</source>
        <translation>Scannt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reconnecting</source>
        <translation>Verbindet neu</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Finishing</source>
        <translation>Schließt ab</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Completed</source>
        <translation>Abgeschlossen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Aborted</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>The scan could not start</source>
        <translation>Der Scan konnte nicht starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the failed preflight items (see the list and what to do), then press Scan again.</source>
        <translation>Beheben Sie die fehlgeschlagenen Prüfpunkte (siehe Liste und was zu tun ist) und drücken Sie dann erneut „Scannen“.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cannot resume yet</source>
        <translation>Fortsetzen noch nicht möglich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear the stop in the Devices dock (Unlock), then press Resume.</source>
        <translation>Heben Sie den Stopp im Geräte-Fenster auf (Entsperren) und drücken Sie dann „Fortsetzen“.</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Load a part first (Part stage).</source>
        <translation>Laden Sie zuerst ein Teil (Schritt Teil).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan the part first (Plan stage).</source>
        <translation>Planen Sie zuerst das Teil (Schritt Planen).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The plan is out of date: plan again (Plan stage).</source>
        <translation>Der Plan ist veraltet: Planen Sie erneut (Schritt Planen).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Localise the part and accept its pose first (Localise stage).</source>
        <translation>Lokalisieren Sie zuerst das Teil und übernehmen Sie seine Pose (Schritt Lokalisieren).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No robot is configured for this cell.</source>
        <translation>Für diese Zelle ist kein Roboter konfiguriert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No line camera is configured.</source>
        <translation>Keine Zeilenkamera konfiguriert.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Enter the part&apos;s serial number</source>
        <translation>Seriennummer des Teils eingeben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every record is filed under the serial number of the part on the table.</source>
        <translation>Jeder Datensatz wird unter der Seriennummer des Teils auf dem Tisch abgelegt.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>start a scan of %1</source>
        <translation>einen Scan von %1 starten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scan refused</source>
        <translation>Scan abgelehnt</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The scan settings are not valid</source>
        <translation>Die Scan-Einstellungen sind ungültig</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>%v of %m patches</source>
        <translation>%v von %m Bereichen</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>What to do: %1</source>
        <translation>Was zu tun ist: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Preflight: all %1 checks passed</source>
        <translation>Vorabprüfung: alle %1 Prüfungen bestanden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Preflight: %1 of %2 checks failed</source>
        <translation>Vorabprüfung: %1 von %2 Prüfungen fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 of %2 patches</source>
        <translation>%1 von %2 Bereichen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: patch %2 of %3</source>
        <translation>%1: Bereich %2 von %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Elapsed %1, remaining about %2, %3 s per patch</source>
        <translation>Vergangen %1, verbleibend etwa %2, %3 s pro Bereich</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Protective stop</source>
        <translation>Schutzstopp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The run is paused. Make the cell safe, clear the stop in the Devices dock (Unlock), then press Resume. The interrupted patch is scanned again.</source>
        <translation>Der Lauf ist angehalten. Sichern Sie die Zelle, heben Sie den Stopp im Geräte-Fenster auf (Entsperren) und drücken Sie dann „Fortsetzen“. Der unterbrochene Bereich wird erneut gescannt.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Device lost</source>
        <translation>Gerät verloren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The run tries to reconnect. Check the device&apos;s cable and power; press Resume when it is back, or Abort to end the run (the record is kept as partial).</source>
        <translation>Der Lauf versucht, die Verbindung wiederherzustellen. Prüfen Sie Kabel und Stromversorgung des Geräts; drücken Sie „Fortsetzen“, wenn es wieder da ist, oder „Abbrechen“, um den Lauf zu beenden (der Datensatz bleibt als unvollständig erhalten).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stopped by the operator</source>
        <translation>Vom Bediener gestoppt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Motion is halted and the run is paused. Press Resume to scan the interrupted patch again, or Abort to end the run.</source>
        <translation>Die Bewegung ist gestoppt und der Lauf angehalten. Drücken Sie „Fortsetzen“, um den unterbrochenen Bereich erneut zu scannen, oder „Abbrechen“, um den Lauf zu beenden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Patch failed</source>
        <translation>Bereich fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The patch stays without results and the record becomes partial. Check the line camera and the light; the run goes on with the next patch.</source>
        <translation>Der Bereich bleibt ohne Ergebnis und der Datensatz wird unvollständig. Prüfen Sie Zeilenkamera und Beleuchtung; der Lauf setzt mit dem nächsten Bereich fort.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the cause named above and start a new scan.</source>
        <translation>Beheben Sie die oben genannte Ursache und starten Sie einen neuen Scan.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: verdict %2, %3 of %4 patches done (%5 failed), %6 defects, %7 s&lt;br&gt;Record %8 in %9</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;: Urteil %2, %3 von %4 Bereichen erledigt (%5 fehlgeschlagen), %6 Fehler, %7 s&lt;br&gt;Datensatz %8 in %9</translation>
    </message>
    <message>
        <location line="+42"/>
        <location line="+15"/>
        <source>Scan</source>
        <translation>Scannen</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Passes to scan</source>
        <translation>Zu scannende Bahnen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Serial number</source>
        <translation>Seriennummer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lot</source>
        <translation>Los</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random defects</source>
        <translation>Zufällige Fehler</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Records</source>
        <translation>Datensätze</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>SIM-&lt;time&gt; if empty</source>
        <translation>SIM-&lt;Zeit&gt;, wenn leer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>required</source>
        <translation>erforderlich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The serial number of the part on the table; the record is filed under it.</source>
        <translation>Die Seriennummer des Teils auf dem Tisch; der Datensatz wird darunter abgelegt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The production lot of the part (optional).</source>
        <translation>Das Produktionslos des Teils (optional).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All</source>
        <translation>Alle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan only the first passes of the tour (a partial record). 0 scans all of them.</source>
        <translation>Nur die ersten Bahnen der Tour scannen (unvollständiger Datensatz). 0 scannt alle.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulated cell: defects placed at random on the simulated part.</source>
        <translation>Simulierte Zelle: zufällig auf dem simulierten Teil platzierte Fehler.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pause after the current patch.</source>
        <translation>Nach dem aktuellen Bereich anhalten.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop (not an emergency stop)</source>
        <translation>Stopp (kein Not-Halt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Halts the robot&apos;s motion and pauses the run. For danger use the emergency stop button of the cell.</source>
        <translation>Stoppt die Bewegung des Roboters und hält den Lauf an. Bei Gefahr den Not-Halt-Taster der Zelle benutzen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End the run; the record is closed as aborted (partial).</source>
        <translation>Beendet den Lauf; der Datensatz wird als abgebrochen (unvollständig) geschlossen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
</context>
<context>
    <name>specscan::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/users/settings_dialog.cpp" line="+121"/>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Theme:</source>
        <translation>&amp;Design:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System (%1)</source>
        <translation>System (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The language of menus, panels and messages; applies at once</source>
        <translation>Die Sprache der Menüs, Fenster und Meldungen; gilt sofort</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Light</source>
        <translation>Hell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dark</source>
        <translation>Dunkel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dark suits a dim cell. Both themes keep colour for abnormal states only.</source>
        <translation>Dunkel eignet sich für eine schwach beleuchtete Zelle. Beide Designs verwenden Farbe nur für abnormale Zustände.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Both settings apply at once and are kept for the next start. The --lang option overrides the language for one run.</source>
        <translation>Beide Einstellungen gelten sofort und bleiben für den nächsten Start erhalten. Die Option --lang überschreibt die Sprache für einen Programmlauf.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>specscan::ui::StatisticsPage</name>
    <message>
        <location filename="../ui/history/statistics_page.cpp" line="+103"/>
        <source>Scratch</source>
        <translation>Kratzer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pit / dent</source>
        <translation>Delle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dust</source>
        <translation>Staub</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Other</source>
        <translation>Sonstiges</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Patch %1</source>
        <translation>Patch %1</translation>
    </message>
    <message>
        <location line="+256"/>
        <source>No records database is open.</source>
        <translation>Es ist keine Datensatz-Datenbank geöffnet.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The statistics could not be computed: %1 (%2)</source>
        <translation>Die Statistik konnte nicht berechnet werden: %1 (%2)</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>%1 (the %2 largest of %3)</source>
        <translation>%1 (die %2 größten von %3)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+24"/>
        <location line="+146"/>
        <source>Defects</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="-167"/>
        <source>Cumulative %</source>
        <translation>Kumuliert %</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>no defects</source>
        <translation>keine Fehler</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cumulative share</source>
        <translation>Kumulierter Anteil</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Cycle time of the completed runs</source>
        <translation>Taktzeit der abgeschlossenen Läufe</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1–%2 s</source>
        <translation>%1–%2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+16"/>
        <location line="+91"/>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <location line="-95"/>
        <source>no completed runs</source>
        <translation>keine abgeschlossenen Läufe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time</source>
        <translation>Taktzeit</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Yield per week</source>
        <translation>Ausbeute pro Woche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Yield per day</source>
        <translation>Ausbeute pro Tag</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Yield %</source>
        <translation>Ausbeute %</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>no runs</source>
        <translation>keine Läufe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Week from (inspected parts)</source>
        <translation>Woche ab (geprüfte Teile)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Day (inspected parts)</source>
        <translation>Tag (geprüfte Teile)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+58"/>
        <source>Yield</source>
        <translation>Ausbeute</translation>
    </message>
    <message>
        <location line="-45"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 passed, %2 failed</source>
        <translation>%1 i. O., %2 n. i. O.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 of %2 reviewed defects rejected</source>
        <translation>%1 von %2 gesichteten Fehlern verworfen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Defects by class (Pareto)</source>
        <translation>Fehler nach Klasse (Pareto)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Defects by region (Pareto)</source>
        <translation>Fehler nach Region (Pareto)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No runs in this selection.</source>
        <translation>Keine Läufe in dieser Auswahl.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n run(s) selected; false alarms (rejected in review) are not counted as defects.</source>
        <translation>
            <numerusform>%n Lauf ausgewählt; Fehlalarme (bei der Sichtprüfung verworfen) zählen nicht als Fehler.</numerusform>
            <numerusform>%n Läufe ausgewählt; Fehlalarme (bei der Sichtprüfung verworfen) zählen nicht als Fehler.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last 24 h</source>
        <translation>Letzte 24 h</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last 7 days</source>
        <translation>Letzte 7 Tage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last 30 days</source>
        <translation>Letzte 30 Tage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Serial</source>
        <translation>&amp;Seriennummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Lot</source>
        <translation>&amp;Los</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Part number</source>
        <translation>&amp;Teilenummer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recipe</source>
        <translation>&amp;Rezept</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>any</source>
        <translation>beliebig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inspected</source>
        <translation>Geprüft</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>False-alarm rate</source>
        <translation>Fehlalarmquote</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time (mean)</source>
        <translation>Taktzeit (Mittelwert)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time (P95)</source>
        <translation>Taktzeit (P95)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Completed runs with a pass or fail verdict</source>
        <translation>Abgeschlossene Läufe mit Urteil i. O. oder n. i. O.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rejected / reviewed defects (unsure decisions are not counted)</source>
        <translation>Verworfene / gesichtete Fehler (unsichere Entscheidungen werden nicht gezählt)</translation>
    </message>
</context>
<context>
    <name>specscan::ui::UsersDialog</name>
    <message>
        <location filename="../ui/users/users_dialog.cpp" line="+49"/>
        <source>&amp;User name:</source>
        <translation>&amp;Benutzername:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Role:</source>
        <translation>&amp;Rolle:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>User:</source>
        <translation>Benutzer:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>R&amp;epeat password:</source>
        <translation>Passwort &amp;wiederholen:</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The two passwords differ.</source>
        <translation>Die beiden Passwörter stimmen nicht überein.</translation>
    </message>
    <message>
        <location line="+60"/>
        <location line="+93"/>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <location line="-62"/>
        <source>Cannot read the accounts: %1</source>
        <translation>Die Konten können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+1"/>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>until %1</source>
        <translation>bis %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>&amp;Deactivate</source>
        <translation>&amp;Deaktivieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&amp;Activate</source>
        <translation>&amp;Aktivieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Only an admin can change accounts. You can see the list.</source>
        <translation>Nur ein Administrator kann Konten ändern. Sie können die Liste ansehen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accounts of this cell. Every change is written to the audit log with the old and the new value.</source>
        <translation>Konten dieser Zelle. Jede Änderung wird mit dem alten und dem neuen Wert in das Audit-Protokoll geschrieben.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Another account change is still running.</source>
        <translation>Eine andere Kontoänderung läuft noch.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>create user %1</source>
        <translation>Benutzer %1 anlegen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Created %1 (%2).</source>
        <translation>%1 (%2) angelegt.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>change the role of %1</source>
        <translation>die Rolle von %1 ändern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is now %2.</source>
        <translation>%1 ist jetzt %2.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>unlock %1</source>
        <translation>%1 entsperren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 is unlocked.</source>
        <translation>%1 ist entsperrt.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>activate %1</source>
        <translation>%1 aktivieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deactivate %1</source>
        <translation>%1 deaktivieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is active.</source>
        <translation>%1 ist aktiv.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 is deactivated.</source>
        <translation>%1 ist deaktiviert.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>set the password of %1</source>
        <translation>das Passwort von %1 setzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The password of %1 is set.</source>
        <translation>Das Passwort von %1 ist gesetzt.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>New User</source>
        <translation>Neuer Benutzer</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Change Role</source>
        <translation>Rolle ändern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role of %1:</source>
        <translation>Rolle von %1:</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Set Password</source>
        <translation>Passwort setzen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Users</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Active</source>
        <translation>Aktiv</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Locked</source>
        <translation>Gesperrt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Last login</source>
        <translation>Letzte Anmeldung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New User...</source>
        <translation>&amp;Neuer Benutzer...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create an account with a role and an initial password</source>
        <translation>Ein Konto mit einer Rolle und einem Anfangspasswort anlegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change &amp;Role...</source>
        <translation>&amp;Rolle ändern...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Operator: scans and reviews; engineer: also recipes, plans, cell and devices; admin: also users</source>
        <translation>Bediener: Scans und Sichtprüfungen; Ingenieur: zusätzlich Rezepte, Pläne, Zelle und Geräte; Administrator: zusätzlich Benutzer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Unlock</source>
        <translation>&amp;Entsperren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unlock an account locked after too many wrong passwords</source>
        <translation>Ein nach zu vielen falschen Passwörtern gesperrtes Konto entsperren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A deactivated account cannot log in; its records stay</source>
        <translation>Ein deaktiviertes Konto kann sich nicht anmelden; seine Datensätze bleiben erhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set &amp;Password...</source>
        <translation>&amp;Passwort setzen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set a new password for the selected account</source>
        <translation>Ein neues Passwort für das ausgewählte Konto setzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
</TS>
