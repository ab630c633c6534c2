<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.vsaworkbench.VsaWorkbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>VSA Workbench</name>
  <summary>Simulate and control a two-inertia variable stiffness actuator</summary>
  <developer_name>VSA Workbench developers</developer_name>
  <description>
    <p>
      VSA Workbench models a variable stiffness actuator as a two-inertia system, after Yang et
      al., Mathematics 2023. Control engineers and students use it to:
    </p>
    <ul>
      <li>reproduce the paper's figures and its Table 2,</li>
      <li>explore how LuGre friction and gravity change the actuator's dynamics,</li>
      <li>learn with guided lessons,</li>
      <li>tune the disturbance observer with sliding-mode control, and run it against a test rig
        over a serial or CAN link, or against the built-in virtual rig, with logging and replay.</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.vsaworkbench.VsaWorkbench.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <provides>
    <binary>vsa-workbench</binary>
    <binary>vsa-sim</binary>
    <binary>vsa-rig-sim</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-16">
      <description>
        <p>First packaged release.</p>
      </description>
    </release>
  </releases>
</component>
