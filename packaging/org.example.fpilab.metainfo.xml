<?xml version="1.0" encoding="UTF-8"?>
<!--
  AppStream metainfo of FPI Lab (https://www.freedesktop.org/software/appstream/docs/).

  The component id is a reverse domain name. FPI Lab has no domain of its own, and ids under
  the domains of its hosts or of the university its method comes from would claim names that
  are not the project's. example.org is reserved by RFC 2606 and belongs to no one, so
  org.example.fpilab claims nothing; should the project gain a domain, the new id takes this
  one in a <replaces> element.

  Screenshots are left out: AppStream wants them as web addresses (https://...) and the
  project publishes none yet.
-->
<component type="desktop-application">
  <id>org.example.fpilab</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>FPI Lab</name>
  <summary>Simulator of an adaptive controller based on fixed point iteration</summary>
  <developer_name>The FPI Lab authors</developer_name>
  <description>
    <p>
      FPI Lab simulates the fixed point iteration-based adaptive controller of J. K. Tar's
      school at Óbuda University, in its multiple-components form. The controller keeps a
      short buffer of filtered positions and, cycle after cycle, deforms it by an abstract
      rotation until the response of the real system matches what the kinematic design asked
      for, although it knows the system only through an imprecise model.
    </p>
    <p>
      The system under control is a van der Pol oscillator with a time delay. The window shows
      the trajectory, the phase portrait, the accelerations, the control force, the rotation
      angle and the tracking error as the run unfolds, with the adaptive controller and its
      non-adaptive twin side by side. Sliders change the buffer length, the cycle time, the
      measurement noise and the parameters of the rotation, and a stability map shows where
      the iteration converges.
    </p>
    <p>
      It is meant for lectures and for research: the seed paper's simulations are built in as
      presets, and every run can also be made without a window and exported as CSV, JSON and
      figures in PNG, SVG or PDF.
    </p>
  </description>
  <launchable type="desktop-id">fpisim.desktop</launchable>
  <provides>
    <binary>fpisim</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>
          The first release: the simulation core, the window with its six plots, twin runs,
          the stability map, headless exports, parameter sweeps and the seed paper's report.
        </p>
      </description>
    </release>
  </releases>
</component>
