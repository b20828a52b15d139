// SPDX-License-Identifier: Apache-2.0
// The dissertation's mid-range run, written as the lab wrote it in com_jig_rimu.m: four MATLAB lists (angles in °,
// or ms where the speed is 0; speeds signed by direction). matlab() builds exactly what createComVector.m built:
// `rimu jig preview mid-range.js` gives 65.78 s reconstructed (the recording: 65.775 s).
name("mid range (lab, 2018)");
notes("The mid-range list of com_jig_rimu.m; per-axis mean rate about 44 °/s. Returns to the start.");

matlab(
    [5000, 30, 30, 30, 1000, 130, 30, 40, 80, 2000, 45, 45, 75, 2000, 150, 35, 90, 300, 120, 45, 3000, 60, 120, 200, 45,
     150, 15, 30, 1000, 85, 45, 45, 45, 95, 60, 30, 30, 3000],
    [0, 60, 100, 150, 0, -110, 45, -80, 200, 0, 300, -300, 60, 0, -60, 99, 145, -120, 200, 64, 0, 89, 254, -99, 130,
     -89, -78, -60, 0, 320, 60, -90, 120, 72, 123, -99, -210, 0],
    [5000, 45, 99, 120, 1000, 120, 15, 45, 240, 2000, 75, 360, 65, 2000, 200, 99, 46, 135, 120, 90, 1000, 20, 90, 170,
     25, 20, 95, 30, 1000, 145, 115, 260, 60, 60, 360, 60, 124, 3000],
    [0, 200, 120, -45, 0, -75, 45, -90, -200, 0, 200, -85, 160, 0, 90, -99, 145, -120, 220, 64, 0, 89, 154, -99, 30,
     -89, -220, -70, 0, 120, 187, -180, 60, -30, 104, 55, 109, 0]);
