<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.swaylab.SwayLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>SwayLab</name>
  <summary>Posturography workstation: balance tests on a force plate and a trunk IMU</summary>
  <description>
    <p>
      SwayLab runs clinical balance tests — quiet stance, Romberg, mCTSIB, tandem, single-leg stance
      and limits of stability — on a force plate and a trunk-worn IMU, and analyses balance
      recordings in batches for research.
    </p>
    <ul>
      <li>Patients, visits and guided protocols with their checks (weight, stepping off, a lifted foot)</li>
      <li>Force plates and IMUs: a simulator, serial devices, the Wii Balance Board, C3D and text files, phone exports</li>
      <li>The centre of pressure, the centre of mass and the published sway measures, each citing its paper</li>
      <li>Review against normative data with percentiles, trends, and a PDF report</li>
    </ul>
  </description>
  <launchable type="desktop-id">swaylab.desktop</launchable>
  <icon type="stock">swaylab</icon>
  <url type="homepage">https://github.com/swaylab/swaylab</url>
  <developer_name>The SwayLab developers</developer_name>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <provides>
    <binary>swaylab</binary>
    <binary>swaylab-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-24">
      <description>
        <p>The first release: guided protocols, devices, analysis, review and reports.</p>
      </description>
    </release>
  </releases>
</component>
