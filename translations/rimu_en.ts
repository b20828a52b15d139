<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>main</name>
    <message>
        <source>RIMU Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open on the simulated lab.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Never start the simulated lab.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run a short profile on the simulated lab and save the window to FILE.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seconds into the run for --screenshot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feed the live views synthetic samples for S seconds and print the CPU used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate of --measure-live, Hz.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --screenshot: no profile run, the simulated RIMU streaming only.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::AlignmentResultPage</name>
    <message>
        <source>Alignment: misalignment fits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean error of the five estimators at each rest against the jig angle, with the 4th-order fit and its 95 % prediction band (MATLAB predint).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>roll error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pitch error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>jig yaw, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>jig pitch, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Yaw run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pitch run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>polynomial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p1 (x⁴)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p2 (x³)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p3 (x²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p4 (x)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max band, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coefficients (rad, ± 95 %)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device id:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running the five estimators on the two runs…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted %1 rest points of %2 and %3 of %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 run (%2 profile), lags in samples: %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Yaw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a jig run (no jig command list)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no alignment polynomials applied before the fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Yaw run %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pitch run %1…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::AlignmentWizard</name>
    <message>
        <source>Alignment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alignment: the two step runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A run of 10° steps of the base (yaw) and one of the top (pitch), each resting 5 s after every step, as yaw_comp_data and pitch_comp_data.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Yaw run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pitch run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Yaw run evaluation:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>default (quirks fixed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dissertation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pitch run profile:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::AttitudePanel</name>
    <message>
        <source>Filter whose estimate the board shows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference ghost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw %1°  roll %2°  pitch %3°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::ComputePage</name>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live run: command %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live run into %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Starting the live run of &apos;%1&apos;…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::DevicesPanel</name>
    <message>
        <source>0xA0  LSM6DS33, 500 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA1  LIS3MDL, 500 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA2  LSM6DS33 + LIS3MDL, 500 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA3  BNO055 raw, 100 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA4  all raw, 100 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA5  all raw + BNO055 quaternion, 100 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA6  LSM6DS33 500 Hz + all at 100 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xA7  LSM6DS33 + LIS3MDL, 750 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0xAA  with temperature, 100 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A tty path, bt:NAME or bt:ADDRESS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search Bluetooth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jig:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect RIMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect jig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU acquisition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BNO055 status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU link statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errors:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resyncs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaps:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skipped bytes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connection losses:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no adapter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated RIMU (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated jig (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n device(s) found</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>search failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>searching…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect RIMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect jig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU: %1 for %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>asking…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>system %1/3, gyro %2/3, acc %3/3, mag %4/3; self-test 0x%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 kB/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::EvalOptionsWidget</name>
    <message>
        <source>default (quirks fixed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dissertation (2018 pipeline exactly)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation profile:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor scenario:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>looked for next to the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIS3MDL calibration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIS3MDL calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrations (*.json *.mat *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::GyroCalibrationWizard</name>
    <message>
        <source>Gyro calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gyro calibration: data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A jig run in which one motor turns at a sequence of constant speeds (giro_test_filt2), recorded or run now.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed-step run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic (LSM6DS33 first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gyroscope:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::GyroResultPage</name>
    <message>
        <source>Gyro calibration: bias and gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean readings of the constant-speed and rest windows against the commanded speed; the gain is 1/|slope| of the driven axis, the bias the mean at rest.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bias (x, y, z), °/s:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gain of the driven axis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driven:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jig acceleration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>commanded speed of the driven motor, °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean reading, °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>± 95 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>offset, °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual σ, °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bias, °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit per axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>commanded, °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>end, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Windows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device id:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting the speed steps of %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted %1 windows of %2 from %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 %3 (± %4 %5 %6, %7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from %1 rest samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from the fit&apos;s offset: the run has no rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ± %2 (%3 axis; the other axes are not excited: gain 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 motor, seen by the %2 axis (sign %3, %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>detected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t_recording = %1·t_jig %2 %3 s (correlation %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ± %2 °/s² over %3 ramps (as read: %4 ± %5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no ramp long enough</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 (not excited)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cmd %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no gyroscope stream (lsm6ds33, imu or bno055)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no %2 gyroscope stream</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::LiveAcquisition</name>
    <message>
        <source>the profile cannot run: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the simulated lab cannot start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recorded %1 samples and %2 jig replies into %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the run was aborted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the run failed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::LivePanel</name>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause or resume the live plots (F8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Visible time span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Span:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gyroscopes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Euler angles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LSM6DS33 gyro %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LSM6DS33 acc %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIS3MDL mag %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw·40/32768</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BNO055 gyro %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BNO055 acc %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BNO055 mag %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw/409.6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LSM6DS33 temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°C</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels shown in the plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cursor at %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>roll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>jig reference %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 error %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::MagCalibrationWizard</name>
    <message>
        <source>Magnetometer calibration</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::MagResultPage</name>
    <message>
        <source>Magnetometer calibration: fit and coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every grey region of the map is a direction the field was never seen from; the fit is only trustworthy where the map is coloured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere coverage:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest gap:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit residual (RMS of |m_cal| − 1):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ca, Cb:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>longitude of the field direction, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>latitude, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log₁₀(1 + samples) per region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>before: |m|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>after: |Ca·m + Cb|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device id:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting the ellipsoid to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted %1 samples of %2 from %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % (%2 of %3 equal-area regions)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1° (a cap around latitude %2°, longitude %3°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (max %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fitted, %2 flagged invalid; field radius %3 %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>✕ largest gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>before: |m|, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the device id the calibration belongs to.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage and fit are good: Finish saves the calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish is disabled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage %1 % is below %2 %: turn the board so that the grey regions of the map fill.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The largest gap (%1°) is wider than %2°: point the board towards the marked direction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fit residual %1 is above %2: the samples do not lie on one ellipsoid (a disturbance, a moving magnet, or saturated readings).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no magnetometer stream (lis3mdl, imu or bno055)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no %2 magnetometer stream</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::MagSourcePage</name>
    <message>
        <source>Magnetometer sphere sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer calibration: data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit the hard- and soft-iron calibration m_cal = Ca·m + Cb to a recording in which the board pointed in every direction, or run a sphere sweep on the jig now.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The top turns through a full circle in 20° steps; the base turns a full circle at every step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic (LIS3MDL first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::MainWindow</name>
    <message>
        <source>RIMU Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D attitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export .&amp;mat…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export .mat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MATLAB (*.mat)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Abort run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start RIMU &amp;stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;top RIMU stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the &amp;simulated lab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause live plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F8 in the live plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pa&amp;lette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Light</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Dark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Wizards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Magnetometer calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Gyroscope calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Alignment…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Time synchronisation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter &amp;optimisation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The wizards library is not part of this build</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+,</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About RIMU Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU Workbench %1
The 2-DoF test jig and the redundant IMU board RIMU: profiles, live data, calibration, evaluation and reports.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated lab: RIMU on %1, jig on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a run is already going on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the profile has errors; see the messages under the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>choose the RIMU and the jig port in the devices panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running %1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — session %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n parameter(s) applied to the live filter</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>RIMU: recording, %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>jig: running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU: %1, %2 Hz, %3 kB/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>jig: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 will be used from the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run in progress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A run is going on. Abort it and quit? What was received is kept.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationDataPage</name>
    <message>
        <source>Parameter optimisation: data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tune on the training sessions, check on the validation sessions; every checked filter in every checked scenario.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenarios</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>default (quirks fixed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dissertation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation profile:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>looked for next to each recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIS3MDL calibration:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationMethodPage</name>
    <message>
        <source>Parameter optimisation: method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exhaustive grid of BruteFit.m for the one-parameter filters, the dissertation&apos;s genetic algorithm for the MEKF, or a local NLopt search.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic (grid for Madgwick, Mahony, CF; GA for the MEKF; NLopt otherwise)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exhaustive grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>genetic algorithm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NLopt (Subplex)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.01:0.01:3 (the dissertation&apos;s; CF crossover i/3 − 0.001)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid FROM:STEP:TO:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GA population:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GA generations:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed (GA, NLopt):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NLopt evaluations:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all cores</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threads:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean KTE of the three axes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean RMSE of the three axes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationResultPage</name>
    <message>
        <source>Parameter optimisation: results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Best parameter and errors per scenario and filter (Table 5 of the dissertation), and the cost against the parameter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>best parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>training KTE, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>training RMSE, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation KTE, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation RMSE, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>evaluations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean KTE over the training sessions, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>generation (GA) / evaluation (NLopt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>best cost, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply to live filters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 evaluations in %2 s%3; profile %4; training: %5; validation: %6.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (cancelled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cancelled: best so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, scenario %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No live filters to apply the parameters to.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied %1 to the live %2 filter.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationRunPage</name>
    <message>
        <source>Parameter optimisation: running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every evaluation&apos;s cost as it arrives and the best so far; Cancel stops the search and keeps the best point found.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>evaluation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cost, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>best so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing %1 training and %2 validation sessions…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Best so far: %1° (%2 in scenario %3, %4 evaluations)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled after %1 evaluations (%2 s); the best points so far are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: %1 evaluations in %2 s.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::OptimisationWizard</name>
    <message>
        <source>Parameter optimisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>filter &apos;%1&apos; has no default search box; choose another filter or method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no training recording chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>choose at least one filter and one scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a jig run (no jig command list)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 in scenario %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the grid tunes one parameter (madgwick, mahony, cf); use ga or nlopt for &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method &apos;%1&apos; is not grid, ga or nlopt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 of %3 evaluations, best %4°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::ProfileEditor</name>
    <message>
        <source>profile name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seed </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use template</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>// JavaScript: move(base°, base°/s, top°, top°/s), wait(ms), repeat(n, fn), random({preset: &quot;slow&quot;}), template(&quot;yaw-steps&quot;) …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply script (Ctrl+Return)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script from table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>top angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>top speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run on the jig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Abort</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>command %v of %m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running the script…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The profile is valid: %n command(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>No preview: the profile has errors.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Total duration %1 s (%n command(s)); ends at base %2°, top %3°</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Open profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profiles (*.json *.js);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::ProfileTableModel</name>
    <message>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base hold ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top hold ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validation</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::ResultsModel</name>
    <message>
        <source>%1 (not applied)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>KTE yaw °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>KTE roll °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>KTE pitch °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>KTE mean °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE yaw °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE roll °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE pitch °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE mean °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lag (samples)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::ResultsView</name>
    <message>
        <source>yaw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>roll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not a jig run (no jig commands): it can be exported but not evaluated against the jig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>default profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dissertation profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation method: the dissertation&apos;s pipeline exactly, or with its quirks fixed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scenario %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inverse variance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor combination (scenarios 1 and 6 use the BNO055 magnetometer and need no LIS3MDL calibration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIS3MDL calibration (optional)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIS3MDL calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrations (*.mat *.csv *.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Euler angle [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Euler and errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Box plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export .mat…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save plot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export .mat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MATLAB (*.mat)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG (*.png);;PDF (*.pdf);;SVG (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an evaluation is running; cancel it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>evaluating %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>evaluation cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n filter(s) evaluated with the %2 profile, scenario %3</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>jig %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mean KTE °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>open a recording first</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n CSV file(s) written to %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>written %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG export needs the Qt SVG module, which is not installed here; save as PNG or PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown plot format (use .png, .pdf or .svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>evaluate a jig run first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a report is .pdf or .html</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>building the report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU Workbench report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::RunController</name>
    <message>
        <source>a run is already going on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU action 0x%1 does not stream samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sessions folder %1 cannot be created</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::SettingsDialog</name>
    <message>
        <source>Settings</source>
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
        <source>empty: the simulated lab when no hardware is attached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stream the simulated RIMU at start-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language takes effect at the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Palette:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default RIMU port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default jig port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions folder:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions folder</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::SimulatedLab</name>
    <message>
        <source>the simulated lab cannot create its pseudo-terminals: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::SourceSelector</name>
    <message>
        <source>Recorded session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live run of a generated profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On the real lab (otherwise the simulated lab)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>/dev/ttyUSB0 or bt:RIMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>/dev/ttyACM0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RIMU port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jig port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 commands, %3 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the RIMU and the jig port for a run on the real lab.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a recorded session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no such file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.rimu *.mat *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::TaskRunner</name>
    <message>
        <source>the computation failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the computation failed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::TimeSyncResultPage</name>
    <message>
        <source>Time synchronisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jig&apos;s replies against the reconstructed command starts: one clock rate and offset fitted to all replies, and what is left of each command&apos;s timing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lag of the estimate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reply clock:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run length:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual timing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal start, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reply start, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal length, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured length, s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual, ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timing %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 commands of %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s (%2 samples of the %3 estimate; negative: the estimate led)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rate %1, offset %2 ms; ratio(2) %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;E&apos; − &apos;S&apos; measured %1 s, reconstructed %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms σ of the replies about the fit; measured − nominal length %2 ± %3 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reply start − fitted clock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured − nominal length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a jig run (no jig command list)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lag of the %1 estimate…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::TimeSyncWizard</name>
    <message>
        <source>Time synchronisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time synchronisation: data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any jig run with the jig&apos;s replies: a recorded session or a profile run now.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jig run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::gui::WizardSupport</name>
    <message>
        <source>%1: cannot create the calibration folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write the file (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iv — inverse-variance weights of all sensors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — gyro %2, acc %3, mag %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::widgets::AttitudeWidget2D</name>
    <message>
        <source>Top (x right, y up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Front (x right, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side (y right, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw %1°  roll %2°  pitch %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Board attitude (2D view: no OpenGL here). Wheel zooms, double click resets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate (w, x, y, z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference (w, x, y, z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle between them: %1°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::widgets::ErrorBoxPlot</name>
    <message>
        <source>Errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outliers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (no data)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1
n = %2
median %3 %9
quartiles %4 … %5 %9
whiskers %6 … %7 %9
outliers %8</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rimu::widgets::LivePlot</name>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a channel in the legend to hide or show it; pause (Space) to zoom and pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n/a</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show all</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
