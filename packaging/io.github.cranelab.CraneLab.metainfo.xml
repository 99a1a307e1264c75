<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata of CraneLab, checked by the ctest test package.metainfo_validates
     with appstreamcli validate in its no-network mode. -->
<component type="desktop-application">
  <id>io.github.cranelab.CraneLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>CraneLab</name>
  <summary>Operate and simulate a laboratory tower crane</summary>
  <developer_name>The CraneLab developers</developer_name>
  <description>
    <p>
      CraneLab is the operator and laboratory program for an INTECO laboratory tower crane.
      It runs robust controllers on the crane, or on a built-in simulator of it: conventional
      sliding mode control (SMC) and integral sliding mode control (ISMC) with a boundary
      layer, on a four-degree-of-freedom nonlinear model with friction.
    </p>
    <p>Features:</p>
    <ul>
      <li>an operator window with a 3D view of the crane, live plots and live gains with a stability indicator</li>
      <li>a 1 kHz real-time control loop on the simulator or on the crane over a serial port, with an emergency stop</li>
      <li>headless closed-loop simulations with trajectories as CSV and metrics as JSON</li>
      <li>recording of every run, and an emulator of the crane's serial protocol</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.cranelab.CraneLab.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Education</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>crane</keyword>
    <keyword>control</keyword>
    <keyword>sliding mode</keyword>
    <keyword>simulation</keyword>
  </keywords>
  <provides>
    <binary>cranelab</binary>
    <binary>cranelab-emulator</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First packaged release: operator GUI, headless simulation and real-time loop, serial emulator.</p>
      </description>
    </release>
  </releases>
</component>
