<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>CalibrationStepText</name>
    <message>
        <source>1. Camera intrinsics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2. Belt plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3. Belt motion scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4. Camera → robot registration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5. End-to-end check and save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold the %1×%2 chessboard (%3 mm squares) in front of the camera, %4 times: tilted, at different distances, and into every part of the image. The camera finds the corners in each view and fits the lens (focal length, centre, distortion).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lay the %1×%2 chessboard (%3 mm squares) flat on the belt under the camera and stop the belt. One frame gives the camera&apos;s pose over the belt.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave the board where it lies and let the belt carry it about %1 mm downstream, then stop the belt. The encoder counts between the two frames give the belt&apos;s direction and its scale (metres per count).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Let the belt carry the board into the robot&apos;s reach and touch eight of its corners with the tool tip, at two belt stops %1 mm up- and downstream of the robot&apos;s axis. Five touches are fitted, three validate the fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lay the board somewhere new under the camera. Its corners are located by the camera, carried by the encoder to the robot&apos;s axis and compared with where the robot finds them. Then save the calibration for production.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated: on the virtual rig the wizard holds the board up itself (%1 views) and grabs the rendered camera&apos;s frames.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated: the wizard lays the board on the virtual belt and grabs a rendered frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated: the virtual belt carries the board; the encoder counts are the rig&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated: the wizard touches the corners with the virtual tool (touch error %1 mm per axis).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated: the board&apos;s true position on the virtual rig is the reference.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass: at least %1 views with the board found and a reprojection RMS ≤ %2 px.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass: held-out corners mapped onto the belt with an RMS error ≤ %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass: the corners&apos; displacements agree to ≤ %1 mm RMS.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass: fit and validation RMS ≤ %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass: every corner within %1 mm at the robot&apos;s axis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 stages (frame, corners, solve)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Views with the board found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reprojection RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worst view RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image covered by corners</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Focal length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held-out corners RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held-out corners max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera above the belt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conveyor scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 µm/count (%2 counts/m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Displacement residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Board rotation between frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured belt speed at full set-point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m/s (rated %2 m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm (%2 points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave-one-out RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corners checked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Carried to the robot&apos;s axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error at the robot&apos;s axis, RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error at the robot&apos;s axis, max</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CellScene</name>
    <message>
        <source>belt robotFromBelt: not a finite transform; belt not drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>belt width: %1 m is not a positive length; belt not drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>belt x range: %1 … %2 m is not a finite stretch with xMin &lt; xMax; belt not drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pick window direction: (%1, %2) is not a finite, non-zero vector; window not drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pick window begin/end: %1 … %2 m is not a finite stretch with begin &lt; end; window not drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>parts: %n not drawn (track #%1 at (%2, %3, %4) m, φ %5 rad is not finite)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>tool pose: (%1, %2, %3) m, φ %4 rad is not finite; tool not drawn</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CellScenePainter</name>
    <message>
        <source>belt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pick window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r(z) at the belt = %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r(z) = %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1 next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>usable workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>next pick</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>DeltaPick: operator application for camera-guided 4-DOF delta picking robots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read the robot configuration (JSON) from &lt;file&gt;. Default: the user&apos;s deltapick.json; when that does not exist the documented defaults are used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render the main window offscreen to the PNG &lt;file&gt; and exit (for documentation and tests). On the cell page the virtual cell is started and shown running for about ten seconds first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window language: system (follow the system locale), en (English) or fa (Persian, right to left). Remembered for the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--language %1: expected system, en or fa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open on &lt;page&gt;: cell (the live cell, default), manual (jog and teach), plots, alarms or explorer (the kinematics explorer).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--page %1: expected cell, manual, plots, alarms or explorer</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>DeviceStatus</name>
    <message>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected by Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected, not enabled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>enabled, idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>enabled, moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAULT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (firmware %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected%1, waiting for status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOP input open (the e-stop chain is broken or pressed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected%1, tripped at power-up (%2): cleared by Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TRIPPED: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected%1, untripped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running, %1 frames/s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>JogCommand</name>
    <message>
        <source>continuous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.1 mm / 0.1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 mm / 1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>10 mm / 5°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step refused: axis %1, direction %2 is not a jog axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step refused: step %1 for %2 must be positive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step refused: the measured pose is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step refused: the measured joint angles are not numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step refused: %1 at %2° has no pose (%3)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <source>language %1 is not shipped (available: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 translation is missing from this build</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>OverlayPainter</name>
    <message>
        <source>Top view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x–y plane, looking down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x–z plane, looking along +y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>[mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ = %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forearm pair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>platform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>usable workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO 9283 test cube</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>refused target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>last valid pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — showing the last valid pose (grey)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1  y %2  z %3 mm   φ %4°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PlatformText</name>
    <message>
        <source>Articulated plate (default)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper rigid plate (reproduction only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Three arms + rotary axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Par4-like travelling plate: two translating bars joined by a parallelogram that turns the tool through a gear ratio. The physically valid 4-DOF model and the default.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s rigid plate on four single rods. For reproducing the paper only: on a real mechanism this model cannot make the tool rotation φ controllable (parallel singularity everywhere), so it has no usable workspace.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classic three-arm delta for x, y, z plus a separate rotary axis for φ (θ4 = φ + offset).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PoseAssessment</name>
    <message>
        <source>this platform model has no usable workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outside the usable workspace by %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ%1 %2° from its limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ4 %1° from its limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>near a serial singularity (an arm almost stretched or folded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>near a parallel singularity (the platform gains a free motion)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reachable, %1 mm inside the usable workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reachable, limit near: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RobotPainter</name>
    <message>
        <source>No usable workspace for this platform model: no pose passes the reach, limit and singularity checks at every sampled φ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r(z) = %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z outside the usable workspace (%1 … %2 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>usable workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO 9283 cube %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z = %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SettingsPages</name>
    <message>
        <source>Drive bus %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Modbus RTU (serial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Modbus TCP gateway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a whole number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>even</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>odd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data bits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop bits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reply timeout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retries</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TCP gateway host</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TCP port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive %1 slave ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive %1 moves joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(0-based)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mechanism</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Platform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper rigid plate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>articulated plate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>three arms + rotary axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base radius R1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Platform radius R2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper arm L1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm L2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm %1 azimuth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attachment offset β</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plate gear ratio k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotary offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elbow branch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint %1 minimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint %1 maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotary joint limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool rotation limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ball joint limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor speed limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gear ratio N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint acceleration limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint jerk limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad/s³</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control law</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ki</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derivative filter τd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output clamp (0 = none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Integral bound (0 = none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad·s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bus delay compensation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cycles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(/dev/videoN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device path (empty = index)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour-class file</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StartupConfig</name>
    <message>
        <source>configuration file %1 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was not accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source> (and %n more problem(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Configuration ignored: %1%2 — using defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration warning: %1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration: built-in defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration: built-in defaults (%1 refused)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>could not write the default configuration to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration: %1 (first run: written with the defaults)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>TrackLabels</name>
    <message>
        <source>#%1 tentative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1 picking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::AlarmTableModel</name>
    <message>
        <source>%1 (not kept)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shown only here: this alarm is not in the production database.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not acknowledged yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acknowledged at</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::AlarmsPanel</name>
    <message>
        <source>Unacknowledged only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All severities</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Information</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run whose alarms are listed; earlier runs are the history.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acknowledge selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acknowledge all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acknowledge every listed alarm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the listed alarms (filters apply) as CSV.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This run (#%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run #%1, %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The production database is not open: alarms are listed from memory and not kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the alarms from the production database: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot count the unacknowledged alarms: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The production database failed: %1. Alarms it could not store are listed as not kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No database: alarms are shown but not kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not acknowledge: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot export the alarms to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export alarms as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the alarms to %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CalibrationStepPage</name>
    <message>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run this step again with new frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved to %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CalibrationWizard</name>
    <message>
        <source>Calibration wizard</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellControlBar</name>
    <message>
        <source>&amp;Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect and enable the drives, start the conveyor and pick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish the current pick, then hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conveyor up to speed, then pick again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish the current pick, stop the conveyor, disable the drives</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;cover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset the drives and the IO board, lift the tool clear; the cell is then paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: drives stopped at once, conveyor and vacuum off (Esc or F12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no cell connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NO CELL — %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellPage</name>
    <message>
        <source>&lt;b&gt;Virtual rig (simulated)&lt;/b&gt; — no hardware is configured, so the cell runs on the in-process virtual rig: drives, IO board, conveyor, parts and camera are simulated in real time. The robot moves only after Start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The virtual rig (simulated) connects when this page is first shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to the virtual rig (simulated)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting to the virtual rig (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>commissioning the virtual cell failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The virtual rig could not be started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the virtual rig could not be started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Virtual rig (simulated) connected: waiting for the first camera frame…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>press Start to run the cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The virtual rig is closed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the cell is closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e-stop pressed: no cell is connected, nothing to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e-stop pressed by the operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last %1 (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Hardware&lt;/b&gt; — the cell runs on the drives, IO board and camera of the configuration (%1). The robot moves only after Start or a jog in manual operation. The e-stop button here is not a safety function: the hardware e-stop chain is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hardware connects when this page is first shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to the hardware…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting to the hardware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hardware cell could not be opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the hardware cell could not be opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. Production is not possible yet (manual operation is): %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: waiting for the first camera frame…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hardware cell is closed: drives disabled, conveyor and valve off.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellSceneView</name>
    <message>
        <source>Robot and cell view</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::CellStatusPanel</name>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drives</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IO board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot (measured)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool speed (measured / set-point)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conveyor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set-point (applied / production) [mm/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured (encoder) [mm/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Production</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Picked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missed by reason</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Picks / min (last minute)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>picked %1, missed %2 (%3), %4 picks/min</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::ExplorerPanel</name>
    <message>
        <source>Platform model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool centre point x in the base frame [mm]; x points towards arm 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool centre point y in the base frame [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool centre point z in the base frame [mm]; z is up, so working poses are negative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool rotation φ about z [deg], counter-clockwise seen from above</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Home pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x = y = φ = 0, z in the middle of the reachable stretch of the z axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base frame: origin at the centre of the motor plane, z up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0° = upper arm horizontal, pointing outwards; positive = elbow down.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jacobian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sine of the smallest upper-arm/forearm angle. 0 = serial singularity: an arm stretched or folded, the edge of the workspace.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|det| of the normalised constraint matrix A. 0 = parallel singularity: the platform gains a free motion the motors cannot hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest joint rate per tool speed over all directions of motion, from J = B⁻¹A.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial measure (0 = arm stretched/folded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parallel measure (0 = platform free)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity gain [rad/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ4 (rotary)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>limits %1° … %2°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::FormPage</name>
    <message>
        <source>not a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a whole number</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::HsvTuningWidget</name>
    <message>
        <source>Hue min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hue max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saturation min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saturation max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save colour classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No camera frame yet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::JogAxisRow</name>
    <message>
        <source>Hold to turn joint %1 negative; in step mode, one click is one step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to move the tool in −%1; in step mode, one click is one step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to turn joint %1 positive; in step mode, one click is one step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to move the tool in +%1; in step mode, one click is one step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint %1 between its soft limits: amber near a limit, red at it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tool along %1 between the workspace boundaries: amber near one, red at it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position, then the distance to the lower and to the upper limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  (%2 / %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  outside the limits</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::JogPanel</name>
    <message>
        <source>Enter manual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bring the drives and the IO board up for manual operation (cell stopped or paused)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cartesian (x, y, z, φ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint (q1 … q4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the tool along the base frame&apos;s axes, or each joint on its own</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continuous: move while a button is held. A step: one click moves by that much</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed override: 100 % is 100 mm/s along x, y, z, 0.5 rad/s for φ and for joints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why the jog controls are enabled or not</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell&apos;s last answer to a manual command: limits reached, refusals, step results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the cell was closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1%2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>starting</source>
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
        <source>paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency-stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in manual operation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No cell: jog and manual controls need an open cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No cell (%1): jog and manual controls need an open cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell is starting (%1); jog waits for manual operation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog needs manual operation; the cell is %1: press Enter manual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog needs manual operation; the cell is %1: stop or pause it, then press Enter manual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A step move is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the robot&apos;s measured position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Manual operation: hold a button to jog, or choose a step and click</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %  (%2 rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %  (%2 mm/s, φ %3 rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::MainWindow</name>
    <message>
        <source>Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kinematics explorer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Kinematics explorer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Home pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;ell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;cover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About DeltaPick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About DeltaPick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;DeltaPick %1&lt;/h3&gt;&lt;p&gt;Operator application for camera-guided 4-DOF delta picking robots.&lt;/p&gt;&lt;p&gt;The Cell page shows the live cell (on the simulated virtual rig while no hardware is configured): camera, devices, robot, conveyor and production. The Kinematics explorer page sets a target pose and shows the joint angles, the mechanism and the workspace computed live.&lt;/p&gt;&lt;p&gt;Built with Qt %2 (running on Qt %3).&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the window could not be rendered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the virtual cell could not be opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the cell did not reach running within 30 s (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Configuration ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 could not be used. DeltaPick runs with the documented defaults until it is fixed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Manual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the robot and teach points and programs (in manual operation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint position, set-point, following error and velocity command, live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms and events of the cell, with acknowledgement and history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alarms (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Manual (jog and teach)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Alarms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration saved to %1; the cell is reopened with it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration saved to %1; it is used when the cell is next opened (stop it and restart DeltaPick).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes when DeltaPick is started again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the system</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings saved to %1. The virtual cell runs on its own simulated hardware and does not use them; colour changes made here apply to the open cell&apos;s camera at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings saved to %1. Devices, drives, geometry and gains take effect when DeltaPick is restarted; colour changes apply to the open cell&apos;s camera at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration wizard works on the virtual rig&apos;s camera only. This cell runs on hardware; its calibration store is %1 (steps and acceptance limits: docs/vision.md).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::ManualIoControls</name>
    <message>
        <source>Vacuum valve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop conveyor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open or close the suction cup&apos;s vacuum valve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conveyor belt speed to apply [mm/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the conveyor at the speed on the left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the conveyor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conveyor:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::OperatorPages</name>
    <message>
        <source>the cell is closed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::PlotChart</name>
    <message>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::PointTableModel</name>
    <message>
        <source>no point selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no robot attached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reachable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reachable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2: must be a number</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::ProgramPanel</name>
    <message>
        <source>New program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Programs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Program %1: step %2 of %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Program %1 paused before step %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Completed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ended: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record a point before adding a move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a program</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::RobotView</name>
    <message>
        <source>Robot view</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive bus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive train</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour classes not loaded from %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::StepTableModel</name>
    <message>
        <source>Move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vacuum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conveyor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point / value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1: %2 is not a number</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::TeachEditor</name>
    <message>
        <source>%1 refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record point %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete refused: no point in row %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point %1 is used by program %2, step %3: not deleted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete point %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move point %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit refused: no point in row %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit point %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename point %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Program %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New program %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit refused: no program %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete program %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename program %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add step: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete refused: no step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete step: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move step: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit refused: no step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit step: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::TeachPanel</name>
    <message>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the robot&apos;s measured pose as a new point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go-to speed, percent of the robot&apos;s limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Programs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last edit: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reached %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No cell attached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Programs run in manual operation only (now %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No measured pose yet: nothing recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to needs manual operation (now %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A program is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to %1 refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Going to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a point to preview the move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm, Δφ %2° from here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance unknown (no measured pose)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2; %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reachable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reachable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the robot to the selected point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Needs the cell in manual operation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loaded %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save teach file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teach files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load teach file</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltapick::ui::TelemetryPlotPanel</name>
    <message>
        <source>No telemetry source: the motion controller is not running, so there is nothing to plot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All joints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze the plots; the controller keeps recording and Resume catches up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the samples of the visible window as CSV.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save an image of the plots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint position and set-point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>joint angle [rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Following error q_d − q</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>following error [mrad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>velocity command [rad/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q%1 measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>q_d%1 set-point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ω%1 command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor torque: not measured. The drives&apos; current is not read, so no torque curve is shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot save %1: the plots could not be drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot save %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export telemetry as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Saved %n sample(s) to %1.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Export plots as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the plots to %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
