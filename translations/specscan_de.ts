<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/specscan_main.cpp" line="+71"/>
        <source>SpecScan: robotic line-scan inspection of glossy free-form parts.</source>
        <translation>SpecScan: robotergestützte Zeilenkamera-Inspektion glänzender Freiformteile.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mesh or CAD file to open, or a demo part (demo:mirror, demo:mouse, demo:bottle, demo:ycb-bottle).</source>
        <translation>Zu öffnende Netz- oder CAD-Datei oder ein Demoteil (demo:mirror, demo:mouse, demo:bottle, demo:ycb-bottle).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>[mesh]</source>
        <translation>[netz]</translation>
    </message>
    <message>
        <location line="+2"/>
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
        <location line="+1"/>
        <source>file</source>
        <translation>datei</translation>
    </message>
    <message>
        <location line="+15"/>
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
</context>
<context>
    <name>specscan::ui::AboutDialog</name>
    <message>
        <location filename="../ui/main/about_dialog.cpp" line="+23"/>
        <source>About SpecScan</source>
        <translation>Über SpecScan</translation>
    </message>
    <message>
        <location line="+15"/>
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
        <location line="+1"/>
        <source>Copyright 2026 the SpecScan developers. Proprietary software, all rights reserved (see LICENSE); the libraries above keep their own licenses.</source>
        <translation>Copyright 2026 die SpecScan-Entwickler. Proprietäre Software, alle Rechte vorbehalten (siehe LICENSE); die oben genannten Bibliotheken behalten ihre eigenen Lizenzen.</translation>
    </message>
    <message>
        <location line="+2"/>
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
        <location line="+2"/>
        <source>The file contains no usable geometry.</source>
        <translation>Die Datei enthält keine verwendbare Geometrie.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The part is larger than the configured limit.</source>
        <translation>Das Teil ist größer als die eingestellte Grenze.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reading or writing failed at the system level.</source>
        <translation>Lesen oder Schreiben ist auf Systemebene fehlgeschlagen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A device reported a fault.</source>
        <translation>Ein Gerät hat einen Fehler gemeldet.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The operation timed out.</source>
        <translation>Die Zeit für den Vorgang ist abgelaufen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>An internal error occurred.</source>
        <translation>Ein interner Fehler ist aufgetreten.</translation>
    </message>
</context>
<context>
    <name>specscan::ui::LogDock</name>
    <message>
        <location filename="../ui/main/log_dock.cpp" line="+57"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
</context>
<context>
    <name>specscan::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/main_window.cpp" line="+57"/>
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
        <location line="+177"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <source>Cancel loading (Esc)</source>
        <translation>Laden abbrechen (Esc)</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+68"/>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cell: %1</source>
        <translation>Zelle: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No part loaded</source>
        <translation>Kein Teil geladen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 — %2 × %3 × %4 mm, %5 triangles</source>
        <translation>%1 — %2 × %3 × %4 mm, %5 Dreiecke</translation>
    </message>
    <message>
        <location line="+13"/>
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
        <location line="+14"/>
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
        <location line="+12"/>
        <source>Loaded %1</source>
        <translation>%1 geladen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not open %1</source>
        <translation>%1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot Open Part</source>
        <translation>Teil kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not open %1.</source>
        <translation>%1 konnte nicht geöffnet werden.</translation>
    </message>
    <message>
        <location line="+11"/>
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
        <location line="+2"/>
        <source>Units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <location line="+6"/>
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
        <location line="-10"/>
        <source>%1 (from the file)</source>
        <translation>%1 (aus der Datei)</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location filename="../ui/views/part_view.cpp" line="+131"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+66"/>
        <location line="+107"/>
        <source>No part loaded.
Open a mesh or CAD file with File ▸ Open…, pick a demo part, or drop a file here.</source>
        <translation>Kein Teil geladen.
Öffnen Sie eine Netz- oder CAD-Datei mit Datei ▸ Öffnen…, wählen Sie ein Demoteil oder ziehen Sie eine Datei hierher.</translation>
    </message>
</context>
</TS>
