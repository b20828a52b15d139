// SPDX-License-Identifier: Apache-2.0
// An example profile script: a static start, a few hand-written moves, a seeded random block that returns to where
// it started, and a sweep of the top motor built in a loop. `rimu jig check example.js` validates it.
name("example script");
notes("Static start, a square on both axes, a random slow-range block, a top sweep, back home.");

wait(5000);                       // 5 s static period for bias and initial orientation

// a square: base and top in turn, 90° at 120 °/s, with 1 s rests
repeat(4, function (i) {
    if (i % 2 === 0) {
        base(90, 120);
    } else {
        top(90, 120);
    }
    wait(1000);
});
move(-180, 120, -180, 120);       // both motors back together

random({preset: "slow", seed: 7, count: 10, startWaitMs: 0, endWaitMs: 0});

// the top at increasing speeds, 45° each way
[60, 120, 240].forEach(function (speed) {
    top(45, speed);
    top(-45, speed);
});

var p = position();               // where the motors are now (° turned, in whole microsteps)
if (p.base !== 0 || p.top !== 0) {
    move(-p.base, 60, -p.top, 60);
}
wait(5000);
print("commands:", count());
