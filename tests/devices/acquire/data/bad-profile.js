// A profile script with a syntax error on line 4: `rimu acquire` must name the file and the line, and create no
// session.
base(90, 60);
wait(500 500);
