<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>es.upv.Genu</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Genu</name>
  <summary>Knee-rehabilitation robot controller and clinician application</summary>
  <description>
    <p>
      Genu drives the UPV 3UPS+RPU parallel robot for knee rehabilitation and diagnosis. Therapists
      manage patients and exercise protocols and run therapy sessions; a real-time controller with
      gravity compensation estimates the patient's leg mass online, without a force sensor.
    </p>
    <p>
      Without the robot attached, every exercise runs on a digital twin. The clinic data is kept in
      a SQLite file per user or on the clinic's PostgreSQL server, with user accounts and an audit
      trail. The command-line tool genu-cli gives the same functions to scripts.
    </p>
  </description>
  <launchable type="desktop-id">es.upv.Genu.desktop</launchable>
  <icon type="stock">es.upv.Genu</icon>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <developer_name>The Genu authors</developer_name>
  <provides>
    <binary>genu</binary>
    <binary>genu-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>First packaged release: clinician application, genu-cli, digital twin and DAQ backend.</p>
      </description>
    </release>
  </releases>
</component>
